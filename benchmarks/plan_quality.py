"""Plan quality on the bundled district: every candidate against the incumbent, forecast and actual day.

Forecasts the held-out day from the history (LightGBM), builds routes from the forecast's P50 and
from the actual day's counts, plans (candidates, refinement, choice), and simulates incumbent,
Webster, Webster + offsets, Webster on a progression cycle, the policy-distilled plan, the composed
plan (screened per period, refined) and adaptive max-pressure (a reference, not a plan) on both
demands. `--span` keeps a run short.

    .venv/bin/python benchmarks/plan_quality.py --span 06:30-09:30 --budget 16
"""

from __future__ import annotations

import argparse
import datetime as dt
import time
from pathlib import Path

from pipeline.district import load_district
from pipeline.history import history_window, read_counts
from pipeline.network import load_network
from pipeline.sumo.demand import candidate_routes, sample_routes, write_turn_counts

REFERENCE = "max-pressure"


def _rollout(job: tuple) -> dict:
    """One max-pressure rollout as the first simulation of a process (`pipeline.sumo.fresh`): green
    per phase and network metrics."""
    from pipeline.sumo.fresh import first_in_process
    return first_in_process(_rollout_here, job)


def _rollout_here(job: tuple) -> dict:
    net, routes, begin, end, label = job
    from planner.control.rollout import run_rollout
    from planner.policies.max_pressure import MaxPressurePolicy
    res = run_rollout(load_network(Path(net)), Path(routes), begin, end, MaxPressurePolicy(), 1, period=label)
    return {"label": label, "green_s": res.green_s, "mean_delay_s": res.metrics.network.mean_delay_s,
            "queue_max_veh": res.metrics.network.queue_max_veh}


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--span", default="00:00-24:00", help="local HH:MM-HH:MM simulated (default: whole day)")
    ap.add_argument("--budget", type=int, help="refinement SUMO runs (default: the district's setting)")
    ap.add_argument("--work", default="/tmp/signalplan-bench", help="scratch folder")
    ap.add_argument("--reuse", action="store_true", help="reuse the forecast and routes of an earlier run")
    args = ap.parse_args(argv)
    import pandas as pd

    from flows.commands.plan import CLEARANCE_S, plan_network, span_periods
    from planner.design.distill import design_hour
    from planner.search.selection import by_variant, evaluate, parallel_map

    work = Path(args.work)
    work.mkdir(parents=True, exist_ok=True)
    district = load_district()
    network = load_network(district.network_file)
    day = dt.date(2026, 10, 19)
    begin, end = district.local_day(day).span_s(*args.span.split("-"))
    t0 = time.perf_counter()
    from forecasting.model import forecast_day
    history = history_window(district.history_dir, day, district.planning.history_days, network)
    saved = work / "forecast.parquet"
    fc = pd.read_parquet(saved) if args.reuse and saved.is_file() else forecast_day(history, day, district, network)
    fc.to_parquet(saved)
    actual = read_counts(district.actual_dir, network)
    cands = candidate_routes(network, work / "cache")
    routes = {}
    for name, frame, col in (("forecast", fc, "p50"), ("actual", actual, "count")):
        routes[name] = work / f"routes-{name}.rou.xml"
        if not (args.reuse and routes[name].is_file()):
            turns = write_turn_counts(frame, network, day, district.timezone, work / f"turns-{name}.xml", value=col)
            sample_routes(turns, cands, routes[name], seed=1)
    print(f"forecast and demand: {time.perf_counter() - t0:.0f} s")

    t1 = time.perf_counter()
    local = district.local_day(day)
    periods = span_periods(fc, day, district.timezone, begin, end)
    jobs = [(str(network.path), str(routes["forecast"]), *design_hour(fc, s, e, local), f"{s}-{e}")
            for s, e in periods]
    greens = {r["label"]: r["green_s"] for r in parallel_map(_rollout, jobs)}
    outcome = plan_network(network, district, fc, day, routes["forecast"], work / "plan",
                           green_by_period=greens, budget_runs=args.budget, span_s=(begin, end))
    stage_s = time.perf_counter() - t1
    plans = {k: v for k, v in outcome.plans.items() if not k.startswith("flow-ratio")}
    window = (begin, min(end, local.length_s) + CLEARANCE_S)
    act_rows, _ = evaluate({"incumbent": district.incumbent_file, **plans}, network,
                           {"actual": routes["actual"]}, [1], *window, work / "eval-actual",
                           timezone=district.timezone)
    mp = parallel_map(_rollout, [(str(network.path), str(routes[d]), *window, d) for d in ("forecast", "actual")])

    table = {d: {v: rows[0] for v, rows in by_variant(rows_, d).items()}
             for d, rows_ in (("p50", outcome.network_rows), ("actual", act_rows))}
    for r in mp:
        table["p50" if r["label"] == "forecast" else "actual"][REFERENCE] = r
    order = ["incumbent", "webster", "webster+offsets", "webster+progression", "webster+actuated", "policy-distilled",
             "policy-distilled+offsets", "candidate", REFERENCE]
    print(f"\nspan {args.span}; chosen plan: {outcome.chosen} ({outcome.verdict['verdict']} on forecast P50)")
    print(f"{'variant':26s} {'fc delay':>9s} {'fc maxQ':>8s} {'act delay':>10s} {'act maxQ':>9s} "
          f"{'vs incumbent':>13s} {'vs web+off':>11s}")
    for v in order:
        f, a = table["p50"].get(v), table["actual"].get(v)
        if f is None and a is None:
            continue
        inc, wo = table["actual"]["incumbent"], table["actual"].get("webster+offsets")
        def ratio(ref, a=a):
            return f"{a['mean_delay_s'] / ref['mean_delay_s']:.3f}" if a and ref else "-"
        print(f"{v:26s} {f['mean_delay_s'] if f else float('nan'):9.1f} {f['queue_max_veh'] if f else 0:8.0f} "
              f"{a['mean_delay_s'] if a else float('nan'):10.1f} {a['queue_max_veh'] if a else 0:9.0f} "
              f"{ratio(inc):>13s} {ratio(wo):>11s}")
    chosen = table["actual"].get(outcome.chosen)
    if chosen:
        inc, wo = table["actual"]["incumbent"], table["actual"]["webster+offsets"]
        print(f"\nchosen on the actual day: {1 - chosen['mean_delay_s'] / inc['mean_delay_s']:+.1%} delay below "
              f"incumbent, {1 - chosen['mean_delay_s'] / wo['mean_delay_s']:+.1%} below webster+offsets; "
              f"max queue {chosen['queue_max_veh']:.0f} vs incumbent {inc['queue_max_veh']:.0f}")
    print(f"planning + validation stage: {stage_s:.0f} s (rollouts, candidates, refinement, P50 validation)")
    for line in outcome.verdict["reasons"] + outcome.verdict["notes"]:
        print(f"  {line}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
