"""The evaluation set: incident texts with accepted actions, and the paper's emergency action accuracy (EAA)."""

from __future__ import annotations

import json
from collections.abc import Sequence
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Any

from pipeline.errors import UserError
from pipeline.network import PHASES
from planner.incident.decision import _legal
from planner.incident.rules import rule_decision
from planner.incident.snapshot import observation_from_entry
from planner.incident.text import clean_incident_text
from planner.policies.base import Policy

# A weekday-peak state of an arterial signal, used for set items that bring no observation of their
# own: the east-west arterial carries most traffic, so max-pressure picks ETWT on it.
DEFAULT_EVAL_OBSERVATION = {"approaches": {
    "E": {"T": {"queued": 6, "segments": [2, 2, 1]}, "L": {"queued": 2, "segments": [1, 0, 0]}},
    "W": {"T": {"queued": 5, "segments": [2, 1, 1]}, "L": {"queued": 2, "segments": [0, 1, 0]}},
    "N": {"T": {"queued": 4, "segments": [1, 1, 0]}, "L": {"queued": 1, "segments": [1, 0, 0]}},
    "S": {"T": {"queued": 4, "segments": [1, 0, 1]}, "L": {"queued": 1, "segments": [0, 0, 1]}}}}


@dataclass(frozen=True)
class IncidentExample:
    """One evaluation item: the incident text and the actions traffic managers accept."""

    id: str
    text: str
    accepted: tuple[str, ...]
    observation: dict


def load_examples(path: Path) -> list[IncidentExample]:
    """An incident set (JSON lines: id, text, accepted, optional observation); bad lines are UserErrors."""
    path = Path(path)
    if not path.is_file():
        raise UserError(f"{path}: incident set not found")
    out = []
    for n, line in enumerate(path.read_text(encoding="utf-8").splitlines(), 1):
        if not line.strip() or line.lstrip().startswith("#"):
            continue
        try:
            raw = json.loads(line)
        except json.JSONDecodeError as exc:
            raise UserError(f"{path}:{n}: not valid JSON ({exc})") from exc
        accepted = raw.get("accepted") if isinstance(raw, dict) else None
        if isinstance(accepted, str):
            accepted = [accepted]
        if not isinstance(accepted, list) or not accepted or any(a not in PHASES for a in accepted):
            raise UserError(f"{path}:{n}: 'accepted' must list one or more of {', '.join(PHASES)}")
        try:
            text = clean_incident_text(raw.get("text"))
        except UserError as exc:
            raise UserError(f"{path}:{n}: {exc}") from None
        out.append(IncidentExample(str(raw.get("id", n)), text, tuple(accepted),
                                   raw.get("observation") or DEFAULT_EVAL_OBSERVATION))
    if not out:
        raise UserError(f"{path}: no incidents in the set")
    return out


def evaluate_set(policy: Policy, examples: Sequence[IncidentExample]) -> dict[str, Any]:
    """EAA: the share of incidents whose chosen phase is among the accepted actions (one batch per set)."""
    obs = [replace(observation_from_entry(f"X{k}", e.observation, 0.0, f"incident {e.id}"), incident=e.text)
           for k, e in enumerate(examples)]
    decisions = [_legal(d, o) for d, o in zip(policy.decide(obs, [[] for _ in obs]), obs)]
    rules = [rule_decision(o) for o in obs]
    rows: list[dict[str, Any]] = [{"id": e.id, "text": e.text, "accepted": list(e.accepted), "phase": d.phase,
             "correct": d.phase in e.accepted, "fallback": d.fallback, "fallback_reason": d.fallback_reason,
             "output_tokens": d.output_tokens, "category": reading.category, "rule_phase": rule.phase,
             "reasoning": d.reasoning}
            for e, d, (rule, reading) in zip(examples, decisions, rules)]
    usable = [r for r in rows if not r["fallback"]]
    out = {"n": len(rows), "eaa": round(sum(r["correct"] for r in rows) / len(rows), 3),
           "fallbacks": len(rows) - len(usable),
           "eaa_usable_answers": round(sum(r["correct"] for r in usable) / len(usable), 3) if usable else None,
           "policy": policy.identity(), "rows": rows,
           "by_category": _by_category(rows)}
    if policy.identity().get("policy") != "rules":     # how the rule policy would have answered, side by side
        out["rule_agreement"] = round(sum(r["phase"] == r["rule_phase"] for r in rows) / len(rows), 3)
        out["rule_eaa"] = round(sum(r["rule_phase"] in r["accepted"] for r in rows) / len(rows), 3)
    return out


def _by_category(rows: Sequence[dict]) -> dict[str, dict]:
    """Items and correct answers per incident category the text was read as: where the misses are."""
    out: dict[str, dict] = {}
    for r in rows:
        c = out.setdefault(r["category"] or "none", {"n": 0, "correct": 0})
        c["n"] += 1
        c["correct"] += int(r["correct"])
    return dict(sorted(out.items()))
