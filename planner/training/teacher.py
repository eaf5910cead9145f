"""The lookahead teacher: from the current SUMO state, try each of the four phases for the next step and
keep the one that leaves the least queue.

For one intersection at one decision time, the simulation state is saved (libsumo
`simulation.saveState`), then for each phase the light runs the paper's timing for HORIZON_S seconds
(3 s yellow and 2 s all-red when the phase changes, then green) while every other signal holds its
current state; the queue on the intersection's approaches (halted vehicles, summed every second,
i.e. vehicle-seconds of queue) is recorded and the state restored. The phase with the least queue
wins; a tie keeps the current phase, then the larger pressure. The per-phase outcomes are kept with
each label, so the stage-2 reward needs no SUMO run.
"""

from __future__ import annotations

import random
import tempfile
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path

from pipeline.network import Network
from pipeline.sumo.live import libsumo
from planner.control.messaging import Message
from planner.control.observation import PROMPT_PHASES, Observation
from planner.control.rollout import ALL_RED_S, GREEN_S, YELLOW_S
from planner.policies.base import Decision
from planner.policies.max_pressure import max_pressure_phase

HORIZON_S = YELLOW_S + ALL_RED_S + GREEN_S     # one decision of the paper's control loop: 20 s


@dataclass(frozen=True)
class Label:
    """The teacher's choice for one observation, with the queue each phase would leave."""

    observation: Observation
    phase: str
    queue_veh_s: dict[str, float]          # phase -> vehicle-seconds of queue over the horizon
    period: str = ""


@dataclass
class LookaheadTeacher:
    """A Policy that labels decisions by SUMO lookahead; `label_every_s` spaces a signal's labelled
    decisions and none is labelled before `label_from_s` (the network filling up); max-pressure decides
    in between, so the rollout's cost stays bounded, except for an `explore` share of those decisions,
    a random phase: a network driven well has short queues only, and a model that never saw a long one
    does not learn to read the numbers (a student makes mistakes, and must know the states they lead
    to). A state where every phase leaves the same queue (an empty approach) teaches nothing and is not
    kept."""

    network: Network
    horizon_s: int = HORIZON_S
    label_every_s: float = 0.0
    label_from_s: float = 0.0
    period: str = ""
    explore: float = 0.0
    seed: int = 1
    labels: list[Label] = field(default_factory=list)
    ties: int = 0
    name: str = "lookahead"
    _next_label_s: dict[str, float] = field(default_factory=dict, init=False)   # per intersection
    _lanes: dict[str, list[str]] = field(default_factory=dict, init=False)
    _rng: random.Random = field(init=False)
    _tmp: tempfile.TemporaryDirectory = field(
        default_factory=lambda: tempfile.TemporaryDirectory(prefix="signalplan-teacher-"), init=False)

    def __post_init__(self) -> None:
        self._rng = random.Random(self.seed)

    def identity(self) -> dict:
        return {"policy": self.name, "backend": "sumo-lookahead", "model": None, "horizon_s": self.horizon_s}

    def decide(self, observations: Sequence[Observation],
               messages: Sequence[Sequence[Message]] = ()) -> list[Decision]:
        out = []
        for obs in observations:
            if obs.time_s < max(self.label_from_s, self._next_label_s.get(obs.intersection_id, float("-inf"))):
                if self.explore and self._rng.random() < self.explore:
                    out.append(Decision(self._rng.choice(PROMPT_PHASES), reasoning="a random phase (exploring)"))
                else:
                    out.append(Decision(max_pressure_phase(obs), reasoning="max pressure (between labelled decisions)"))
                continue
            self._next_label_s[obs.intersection_id] = obs.time_s + self.label_every_s
            label = self.label(obs)
            if len(set(label.queue_veh_s.values())) > 1:
                self.labels.append(label)
            else:
                self.ties += 1
            out.append(Decision(label.phase, reasoning=f"lookahead: {label.phase} leaves "
                                                       f"{label.queue_veh_s[label.phase]:.0f} veh-s of queue"))
        return out

    def label(self, obs: Observation) -> Label:
        """Try every phase from the running simulation's current state and restore it afterwards."""
        state = str(Path(self._tmp.name) / "state.xml")
        libsumo.simulation.saveState(state)
        lights = {i.tls_id: libsumo.trafficlight.getRedYellowGreenState(i.tls_id)
                  for i in self.network.intersections.values()}
        outcomes: dict[str, float] = {}
        try:
            for phase in PROMPT_PHASES:
                outcomes[phase] = self._try(obs, phase)
                libsumo.simulation.loadState(state)
                for tls, s in lights.items():       # the online states are not part of the saved state
                    libsumo.trafficlight.setRedYellowGreenState(tls, s)
        finally:
            Path(state).unlink(missing_ok=True)
        best = min(outcomes.values())
        tied = [p for p in PROMPT_PHASES if outcomes[p] == best]
        if obs.current_phase in tied:
            phase = obs.current_phase
        else:
            phase = max(tied, key=lambda p: (obs.phases[p].pressure, -PROMPT_PHASES.index(p)))
        return Label(obs, phase, outcomes, self.period)

    def _try(self, obs: Observation, phase: str) -> float:
        """Queue (vehicle-seconds on the intersection's approaches) over the horizon with `phase` next."""
        inter = self.network.intersections[obs.intersection_id]
        lanes = self._approach_lanes(obs.intersection_id)
        t0 = libsumo.simulation.getTime()
        if obs.current_phase in (None, phase):
            timeline = [(0.0, inter.green_state(phase))]
        else:
            timeline = [(0.0, inter.yellow_state(obs.current_phase)), (YELLOW_S, inter.red_state()),
                        (YELLOW_S + ALL_RED_S, inter.green_state(phase))]
        total = 0.0
        for k in range(1, self.horizon_s + 1):
            for at, s in timeline:
                if at == k - 1:
                    libsumo.trafficlight.setRedYellowGreenState(inter.tls_id, s)
            libsumo.simulationStep(t0 + k)
            total += sum(libsumo.lane.getLastStepHaltingNumber(ln) for ln in lanes)
        return total

    def _approach_lanes(self, intersection_id: str) -> list[str]:
        if intersection_id not in self._lanes:
            inter = self.network.intersections[intersection_id]
            self._lanes[intersection_id] = [
                ln for chain in inter.approach_chains.values() for e in chain
                for ln in (f"{e}_{k}" for k in range(libsumo.edge.getLaneNumber(e)))]
        return self._lanes[intersection_id]
