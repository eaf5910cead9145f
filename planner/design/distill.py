"""The policy-distilled plan: the green time a policy used on the forecast, turned into fixed programs."""

from __future__ import annotations

import datetime as dt

import pandas as pd

from pipeline.daytime import LocalDay
from pipeline.district import District
from pipeline.network import Network
from pipeline.plan import IntersectionPlan, Plan
from planner.design.synthesis import design_flows, synthesize_program
from planner.judge.constraints import violations


def design_hour(forecast: pd.DataFrame, start: str, end: str, day: LocalDay) -> tuple[int, int]:
    """The local period's busiest district-wide hour, [begin, end) in seconds after `day`'s midnight."""
    s, e = day.span_s(start, end)
    t = (forecast["interval_start"] - day.midnight).dt.total_seconds()
    total = forecast.assign(t=t).query("@s <= t < @e").groupby("t")["p50"].sum().sort_index()
    window = max(1, min(len(total), 4))
    if total.empty:
        return s, min(e, s + 3600)
    peak_end = int(total.rolling(window).sum().idxmax()) + int(forecast["interval_s"].iloc[0])
    begin = max(s, peak_end - 3600)
    return begin, min(e, begin + 3600)


def distill_plan(network: Network, district: District, forecast: pd.DataFrame, target_date: dt.date,
                 periods: list[tuple[str, str]], green_by_period: dict[str, dict[str, dict[str, float]]],
                 *, inputs: dict[str, str], policy: dict[str, str], name: str = "policy-distilled") -> Plan:
    """One program per (intersection, period) from design-hour flows and the policy's green per phase."""
    day = district.local_day(target_date)
    inters = []
    for iid in sorted(network.intersections):
        inter = network.intersections[iid]
        programs = []
        for start, end in periods:
            flows = design_flows(forecast, iid, *day.span_s(start, end), day.midnight)
            green = green_by_period.get(f"{start}-{end}", {}).get(iid)
            prog = synthesize_program(inter, start, end, flows, green, district.signal)
            broken = violations(prog, inter, district.signal)
            if broken:  # synthesis is safe by construction; this guards the construction itself
                raise AssertionError("; ".join(broken))
            programs.append(prog)
        inters.append(IntersectionPlan(iid, tuple(programs)))
    return Plan(district=district.name, target_date=target_date.isoformat(), name=name, inputs=inputs,
                policy=policy, intersections=tuple(inters))
