"""A large district's demand sampled whole against sampled region by region and joined.

    .venv/bin/python benchmarks/demand_regions.py [--shape 7x7] [--region-signals 25]
                                                  [--begin 06:00] [--end 10:00] [--seeds 1 2] [--work DIR]

On a generated grid (tools/build_large_district.py, the sample's load a signal) and its history's
last day, the hours [begin, end) go through routeSampler twice: over the whole network, as the
nightly samples a district of up to `demand_region_signals` signals, and per region of at most
`--region-signals` signals on the region's own network, the regions' trips then joined across
their boundaries (pipeline.sumo.stitching), as the nightly samples a larger one. Printed for each:
the CPU seconds of sampling (routeSampler's included; the candidate routes, built once per network
and cached, apart), how closely the routes meet the counts, and the street's programs simulated on
each route set over the same hours and seeds (mean time loss a vehicle, vehicles, teleports), with
the ratios of regional to whole.
"""

from __future__ import annotations

import argparse
import datetime as dt
import resource
import sys
import tempfile
import time
from pathlib import Path

import pandas as pd

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO / "benchmarks"))


def cpu_s() -> float:
    """CPU seconds of this process and its ended children (routeSampler, randomTrips, netconvert)."""
    own, kids = resource.getrusage(resource.RUSAGE_SELF), resource.getrusage(resource.RUSAGE_CHILDREN)
    return own.ru_utime + own.ru_stime + kids.ru_utime + kids.ru_stime


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--shape", default="7x7", help="grid COLSxROWS (default 7x7, 49 signals)")
    ap.add_argument("--region-signals", type=int, default=25)
    ap.add_argument("--begin", default="06:00")
    ap.add_argument("--end", default="10:00")
    ap.add_argument("--seeds", type=int, nargs="+", default=[1, 2])
    ap.add_argument("--work", type=Path, default=Path("/tmp/signalplan-demand-regions"))
    args = ap.parse_args()

    from nightly_scale import grid

    from pipeline.district import load_district
    from pipeline.history import partition_dates, read_counts
    from pipeline.network import load_network
    from pipeline.regions import demand_regions, region_demand
    from pipeline.sumo.demand import candidate_routes, day_counts, demand_fit, join_routes, sample_routes
    from pipeline.sumo.stitching import stitch
    from planner.search.selection import SimJob, simulate_job

    args.work.mkdir(parents=True, exist_ok=True)
    folder, signals = grid(args.shape, args.work, args.seeds)
    district = load_district(folder)
    network = load_network(district.network_file)
    day = max(partition_dates(district.history_dir))
    begin_s, end_s = district.local_day(day).span_s(args.begin, args.end)
    counts = read_counts(district.history_dir, None, day, day)
    since = (counts["interval_start"] - pd.Timestamp(dt.datetime.combine(day, dt.time(0)), tz=district.timezone))
    counts = counts[(since.dt.total_seconds() >= begin_s) & (since.dt.total_seconds() < end_s)]
    cache = args.work / "cache"
    regions = demand_regions(network, args.region_signals, cache)
    t0 = cpu_s()
    for _, net in [(None, network), *regions]:
        candidate_routes(net, cache)
    print(f"{args.shape} grid, {signals} signals, {day} {args.begin}-{args.end}: "
          f"{int(counts['count'].sum()):,} movement-vehicles counted, {len(regions)} regions of at most "
          f"{args.region_signals}; candidate routes {cpu_s() - t0:.0f} CPU-s (built once per network)")

    out = Path(tempfile.mkdtemp(dir=args.work, prefix="run-"))
    routes: dict[str, Path] = {}
    rows: dict[str, dict] = {}
    t0, w0 = cpu_s(), time.perf_counter()
    whole = day_counts(counts, network, None, day, district.timezone, out, "whole")
    routes["whole"] = sample_routes(whole.turn_counts, candidate_routes(network, cache), out / "whole.rou.xml",
                                    seed=1, mismatch=out / "whole.mismatch.xml")
    rows["whole"] = {"cpu": cpu_s() - t0, "wall": time.perf_counter() - w0,
                     "fit": demand_fit(out / "whole.mismatch.xml")}
    t0, w0 = cpu_s(), time.perf_counter()
    own = {}
    for region, net in regions:
        assert region is not None, "the district is no larger than one region"
        rows_r, counting = region_demand(network, region, counts, None)
        inputs = day_counts(rows_r, net, counting, day, district.timezone, out, region.name)
        own[region.name] = sample_routes(inputs.turn_counts, candidate_routes(net, cache),
                                         out / f"{region.name}.rou.xml", seed=1,
                                         mismatch=out / f"{region.name}.mismatch.xml")
    joined = stitch(own, district.network_file, out / "regional.rou.xml")
    join_routes([out / f"{name}.mismatch.xml" for name in own], out / "regional.mismatch.xml")
    routes["regional"] = out / "regional.rou.xml"
    rows["regional"] = {"cpu": cpu_s() - t0, "wall": time.perf_counter() - w0,
                        "fit": demand_fit(out / "regional.mismatch.xml")}
    print(f"joined: {joined.joined:,} of {joined.region_trips:,} regional trips crossed into another region as "
          f"one vehicle; {joined.unmatched_exits:,} end and {joined.unmatched_entries:,} start on a road "
          "between regions unmatched")

    for name in ("whole", "regional"):
        fit = rows[name]["fit"]
        for seed in args.seeds:
            net_row, _ = simulate_job(SimJob(str(district.network_file), str(routes[name]),
                                             (str(district.incumbent_file),), begin_s, end_s, seed))
            rows[name].setdefault("sims", []).append(net_row)
        sims = rows[name]["sims"]
        delay = sum(r["mean_delay_s"] for r in sims) / len(sims)
        each = ", ".join(f"{r['mean_delay_s']:.1f}" for r in sims)
        rows[name]["delay"] = delay
        print(f"{name:>8}: sampling {rows[name]['cpu']:7.1f} CPU-s ({rows[name]['wall']:6.1f} s wall); "
              f"{fit.short:,} of {fit.counted:,} counted short ({fit.short / max(fit.counted, 1):.2%}), "
              f"{fit.geh_ok_share:.1%} of counts within GEH 5; street's programs, seeds {args.seeds}: "
              f"mean time loss {each} s "
              f"(mean {delay:.1f}), vehicles {', '.join(str(r['vehicles_loaded']) for r in sims)}, "
              f"teleports {', '.join(str(r['teleports']) for r in sims)}")
    print(f"regional / whole: sampling CPU {rows['regional']['cpu'] / max(rows['whole']['cpu'], 1e-6):.2f}x, "
          f"mean time loss {rows['regional']['delay'] / max(rows['whole']['delay'], 1e-6):.3f}x")


if __name__ == "__main__":
    main()
