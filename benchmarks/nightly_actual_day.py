"""Score a nightly run's plans on the day that actually happened (the district's held-out counts).

    python benchmarks/nightly_actual_day.py RUN_DIR [--district DIR] [--seed N] [--all] [--adaptive]

The plan was chosen on the forecast; here the incumbent, the chosen plan and Webster + offsets are
simulated over the whole actual day (routes from the held-out counts through routeSampler), and
the script prints mean delay, max queue and their ratios to the incumbent and to Webster + offsets.
`--all` adds every candidate the run kept (Webster, the policy-distilled plan, ...); `--adaptive`
adds adaptive max-pressure control as a reference (a controller, not a plan).
"""

from __future__ import annotations

import argparse
import datetime as dt
import json
import sys
import time
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

from pipeline import runfolder as rf
from pipeline.district import load_district
from pipeline.history import read_counts
from pipeline.network import load_network
from pipeline.plan import Plan
from pipeline.sumo.demand import candidate_routes, sample_routes, write_turn_counts
from pipeline.sumo.programs import on_day, plan_to_additional
from planner.search.selection import SimJob, simulate_job


def _adaptive(net: str, routes: str, seed: int, end_s: int) -> dict:
    """The whole day under adaptive max-pressure control, in the network metrics' shape."""
    from dataclasses import asdict

    from planner.control.rollout import run_rollout
    from planner.policies.max_pressure import MaxPressurePolicy
    res = run_rollout(load_network(Path(net)), Path(routes), 0, end_s, MaxPressurePolicy(), seed, period="day")
    return {"variant": "max-pressure (adaptive)", **asdict(res.metrics.network)}


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("run", type=Path)
    ap.add_argument("--district", default=None)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--all", action="store_true", help="also every candidate plan of the run")
    ap.add_argument("--adaptive", action="store_true", help="also adaptive max-pressure, as a reference")
    args = ap.parse_args()
    district = load_district(args.district)
    if district.actual_dir is None or not district.actual_dir.is_dir():
        print(f"{district.name}: no held-out actual day ([district] actual); nothing to score")
        return 0
    network = load_network(district.network_file)
    inputs = rf.read_json(args.run / rf.INPUTS)
    day = dt.date.fromisoformat(inputs["target_date"])
    actual = read_counts(district.actual_dir, network, start=day, end=day)
    if actual.empty:
        print(f"{district.actual_dir}: no counts for {day}; nothing to score")
        return 0
    work = args.run / "actual-day"
    work.mkdir(exist_ok=True)
    t0 = time.perf_counter()
    turns = write_turn_counts(actual, network, day, district.timezone, work / "turns.xml")
    routes = sample_routes(turns, candidate_routes(network, args.run.parents[2] / ".cache"),
                           work / "routes.rou.xml", args.seed)
    demand_s = time.perf_counter() - t0
    local = district.local_day(day)   # 23 or 25 hours on a clock-change day; the street switches at local times
    incumbent = district.incumbent_additional
    incumbent = on_day(incumbent, local, work / "incumbent-on-day.add.xml") if incumbent else district.incumbent_file
    variants = {"incumbent": incumbent, "candidate": args.run / rf.PLAN_SUMO}
    webster = args.run / "candidates" / "webster+offsets.json"
    if webster.is_file():
        variants["webster+offsets"] = plan_to_additional(Plan.read(webster), network,
                                                         work / "webster+offsets.add.xml", timezone=district.timezone)
    if args.all:
        for path in sorted((args.run / "candidates").glob("*.json")):
            if path.stem not in variants and path.name != "screening.json":
                variants[path.stem] = plan_to_additional(Plan.read(path), network, work / f"{path.stem}.add.xml",
                                                     timezone=district.timezone)
    jobs = [SimJob(str(network.path), str(routes), (str(add),), 0, local.length_s, args.seed, {"variant": v})
            for v, add in variants.items()]
    t0 = time.perf_counter()
    with ProcessPoolExecutor(max_workers=2) as pool:
        adaptive = (pool.submit(_adaptive, str(network.path), str(routes), args.seed, local.length_s)
                    if args.adaptive else None)
        rows = {n["variant"]: n for n, _ in pool.map(simulate_job, jobs)}
        if adaptive is not None:
            rows["max-pressure (adaptive)"] = adaptive.result()
    sim_s = time.perf_counter() - t0
    base, web = rows["incumbent"], rows.get("webster+offsets")
    print(f"actual day {day}: {int(actual['count'].sum()):,} movement-vehicles counted, "
          f"{base['vehicles_loaded']:,} vehicles simulated (seed {args.seed}); "
          f"demand {demand_s:.0f} s, simulation {sim_s:.0f} s")
    print(f"{'variant':26} {'delay s':>8} {'max queue':>9} {'unfinished':>10} {'teleports':>9} "
          f"{'delay/incumbent':>15} {'delay/web+off':>13}")
    for v, r in rows.items():
        vs_web = f"{r['mean_delay_s'] / web['mean_delay_s']:.3f}" if web else "-"
        print(f"{v:26} {r['mean_delay_s']:8.1f} {r['queue_max_veh']:9.0f} {r['unfinished']:10d} "
              f"{r['teleports']:9d} {r['mean_delay_s'] / base['mean_delay_s']:15.3f} {vs_web:>13}")
    (work / "scores.json").write_text(json.dumps(rows, indent=2))
    return 0


if __name__ == "__main__":
    sys.exit(main())
