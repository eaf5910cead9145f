"""Incident decisions: an operator's report at one intersection becomes an immediate, checked action.

The steps, each a plain function the incident flow calls as a task, one module each:

1. `text.clean_incident_text`: the operator's text is bounded (MAX_TEXT_CHARS), free of control
   characters and of instructions to the model; anything else is refused with a clear message.
2. Current state: `snapshot.load_snapshot` reads an observation snapshot (the shape a sensor feed
   sends, see `snapshot`), or `state.simulated_state` runs the district in SUMO under its active
   plan on the day's demand from WARMUP_S before the incident time and observes every signal then.
3. `decision.decide_incident`: the paper's prompt with the incident information for the reported
   intersection (half-step 1); its other-group neighbours read its message through the two-group
   message network and decide in the next half-step (half-step 2). Whatever the model writes,
   the phase is one of the four; the hold is sized to clear the chosen phase's queue.
4. `check.check_action`: two short SUMO runs from the same seed, identical up to the incident time,
   one holding the proposed phase and one keeping the active plan, measured over CHECK_S.
5. `examples.evaluate_set`: the paper's emergency action accuracy (EAA) over incident texts with
   accepted actions.

`policy.incident_policy` picks the deciding policy; `record.decision_record` is what the operator
confirms or dismisses. The names below are re-exported so `from planner.incident import X` keeps working.
"""

from planner.incident.check import PHASE_APPROACHES, SAMPLE_S, check_action
from planner.incident.decision import (
    MAX_HOLD_S, SATURATION_HEADWAY_S, START_UP_LOST_S, AgentDecision, IncidentDecision, decide_incident,
    hold_seconds, relay_messages)
from planner.incident.examples import DEFAULT_EVAL_OBSERVATION, IncidentExample, evaluate_set, load_examples
from planner.incident.policy import INCIDENT_BACKENDS, incident_policy
from planner.incident.record import PHASE_LABELS, decision_record, incident_id
from planner.incident.snapshot import load_snapshot, observation_from_entry
from planner.incident.state import (
    CHECK_S, WARMUP_S, active_plan_file, current_phase, incident_demand, latest_nightly_routes, simulated_state)
from planner.incident.text import (
    MAX_TEXT_CHARS, affected_approaches, check_intersection, clean_incident_text, hhmm, parse_at)

__all__ = [
    "AgentDecision", "CHECK_S", "DEFAULT_EVAL_OBSERVATION", "INCIDENT_BACKENDS", "IncidentDecision",
    "IncidentExample", "MAX_HOLD_S", "MAX_TEXT_CHARS", "PHASE_APPROACHES", "PHASE_LABELS", "SAMPLE_S",
    "SATURATION_HEADWAY_S", "START_UP_LOST_S", "WARMUP_S", "active_plan_file", "affected_approaches",
    "check_action", "check_intersection", "clean_incident_text", "current_phase", "decide_incident",
    "decision_record", "evaluate_set", "hold_seconds", "hhmm", "incident_demand", "incident_id",
    "incident_policy", "latest_nightly_routes", "load_examples", "load_snapshot", "observation_from_entry",
    "parse_at", "relay_messages", "simulated_state",
]
