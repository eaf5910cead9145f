"""The decision record an operator confirms or dismisses, and its unique incident id."""

from __future__ import annotations

import datetime as dt
import hashlib
import re
from typing import Any

from planner.incident.decision import IncidentDecision
from planner.incident.text import _BOUND_OF, affected_approaches

PHASE_LABELS = {"ETWT": "east-west through", "NTST": "north-south through", "ELWL": "east-west left turns",
                "NLSL": "north-south left turns"}


def incident_id(intersection_id: str, text: str, created_utc: str) -> str:
    """A unique, sortable, path-safe id: UTC time, intersection, a hash of the request."""
    stamp = re.sub(r"[^0-9T]", "", created_utc.replace("Z", ""))[:15] + "Z"
    h = hashlib.sha256(f"{intersection_id}|{text}|{created_utc}|{dt.datetime.now().timestamp()}".encode()).hexdigest()
    return f"{stamp}-{re.sub(r'[^A-Za-z0-9_.-]', '_', intersection_id)[:40]}-{h[:6]}"


def decision_record(*, district: str, intersection_id: str, text: str, at_s: int, at: str, state: dict[str, str],
                    decision: IncidentDecision, check: dict[str, Any], created_utc: str,
                    seconds: dict[str, float]) -> dict[str, Any]:
    """The JSON record an operator confirms or dismisses: request, state source, action, neighbours, check."""
    from dataclasses import asdict
    action = asdict(decision.action)
    # a signal's own phase is labelled by the movements it serves, as its prompt names it
    action["phase_label"] = PHASE_LABELS.get(action["phase"]) or \
        action["observation"].get("phases", {}).get(action["phase"], {}).get("label", action["phase"])
    return {"schema": 1, "incident_id": incident_id(intersection_id, text, created_utc), "district": district,
            "intersection_id": intersection_id, "text": text, "at": at, "at_s": at_s,
            "created_utc": created_utc, "affected_approaches": affected_approaches(text),
            "affected_labels": [f"{a} approach ({_BOUND_OF[a]} traffic)" for a in affected_approaches(text)],
            "state": state,
            "action": action, "neighbours": [asdict(n) for n in decision.neighbours],
            "neighbours_not_observed": decision.not_observed, "check": check, "policy": decision.policy,
            "rule": decision.rule, "model_messages": decision.model_messages,
            "status": "awaiting operator", "seconds": seconds}
