"""Closed-loop rollout: a policy drives every signal of a district in SUMO, with the paper's timing.

Each decision gives the chosen phase 15 s of green. When the next decision picks another phase,
the old one shows 3 s yellow and 2 s all-red before the new green; keeping the phase extends its
green by another 15 s. Decisions are batched per half-step of the two-group message network
(planner.control.messaging), so an LLM backend answers all due intersections of a group in one call.

A four-leg cross is driven on the paper's four phases. With `every_signal`, every other signal (a
T-junction, a cluster, five legs) is driven too, on its incumbent's own phases (`planner.control.phases`) with
the same timing; it is not on the two-group message network, so it neither sends nor reads messages.
Without it, such a signal runs its incumbent program.
"""

from __future__ import annotations

import hashlib
import json
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path

from pipeline.network import Network, load_network
from pipeline.sumo.live import libsumo
from pipeline.sumo.simulation import Simulation, SimulationResult
from planner.control.emergency_notice import emergency_notices as notices_of
from planner.control.messaging import MessageBoard
from planner.control.observation import Observer
from planner.control.phases import PhaseList, paper_phases, phase_lists
from planner.policies.base import Decision, Policy
from planner.policies.max_pressure import max_pressure_phase

GREEN_S = 15
YELLOW_S = 3
ALL_RED_S = 2


@dataclass
class RolloutResult:
    """What a rollout produced: the greens each phase got, every decision, and the run's metrics."""

    green_s: dict[str, dict[str, float]]
    decisions: list[dict]
    fallbacks: int
    att_s: float                      # average travel time, unfinished trips counted to the end
    awt_s: float                      # average waiting time (SUMO waitingTime) per vehicle
    metrics: SimulationResult
    policy_identity: dict
    messages_delivered: int = 0
    fallback_reasons: dict[str, int] = field(default_factory=dict)
    cache_hits: int = 0               # decisions answered from the policy's decision cache


class _SignalController:
    """One signal's light: the current phase and the yellow/all-red/green timeline."""

    def __init__(self, phases: PhaseList, end_s: int):
        self.phases, self.end_s = phases, end_s
        self.tls_id = phases.tls_id
        self.phase: str | None = None
        self.next_decision_s = 0.0
        self._pending: list[tuple[float, str]] = []   # (time, state) still to be set
        self.green_s = {p: 0.0 for p in phases.names}

    def apply(self, phase: str, now: float) -> None:
        """Start the timeline for a decision taken at `now`."""
        pl = self.phases
        if self.phase is None or phase == self.phase:
            if self.phase is None:
                libsumo.trafficlight.setRedYellowGreenState(self.tls_id, pl.phase(phase).green_state)
            green_from = now
        else:
            libsumo.trafficlight.setRedYellowGreenState(self.tls_id, pl.phase(self.phase).yellow_state)
            self._pending = [(now + YELLOW_S, pl.red_state),
                             (now + YELLOW_S + ALL_RED_S, pl.phase(phase).green_state)]
            green_from = now + YELLOW_S + ALL_RED_S
        self.phase = phase
        self.next_decision_s = green_from + GREEN_S
        self.green_s[phase] += max(0.0, min(self.next_decision_s, self.end_s) - min(green_from, self.end_s))

    def next_event_s(self) -> float:
        return min([self.next_decision_s, *(t for t, _ in self._pending)])

    def advance(self, now: float) -> None:
        """Set the states whose time has come."""
        while self._pending and self._pending[0][0] <= now:
            _, state = self._pending.pop(0)
            libsumo.trafficlight.setRedYellowGreenState(self.tls_id, state)


@dataclass(frozen=True)
class RolloutJob:
    """A rollout as a picklable description: what `rollout_job` runs, here or in a fresh process."""

    net: str
    routes: str
    begin_s: int
    end_s: int
    policy: Policy
    seed: int
    period: str = ""
    every_signal: bool = False   # the signals that are no four-leg cross too, on their own phases


def rollout_job(job: RolloutJob) -> RolloutResult:
    return run_rollout(load_network(Path(job.net)), Path(job.routes), job.begin_s, job.end_s, job.policy,
                       job.seed, period=job.period, every_signal=job.every_signal)


def run_rollout(network: Network, routes: Path, begin_s: int, end_s: int, policy: Policy, seed: int,
                period: str = "", incidents: Mapping[str, str] | None = None,
                emergency_notices: bool = False, notice_within_m: float | None = None,
                every_signal: bool = False) -> RolloutResult:
    """Drive the network with `policy` from begin_s to end_s and measure the run; with
    `emergency_notices`, a signal's observation names an emergency vehicle on its approaches
    (within `notice_within_m` of the stop line when given); with `every_signal`, the signals that are
    no four-leg cross too, on their own phases."""
    incidents = dict(incidents or {})
    board = MessageBoard(network)
    lists = phase_lists(network) if every_signal else {i: paper_phases(x) for i, x in network.intersections.items()}
    ids = sorted(lists)
    observers = {i: Observer(lists[i]) for i in ids}
    ctrl = {i: _SignalController(lists[i], end_s) for i in ids}
    identity = policy.identity()
    decisions: list[dict] = []
    reasons: dict[str, int] = {}
    delivered = 0
    sim = Simulation(network, routes, None, begin_s, end_s, seed)
    with sim:
        for c in ctrl.values():
            c.next_decision_s = sim.time_s
        while sim.time_s < end_s:
            now = sim.time_s
            due = [i for i in ids if ctrl[i].next_decision_s <= now]
            notices = notices_of(network, notice_within_m) if emergency_notices and due else {}
            for group in (0, 1):   # the two half-steps of Algorithm 1
                members = [i for i in due if board.group.get(i, 0) == group]
                if not members:
                    continue
                obs = [observers[i].observe(now, ctrl[i].phase,
                                            " ".join(t for t in (incidents.get(i, ""), notices.get(i, "")) if t),
                                            board.recipients.get(i, ()))
                       for i in members]
                inboxes = [board.read(i) if i in board.recipients else [] for i in members]
                chosen = policy.decide(obs, inboxes)
                if len(chosen) != len(obs):
                    raise RuntimeError(f"policy {policy.name} returned {len(chosen)} decisions for "
                                       f"{len(obs)} observations")
                for o, inbox, d in zip(obs, inboxes, chosen):
                    d = _legal(d, o)
                    delivered += board.post(d.messages_out)
                    ctrl[o.intersection_id].apply(d.phase, now)
                    if d.fallback:
                        key = d.fallback_reason or "unusable answer"
                        reasons[key] = reasons.get(key, 0) + 1
                    decisions.append({
                        "period": period, "time_s": now, "intersection_id": o.intersection_id,
                        "phase": d.phase, "fallback": d.fallback, "fallback_reason": d.fallback_reason,
                        "reasoning": d.reasoning, "prompt_sha256": d.prompt_sha256,
                        "output_tokens": d.output_tokens, "cached": d.cached, "observation": o.to_dict(),
                        "messages_in": [{"from": m.sender, "text": m.text} for m in inbox],
                        "messages_out": [{"to": m.recipient, "text": m.text} for m in d.messages_out],
                        "policy": identity,
                    })
            sim.step(min((c.next_event_s() for c in ctrl.values()), default=end_s))
            for c in ctrl.values():
                c.advance(sim.time_s)
        metrics = sim.result()
    fallbacks = sum(1 for d in decisions if d["fallback"])
    return RolloutResult(
        green_s={i: dict(c.green_s) for i, c in ctrl.items()}, decisions=decisions,
        fallbacks=fallbacks, att_s=metrics.network.mean_travel_time_s,
        awt_s=metrics.network.mean_waiting_s, metrics=metrics, policy_identity=identity,
        messages_delivered=delivered, fallback_reasons=reasons,
        cache_hits=sum(1 for d in decisions if d["cached"]))


def _legal(d: Decision, obs) -> Decision:
    """A policy bug must not reach the signal: a phase the signal does not have is replaced by max-pressure."""
    if d.phase in obs.phases:
        return d
    return Decision(max_pressure_phase(obs), fallback=True, reasoning=d.reasoning,
                    prompt_sha256=d.prompt_sha256, output_tokens=d.output_tokens,
                    fallback_reason="illegal phase from policy", cached=d.cached)


def decisions_sha256(result: RolloutResult) -> str:
    """A stable hash of the decision sequence: equal seeds and policy give equal hashes."""
    return hashlib.sha256(json.dumps([(d["time_s"], d["intersection_id"], d["phase"]) for d in result.decisions]
                                     ).encode()).hexdigest()
