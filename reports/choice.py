"""How the plan was chosen: each period's screening in SUMO and the refinement that followed.

The nightly choice is made per period on the period's design hour (`planner.search.choose`); an engineer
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
    if rows and "trial" in rows[0]:
        return _search_section(rows, data)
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
            "refine_runs": len(refinements), "search": False,
            "refine_periods": sorted({str(r.get("period")) for r in refinements})}


def _search_section(rows: list[dict], data: dict) -> dict[str, Any]:
    """A search on the signals' own phases (`planner.search.incumbent_search`): per period the incumbent, Webster,
    the policy's greens where its rollouts started the search, and the trial with least delay of every
    design-hour run it made, and the signals it kept."""
    policy = data.get("policy_start")
    shown = ("incumbent", "webster", *([str(policy)] if policy else []))
    periods = []
    for label in dict.fromkeys(str(r.get("period")) for r in rows):
        mine = [r for r in rows if str(r.get("period")) == label and isinstance(r.get("mean_delay_s"), int | float)]
        by_trial: dict[str, list[dict]] = {}
        for r in mine:
            by_trial.setdefault(str(r.get("trial")), []).append(r)
        if not by_trial:
            continue
        mean = {t: sum(r["mean_delay_s"] for r in rs) / len(rs) for t, rs in by_trial.items()}
        queue = {t: max(r["queue_max_veh"] for r in rs) for t, rs in by_trial.items()}
        best = min(mean, key=mean.__getitem__)
        cells = [{"delay": f"{mean[t]:.1f}" if t in mean else "–", "queue": f"{queue[t]:.0f}" if t in queue else "–",
                  "won": t == best} for t in (*shown, best)]
        periods.append({"period": f"from {_clock(label)}", "winner": best, "cells": cells, "runs": len(mine)})
    kept = data.get("kept")
    kept = kept if isinstance(kept, dict) else {}
    not_run = [f"from {_clock(str(r.get('period')))}: {r.get('trial')}, {r['not_run']}"
               for r in rows if r.get("not_run")]
    labels = ["Incumbent", "Webster", *([f"The policy's greens ({policy})"] if policy else []), "Best trial"]
    return {"available": True, "search": True, "variants": labels,
            "periods": periods, "refine_runs": len(rows) - len(not_run), "refine_periods": [], "not_run": not_run,
            "kept": [f"{s}: {why}" for s, why in sorted(kept.items())],
            "notes": [str(n) for n in data.get("notes") or []]}


def _clock(label: str) -> str:
    """A period's label ("0645") as the report writes a time ("06:45")."""
    return f"{label[:2]}:{label[2:]}" if len(label) == 4 and label.isdigit() else label
