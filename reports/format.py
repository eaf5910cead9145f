"""How the report orders validation rows and writes the figures it compares.

The network table and the per-approach tables read the same validation rows (one per variant,
demand level and seed) and must agree: the same variant and demand order, the same mean over
seeds, and the same rule for when a change against the incumbent counts as better or worse.
"""

from __future__ import annotations

from statistics import fmean
from typing import Any

from reports.runview import RunView

VARIANT_ORDER = ("incumbent", "candidate", "webster+offsets", "webster")
VARIANT_LABEL = {"incumbent": "Incumbent", "candidate": "This plan", "webster+offsets": "Webster + offsets",
                 "webster": "Webster"}
DEMAND_LABEL = {"p50": "Forecast demand (P50)", "p90": "High demand (P90)"}


def variant_order(rows: list[dict[str, Any]]) -> list[str]:
    """Variants present in the rows, incumbent first, unknown ones last."""
    seen = {r["variant"] for r in rows if r.get("variant")}
    return [v for v in VARIANT_ORDER if v in seen] + sorted(seen - set(VARIANT_ORDER))


def demand_order(rows: list[dict[str, Any]], view: RunView) -> list[str]:
    """Demand levels present in the rows, in the order the run declared them."""
    declared = list((view.inputs or {}).get("demand_levels") or [])
    seen = {r["demand"] for r in rows if r.get("demand")}
    return [d for d in declared if d in seen] + sorted(seen - set(declared))


def seed_mean(values: list[Any]) -> float | None:
    """Mean over the seeds that reported a number; None when none did."""
    nums = [float(v) for v in values if isinstance(v, (int, float)) and not isinstance(v, bool)]
    return fmean(nums) if nums else None


def change(base: float | None, new: float | None, better: int) -> dict[str, Any]:
    """Change of `new` against `base` in %, and whether that is an improvement."""
    if base is None or new is None:
        return {"text": "—", "cls": ""}
    if base == 0:
        if new == 0:
            return {"text": "±0", "cls": ""}
        pct_text, diff = f"{new - base:+.0f} (from 0)", new - base
    else:
        diff = (new - base) / abs(base) * 100
        pct_text = f"{diff:+.1f} %"
    cls = ""
    if better and abs(diff) >= 0.5:
        cls = "better" if diff * better > 0 else "worse"
    return {"text": pct_text, "cls": cls}


def number(value: float | None, unit: str, count: bool = False) -> str:
    if value is None:
        return "—"
    if count:   # vehicles are whole; a mean over seeds keeps one decimal only when it has one
        return f"{value:,.0f}" if float(value).is_integer() or abs(value) >= 100 else f"{value:,.1f}"
    if unit == "veh" and abs(value) >= 100:
        return f"{value:,.0f}"
    return f"{value:,.2f}" if abs(value) < 10 else f"{value:,.1f}"
