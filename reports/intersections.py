"""Per intersection: the day's signal programs beside the incumbent's, and delay per approach.

A network mean can hide one intersection made worse. Here an engineer reads, for each
intersection, the programs period by period (cycle, offset, each phase's green, yellow and
all-red) as a timeline and as tables, and the control delay, level of service and worst queue of
every approach under each variant, so no approach pays unseen for the network's gain.
"""

from __future__ import annotations

from collections import defaultdict
from typing import Any

from pipeline import runfolder as rf
from pipeline.los import level_of_service
from pipeline.plan import IntersectionPlan
from reports import charts
from reports.format import VARIANT_LABEL, change, demand_order, number, seed_mean, variant_order
from reports.runview import RunView


def intersections_section(view: RunView, chartset: charts.ChartSet) -> dict[str, Any]:
    """Per intersection: the plan per period, the day's programs against the incumbent, approach delays."""
    if view.plan is None:
        return {"available": False, "why": view.missing.get(rf.PLAN, "no plan")}
    approach_rows_available = bool((view.validation or {}).get("approaches"))
    items: list[dict[str, Any]] = []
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
                                  variant_order((view.validation or {}).get("approaches") or [])]})
    return {"available": True, "items": items,
            "approach_why": None if approach_rows_available else
            view.missing.get(rf.VALIDATION, "validation.json has no per-approach rows")}


def _period_rows(ip: IntersectionPlan) -> list[dict[str, Any]]:
    return [{"period": f"{p.start}–{p.end}", "cycle": p.cycle_s, "offset": p.offset_s,
             "detectors": (f"detectors on every approach lane {p.detectors_ahead_s:g} s of travel ahead of "
                           "the stop line" + ("; each green rests, staying on while no other phase is called"
                                              if p.rests else "")
                           if p.detectors_ahead_s is not None else None),
             "phases": [{"name": ph.name, "green": ph.green_s, "yellow": ph.yellow_s, "all_red": ph.all_red_s,
                         "range": (f"actuated {ph.min_green_s}–{ph.max_green_s} s"
                                   + (", skipped when fewer vehicles wait for it" if ph.skippable else "")
                                   if ph.actuated else None),
                         "colour": charts.PHASE_COLOURS.get(ph.name, charts.OTHER_COLOUR),
                         "share": round(100 * ph.duration_s / p.cycle_s, 2)} for ph in p.phases]}
            for p in ip.periods]


def _approach_table(view: RunView, iid: str) -> list[dict[str, Any]]:
    rows = [r for r in (view.validation or {}).get("approaches") or [] if r.get("intersection_id") == iid]
    groups: dict[tuple[Any, Any, Any], list[dict[str, Any]]] = defaultdict(list)
    for r in rows:
        groups[(r.get("demand"), r.get("approach"), r.get("variant"))].append(r)
    out = []
    for demand in demand_order(rows, view):
        for app in sorted({r.get("approach") for r in rows if r.get("demand") == demand}, key=str):
            line: dict[str, Any] = {"demand": str(demand).upper(), "approach": app, "variants": []}
            base = seed_mean([r.get("control_delay_s") for r in groups.get((demand, app, "incumbent"), [])])
            for v in variant_order(rows):
                delay = seed_mean([r.get("control_delay_s") for r in groups.get((demand, app, v), [])])
                qmax = seed_mean([r.get("queue_max_veh") for r in groups.get((demand, app, v), [])])
                line["variants"].append({
                    "delay": number(delay, "s"), "los": level_of_service(delay) if delay is not None else "—",
                    "queue_max": number(qmax, "veh"),
                    "change": change(base, delay, -1) if v != "incumbent" else None})
            out.append(line)
    return out
