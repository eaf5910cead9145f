"""Scale-out benchmark: region simulations of 10, 50 and 200 signals on 1 and 2 Dask workers.

    python benchmarks/scale.py [--sizes 10 50 200] [--span-min 15] [--max-signals 25] [--work DIR]

For each synthetic grid district (tools/build_large_district.py, one day of counts) it times the
simulation stage (per region: routeSampler demand from the region's counts, then a libsumo run of
the incumbent programs over a short span of the morning):

- plain:     the same plain functions called one after another, no Prefect;
- flow/1:    the Prefect flow on a one-thread task runner (plain vs flow/1 is Prefect's overhead);
- dask/1, dask/2: the flow on a running local Dask cluster of 1 and 2 single-threaded worker
  processes, reached by address as a production cluster is (cluster start printed apart).

It prints wall seconds, cost per signal (worker-seconds per signal), the 1 -> 2 worker scaling
efficiency, and the cost at each size relative to the smallest (goal: at most 1.2x). Region
networks and route candidates are built once per network before timing, as the nightly reuses them.
"""

from __future__ import annotations

import argparse
import datetime as dt
import json
import os
import sys
import time
from pathlib import Path
from typing import Any

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO / "tools"))


def _build(size: int, work: Path) -> Path:
    from build_large_district import build_large_district
    out = work / f"grid-{size}"
    if not (out / "district.toml").is_file():
        build_large_district(size, out, seed=7, days=1)
    return out


def _warm(district_dir: Path, max_signals: int, cache: Path) -> float:
    """Region networks and route candidates, once per network (the nightly keeps them cached)."""
    from flows.regional import regions_of
    from pipeline.district import load_district
    from pipeline.network import load_network
    from pipeline.regions import region_network
    from pipeline.sumo.demand import candidate_routes
    t0 = time.perf_counter()
    network = load_network(load_district(district_dir).network_file)
    for r in regions_of(str(district_dir), max_signals):
        candidate_routes(region_network(network, r, cache), cache)
    return time.perf_counter() - t0


def bench_size(district_dir: Path, day: dt.date, begin: str, end: str, max_signals: int, out: Path,
               clusters: dict) -> dict:
    from prefect.task_runners import ThreadPoolTaskRunner

    from flows.regional import region_run, regional_simulation, regions_of
    from flows.runners import make_task_runner
    from pipeline.district import load_district
    regions = regions_of(str(district_dir), max_signals)
    signals = sum(len(r.intersection_ids) for r in regions)
    cache = out / ".regions"
    warm_s = _warm(district_dir, max_signals, cache)
    b, e = load_district(district_dir).local_day(day).span_s(begin, end)   # as the regional flow cuts it
    row = {"signals": signals, "regions": len(regions), "warm_s": round(warm_s, 1)}

    t0 = time.perf_counter()
    for r in regions:
        region_run(str(district_dir), r, day, b, e, 1, str(out / "plain"), str(cache))
    row["plain_s"] = time.perf_counter() - t0

    args: dict[str, Any] = dict(district_dir=str(district_dir), day=day.isoformat(), begin=begin, end=end,
                                max_signals=max_signals, out=str(out))
    runs = {"flow1": ThreadPoolTaskRunner(max_workers=1),
            "dask1": make_task_runner("dask", dask_address=clusters[1].scheduler_address),
            "dask2": make_task_runner("dask", dask_address=clusters[2].scheduler_address)}
    for name, runner in runs.items():
        t0 = time.perf_counter()
        res = regional_simulation.with_options(task_runner=runner)(**args)
        row[f"{name}_s"] = time.perf_counter() - t0
        row[f"{name}_pids"] = len(res["pids"])
        row["vehicles"] = res["network"]["vehicles_loaded"]
    row["prefect_overhead_s"] = row["flow1_s"] - row["plain_s"]
    row["cost1_s_per_signal"] = row["dask1_s"] / signals
    row["cost2_s_per_signal"] = 2 * row["dask2_s"] / signals
    row["efficiency_1_to_2"] = row["dask1_s"] / (2 * row["dask2_s"])
    return row


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--sizes", type=int, nargs="+", default=[10, 50, 200])
    ap.add_argument("--span-min", type=int, default=15, help="simulated minutes from 07:00 (default 15)")
    ap.add_argument("--max-signals", type=int, default=25, help="largest region (default 25)")
    ap.add_argument("--work", type=Path, default=REPO / "runs" / "bench-scale")
    ap.add_argument("--json", type=Path, help="also write the rows as JSON here")
    args = ap.parse_args()

    from flows.runtime import quiet_prefect
    quiet_prefect()
    os.environ.setdefault("DASK_LOGGING__DISTRIBUTED", "error")
    from build_large_district import START
    begin = "07:00"
    end = f"{7 + args.span_min // 60:02d}:{args.span_min % 60:02d}"
    args.work.mkdir(parents=True, exist_ok=True)
    # Long-lived clusters, as with --dask-address: their start-up is paid once, not per size.
    from distributed import LocalCluster
    clusters, start_s = {}, {}
    for n in (1, 2):
        t0 = time.perf_counter()
        clusters[n] = LocalCluster(n_workers=n, threads_per_worker=1, processes=True, host="127.0.0.1",
                                   dashboard_address=None)
        start_s[n] = time.perf_counter() - t0
    # The first flow run of a process starts Prefect's ephemeral server: warm it before timing.
    t0 = time.perf_counter()
    _warm_prefect()
    print(f"one-off: ephemeral Prefect server {time.perf_counter() - t0:.1f} s, Dask LocalCluster start "
          f"{start_s[1]:.1f} s (1 worker), {start_s[2]:.1f} s (2 workers)", flush=True)
    rows = []
    for size in args.sizes:
        district = _build(size, args.work)
        row = bench_size(district, START, begin, end, args.max_signals, args.work / f"out-{size}", clusters)
        rows.append(row)
        print(f"{row['signals']:>4} signals {row['regions']:>2} regions: plain {row['plain_s']:6.1f} s, "
              f"flow/1 {row['flow1_s']:6.1f} s, dask/1 {row['dask1_s']:6.1f} s, dask/2 {row['dask2_s']:6.1f} s "
              f"({row['dask2_pids']} worker pids)", flush=True)
    base = rows[0]
    print(f"\nsimulated span {begin}-{end}, regions of at most {args.max_signals} signals, "
          f"{os.cpu_count()} cores (shared)")
    print(f"{'signals':>7} {'vehicles':>8} {'1w s':>7} {'2w s':>7} {'1w s/sig':>9} {'2w s/sig':>9} "
          f"{'vs first':>8} {'eff 1->2':>8} {'prefect s':>9}")
    for r in rows:
        print(f"{r['signals']:>7} {r['vehicles']:>8} {r['dask1_s']:>7.1f} {r['dask2_s']:>7.1f} "
              f"{r['cost1_s_per_signal']:>9.3f} {r['cost2_s_per_signal']:>9.3f} "
              f"{r['cost2_s_per_signal'] / base['cost2_s_per_signal']:>7.2f}x {r['efficiency_1_to_2']:>8.0%} "
              f"{r['prefect_overhead_s']:>+9.1f}")
    if args.json:
        args.json.write_text(json.dumps(rows, indent=1))
    for c in clusters.values():
        c.close()


def _warm_prefect() -> None:
    from prefect import flow

    @flow(name="warm-up")
    def warm_up() -> int:
        return 1
    warm_up()


if __name__ == "__main__":
    main()
