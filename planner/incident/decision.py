"""The decision at the reported intersection and its neighbours: hold seconds, legal phases, the relayed message."""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass, field, replace

from pipeline.network import Network
from planner.control.messaging import MAX_MESSAGE_CHARS, Message, MessageBoard
from planner.control.observation import Observation
from planner.control.phases import phase_list
from planner.control.rollout import GREEN_S
from planner.incident.rules import IncidentReading, rule_decision
from planner.incident.text import hhmm
from planner.policies.base import Decision, Policy
from planner.policies.max_pressure import max_pressure_phase

SATURATION_HEADWAY_S = 2.0       # 1,800 veh/h per lane: time for one queued vehicle to clear
START_UP_LOST_S = 4.0
MAX_HOLD_S = 90                  # never starve the cross street longer than this
PATH_CATEGORIES = ("emergency vehicle", "procession")   # a vehicle or a column on its way in, on a named road


@dataclass
class AgentDecision:
    """One intersection's answer in the incident exchange."""

    intersection_id: str
    half_step: int                     # 1: the reported intersection, 2: its neighbours
    phase: str
    hold_s: int
    reasoning: str
    fallback: bool
    fallback_reason: str
    prompt_sha256: str
    output_tokens: int
    messages_in: list[dict] = field(default_factory=list)
    messages_out: list[dict] = field(default_factory=list)
    observation: dict = field(default_factory=dict)


@dataclass
class IncidentDecision:
    """The reported intersection's action and what its neighbours did with its message."""

    action: AgentDecision
    neighbours: list[AgentDecision]
    not_observed: list[str]            # neighbours that got the message but have no observation
    policy: dict
    rule: dict = field(default_factory=dict)   # what the rule policy reads and chooses, beside the policy's
    model_messages: list[dict] = field(default_factory=list)   # written by the model, not forwarded


def hold_seconds(obs: Observation, phase: str) -> int:
    """Green to hold: long enough to discharge the longer queue of the phase, in 15 s decision units."""
    queue = max((c.early_queued + c.segment_1 for c in obs.phases[phase].counts), default=0)
    need = START_UP_LOST_S + SATURATION_HEADWAY_S * queue
    units = max(1, -(-int(need) // GREEN_S))
    return int(min(MAX_HOLD_S, units * GREEN_S))


def path_hold_seconds(obs: Observation, phase: str, travel_s: float) -> int:
    """Green to hold for a vehicle on its way in (an emergency vehicle, a procession's head): the phase's
    queue discharges and the vehicle covers its approach, `travel_s` at free flow, before the hold ends.

    Sized on the queue alone, the hold could end before the vehicle arrives and stop it at red.
    """
    queue = max((c.early_queued + c.segment_1 for c in obs.phases[phase].counts), default=0)
    need = START_UP_LOST_S + SATURATION_HEADWAY_S * queue + travel_s
    units = max(1, -(-int(need) // GREEN_S))
    return int(min(MAX_HOLD_S, units * GREEN_S))


def _legal(d: Decision, obs: Observation) -> Decision:
    """A phase outside the signal's own never reaches it, whatever the text or the model said."""
    if d.phase in obs.phases:
        return d
    return Decision(max_pressure_phase(obs), fallback=True, reasoning=d.reasoning, prompt_sha256=d.prompt_sha256,
                    output_tokens=d.output_tokens, fallback_reason="illegal phase from policy")


def _agent(obs: Observation, d: Decision, half: int, inbox: Sequence[Message], out: Sequence[Message],
           hold_s: int | None = None) -> AgentDecision:
    hold = hold_seconds(obs, d.phase) if hold_s is None else hold_s
    return AgentDecision(obs.intersection_id, half, d.phase, hold, d.reasoning, d.fallback,
                         d.fallback_reason, d.prompt_sha256, d.output_tokens,
                         [{"from": m.sender, "text": m.text} for m in inbox],
                         [{"to": m.recipient, "text": m.text} for m in out], obs.to_dict())


def relay_messages(sender: str, recipients: Sequence[str], reading: IncidentReading, phase: str, hold_s: int,
                   time_s: float, clock: Callable[[int], str] = hhmm) -> list[Message]:
    """What the reported intersection tells its neighbours, built from structured fields only (category,
    approaches, phase, hold): the operator's text is never forwarded, so nothing in it reaches another prompt.
    `clock` writes the hold's start as the local clock (on a clock-change day it is not elapsed time)."""
    where = f" on the {'/'.join(reading.approaches)} approach" + ("es" if len(reading.approaches) > 1 else "") \
        if reading.approaches else ""
    what = reading.category or "incident"
    body = f"Incident at {sender}: {what}{where}. {sender} holds {phase} for {hold_s} s from {clock(int(time_s))}."
    return [Message(sender, r, body[:MAX_MESSAGE_CHARS], time_s) for r in recipients]


def decide_incident(policy: Policy, network: Network, observations: dict[str, Observation],
                    intersection_id: str, text: str, clock: Callable[[int], str] = hhmm) -> IncidentDecision:
    """Half-step 1: the reported intersection decides with the incident; half-step 2: its neighbours."""
    board = MessageBoard(network)
    recipients = board.recipients.get(intersection_id, ())   # a signal off the message network tells no one
    obs = replace(observations[intersection_id], incident=text, neighbours=recipients)
    d = _legal(policy.decide([obs], [[]])[0], obs)
    rule, reading = rule_decision(obs)
    hold = _action_hold(network, obs, d.phase, reading)
    sent = relay_messages(intersection_id, recipients, reading, d.phase, hold, obs.time_s, clock)
    board.post(sent)
    action = _agent(obs, d, 1, [], sent, hold)
    ids = [n for n in recipients if n in observations]
    neigh_obs = [replace(observations[n], incident="", neighbours=board.recipients[n]) for n in ids]
    inboxes = [board.read(n) for n in ids]
    neighbours = []
    if neigh_obs:
        for o, inbox, nd in zip(neigh_obs, inboxes, policy.decide(neigh_obs, inboxes)):
            nd = _legal(nd, o)
            neighbours.append(_agent(o, nd, 2, inbox, nd.messages_out))
    rule_view = {"phase": rule.phase, "reasoning": rule.reasoning, **reading.to_dict(),
                 "agrees": rule.phase == d.phase, "decided_by_rules": policy.identity().get("policy") == "rules"}
    return IncidentDecision(action, neighbours, [n for n in recipients if n not in observations],
                            policy.identity(), rule_view,
                            [{"to": m.recipient, "text": m.text} for m in d.messages_out])


def _action_hold(network: Network, obs: Observation, phase: str, reading: IncidentReading) -> int:
    """The reported intersection's hold: up to the vehicle's arrival where the phase serves the path an
    emergency vehicle or a procession comes in on, else the queue's discharge."""
    pl = phase_list(network, obs.intersection_id)
    served = pl.phase(phase).sides
    if reading.category in PATH_CATEGORIES:
        travel = [pl.travel_s.get(e, 0.0) for a in reading.approaches if a in served for e in pl.edges_of(a)]
        if travel:
            return path_hold_seconds(obs, phase, max(travel))
    return hold_seconds(obs, phase)
