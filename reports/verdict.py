"""The verdict at the top of the report, and the decisions engineers already recorded on the plan.

The pipeline's verdict (recommended or not, with its reasons) is the first thing an engineer
reads; it is flagged stale when it was given for another plan than the one in the run folder.
Approvals and rejections already recorded for this plan are shown beside it, so a re-rendered
report says who decided what.
"""

from __future__ import annotations

from typing import Any

from approval import gate
from pipeline import runfolder as rf
from pipeline.runstate import read_state
from reports.runview import RunView


def verdict_section(view: RunView, final: bool = False) -> dict[str, Any]:
    """The verdict box: the run's verdict once it is complete, else why there is none yet.

    `final`: rendered by the run itself in its report stage, after it wrote its verdict, so the
    verdict shows though the state still says running (it says complete once the report is written).
    """
    run_state = read_state(view.run_dir)
    deciding = final and run_state is not None and run_state.get("state") == "running" \
        and run_state.get("stage") == "report"
    if run_state is not None and run_state.get("state") != "complete" and not deciding:
        at = f" in stage {run_state['stage']}" if run_state.get("stage") else ""
        title = "Run interrupted" if run_state.get("state") == "interrupted" else "Run still running"
        return {"state": "unknown", "title": f"{title}{at}: no verdict", "reasons": [], "notes": [],
                "stale": False, "plan_id": None,
                "why": (run_state.get("detail") or "") + ("; rerun it to plan this day" if title == "Run interrupted"
                                                          else "; render the report again when it is complete")}
    v = view.verdict if isinstance(view.verdict, dict) else None
    if v is None:
        return {"state": "unknown", "title": "No verdict", "reasons": [], "notes": [], "stale": False,
                "plan_id": None,
                "why": view.missing.get(rf.VERDICT, "verdict.json is not valid")}
    verdict = str(v.get("verdict") or "")
    reasons = v.get("reasons") or []
    state = ("recommended" if verdict == "recommended"
             else "not-recommended" if verdict == "not recommended" else "unknown")
    stale = view.plan is not None and v.get("plan_id") not in (None, view.plan.plan_id)
    return {"state": state, "title": {"recommended": "Recommended", "not-recommended": "Not recommended"}.get(
                state, f"Verdict: {verdict or 'none'}"),
            "reasons": [str(r) for r in (reasons if isinstance(reasons, list) else [reasons])],
            "notes": [str(n) for n in (v.get("notes") or []) if isinstance(v.get("notes"), list)],
            "why": "", "stale": stale, "plan_id": v.get("plan_id")}


def decisions_log_section(view: RunView) -> list[dict[str, Any]]:
    """Approvals and rejections already recorded for this plan (a re-rendered report shows them)."""
    if view.plan is None or view.inputs is None:
        return []
    try:
        return [r for r in gate.read_log(gate.district_dir(view.run_dir, view.district))
                if r.get("plan_id") == view.plan.plan_id]
    except (OSError, ValueError, IndexError):
        return []
