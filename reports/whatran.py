"""What ran to make the plan, and how to reproduce it and record the engineer's decision.

The policy, backend and model that produced the decisions, the seeds and demand levels
simulated, the hashes of every input and the versions of the tools: what an engineer needs to
trust that the report describes this run, and to rerun it. The approve and reject commands are
written out for this run folder, so the decision is recorded against exactly the plan shown.
"""

from __future__ import annotations

import shlex
from typing import Any

from pipeline import runfolder as rf
from reports.format import DEMAND_LABEL
from reports.runview import RunView


def policy_section(view: RunView) -> dict[str, Any]:
    """What ran: policy, backend and the model that actually produced the decisions."""
    inputs = view.inputs or {}
    policy = inputs.get("policy") or (view.plan.policy if view.plan else {}) or {}
    if not isinstance(policy, dict):
        policy = {"policy": str(policy)}
    return {"available": bool(inputs or policy), "why": view.missing.get(rf.INPUTS, ""),
            "policy": policy.get("policy") or "—", "backend": policy.get("backend") or "—",
            "model": policy.get("model") or "no model (rule policy)", "model_sha256": policy.get("model_sha256"),
            "note": policy.get("note"), "card": card_lines(policy.get("card")),
            "seeds": ", ".join(str(s) for s in inputs.get("seeds") or []) or "—",
            "demand_levels": ", ".join(DEMAND_LABEL.get(str(d), str(d)) for d in inputs.get("demand_levels") or [])
            or "—"}


def card_lines(card: Any) -> list[dict[str, Any]]:
    """A district-trained model's card as lines for the report; a model not trained here has none."""
    if not isinstance(card, dict) or not card:
        return []
    held = card.get("heldout") or {}
    sizes = ", ".join(f"{n} {k}" for k, n in sorted((card.get("train_sizes") or {}).items()) if n)
    steps = ", ".join(f"{k} {n} steps" for k, n in (card.get("steps") or {}).items())
    lines = [{"label": "Trained from", "text": f"{card.get('base_model')} on district {card.get('district')}: "
              f"{sizes or 'no'} prompts; {steps or 'no stage'}"
              + (f"; {card['wall_seconds'] / 60:.1f} min" if card.get("wall_seconds") else ""), "good": True}]
    if held.get("n"):
        rate, agree = held.get("fallback_rate"), held.get("teacher_agreement")
        text = (f"{held['n']} prompts: {rate:.0%} fell back" if rate is not None else f"{held['n']} prompts")
        if agree is not None:
            text += f", the teacher's phase on {agree:.0%}"
        control = held.get("control") or {}
        if control.get("model_score") is not None:
            text += (f"; lookahead score {control['model_score']:.2f} against max-pressure's "
                     f"{control['max_pressure_score']:.2f}")
        lines.append({"label": "Held out", "text": text, "good": True})
    for name, e in (card.get("eaa") or {}).items():
        if e.get("eaa") is not None:
            rules = e.get("rule_eaa")
            beside = f" (the incident rules: {rules:.2f})" if rules is not None else ""
            lines.append({"label": f"EAA, {name.replace('_', ' ')}", "text": f"{e['eaa']:.2f}{beside}",
                          "good": rules is None or e["eaa"] >= rules})
    lines.append({"label": "Usable", "text": ("forced past its card: " if card.get("forced") else "")
                  + str(card.get("usable_because") or ""), "good": bool(card.get("usable")) and not card.get("forced")})
    return lines


def reproducibility_section(view: RunView) -> dict[str, Any]:
    inputs = view.inputs or {}
    run = shlex.quote(str(view.run_dir.resolve()))   # the commands work from any folder
    return {"run_id": view.run_id, "run_dir": str(view.run_dir), "flow_run_id": inputs.get("flow_run_id"),
            "plan_id": view.plan.plan_id if view.plan else None, "plan_sha256": view.plan_sha256,
            "inputs": sorted((inputs.get("inputs") or {}).items()),
            "versions": sorted((inputs.get("versions") or {}).items()),
            "history": inputs.get("history"),
            "approve": f"signalplan approve {run} --reviewer NAME --note 'why'",
            "reject": f"signalplan reject {run} --reviewer NAME --note 'why'",
            "reject_expert": f"signalplan reject {run} --reviewer NAME --note 'why' "
                             "--period HH:MM-HH:MM --intersection ID --action PHASE"}


def incumbent_source_section(view: RunView) -> dict[str, Any]:
    """Where the incumbent the plan is compared with came from, as the run recorded it: the city's
    timing sheets (folder and sha256), or the network's own programs, which no one vouches the
    street runs."""
    src = (view.inputs or {}).get("incumbent_source")
    if not isinstance(src, dict):
        return {"given": False, "text": "The run does not record where its incumbent came from: it is not known "
                "to be a timing the city gave."}
    if src.get("source") == "timing-sheets":
        return {"given": True, "text": f"The incumbent was built from the city's timing sheets in {src.get('sheets')} "
                f"(sha256 {src.get('sheets_sha256')}): the plan is compared with the timing the city gave."}
    if src.get("source") == "network":
        return {"given": False, "text": f"The incumbent ({src.get('file')}) is the network's own signal program, not "
                "a timing the city gave: every change against it is against what the SUMO network holds, which "
                "the street may not run. Import the city's timing sheets with `signalplan district timings`."}
    return {"given": False, "text": f"The incumbent ({src.get('file')}) is as the district gives it, not from timing "
            "sheets: the district does not record where its programs came from, so it is not known to be a "
            "timing the city gave."}
