"""How the plan was chosen: each period's screening in SUMO and the refinement that followed.

The nightly choice is made per period on the period's design hour (`planner.choose`); an engineer
approving the plan should see which candidate won each period, by how much, and what the
refinement tried, not only the day's totals.
"""

from __future__ import annotations

from typing import Any

from pipeline import runfolder as rf
from reports.runview import RunView, _json

LABELS = {"incumbent": "Incumbent", "webster+offsets": "Webster + offsets",
          "webster+progression": "Webster, progression cycle", "policy-distilled+offsets": "Policy-distilled + offsets",
          "flow-ratio+offsets": "Flow-ratio + offsets"}


def choice_section(view: RunView) -> dict[str, Any]:
    """Per period: the design-hour mean delay and worst queue of every screened variant, and the winner."""
    data = _json(view, rf.SCREENING)
    if not isinstance(data, dict) or not isinstance(data.get("network"), list):
        return {"available": False, "why": view.missing.get(rf.SCREENING, f"{rf.SCREENING} has no screening rows")}
    rows = [r for r in data["network"] if isinstance(r, dict)]
    variants = list(dict.fromkeys(str(r.get("variant")) for r in rows))
    per_period = data.get("per_period") or {}
    periods = []
    for period in dict.fromkeys(str(r.get("period")) for r in rows):
        mine = {str(r.get("variant")): r for r in rows if str(r.get("period")) == period}
        winner: Any = per_period.get(period)
        cells = []
        for v in variants:
            r = mine.get(v)
            cells.append({"delay": f"{r['mean_delay_s']:.1f}" if r else "–",
                          "queue": f"{r['queue_max_veh']:.0f}" if r else "–", "won": v == winner})
        periods.append({"period": period, "winner": LABELS.get(winner, winner or "–"), "cells": cells})
    refinements = [r for r in data.get("refinements") or [] if isinstance(r, dict)]
    return {"available": True, "variants": [LABELS.get(v, v) for v in variants], "periods": periods,
            "refine_runs": len(refinements),
            "refine_periods": sorted({str(r.get("period")) for r in refinements})}
