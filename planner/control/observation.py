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

from pipeline.errors import UserError
from pipeline.network import PHASE_MOVEMENTS, PHASES, Intersection, Network
from pipeline.sumo.live import libsumo
from planner.control.phases import PROMPT_PHASES, PhaseList, paper_phases, phase_list

HALT_SPEED_MPS = 0.1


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
    directions: tuple[str, ...]                 # approaches, e.g. ("E", "W")
    counts: tuple[DirectionCounts, ...]         # one per direction
    pressure: int                               # queued in minus queued out
    label: str = ""                             # what it serves, where it is no paper phase
    serves: tuple[tuple[str, str], ...] = ()    # (approach, movement) it gives a green

    def total(self, name: str) -> int:
        return sum(getattr(c, name) for c in self.counts)

    @property
    def served(self) -> tuple[tuple[str, str], ...]:
        """(approach, movement) the phase serves; a paper phase's own movements where none are given."""
        if self.serves or self.phase not in PHASE_MOVEMENTS:
            return self.serves
        apps, mov = PHASE_MOVEMENTS[self.phase]
        return tuple((a, m) for a in apps for m in ((mov, "R") if mov == "T" else (mov,)))


@dataclass(frozen=True)
class Observation:
    """What a policy sees of one intersection at one decision time."""

    intersection_id: str
    time_s: float
    phases: dict[str, PhaseObservation]
    current_phase: str | None = None
    incident: str = ""
    neighbours: tuple[str, ...] = field(default=())  # who it may write messages to

    @property
    def paper(self) -> bool:
        """The paper's four phases (a four-leg cross), not a signal's own."""
        return set(self.phases) == set(PHASES)

    @property
    def phase_names(self) -> tuple[str, ...]:
        """The phases in prompt order: the paper's order on a cross, the signal's own elsewhere."""
        return PROMPT_PHASES if self.paper else tuple(self.phases)

    def to_dict(self) -> dict:
        """A JSON-ready record of the observation for decision logs."""
        return {
            "intersection_id": self.intersection_id, "time_s": self.time_s,
            "current_phase": self.current_phase, "incident": self.incident,
            "phases": {p: {"directions": list(o.directions), "pressure": o.pressure,
                           "counts": [asdict(c) for c in o.counts],
                           **({"label": o.label, "serves": [list(x) for x in o.serves]} if o.label else {})}
                       for p, o in self.phases.items()},
        }


class Observer:
    """Reads one signal's observation from libsumo on its phase list; lanes are resolved once."""

    def __init__(self, phases: PhaseList | Intersection):
        self.phases = phases if isinstance(phases, PhaseList) else paper_phases(phases)
        pl = self.phases
        self._in: dict[tuple[str, tuple[str, ...]], list[str]] = {}    # column -> its incoming lanes
        self._by_edge: dict[tuple[str, tuple[str, ...]], dict[str, list[str]]] = {}   # ... by stop-line edge
        self._out: dict[tuple[str, tuple[str, ...]], list[str]] = {}
        for ph in pl.phases:
            for side, movs in ph.columns:
                streams = [s for s in pl.streams if s.side == side and s.movement in movs]
                if not streams:
                    kind = " or ".join("left" if m == "L" else "through" for m in movs)
                    raise UserError(f"intersection {pl.signal_id}: approach {side} has no {kind} "
                                    f"lane, so phase {ph.name} cannot be observed")
                lanes: dict[str, list[str]] = {}
                for s in streams:
                    lanes.setdefault(s.from_edge, [])
                    if s.from_lane not in lanes[s.from_edge]:
                        lanes[s.from_edge].append(s.from_lane)
                self._by_edge[(side, movs)] = {e: sorted(ls) for e, ls in sorted(lanes.items())}
                self._in[(side, movs)] = sorted(ln for ls in lanes.values() for ln in ls)
                self._out[(side, movs)] = sorted({s.to_lane for s in streams})
        self._length: dict[str, float] = {}
        # Upstream edges of each stop-line edge (nearest first) and which movement each exit edge is.
        edges = sorted({s.from_edge for s in pl.streams})
        self._upstream = {e: list(pl.chains.get(e, [e])[1:]) for e in edges}
        self._movement_of = {e: {s.to_edge: s.movement for s in pl.streams if s.from_edge == e} for e in edges}
        self._geometry: dict[str, tuple[float, list[tuple[str, float, float]]]] = {}

    def _lane_length(self, lane: str) -> float:
        if lane not in self._length:
            self._length[lane] = libsumo.lane.getLength(lane)
        return self._length[lane]

    def _approach_geometry(self, edge: str) -> tuple[float, list[tuple[str, float, float]]]:
        """Observed length of an approach, and its upstream edges as (edge, offset from stop line, length)."""
        if edge not in self._geometry:
            offset = self._lane_length(f"{edge}_0")
            edges = []
            for e in self._upstream.get(edge, []):
                n = self._lane_length(f"{e}_0")
                edges.append((e, offset, n))
                offset += n
            self._geometry[edge] = (offset, edges)
        return self._geometry[edge]

    def _upstream_vehicles(self, approach_edge: str) -> dict[str, list[tuple[float, bool]]]:
        """Vehicles upstream of the stop-line edge by the movement they will make: (distance, halted)."""
        out: dict[str, list[tuple[float, bool]]] = {m: [] for m in ("T", "L", "R", "U")}
        for edge, offset, length in self._approach_geometry(approach_edge)[1]:
            for veh in libsumo.edge.getLastStepVehicleIDs(edge):
                route = libsumo.vehicle.getRoute(veh)
                try:
                    k = route.index(approach_edge, libsumo.vehicle.getRouteIndex(veh))
                    mov = self._movement_of[approach_edge].get(route[k + 1])
                except (ValueError, IndexError):
                    continue   # ends before the junction, or leaves the chain
                if mov in out:
                    d = offset + length - libsumo.vehicle.getLanePosition(veh)
                    out[mov].append((d, libsumo.vehicle.getSpeed(veh) < HALT_SPEED_MPS))
        return out

    def _direction(self, column: tuple[str, tuple[str, ...]],
                   upstream: dict[str, dict[str, list[tuple[float, bool]]]]) -> DirectionCounts:
        """One column's counts: the lanes of its movements on each stop-line edge from its side, and the
        vehicles upstream that will make them."""
        q = s1 = s2 = s3 = 0
        for edge, lanes in self._by_edge[column].items():
            total = self._approach_geometry(edge)[0]
            vehicles = [v for m in column[1] for v in upstream[edge][m]]
            for lane in lanes:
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
        upstream = {e: self._upstream_vehicles(e) for e in self._upstream}
        pl = self.phases
        phases = {}
        for ph in pl.phases:
            counts = tuple(self._direction(col, upstream) for col in ph.columns)
            # queued in (the whole approach, as observed) minus queued on the exit lanes
            pressure = sum(c.early_queued for c in counts) - sum(
                halting(ln) for col in ph.columns for ln in self._out[col])
            phases[ph.name] = PhaseObservation(ph.name, tuple(side for side, _ in ph.columns), counts,
                                               int(pressure), "" if pl.paper else ph.label,
                                               () if pl.paper else ph.serves)
        return Observation(pl.signal_id, float(time_s), phases, current_phase, incident, neighbours)


def observer_for(network: Network, intersection_id: str) -> Observer:
    """An Observer for a network's signal; a signal no policy can observe is a user error."""
    return Observer(phase_list(network, intersection_id))


assert set(PROMPT_PHASES) == set(PHASES)
