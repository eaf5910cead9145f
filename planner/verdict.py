"""The verdict on a candidate plan: recommended only when it is safe and measurably better."""

from __future__ import annotations

from pathlib import Path
from statistics import mean

from pipeline.district import District
from pipeline.network import Network
from pipeline.plan import Plan
from planner.constraints import violations
from planner.monitor import check_file
from planner.selection import stranded


def _mean_metric(rows: list[dict], variant: str, demand: str, metric: str) -> float | None:
    vals = [r[metric] for r in rows if r["variant"] == variant and r["demand"] == demand]
    return mean(vals) if vals else None


def judge(plan: Plan, network: Network, district: District, network_rows: list[dict],
          approach_rows: list[dict], candidate: str = "candidate", baseline: str = "incumbent",
          programs: Path | None = None) -> dict:
    """Recommended when the plan beats the incumbent's delay by the margin at P50, does not lose
    at P90, adds no approach at LOS F, breaks no constraint and its SUMO programs (`programs`)
    pass the conflict monitor; otherwise the reasons why not."""
    reasons, notes = [], []
    faults = check_file(programs, network.path, district.signal) if programs is not None else []
    reasons += [f"conflict monitor: {f}" for f in faults]
    margin = district.planning.delay_margin
    for ip in plan.intersections:
        for prog in ip.periods:
            reasons += violations(prog, network.intersections[ip.intersection_id], district.signal)
    cand, base = (_mean_metric(network_rows, v, "p50", "mean_delay_s") for v in (candidate, baseline))
    if cand is None or base is None:
        reasons.append("no P50 validation of both the plan and the incumbent")
    else:
        change = (cand - base) / base if base else 0.0
        notes.append(f"P50 mean delay {cand:.1f} s vs incumbent {base:.1f} s ({change:+.1%})")
        if cand > base * (1 - margin):
            reasons.append(f"P50 mean delay {cand:.1f} s does not beat the incumbent's {base:.1f} s "
                           f"by the required {margin:.0%}")
    c90, b90 = (_mean_metric(network_rows, v, "p90", "mean_delay_s") for v in (candidate, baseline))
    if c90 is not None and b90 is not None:
        notes.append(f"P90 mean delay {c90:.1f} s vs incumbent {b90:.1f} s ({(c90 - b90) / b90:+.1%})")
        if c90 > b90:
            reasons.append(f"P90 mean delay {c90:.1f} s is worse than the incumbent's {b90:.1f} s")
    for demand in sorted({r["demand"] for r in approach_rows}):
        base_f = {(r["intersection_id"], r["approach"]) for r in approach_rows
                  if r["variant"] == baseline and r["demand"] == demand and r["los"] == "F"}
        new_f = sorted({(r["intersection_id"], r["approach"]) for r in approach_rows
                        if r["variant"] == candidate and r["demand"] == demand and r["los"] == "F"} - base_f)
        if new_f:
            reasons.append(f"{demand.upper()}: level of service F at " +
                           ", ".join(f"{i} {a}" for i, a in new_f) + " (not F under the incumbent)")
    notes += stranded(network_rows, (candidate, baseline))
    return {"plan_id": plan.plan_id, "verdict": "not recommended" if reasons else "recommended",
            "reasons": reasons, "notes": notes, "monitor": faults if programs is not None else None}
