"""The paper's structured observation of one signalised junction, read from a running libsumo run.

For each phase (ETWT, ELWL, NTST, NLSL) and each of its two directions, the lanes of one movement
are aggregated into one input (as in the deployment the paper describes) and counted as:
*early queued* vehicles (speed < 0.1 m/s) and moving vehicles in segments 1-3 by distance d from
the stop line on a lane of length L (d <= L/3, <= 2L/3, beyond). Right-turn-only lanes are left
out: right turns are always allowed. Each phase also carries its max-pressure number: queued
vehicles on its movements' incoming lanes minus those on their outgoing lanes.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass, field

import pipeline.sumo  # noqa: F401  (sets SUMO_HOME before libsumo loads)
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

    def _lane_length(self, lane: str) -> float:
        if lane not in self._length:
            self._length[lane] = libsumo.lane.getLength(lane)
        return self._length[lane]

    def _direction(self, lanes: list[str]) -> DirectionCounts:
        q = s1 = s2 = s3 = 0
        for lane in lanes:
            length = self._lane_length(lane)
            for veh in libsumo.lane.getLastStepVehicleIDs(lane):
                if libsumo.vehicle.getSpeed(veh) < HALT_SPEED_MPS:
                    q += 1
                    continue
                d = length - libsumo.vehicle.getLanePosition(veh)
                if d <= length / 3:
                    s1 += 1
                elif d <= 2 * length / 3:
                    s2 += 1
                else:
                    s3 += 1
        return DirectionCounts(q, s1, s2, s3)

    def observe(self, time_s: float, current_phase: str | None = None, incident: str = "",
                neighbours: tuple[str, ...] = ()) -> Observation:
        """The observation now; called between simulation steps."""
        halting = libsumo.lane.getLastStepHaltingNumber
        phases = {}
        for phase in PROMPT_PHASES:
            apps, mov = PHASE_MOVEMENTS[phase]
            counts = tuple(self._direction(self._in[(a, mov)]) for a in apps)
            pressure = sum(sum(halting(ln) for ln in self._in[(a, mov)])
                           - sum(halting(ln) for ln in self._out[(a, mov)]) for a in apps)
            phases[phase] = PhaseObservation(phase, apps, counts, int(pressure))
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
