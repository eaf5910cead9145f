"""`signalplan plan`: plan any SUMO network's four-leg signals for the span of the given demand.

Demand is a route file or a Counts parquet file; the incumbent is the network's own programs.
Plans are chosen as the nightly chooses them (`planner.choose`: candidates screened per period
on its design hour, the best composed and refined in SUMO), every candidate and the composed
plan are validated over the whole span, and the best measured is written as JSON and as a SUMO
additional file. Junctions the planner cannot handle keep their programs and are reported.
"""

from __future__ import annotations

import argparse
import datetime as dt
import json
import time
import tomllib
import xml.etree.ElementTree as ET
from collections import defaultdict
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING

import pandas as pd

from pipeline.errors import UserError

if TYPE_CHECKING:
    from planner.choose import Choice

INTERVAL_S = 900
CLEARANCE_S = 900         # simulate past the demand so late trips are measured, not cut off


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("plan", help="plan an arbitrary SUMO network from routes or counts",
                       description="Plan fixed time-of-day programs for the four-leg signals of a SUMO "
                                   "network over the span of the given demand, validate against the "
                                   "network's own programs, and write plan JSON and a SUMO additional.")
    p.add_argument("--net", required=True, metavar="NET.net.xml", help="SUMO network")
    demand = p.add_mutually_exclusive_group(required=True)
    demand.add_argument("--routes", metavar="R.rou.xml", help="SUMO routes (vehicles or flows)")
    demand.add_argument("--counts", metavar="FILE", help="Counts parquet (a file or a dataset folder)")
    p.add_argument("--config", metavar="district.toml", help="[signal] and [planning] settings to use")
    p.add_argument("--out", metavar="DIR", default="plan-out", help="output folder (default: ./plan-out)")
    p.add_argument("--budget", type=int, metavar="RUNS", help="SUMO runs for refinement "
                                                              "(default: [planning] refine_budget_runs)")
    p.add_argument("--json", action="store_true", help="print a one-line JSON summary")
    p.set_defaults(func=run)


@dataclass
class Outcome:
    """What a planning run produced: the plans, their validation and the choice."""

    plans: dict
    network_rows: list[dict]
    approach_rows: list[dict]
    chosen: str
    reasons: list[str]
    verdict: dict
    seconds: float
    choice: Choice | None = None   # the per-period screening behind the plan


def run(args: argparse.Namespace) -> int:
    from pipeline.network import load_network
    t0 = time.perf_counter()
    network = load_network(Path(args.net))
    if not network.intersections:
        raise UserError(f"{args.net}: no signal the planner can handle: " +
                        "; ".join(f"{k}: {v}" for k, v in network.skipped.items()))
    district = _district(network, Path(args.config) if args.config else None, Path(args.out))
    from planner.constraints import check_settings
    check_settings(district.signal)
    for inter in network.intersections.values():
        check_settings(district.signal, inter)
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    if args.routes:
        routes = Path(args.routes)
        if not routes.is_file():
            raise UserError(f"--routes {routes}: file not found")
        day = dt.date(2000, 1, 1)
        demand = counts_from_routes(routes, network, day, district.timezone)
    else:
        demand, day, routes = _routes_from_counts(Path(args.counts), network, district, out)
    if demand.empty:
        raise UserError("the demand crosses none of the network's signals")
    outcome = plan_network(network, district, demand, day, routes, out, budget_runs=args.budget)
    findings = [f"{tls}: kept its current program ({why})" for tls, why in sorted(network.skipped.items())]
    plan = outcome.plans[outcome.chosen]
    from pipeline.sumo.programs import plan_to_additional
    plan.write(out / "plan.json")
    plan_to_additional(plan, network, out / "plan.add.xml")
    summary = {"chosen": outcome.chosen, "plan_id": plan.plan_id, "verdict": outcome.verdict["verdict"],
               "reasons": outcome.verdict["reasons"], "notes": outcome.verdict["notes"],
               "selection": outcome.reasons, "findings": findings,
               "plan": str(out / "plan.json"), "sumo": str(out / "plan.add.xml"),
               "wall_s": round(time.perf_counter() - t0, 1)}
    (out / "validation.json").write_text(json.dumps({"network": outcome.network_rows,
                                                     "approaches": outcome.approach_rows}, indent=1))
    (out / "summary.json").write_text(json.dumps(summary, indent=2))
    c = outcome.choice
    (out / "screening.json").write_text(json.dumps({"per_period": c.per_period, "reasons": c.reasons,
                                                    "network": c.screening, "refinements": c.refinements},
                                                   indent=1, default=str))
    if args.json:
        print(json.dumps(summary))
    else:
        for line in [*findings, *outcome.reasons]:
            print(line)
        print(f"verdict: {summary['verdict']}")
        for r in summary["reasons"]:
            print(f"  - {r}")
        print(f"plan: {summary['plan']}\nsumo: {summary['sumo']}")
    return 0


def plan_network(network, district, demand: pd.DataFrame, day: dt.date, routes: Path, work: Path, *,
                 green_by_period: dict | None = None, budget_runs: int | None = None, map_fn=None,
                 span_s: tuple[int, int] | None = None) -> Outcome:
    """The nightly's choice (per-period screening, composition, refinement), then every candidate
    and the composed plan validated over the whole span against the incumbent."""
    from dataclasses import replace

    from planner.choose import CHOSEN, choose_plan
    from planner.selection import by_variant, evaluate, select_plan
    from planner.verdict import judge
    t0 = time.perf_counter()
    work.mkdir(parents=True, exist_ok=True)
    begin, end = span_s or demand_span(demand, day, district.timezone)
    periods = span_periods(demand, day, district.timezone, begin, end)
    if budget_runs is not None:
        district = replace(district, planning=replace(district.planning, refine_budget_runs=budget_runs))
    policy = {"policy": district.planning.policy if green_by_period else "none"}
    choice = choose_plan(network, district, demand, day, periods, routes, green_by_period or {},
                         inputs={}, policy=policy, work_dir=work, map_fn=map_fn)
    plans = {**choice.candidates, CHOSEN: choice.plan}
    window = (begin, min(end + CLEARANCE_S, 86400 + CLEARANCE_S))
    net_rows, app_rows = evaluate({"incumbent": district.incumbent_additional, **plans}, network,
                                  {"p50": routes}, list(district.planning.seeds), *window, work / "eval", map_fn)
    chosen, reasons = select_plan(by_variant(net_rows))
    verdict = judge(plans[chosen], network, district, net_rows, app_rows, candidate=chosen)
    return Outcome(plans, net_rows, app_rows, chosen, reasons, verdict, time.perf_counter() - t0, choice)


def demand_span(demand: pd.DataFrame, day: dt.date, timezone: str) -> tuple[int, int]:
    """Seconds after midnight of the first and past the last demand interval."""
    t = (demand["interval_start"] - _midnight(day, timezone)).dt.total_seconds()
    return int(t.min()), int(t.max()) + INTERVAL_S


def span_periods(demand: pd.DataFrame, day: dt.date, timezone: str, begin_s: int, end_s: int
                 ) -> list[tuple[str, str]]:
    """Periods segmented over the span's intervals, the first and last stretched to the whole day."""
    from planner.periods import segment, volume_matrix
    t = (demand["interval_start"] - _midnight(day, timezone)).dt.total_seconds()
    part = demand[(t >= begin_s) & (t < end_s)]
    cuts = [begin_s + a * INTERVAL_S for a, _ in segment(volume_matrix(part))][1:]
    edges = [0, *cuts, 86400]
    hhmm = [f"{s // 3600:02d}:{s % 3600 // 60:02d}" for s in edges]
    return list(zip(hhmm[:-1], hhmm[1:]))


def counts_from_routes(routes: Path, network, day: dt.date, timezone: str) -> pd.DataFrame:
    """Movement counts per 15 minutes implied by a route file (by departure time): a P50 stand-in."""
    key = {(r["from_edge"], r["to_edge"]): (r["intersection_id"], r["approach"], r["movement"])
           for r in network.movement_table}
    named: dict[str, str] = {}
    counts: dict[tuple, float] = defaultdict(float)
    try:
        for _, el in ET.iterparse(routes):
            if el.tag == "route" and el.get("id") and el.get("edges"):
                named[el.get("id")] = el.get("edges")
            if el.tag not in ("vehicle", "flow"):
                continue
            inner = el.find("route")
            edges = (inner.get("edges") if inner is not None else named.get(el.get("route", ""), "")).split()
            if el.tag == "vehicle":
                departs = [float(el.get("depart", 0))]
            else:
                b, e, n = float(el.get("begin", 0)), float(el.get("end", 3600)), int(float(el.get("number", 0)))
                departs = [b + k * (e - b) / n for k in range(n)]
            for a, b2 in zip(edges, edges[1:]):
                if (a, b2) in key:
                    for dep in departs:
                        counts[(*key[(a, b2)], int(dep // INTERVAL_S))] += 1
            el.clear()
    except ET.ParseError as exc:
        raise UserError(f"{routes}: not a readable SUMO route file ({exc})") from exc
    mid = _midnight(day, timezone)
    rows = [{"intersection_id": i, "approach": a, "movement": m, "interval_s": INTERVAL_S,
             "interval_start": mid + pd.Timedelta(seconds=k * INTERVAL_S), "count": c, "p50": c}
            for (i, a, m, k), c in counts.items() if 0 <= k < 96]
    return _dense(pd.DataFrame(rows), network)


def _dense(df: pd.DataFrame, network) -> pd.DataFrame:
    """Every movement in every interval of the span (zeros where nothing was counted)."""
    if df.empty:
        return df
    idx = pd.MultiIndex.from_product(
        [sorted({(r["intersection_id"], r["approach"], r["movement"]) for r in network.movement_table}),
         sorted(df["interval_start"].unique())], names=["key", "interval_start"])
    df = df.assign(key=list(zip(df.intersection_id, df.approach, df.movement)))
    full = df.groupby(["key", "interval_start"])[["count", "p50"]].sum().reindex(idx, fill_value=0).reset_index()
    full[["intersection_id", "approach", "movement"]] = pd.DataFrame(full["key"].tolist(), index=full.index)
    full["interval_s"] = INTERVAL_S
    return full.drop(columns="key")


def _routes_from_counts(path: Path, network, district, out: Path) -> tuple[pd.DataFrame, dt.date, Path]:
    from pipeline.sumo.demand import candidate_routes, sample_routes, write_turn_counts
    if not path.exists():
        raise UserError(f"--counts {path}: not found")
    try:
        counts = pd.read_parquet(path)
    except Exception as exc:
        raise UserError(f"--counts {path}: not a readable Counts parquet ({exc})") from exc
    missing = {"intersection_id", "approach", "movement", "interval_start", "count"} - set(counts.columns)
    if missing:
        raise UserError(f"--counts {path}: missing column(s) {sorted(missing)}")
    local = counts["interval_start"].dt.tz_convert(district.timezone)
    day = local.dt.date.min()
    counts = counts[local.dt.date == day].assign(p50=lambda d: d["count"].astype(float))
    if "interval_s" not in counts:
        counts["interval_s"] = INTERVAL_S
    turns = write_turn_counts(counts, network, day, district.timezone, out / "turns.xml")
    routes = sample_routes(turns, candidate_routes(network, out / ".cache"), out / "routes.rou.xml", seed=1)
    return counts, day, routes


def _district(network, config: Path | None, out: Path):
    """Settings for a network without a district folder: defaults, or [signal]/[planning] of a TOML."""
    from pipeline.district import District, PlanningSettings, SignalSettings, _section
    signal, planning, timezone = SignalSettings(), PlanningSettings(), "UTC"
    if config is not None:
        try:
            raw = tomllib.loads(config.read_text())
        except (OSError, tomllib.TOMLDecodeError) as exc:
            raise UserError(f"--config {config}: not a readable TOML file ({exc})") from exc
        signal = _section(raw, "signal", SignalSettings, config)
        planning = _section(raw, "planning", PlanningSettings, config)
        timezone = raw.get("district", {}).get("timezone", timezone)
    return District(name=network.path.name.split(".")[0], root=out, timezone=timezone, country="",
                    network_file=network.path, incumbent_file=network.path, history_dir=out,
                    actual_dir=None, signal=signal, planning=planning)


def _midnight(day: dt.date, timezone: str) -> pd.Timestamp:
    return pd.Timestamp(dt.datetime.combine(day, dt.time(0)), tz=timezone)
