"""The paper's structured observation of one signalised junction, read from a running libsumo run.

For each phase (ETWT, ELWL, NTST, NLSL) and each of its two directions, the lanes of one movement
are aggregated into one input (as in the deployment the paper describes) and counted as:
*early queued* vehicles (speed < 0.1 m/s) and moving vehicles in segments 1-3 by distance d from
the stop line on a lane of length L (d <= L/3, <= 2L/3, beyond). Right-turn-only lanes are left
out: right turns are always allowed. The observed stretch is the whole approach back to the
previous junction (the paper's lane is a road between intersections): where a turn-lane pocket
splits the road, vehicles upstream of the pocket count for the movement their route takes next.
Each phase also carries its max-pressure number: queued
vehicles on its movements' incoming lanes minus those on their outgoing lanes.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass, field
from typing import cast

import pipeline.sumo  # noqa: F401  (sets SUMO_HOME before libsumo loads)

# isort: split
import libsumo

from pipeline.errors import UserError
from pipeline.network import PHASE_MOVEMENTS, PHASES, Intersection, Network

HALT_SPEED_MPS = 0.1
# Prompt order of the paper's template.
PROMPT_PHASES = ("ETWT", "ELWL", "NTST", "NLSL")


@dataclass(frozen=True)
class DirectionCounts:
    """The paper's four numbers for one movement of one approach."""

    early_queued: int = 0
    segment_1: int = 0
    segment_2: int = 0
    segment_3: int = 0


@dataclass(frozen=True)
class PhaseObservation:
    """One phase's block of the prompt, plus its max pressure."""

    phase: str
    directions: tuple[str, str]                 # approaches, e.g. ("E", "W")
    counts: tuple[DirectionCounts, DirectionCounts]
    pressure: int                               # queued in minus queued out

    def total(self, name: str) -> int:
        return sum(getattr(c, name) for c in self.counts)


@dataclass(frozen=True)
class Observation:
    """What a policy sees of one intersection at one decision time."""

    intersection_id: str
    time_s: float
    phases: dict[str, PhaseObservation]
    current_phase: str | None = None
    incident: str = ""
    neighbours: tuple[str, ...] = field(default=())  # who it may write messages to

    def to_dict(self) -> dict:
        """A JSON-ready record of the observation for decision logs."""
        return {
            "intersection_id": self.intersection_id, "time_s": self.time_s,
            "current_phase": self.current_phase, "incident": self.incident,
            "phases": {p: {"directions": list(o.directions), "pressure": o.pressure,
                           "counts": [asdict(c) for c in o.counts]} for p, o in self.phases.items()},
        }


class Observer:
    """Reads one intersection's observation from libsumo; lanes are resolved once."""

    def __init__(self, intersection: Intersection):
        self.intersection = intersection
        self._in: dict[tuple[str, str], list[str]] = {}
        self._out: dict[tuple[str, str], list[str]] = {}
        for phase, (apps, mov) in PHASE_MOVEMENTS.items():
            for app in apps:
                lanes = intersection.movement_lanes(app, mov)
                if not lanes:
                    kind = "left" if mov == "L" else "through"
                    raise UserError(f"intersection {intersection.id}: approach {app} has no {kind} "
                                    f"lane, so phase {phase} cannot be observed")
                self._in[(app, mov)] = lanes
                self._out[(app, mov)] = sorted({lk.to_lane for lk in intersection.links
                                                if lk.approach == app and lk.movement == mov})
        self._length: dict[str, float] = {}
        # Upstream edges of each approach (nearest first) and which movement each exit edge is.
        self._upstream = {app: list(chain[1:]) for app, chain in intersection.approach_chains.items()}
        self._movement_of = {app: {to: mov for (a, mov), to in intersection.exit_edges.items() if a == app}
                             for app in intersection.approach_edges}
        self._geometry: dict[str, tuple[float, list[tuple[str, float, float]]]] = {}

    def _lane_length(self, lane: str) -> float:
        if lane not in self._length:
            self._length[lane] = libsumo.lane.getLength(lane)
        return self._length[lane]

    def _approach_geometry(self, app: str) -> tuple[float, list[tuple[str, float, float]]]:
        """Observed length of an approach, and its upstream edges as (edge, offset from stop line, length)."""
        if app not in self._geometry:
            offset = self._lane_length(f"{self.intersection.approach_edges[app]}_0")
            edges = []
            for e in self._upstream.get(app, []):
                n = self._lane_length(f"{e}_0")
                edges.append((e, offset, n))
                offset += n
            self._geometry[app] = (offset, edges)
        return self._geometry[app]

    def _upstream_vehicles(self, app: str) -> dict[str, list[tuple[float, bool]]]:
        """Vehicles upstream of the stop-line edge by the movement they will make: (distance, halted)."""
        out: dict[str, list[tuple[float, bool]]] = {"L": [], "T": []}
        approach_edge = self.intersection.approach_edges[app]
        for edge, offset, length in self._approach_geometry(app)[1]:
            for veh in libsumo.edge.getLastStepVehicleIDs(edge):
                route = libsumo.vehicle.getRoute(veh)
                try:
                    k = route.index(approach_edge, libsumo.vehicle.getRouteIndex(veh))
                    mov = self._movement_of[app].get(route[k + 1])
                except (ValueError, IndexError):
                    continue   # ends before the junction, or leaves the chain
                if mov in out:
                    d = offset + length - libsumo.vehicle.getLanePosition(veh)
                    out[mov].append((d, libsumo.vehicle.getSpeed(veh) < HALT_SPEED_MPS))
        return out

    def _direction(self, app: str, mov: str, upstream: list[tuple[float, bool]]) -> DirectionCounts:
        total = self._approach_geometry(app)[0]
        q = s1 = s2 = s3 = 0
        vehicles = list(upstream)
        for lane in self._in[(app, mov)]:
            length = self._lane_length(lane)
            for veh in libsumo.lane.getLastStepVehicleIDs(lane):
                vehicles.append((length - libsumo.vehicle.getLanePosition(veh),
                                 libsumo.vehicle.getSpeed(veh) < HALT_SPEED_MPS))
        for d, halted in vehicles:
            if halted:
                q += 1
            elif d <= total / 3:
                s1 += 1
            elif d <= 2 * total / 3:
                s2 += 1
            else:
                s3 += 1
        return DirectionCounts(q, s1, s2, s3)

    def observe(self, time_s: float, current_phase: str | None = None, incident: str = "",
                neighbours: tuple[str, ...] = ()) -> Observation:
        """The observation now; called between simulation steps."""
        halting = libsumo.lane.getLastStepHaltingNumber
        upstream = {app: self._upstream_vehicles(app) for app in self.intersection.approach_edges}
        phases = {}
        for phase in PROMPT_PHASES:
            apps, mov = PHASE_MOVEMENTS[phase]
            counts = tuple(self._direction(a, mov, upstream[a][mov]) for a in apps)
            # queued in (the whole approach, as observed) minus queued on the exit lanes
            pressure = sum(c.early_queued for c in counts) - sum(
                halting(ln) for a in apps for ln in self._out[(a, mov)])
            phases[phase] = PhaseObservation(phase, cast("tuple[str, str]", apps),
                                             cast("tuple[DirectionCounts, DirectionCounts]", counts), int(pressure))
        return Observation(self.intersection.id, float(time_s), phases, current_phase, incident,
                           neighbours)


def observer_for(network: Network, intersection_id: str) -> Observer:
    """An Observer for a network's intersection; a junction the planner cannot observe is a user error."""
    if intersection_id in network.intersections:
        return Observer(network.intersections[intersection_id])
    if intersection_id in network.skipped:
        raise UserError(f"{network.path}: signal {intersection_id} cannot be observed: "
                        f"{network.skipped[intersection_id]}")
    raise UserError(f"{network.path}: no signalised intersection {intersection_id!r}; known: "
                    f"{', '.join(sorted(network.intersections)) or 'none'}")


assert set(PROMPT_PHASES) == set(PHASES)
