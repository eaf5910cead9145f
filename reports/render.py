"""The run report: one self-contained HTML file an engineer reads before approving a plan.

`render_report(run_dir)` reads the run folder (any file may be missing), builds the charts, renders
`templates/report.html.j2` with autoescaping, and writes `report.html` plus `report.json`, which
records the sha256 of the plan.json the engineer was shown; approval checks it.
"""

from __future__ import annotations

import datetime as dt
import json
import logging
import shlex
from collections import Counter, defaultdict
from pathlib import Path
from statistics import fmean
from typing import Any, Callable

import jinja2
import pandas as pd
import pyarrow as pa

from pipeline import runfolder as rf
from pipeline.los import level_of_service
from pipeline.plan import IntersectionPlan, Plan
from reports import approval, charts
from reports.choice import choice_section
from reports.demand_fit import demand_fit_section
from reports.runview import RunView, load_run

log = logging.getLogger(__name__)

REPORT_JSON = approval.REPORT_JSON
VARIANT_ORDER = ("incumbent", "candidate", "webster+offsets", "webster")
VARIANT_LABEL = {"incumbent": "Incumbent", "candidate": "This plan", "webster+offsets": "Webster + offsets",
                 "webster": "Webster"}
DEMAND_LABEL = {"p50": "Forecast demand (P50)", "p90": "High demand (P90)"}
# (key, label, unit, which direction is better: -1 lower, +1 higher, 0 neither)
NETWORK_METRICS: tuple[tuple[str, str, str, int], ...] = (
    ("mean_delay_s", "Mean delay", "s", -1),
    ("mean_travel_time_s", "Mean travel time", "s", -1),
    ("mean_waiting_s", "Mean waiting time", "s", -1),
    ("queue_mean_veh", "Queue, mean", "veh", -1),
    ("queue_max_veh", "Queue, max", "veh", -1),
    ("mean_stops", "Stops per vehicle", "", -1),
    ("throughput_veh", "Throughput", "veh", +1),
    ("vehicles_loaded", "Vehicles loaded", "veh", 0),
    ("vehicles_arrived", "Vehicles arrived", "veh", +1),
    ("unfinished", "Unfinished vehicles", "veh", -1),
    ("teleports", "Teleported vehicles", "veh", -1),
)
ALWAYS_SHOWN = {"unfinished", "teleports"}
REPRESENTATIVE_DECISIONS = 8
OBSERVATION_CHARS = 2500




def _variants(rows: list[dict[str, Any]]) -> list[str]:
    seen = {r.get("variant") for r in rows if r.get("variant")}
    return [v for v in VARIANT_ORDER if v in seen] + sorted(seen - set(VARIANT_ORDER))


def _demands(rows: list[dict[str, Any]], view: RunView) -> list[str]:
    declared = list((view.inputs or {}).get("demand_levels") or [])
    seen = {r.get("demand") for r in rows if r.get("demand")}
    return [d for d in declared if d in seen] + sorted(seen - set(declared))


def _mean(values: list[Any]) -> float | None:
    nums = [float(v) for v in values if isinstance(v, (int, float)) and not isinstance(v, bool)]
    return fmean(nums) if nums else None


def _change(base: float | None, new: float | None, better: int) -> dict[str, Any]:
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


COUNT_METRICS = {"throughput_veh", "vehicles_loaded", "vehicles_arrived", "unfinished", "teleports"}


def _fmt(value: float | None, unit: str, count: bool = False) -> str:
    if value is None:
        return "—"
    if count:   # vehicles are whole; a mean over seeds keeps one decimal only when it has one
        return f"{value:,.0f}" if float(value).is_integer() or abs(value) >= 100 else f"{value:,.1f}"
    if unit == "veh" and abs(value) >= 100:
        return f"{value:,.0f}"
    return f"{value:,.2f}" if abs(value) < 10 else f"{value:,.1f}"


def summary_section(view: RunView) -> dict[str, Any]:
    """Network metrics per demand level: incumbent, the plan and any other variant, mean over seeds."""
    rows = (view.validation or {}).get("network") or []
    if not rows:
        return {"available": False, "why": view.missing.get(rf.VALIDATION, "validation.json has no network rows")}
    variants = _variants(rows)
    tables: list[dict[str, Any]] = []
    headline: list[dict[str, Any]] = []
    for demand in _demands(rows, view):
        sub = [r for r in rows if r.get("demand") == demand]
        seeds = sorted({r.get("seed") for r in sub}, key=str)
        means = {v: {m[0]: _mean([r.get(m[0]) for r in sub if r.get("variant") == v]) for m in NETWORK_METRICS}
                 for v in variants}
        lines = []
        for key, label, unit, better in NETWORK_METRICS:
            if key not in ALWAYS_SHOWN and all(means[v][key] is None for v in variants):
                continue
            base = means.get("incumbent", {}).get(key)
            cells = []
            for v in variants:
                val = means[v][key]
                cells.append({"value": _fmt(val, unit, key in COUNT_METRICS) if val is not None or key not in ALWAYS_SHOWN else "not reported",
                              "change": _change(base, val, better) if v != "incumbent" else None})
            lines.append({"label": label, "unit": unit, "cells": cells, "always": key in ALWAYS_SHOWN})
        tables.append({"demand": demand, "demand_label": DEMAND_LABEL.get(demand, demand), "seeds": seeds,
                       "lines": lines})
        if len(tables) == 1:
            headline = _headline(means)
    return {"available": True, "variants": [{"key": v, "label": VARIANT_LABEL.get(v, v)} for v in variants],
            "tables": tables, "has_incumbent": "incumbent" in variants,
            "headline": headline if tables else [],
            "headline_demand": tables[0]["demand_label"] if tables else ""}


HEADLINE = ("mean_delay_s", "mean_travel_time_s", "queue_max_veh", "throughput_veh", "unfinished", "teleports")


def _headline(means: dict[str, dict[str, float | None]]) -> list[dict[str, Any]]:
    """The figures an engineer looks at first: the plan against the incumbent."""
    if "candidate" not in means:
        return []
    out = []
    for key, label, unit, better in NETWORK_METRICS:
        if key not in HEADLINE:
            continue
        new, base = means["candidate"].get(key), means.get("incumbent", {}).get(key)
        out.append({"label": label, "value": _fmt(new, unit, key in COUNT_METRICS) + (f" {unit}" if unit and new is not None else ""),
                    "change": _change(base, new, better) if "incumbent" in means else None})
    return out


def _approach_table(view: RunView, iid: str) -> list[dict[str, Any]]:
    rows = [r for r in (view.validation or {}).get("approaches") or [] if r.get("intersection_id") == iid]
    groups: dict[tuple[str, str, str], list[dict[str, Any]]] = defaultdict(list)
    for r in rows:
        groups[(r.get("demand"), r.get("approach"), r.get("variant"))].append(r)
    out = []
    for demand in _demands(rows, view):
        for app in sorted({r.get("approach") for r in rows if r.get("demand") == demand}, key=str):
            line = {"demand": str(demand).upper(), "approach": app, "variants": []}
            base = _mean([r.get("control_delay_s") for r in groups.get((demand, app, "incumbent"), [])])
            for v in _variants(rows):
                delay = _mean([r.get("control_delay_s") for r in groups.get((demand, app, v), [])])
                qmax = _mean([r.get("queue_max_veh") for r in groups.get((demand, app, v), [])])
                line["variants"].append({
                    "delay": _fmt(delay, "s"), "los": level_of_service(delay) if delay is not None else "—",
                    "queue_max": _fmt(qmax, "veh"),
                    "change": _change(base, delay, -1) if v != "incumbent" else None})
            out.append(line)
    return out


def _period_rows(ip: IntersectionPlan) -> list[dict[str, Any]]:
    return [{"period": f"{p.start}–{p.end}", "cycle": p.cycle_s, "offset": p.offset_s,
             "phases": [{"name": ph.name, "green": ph.green_s, "yellow": ph.yellow_s, "all_red": ph.all_red_s,
                         "colour": charts.PHASE_COLOURS.get(ph.name, charts.OTHER_COLOUR),
                         "share": round(100 * ph.duration_s / p.cycle_s, 2)} for ph in p.phases]}
            for p in ip.periods]


def intersections_section(view: RunView, chartset: charts.ChartSet) -> dict[str, Any]:
    """Per intersection: the plan per period, the day's programs against the incumbent, approach delays."""
    if view.plan is None:
        return {"available": False, "why": view.missing.get(rf.PLAN, "no plan")}
    approach_rows_available = bool((view.validation or {}).get("approaches"))
    items = []
    for ip in view.plan.intersections:
        iid = ip.intersection_id
        plans = {}
        incumbent_ip = None
        if view.incumbent is not None:
            try:
                incumbent_ip = view.incumbent.intersection(iid)
                plans["Incumbent"] = incumbent_ip
            except KeyError:
                pass
        plans["This plan"] = ip
        key = chartset.add(f"timeline-{len(items)}", charts.timeline_figure(plans))
        items.append({
            "id": iid, "anchor": f"int-{len(items)}", "periods": _period_rows(ip),
            "incumbent_periods": _period_rows(incumbent_ip) if incumbent_ip else None,
            "timeline": key, "approaches": _approach_table(view, iid) if approach_rows_available else None,
            "approach_variants": [VARIANT_LABEL.get(v, v) for v in
                                  _variants((view.validation or {}).get("approaches") or [])]})
    return {"available": True, "items": items,
            "approach_why": None if approach_rows_available else
            view.missing.get(rf.VALIDATION, "validation.json has no per-approach rows")}


def _local_frame(table: pa.Table, view: RunView) -> pd.DataFrame:
    """A table as pandas with its UTC interval starts in the district's local time."""
    frame = table.to_pandas()
    frame["local"] = pd.to_datetime(frame["interval_start"], utc=True).dt.tz_convert(view.tz())
    return frame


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

    district_key = chartset.add("forecast-district", figure(f"District {view.district}: all movements",
                                                             fc, hist))
    per = []
    for i, iid in enumerate(sorted(fc["intersection_id"].unique())):
        h = hist[hist["intersection_id"] == iid] if hist is not None else None
        per.append({"id": iid, "chart": chartset.add(f"forecast-{i}",
                                                      figure(f"Intersection {iid}", fc[fc["intersection_id"] == iid], h,
                                                             legend=False))})
    weekdays = sorted(hist["day"].unique()) if hist is not None else []
    total = fc[["p10", "p50", "p90"]].sum()
    return {"available": True, "district_chart": district_key, "per_intersection": per,
            "history_days": weekdays, "weekday": day.strftime("%A"),
            "history_why": None if hist is not None else view.missing.get("history", "no history"),
            "timezone": view.timezone_source,
            "totals": {k: f"{total[k]:,.0f}" for k in ("p10", "p50", "p90")}}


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
                        "share": f"{100 * (by.get('imputed', 0) + by.get('missing', 0)) / total:.2f} %" if total else "—"})
    actions = Counter(str(f.get("action") or "none") for f in findings or [] if isinstance(f, dict))
    return {"available": findings is not None,
            "why": view.missing.get(rf.FINDINGS, ""),
            "findings": [f for f in findings or [] if isinstance(f, dict)],
            "actions": sorted(actions.items()),
            "imputed": imputed,
            "imputed_why": None if view.imputed_by_intersection is not None else view.missing.get("history", "")}


def _pretty(obj: Any) -> str:
    text = json.dumps(obj, indent=1, sort_keys=True, default=str, ensure_ascii=False)
    return text if len(text) <= OBSERVATION_CHARS else text[:OBSERVATION_CHARS] + "\n… (cut)"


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
    for i, (period, rows) in enumerate(sorted(by_period.items())):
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
        periods.append({"period": period, "decisions": len(rows), "fallbacks": sum(1 for r in rows if r.get("fallback")),
                        "phases": ", ".join(f"{p} {n}" for p, n in phases.most_common())})
    fb_by_int = Counter(str(d.get("intersection_id")) for d in fallbacks)
    return {"available": True, "total": len(decisions), "fallbacks": len(fallbacks),
            "fallback_share": f"{100 * len(fallbacks) / len(decisions):.1f} %",
            "fallback_by_intersection": sorted(fb_by_int.items()), "periods": periods,
            "torn": view.missing.get(rf.DECISIONS + ":torn"),
            "examples": [{"period": d.get("period"), "time": _clock(d.get("time_s")),
                          "intersection": d.get("intersection_id"), "phase": d.get("phase"),
                          "fallback": bool(d.get("fallback")), "reasoning": str(d.get("reasoning") or ""),
                          "prompt_sha256": d.get("prompt_sha256"), "observation": _pretty(d.get("observation"))}
                         for d in chosen]}


def _clock(seconds: Any) -> str:
    if not isinstance(seconds, (int, float)):
        return "—"
    s = int(seconds)
    return f"{s // 3600:02d}:{s % 3600 // 60:02d}:{s % 60:02d}"


def policy_section(view: RunView) -> dict[str, Any]:
    """What ran: policy, backend and the model that actually produced the decisions."""
    inputs = view.inputs or {}
    policy = inputs.get("policy") or (view.plan.policy if view.plan else {}) or {}
    if not isinstance(policy, dict):
        policy = {"policy": str(policy)}
    return {"available": bool(inputs or policy), "why": view.missing.get(rf.INPUTS, ""),
            "policy": policy.get("policy") or "—", "backend": policy.get("backend") or "—",
            "model": policy.get("model") or "no model (rule policy)", "model_sha256": policy.get("model_sha256"),
            "note": policy.get("note"),
            "seeds": ", ".join(str(s) for s in inputs.get("seeds") or []) or "—",
            "demand_levels": ", ".join(DEMAND_LABEL.get(str(d), str(d)) for d in inputs.get("demand_levels") or [])
            or "—"}


def verdict_section(view: RunView) -> dict[str, Any]:
    v = view.verdict if isinstance(view.verdict, dict) else None
    if v is None:
        return {"state": "unknown", "title": "No verdict", "reasons": [], "notes": [], "stale": False,
                "plan_id": None,
                "why": view.missing.get(rf.VERDICT, "verdict.json is not valid")}
    verdict = str(v.get("verdict") or "")
    reasons = v.get("reasons") or []
    state = "recommended" if verdict == "recommended" else "not-recommended" if verdict == "not recommended" else "unknown"
    stale = view.plan is not None and v.get("plan_id") not in (None, view.plan.plan_id)
    return {"state": state, "title": {"recommended": "Recommended", "not-recommended": "Not recommended"}.get(
                state, f"Verdict: {verdict or 'none'}"),
            "reasons": [str(r) for r in (reasons if isinstance(reasons, list) else [reasons])],
            "notes": [str(n) for n in (v.get("notes") or []) if isinstance(v.get("notes"), list)],
            "why": "", "stale": stale, "plan_id": v.get("plan_id")}


def reproducibility_section(view: RunView) -> dict[str, Any]:
    inputs = view.inputs or {}
    run = shlex.quote(str(view.run_dir))
    return {"run_id": view.run_id, "run_dir": str(view.run_dir), "flow_run_id": inputs.get("flow_run_id"),
            "plan_id": view.plan.plan_id if view.plan else None, "plan_sha256": view.plan_sha256,
            "inputs": sorted((inputs.get("inputs") or {}).items()),
            "versions": sorted((inputs.get("versions") or {}).items()),
            "history": inputs.get("history"),
            "approve": f"signalplan approve {run} --reviewer NAME --note 'why'",
            "reject": f"signalplan reject {run} --reviewer NAME --note 'why'",
            "reject_expert": f"signalplan reject {run} --reviewer NAME --note 'why' "
                             "--period HH:MM-HH:MM --intersection ID --action PHASE"}


def decisions_log_section(view: RunView) -> list[dict[str, Any]]:
    """Approvals and rejections already recorded for this plan (a re-rendered report shows them)."""
    if view.plan is None or view.inputs is None:
        return []
    try:
        return [r for r in approval.read_log(approval.district_dir(view.run_dir, view.district))
                if r.get("plan_id") == view.plan.plan_id]
    except (OSError, ValueError, IndexError):
        return []


def _safe(name: str, build: Callable[[], dict[str, Any]], **fallback: Any) -> dict[str, Any]:
    """A malformed file costs its own section, never the whole report."""
    try:
        return build()
    except Exception as exc:  # noqa: BLE001 - any reader error is reported in the section instead
        log.exception("report section %s failed", name)
        return {**fallback, "available": False, "why": f"could not be shown: {type(exc).__name__}: {exc}"}


def environment() -> jinja2.Environment:
    """Jinja environment over the packaged templates; autoescape everywhere, undefined names fail."""
    return jinja2.Environment(loader=jinja2.PackageLoader("reports", "templates"), autoescape=True,
                              undefined=jinja2.StrictUndefined, trim_blocks=True, lstrip_blocks=True)


def render_report(run_dir: Path) -> Path:
    """Write run_dir/report.html (and report.json with the plan hash it shows); return the HTML path."""
    run_dir = Path(run_dir)
    view = load_run(run_dir)
    chartset = charts.ChartSet()
    generated = dt.datetime.now(dt.timezone.utc).replace(microsecond=0)
    context = {
        "district": view.district, "target_date": view.target_date, "run_id": view.run_id,
        "generated": generated.isoformat().replace("+00:00", "Z"),
        "plan_name": view.plan.name if view.plan else None,
        "verdict": _safe("verdict", lambda: verdict_section(view), state="unknown", title="No verdict",
                         reasons=[], notes=[], stale=False),
        "policy": _safe("policy", lambda: policy_section(view)),
        "summary": _safe("summary", lambda: summary_section(view)),
        "choice": _safe("choice", lambda: choice_section(view)),
        "demand_fit": _safe("demand_fit", lambda: demand_fit_section(view)),
        "intersections": _safe("intersections", lambda: intersections_section(view, chartset)),
        "forecast": _safe("forecast", lambda: forecast_section(view, chartset)),
        "quality": _safe("quality", lambda: quality_section(view)),
        "reasoning": _safe("reasoning", lambda: reasoning_section(view)),
        "repro": _safe("reproducibility", lambda: reproducibility_section(view)),
        "recorded": decisions_log_section(view),
        "notes": [str(n) for n in (view.plan.notes if view.plan else ())],
        "missing": sorted(v for k, v in view.missing.items() if not k.endswith(":torn")),
        "chart": chartset.html,
    }
    html = environment().get_template("report.html.j2").render(**context)
    out = run_dir / rf.REPORT
    tmp = out.with_suffix(".html.tmp")
    tmp.write_text(html, encoding="utf-8")
    tmp.replace(out)
    rf.write_json(run_dir / REPORT_JSON, {
        "run_id": view.run_id, "district": view.district, "target_date": view.target_date,
        "plan_id": view.plan.plan_id if view.plan else None, "plan_sha256": view.plan_sha256,
        "verdict": (view.verdict or {}).get("verdict") if isinstance(view.verdict, dict) else None,
        "report_sha256": rf.sha256_file(out), "rendered_at": context["generated"],
        "missing": context["missing"]})
    return out
