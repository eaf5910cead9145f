"""The plan against the incumbent over the whole network, and the headline figures.

Per demand level, the mean over seeds of delay, travel time, waiting, queues, stops and
throughput for the incumbent, this plan and the other variants validated beside it. This is the
comparison approval rests on; the headline at the top of the report repeats its key figures for
the first demand level. Unfinished and teleported vehicles are always listed, even when not
reported, because a lower delay means little if vehicles were left unserved.

Below each table, seed by seed: the incumbent's and the plan's figure on each seed (same seed,
same routes), their difference, and the mean difference with its 95 % interval (Student t over
the seeds, `pipeline.paired`), which is what the verdict reads.
"""

from __future__ import annotations

from typing import Any

from pipeline import runfolder as rf
from pipeline.paired import paired
from reports.format import DEMAND_LABEL, VARIANT_LABEL, change, demand_order, number, seed_mean, variant_order
from reports.runview import RunView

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
COUNT_METRICS = {"throughput_veh", "vehicles_loaded", "vehicles_arrived", "unfinished", "teleports"}
HEADLINE = ("mean_delay_s", "mean_travel_time_s", "queue_max_veh", "throughput_veh", "unfinished", "teleports")


def summary_section(view: RunView) -> dict[str, Any]:
    """Network metrics per demand level: incumbent, the plan and any other variant, mean over seeds."""
    rows = (view.validation or {}).get("network") or []
    if not rows:
        return {"available": False, "why": view.missing.get(rf.VALIDATION, "validation.json has no network rows")}
    variants = variant_order(rows)
    tables: list[dict[str, Any]] = []
    headline: list[dict[str, Any]] = []
    for demand in demand_order(rows, view):
        sub = [r for r in rows if r.get("demand") == demand]
        seeds = sorted({r.get("seed") for r in sub}, key=str)
        means = {v: {m[0]: seed_mean([r.get(m[0]) for r in sub if r.get("variant") == v]) for m in NETWORK_METRICS}
                 for v in variants}
        lines = []
        for key, label, unit, better in NETWORK_METRICS:
            if key not in ALWAYS_SHOWN and all(means[v][key] is None for v in variants):
                continue
            base = means.get("incumbent", {}).get(key)
            cells = []
            for v in variants:
                val = means[v][key]
                shown = val is not None or key not in ALWAYS_SHOWN
                cells.append({"value": number(val, unit, key in COUNT_METRICS) if shown else "not reported",
                              "change": change(base, val, better) if v != "incumbent" else None})
            lines.append({"label": label, "unit": unit, "cells": cells, "always": key in ALWAYS_SHOWN})
        tables.append({"demand": demand, "demand_label": DEMAND_LABEL.get(demand, demand), "seeds": seeds,
                       "lines": lines, "by_seed": _by_seed(sub, demand) if {"incumbent", "candidate"} <= set(variants)
                       else None})
        if len(tables) == 1:
            headline = _headline(means)
    return {"available": True, "variants": [{"key": v, "label": VARIANT_LABEL.get(v, v)} for v in variants],
            "tables": tables, "has_incumbent": "incumbent" in variants,
            "headline": headline if tables else [],
            "headline_demand": tables[0]["demand_label"] if tables else ""}


def _headline(means: dict[str, dict[str, float | None]]) -> list[dict[str, Any]]:
    """The figures an engineer looks at first: the plan against the incumbent."""
    if "candidate" not in means:
        return []
    out = []
    for key, label, unit, better in NETWORK_METRICS:
        if key not in HEADLINE:
            continue
        new, base = means["candidate"].get(key), means.get("incumbent", {}).get(key)
        value = number(new, unit, key in COUNT_METRICS) + (f" {unit}" if unit and new is not None else "")
        out.append({"label": label, "value": value,
                    "change": change(base, new, better) if "incumbent" in means else None})
    return out


def _by_seed(rows: list[dict[str, Any]], demand: str) -> dict[str, Any] | None:
    """Each KPI seed by seed (incumbent, plan, difference) and the paired difference's 95 % interval."""
    lines = []
    seeds: list[Any] = []
    for key, label, unit, better in NETWORK_METRICS:
        if not better:
            continue
        p = paired(rows, key, demand)
        if not p.pairs:
            continue
        seeds = seeds or [pr.seed for pr in p.pairs]
        count = key in COUNT_METRICS
        cells = [{"seed": pr.seed, "incumbent": number(pr.incumbent, unit, count),
                  "candidate": number(pr.candidate, unit, count), "diff": _signed(pr.diff, unit, count),
                  "cls": _cls(pr.diff, better)} for pr in p.pairs]
        ci = p.ci95
        lines.append({"label": label, "unit": unit, "cells": cells,
                      "mean_diff": _signed(p.mean_diff, unit, count), "cls": _cls(p.mean_diff, better),
                      "ci": f"[{_signed(ci[0], unit, count)}, {_signed(ci[1], unit, count)}]" if ci else "—"})
    if not lines:
        return None
    return {"seeds": seeds, "lines": lines, "one_seed": len(seeds) == 1}


def _signed(value: float | None, unit: str, count: bool) -> str:
    if value is None:
        return "—"
    text = number(abs(value), unit, count)
    return ("+" if value > 0 else "−" if value < 0 else "±") + text


def _cls(diff: float | None, better: int) -> str:
    """better/worse for the plan: the difference's sign against the direction that is better."""
    if diff is None or diff == 0 or not better:
        return ""
    return "better" if diff * better > 0 else "worse"
