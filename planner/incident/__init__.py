"""Incident decisions: an operator's report at one intersection becomes an immediate, checked action.

The steps, each a plain function the incident flow calls as a task, one module each:

1. `text.clean_incident_text`: the operator's text is bounded (MAX_TEXT_CHARS), valid UTF-8, free of
   control characters and of instructions to the model; anything else is refused with a clear message.
   `rules.read_incident` reads its category (blocked lane, congestion, emergency vehicle, pedestrians,
   procession) and the road that implies serving; `rules.IncidentRulePolicy` decides on it with no model.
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
confirms or dismisses. The names below are re-exported so `from planner.incident import X` keeps working;
they load on first use, so that checking an operator's text (`text`) does not wait for SUMO or pandas.
"""

from importlib import import_module

_WHERE = {
    "check": ("PHASE_APPROACHES", "SAMPLE_S", "check_action"),
    "decision": ("MAX_HOLD_S", "SATURATION_HEADWAY_S", "START_UP_LOST_S", "AgentDecision", "IncidentDecision",
                 "decide_incident", "hold_seconds", "relay_messages"),
    "examples": ("DEFAULT_EVAL_OBSERVATION", "IncidentExample", "evaluate_set", "load_examples"),
    "policy": ("INCIDENT_BACKENDS", "incident_policy"),
    "record": ("PHASE_LABELS", "decision_record", "incident_id"),
    "rules": ("IncidentReading", "IncidentRulePolicy", "read_incident", "rule_decision"),
    "snapshot": ("load_snapshot", "observation_from_entry"),
    "state": ("CHECK_S", "WARMUP_S", "active_plan_file", "current_phase", "incident_demand", "latest_nightly_routes",
              "simulated_state"),
    "text": ("MAX_TEXT_CHARS", "affected_approaches", "check_intersection", "clean_incident_text", "hhmm", "parse_at"),
}
_MODULE_OF = {name: mod for mod, names in _WHERE.items() for name in names}
__all__ = sorted(_MODULE_OF)


def __getattr__(name: str):
    if name not in _MODULE_OF:
        raise AttributeError(f"module 'planner.incident' has no attribute {name!r}")
    return getattr(import_module(f"planner.incident.{_MODULE_OF[name]}"), name)
