"""`signalplan plan` at city scale: a 14 x 14 grid (196 signals) with one hour of demand, beside a 4 x 4 grid.

    .venv/bin/python benchmarks/plan_scale.py [--shapes 4x4 14x14] [--hour 07:30] [--budget 0] [--work DIR]

Each grid district comes from tools/build_large_district.py (one day of synthetic counts); the
benchmark cuts one hour of its counts and runs the real command, `signalplan plan --counts`, in a
subprocess: demand from the counts (routeSampler), candidates, screening, refinement within
`--budget` SUMO runs, validation against the incumbent. Printed per grid: wall seconds, CPU
seconds of the command and its workers, CPU seconds per signal and its ratio to the smallest grid
(cost that grows faster than the signals shows here), the largest single process's peak memory,
the verdict and the delay it was judged on.
"""

from __future__ import annotations

import argparse
import datetime as dt
import json
import os
import resource
import subprocess
import sys
import time
from pathlib import Path

import pandas as pd

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO / "tools"))


def one_hour_of_counts(district: Path, start: str, out: Path) -> Path:
    """The district's history cut to one local hour from `start`, as a Counts parquet file."""
    from pipeline.district import load_district
    d = load_district(district)
    counts = pd.read_parquet(district / "history")
    local = counts["interval_start"].dt.tz_convert(d.timezone)
    day = local.dt.date.min()
    t0 = pd.Timestamp(dt.datetime.combine(day, dt.time.fromisoformat(start)), tz=d.timezone)
    hour = counts[(local >= t0) & (local < t0 + pd.Timedelta(hours=1))]
    hour = hour.drop(columns=[c for c in hour.columns if c == "date"])
    hour.to_parquet(out, index=False)
    return out


def run_plan(district: Path, counts: Path, out: Path, budget: int) -> dict:
    """Run the command; its wall and CPU seconds, peak memory of its largest process, its summary."""
    cmd = [str(Path(sys.executable).parent / "signalplan"), "plan", "--net", str(district / "network.net.xml"),
           "--counts", str(counts), "--settings", str(district / "district.toml"), "--out", str(out),
           "--budget", str(budget), "--json"]
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    t0 = time.perf_counter()
    done = subprocess.run(cmd, capture_output=True, text=True, env={**os.environ, "PYTHONPATH": str(REPO)})
    wall = time.perf_counter() - t0
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    if done.returncode != 0:
        raise SystemExit(f"signalplan plan failed on {district} (rc {done.returncode}):\n{done.stderr[-3000:]}")
    summary = json.loads(done.stdout.strip().splitlines()[-1])
    return {"wall_s": wall, "cpu_s": (after.ru_utime + after.ru_stime) - (before.ru_utime + before.ru_stime),
            "peak_rss_mib": after.ru_maxrss / 1024, "summary": summary}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--shapes", nargs="+", default=["4x4", "14x14"], help="grid shapes COLSxROWS, smallest first")
    ap.add_argument("--hour", default="07:30", help="local start of the hour of demand (default 07:30)")
    ap.add_argument("--budget", type=int, default=0, help="refinement SUMO runs (default 0)")
    ap.add_argument("--work", type=Path, default=Path("/tmp/signalplan-plan-scale"))
    args = ap.parse_args()
    from build_large_district import build_large_district

    from pipeline.network import load_network
    rows = []
    for shape in args.shapes:
        cols, nrows = (int(v) for v in shape.lower().split("x"))
        district = args.work / f"grid-{cols}x{nrows}"
        if not (district / "district.toml").is_file():
            build_large_district(cols * nrows, district, seed=7, days=1, shape=(cols, nrows))
        n = len(load_network(district / "network.net.xml").intersections)
        counts = one_hour_of_counts(district, args.hour, args.work / f"counts-{cols}x{nrows}.parquet")
        result = run_plan(district, counts, args.work / f"plan-{cols}x{nrows}", args.budget)
        rows.append((shape, n, result))
        s = result["summary"]
        print(f"{shape:>6} {n:4d} signals: wall {result['wall_s']:7.1f} s, CPU {result['cpu_s']:7.1f} s "
              f"({result['cpu_s'] / n:5.2f} s/signal), largest process {result['peak_rss_mib']:6.0f} MiB; "
              f"{s['chosen']} {s['verdict']}: {'; '.join(s['notes'])}", flush=True)
    base = rows[0][2]["cpu_s"] / rows[0][1]
    for shape, n, result in rows[1:]:
        print(f"{shape}: CPU per signal {result['cpu_s'] / n / base:.2f}x the {rows[0][0]} grid's "
              f"(wall {result['wall_s'] / rows[0][2]['wall_s']:.1f}x for {n / rows[0][1]:.1f}x the signals)")


if __name__ == "__main__":
    main()
