"""The demand the plan was designed for, and how far the counts behind it can be trusted.

The forecast section draws the target day's P10–P90 band and P50 over the counts of the same
weekday in recent weeks, for the district and for each intersection; the data-quality section
lists what the checks found in the history and how many rows were imputed or missing. A plan is
only as good as its forecast: a day unlike recent weeks, or an intersection whose history is
largely imputed, is a reason to read the rest of the report with care.
"""

from __future__ import annotations

import datetime as dt
from collections import Counter
from typing import Any

import pandas as pd
import pyarrow as pa

from pipeline import runfolder as rf
from pipeline.schema import NO_KEY
from reports import charts
from reports.runview import RunView


def forecast_section(view: RunView, chartset: charts.ChartSet) -> dict[str, Any]:
    """District and per-intersection forecast bands over the same weekday of recent weeks."""
    if view.forecast is None or view.forecast.num_rows == 0:
        return {"available": False, "why": view.missing.get(rf.FORECAST, "forecast.parquet is empty")}
    try:
        day = dt.date.fromisoformat(view.target_date)
    except ValueError:
        day = dt.date(2000, 1, 1)
    fc = _local_frame(view.forecast, view)
    fc["clock"] = charts.clock_on(day, fc["local"])
    hist = None
    if view.history is not None and view.history.num_rows:
        hist = _local_frame(view.history, view)
        hist["clock"] = charts.clock_on(day, hist["local"])
        hist["day"] = hist["local"].dt.date.astype(str)

    def figure(title: str, f: pd.DataFrame, h: pd.DataFrame | None, legend: bool = True):
        band = f.groupby("clock", as_index=False)[["p10", "p50", "p90"]].sum()
        days = {}
        if h is not None:
            for d, part in h.groupby("day"):
                days[d] = part.groupby("clock", as_index=False)["count"].sum()
        return charts.forecast_figure(title, band, days, legend)

    detectors = bool((fc["approach"] == NO_KEY).all())   # a detector district forecasts its detectors
    series, each = ("detectors", "Detector") if detectors else ("movements", "Intersection")
    district_key = chartset.add("forecast-district", figure(f"District {view.district}: all {series}",
                                                             fc, hist))
    per = []
    for i, iid in enumerate(sorted(fc["intersection_id"].unique())):
        h = hist[hist["intersection_id"] == iid] if hist is not None else None
        per.append({"id": iid, "chart": chartset.add(f"forecast-{i}",
                                                      figure(f"{each} {iid}", fc[fc["intersection_id"] == iid], h,
                                                             legend=False))})
    weekdays = sorted(hist["day"].unique()) if hist is not None else []
    total = fc[["p10", "p50", "p90"]].sum()
    return {"available": True, "district_chart": district_key, "per_intersection": per, "series": series,
            "history_days": weekdays, "weekday": day.strftime("%A"),
            "history_why": None if hist is not None else view.missing.get("history", "no history"),
            "timezone": view.timezone_source,
            "totals": {k: f"{total[k]:,.0f}" for k in ("p10", "p50", "p90")}}


def _detector_series(view: RunView) -> bool:
    """Whether the run's series are detectors (their approach and movement are the `-` placeholder)."""
    for table in (view.forecast, view.history):
        if table is not None and table.num_rows and "approach" in table.column_names:
            return all(a == NO_KEY for a in table.column("approach").unique().to_pylist())
    return False


def _local_frame(table: pa.Table, view: RunView) -> pd.DataFrame:
    """A table as pandas with its UTC interval starts in the district's local time."""
    frame = table.to_pandas()
    frame["local"] = pd.to_datetime(frame["interval_start"], utc=True).dt.tz_convert(view.tz())
    return frame


FALLBACK_TEXT = {"own_profile": "its own weekday profile from its good days",
                 "neighbours": "flow conservation with its upstream neighbour",
                 "design": "the incumbent's capacity at the district's saturation",
                 "none": "nothing: not forecast"}


def quality_section(view: RunView) -> dict[str, Any]:
    """Data-quality findings and how many history rows were imputed or missing, per intersection."""
    findings = view.findings
    if findings is not None and not isinstance(findings, list):
        findings = None
        view.missing[rf.FINDINGS] = "findings.json is not a list"
    imputed = []
    for iid, by in sorted((view.imputed_by_intersection or {}).items()):
        total = sum(by.values())
        imputed.append({"id": iid, "rows": total, "imputed": by.get("imputed", 0), "missing": by.get("missing", 0),
                        "share": (f"{100 * (by.get('imputed', 0) + by.get('missing', 0)) / total:.2f} %"
                                  if total else "—")})
    actions = Counter(str(f.get("action") or "none") for f in findings or [] if isinstance(f, dict))
    excluded = [f for f in findings or [] if isinstance(f, dict) and f.get("check") == "unusable_series"]
    return {"available": findings is not None, "detectors": _detector_series(view),
            "why": view.missing.get(rf.FINDINGS, ""),
            "findings": [f for f in findings or [] if isinstance(f, dict)],
            "actions": sorted(actions.items()),
            "excluded": [{"series": " ".join(str(f.get(k)) for k in ("intersection_id", "approach", "movement")
                                            if f.get(k) not in (None, "-")),
                          "bad": f"{float(f.get('bad_share', 0)):.0%}",
                          "fallback": FALLBACK_TEXT.get(str(f.get("fallback")), str(f.get("fallback"))),
                          "volume": "unknown" if f.get("volume_share") is None
                          else f"{float(f['volume_share']):.1%}"} for f in excluded],
            "excluded_share": f"{sum(float(f.get('volume_share') or 0) for f in excluded):.1%}",
            "excluded_limit": f"{float(excluded[0].get('volume_limit', 0.2)):.0%}" if excluded else "",
            "imputed": imputed,
            "imputed_why": None if view.imputed_by_intersection is not None else view.missing.get("history", "")}
