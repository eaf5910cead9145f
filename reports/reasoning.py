"""What the policy decided in the planning rollouts, and the reasoning it gave.

The policy-distilled candidate is built from these phase decisions, so an engineer should see how
often the policy's answer could not be used (a max-pressure fallback), where and when, and read a
few representative decisions with the observation the policy saw, to judge whether its reasoning
is sound.
"""

from __future__ import annotations

import datetime as dt
import json
from collections import Counter, defaultdict
from typing import Any

import pandas as pd

from pipeline import runfolder as rf
from pipeline.daytime import LocalDay
from reports.runview import RunView

REPRESENTATIVE_DECISIONS = 8
OBSERVATION_CHARS = 2500


def reasoning_section(view: RunView) -> dict[str, Any]:
    """Fallback count and a few representative decisions, with what the policy saw and said."""
    decisions = view.decisions
    if decisions is None:
        return {"available": False, "why": view.missing.get(rf.DECISIONS, "")}
    if not decisions:
        return {"available": False, "why": "decisions.jsonl is empty (a rule policy, or no rollout ran)"}
    by_period: dict[str, list[dict[str, Any]]] = defaultdict(list)
    for d in decisions:
        by_period[str(d.get("period"))].append(d)
    fallbacks = [d for d in decisions if d.get("fallback")]
    chosen: list[dict[str, Any]] = []
    # One decision per period, rotating over intersections, so the sample spans the day and the
    # district; then a few fallbacks, because those are the decisions the model got wrong.
    for i, (_period, rows) in enumerate(sorted(by_period.items())):
        ints = sorted({str(r.get("intersection_id")) for r in rows})
        want = ints[i % len(ints)] if ints else None
        pick = [r for r in rows if not r.get("fallback") and str(r.get("intersection_id")) == want] or \
               [r for r in rows if not r.get("fallback")]
        if pick:
            chosen.append(min(pick, key=lambda r: (r.get("time_s") or 0)))
    for d in fallbacks[:3]:
        if d not in chosen:
            chosen.append(d)
    chosen = chosen[:REPRESENTATIVE_DECISIONS]
    periods = []
    for period, rows in sorted(by_period.items()):
        phases = Counter(str(r.get("phase")) for r in rows)
        periods.append({"period": period, "decisions": len(rows),
                        "fallbacks": sum(1 for r in rows if r.get("fallback")),
                        "phases": ", ".join(f"{p} {n}" for p, n in phases.most_common())})
    fb_by_int = Counter(str(d.get("intersection_id")) for d in fallbacks)
    fb_reasons = Counter(str(d.get("fallback_reason") or "unusable answer") for d in fallbacks)
    asked = [d for d in decisions if d.get("prompt_sha256")]   # model decisions; rule policies have no prompt
    hits = sum(1 for d in asked if d.get("cached"))
    return {"available": True, "total": len(decisions), "fallbacks": len(fallbacks),
            "fallback_share": f"{100 * len(fallbacks) / len(decisions):.1f} %",
            "fallback_reasons": fb_reasons.most_common(),
            "model_decisions": len(asked), "cache_hits": hits,
            "cache_share": f"{100 * hits / len(asked):.1f} %" if asked else "",
            "fallback_by_intersection": sorted(fb_by_int.items()), "periods": periods,
            "torn": view.missing.get(rf.DECISIONS + ":torn"),
            "examples": [{"period": d.get("period"), "time": _clock(d.get("time_s"), view),
                          "intersection": d.get("intersection_id"), "phase": d.get("phase"),
                          "fallback": bool(d.get("fallback")), "reasoning": str(d.get("reasoning") or ""),
                          "prompt_sha256": d.get("prompt_sha256"), "observation": _pretty(d.get("observation"))}
                         for d in chosen]}


def _pretty(obj: Any) -> str:
    text = json.dumps(obj, indent=1, sort_keys=True, default=str, ensure_ascii=False)
    return text if len(text) <= OBSERVATION_CHARS else text[:OBSERVATION_CHARS] + "\n… (cut)"


def _clock(seconds: Any, view: RunView) -> str:
    """A decision's simulation time as the local clock read it: an hour apart from the elapsed
    time after a clock change."""
    if not isinstance(seconds, (int, float)):
        return "—"
    s = int(seconds)
    try:
        day = dt.date.fromisoformat(view.target_date)
    except ValueError:   # the page says elsewhere that the run has no date; show elapsed time
        return f"{s // 3600:02d}:{s % 3600 // 60:02d}:{s % 60:02d}"
    t = (LocalDay(day, view.timezone).midnight + pd.Timedelta(seconds=s)).tz_convert(view.timezone)
    return f"{t.hour:02d}:{t.minute:02d}:{t.second:02d}"
