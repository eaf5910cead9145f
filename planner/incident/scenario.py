"""The incident itself in the SUMO check: a blocked lane closed, an emergency vehicle driven along its path.

Both check runs (hold the action, keep the plan) apply the same scenario at the incident time, so the
action is judged under the incident and not under normal traffic:

- *blocked lane* (and pedestrians in a crosswalk): the through lane nearest the kerb on each named
  approach, at the stop line, is closed to every vehicle class (libsumo lane permissions); vehicles
  already on it may leave, no new one enters;
- *road closed* in both directions: every lane of both approaches of the road, at the stop line;
- *emergency vehicle*: one vehicle of SUMO's class `emergency` departs at the incident time from the
  far end of the named approach and drives straight through (where the approach has no through
  movement, a T-junction's stem, it takes the first turn it has); its travel and waiting time to the
  exit edge are measured (the paper's AETT/AEWT for one vehicle).

The approaches are the signal's own (`planner.control.phases`): a side with two stop-line edges (a cluster)
has each of them closed.

Other categories (congestion, processions) change demand, not the road: no scenario is applied.
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace

from pipeline.network import Intersection
from pipeline.sumo.live import libsumo
from planner.control.phases import PhaseList, paper_phases
from planner.incident.rules import IncidentReading

EV_ID = "incident-emergency-vehicle"
EV_TYPE = "incident-emergency"
CLOSES_LANE = ("blocked lane", "pedestrians")


@dataclass(frozen=True)
class Scenario:
    """What is changed in the simulation at the incident time."""

    closed_on: tuple[str, ...] = ()          # approaches whose kerbside through lane is closed
    emergency_from: str | None = None         # approach the emergency vehicle arrives on
    label: str = "no change to the road (the category changes demand, not the network)"
    all_lanes: bool = False                   # every lane of the closed approaches, not the kerbside one

    def to_dict(self) -> dict:
        return {"closed_on": list(self.closed_on), "emergency_from": self.emergency_from, "label": self.label,
                "all_lanes": self.all_lanes}


def scenario_for(signal: Intersection | PhaseList, reading: IncidentReading) -> Scenario:
    """The scenario the incident's reading implies at this signal (approaches it does not have are left out)."""
    pl = signal if isinstance(signal, PhaseList) else paper_phases(signal)
    here = tuple(a for a in reading.approaches if pl.edges_of(a))
    if reading.category == "road closed" and here:
        return Scenario(closed_on=here, all_lanes=True,
                        label=f"road closed: every lane of the {'/'.join(here)} approach"
                              f"{'es' if len(here) > 1 else ''} closed at the stop line")
    reading = replace(reading, approaches=here)
    if reading.category in CLOSES_LANE and reading.approaches:
        return Scenario(closed_on=reading.approaches,
                        label=f"{reading.category}: the kerbside through lane of the {'/'.join(reading.approaches)} "
                              "approach closed at the stop line")
    if reading.category == "emergency vehicle" and len(reading.approaches) == 1:
        app = reading.approaches[0]
        return Scenario(emergency_from=app, label=f"an emergency vehicle arrives on the {app} approach and drives "
                                                  "straight through")
    return Scenario()


def _exit_of(pl: PhaseList, edge: str) -> str:
    """Where traffic from a stop-line edge goes straight on, else its first turn."""
    streams = [s for s in pl.streams if s.from_edge == edge]
    ahead = [s for s in streams if s.movement == "T"] or streams
    return ahead[0].to_edge if ahead else ""


def _through_lane(pl: PhaseList, edge: str) -> int:
    """Index of the kerbside lane of a stop-line edge that leads straight on (0 if none does)."""
    exit_edge = _exit_of(pl, edge)
    for k in range(libsumo.edge.getLaneNumber(edge)):
        if any(link[0].rsplit("_", 1)[0] == exit_edge for link in libsumo.lane.getLinks(f"{edge}_{k}")):
            return k
    return 0


@dataclass
class ScenarioRun:
    """The scenario applied in one running simulation, and the emergency vehicle's measures."""

    scenario: Scenario
    signal: Intersection | PhaseList
    depart_s: float = 0.0
    ev_exit_s: float | None = None
    ev_waiting_s: float = 0.0
    _route: list[str] = field(default_factory=list)
    _seen: bool = False
    closed_lanes: list[str] = field(default_factory=list)

    def apply(self, now_s: float) -> None:
        """Close the lanes and insert the emergency vehicle, at the incident time."""
        pl = self.signal if isinstance(self.signal, PhaseList) else paper_phases(self.signal)
        for app in self.scenario.closed_on:
            for edge in pl.edges_of(app):
                lanes = range(libsumo.edge.getLaneNumber(edge)) if self.scenario.all_lanes \
                    else [_through_lane(pl, edge)]
                for k in lanes:
                    libsumo.lane.setDisallowed(f"{edge}_{k}", ["all"])
                    self.closed_lanes.append(f"{edge}_{k}")
        origin = self.scenario.emergency_from
        if origin is None or not pl.edges_of(origin):
            return
        edge = pl.edges_of(origin)[0]
        chain = pl.chains.get(edge) or [edge]
        exit_edge = _exit_of(pl, edge)
        self._route = list(libsumo.simulation.findRoute(chain[-1], exit_edge).edges)
        libsumo.route.add(f"{EV_ID}-route", self._route)
        if EV_TYPE not in libsumo.vehicletype.getIDList():
            libsumo.vehicletype.copy("DEFAULT_VEHTYPE", EV_TYPE)
            libsumo.vehicletype.setVehicleClass(EV_TYPE, "emergency")
        libsumo.vehicle.add(EV_ID, f"{EV_ID}-route", typeID=EV_TYPE, departLane="best", departSpeed="max")
        self.depart_s = now_s

    def sample(self, now_s: float, dt_s: float) -> None:
        """Follow the emergency vehicle until it reaches the exit edge (to the sampling step)."""
        if self.scenario.emergency_from is None or self.ev_exit_s is not None:
            return
        if EV_ID not in libsumo.vehicle.getIDList():
            if self._seen:                        # gone: its route ends on the exit edge
                self.ev_exit_s = now_s
            return
        self._seen = True
        if libsumo.vehicle.getSpeed(EV_ID) < 0.1:
            self.ev_waiting_s += dt_s
        if libsumo.vehicle.getRoadID(EV_ID) == self._route[-1]:
            self.ev_exit_s = now_s

    def result(self) -> dict:
        if self.scenario.emergency_from is None:
            return {"closed_lanes": self.closed_lanes}
        travel = None if self.ev_exit_s is None else round(self.ev_exit_s - self.depart_s, 1)
        return {"closed_lanes": self.closed_lanes, "emergency_travel_s": travel,
                "emergency_waiting_s": round(self.ev_waiting_s, 1)}
