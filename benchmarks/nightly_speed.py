"""Nightly speed benchmark: where a night's time goes, and each speed-up beside its baseline.

    python benchmarks/nightly_speed.py [--day YYYY-MM-DD] [--hour HH:MM] [--nightly | --nightly-only] [--seeds 1 2 3]

On the bundled sample district, in one run on this machine:

- demand: routeSampler over one day of counts as one file (the baseline) and as the product runs
  it, in two-hour pieces; CPU seconds of the tool processes, and whether both meet the counts
  equally (routeSampler's own deficit and GEH);
- stepping: one design hour of the incumbent with a Python call per simulated second (the
  baseline) and with SUMO stepping itself between queue samples, as the product does; CPU
  seconds and equal metrics;
- search: the plan stage's search (`search_network`, the sample's budget) on the demand above, its
  runs in worker processes as the nightly's task runner sends them, with the periods searched one
  after another (the baseline) and side by side as the nightly does; wall seconds, and whether
  both give the same plans and trials;
- with `--nightly`: whole nightlies on copies of the district, on the first seed alone (the
  baseline) and on all the given seeds: wall seconds per stage, verdicts, each seed's P50 delays,
  and the ratio of the two nightlies' stage seconds.
"""

from __future__ import annotations

import argparse
import datetime as dt
import json
import re
import resource
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import pipeline.sumo  # noqa: F401  (sets SUMO_HOME before libsumo loads)

# isort: split
import libsumo

from pipeline.district import load_district
from pipeline.history import read_counts
from pipeline.network import load_network
from pipeline.plan import minutes
from pipeline.sumo import run_tool
from pipeline.sumo.demand import GEH_OK, candidate_routes, demand_fit, sample_routes, write_turn_counts
from pipeline.sumo.simulation import QUEUE_SAMPLE_S, Simulation

REPO = Path(__file__).resolve().parents[1]


def _child_cpu() -> float:
    r = resource.getrusage(resource.RUSAGE_CHILDREN)
    return r.ru_utime + r.ru_stime


def bench_demand(work: Path, day: dt.date) -> None:
    district = load_district()
    network = load_network(district.network_file)
    counts = read_counts(district.history_dir, network, start=day, end=day)
    turns = write_turn_counts(counts, network, day, district.timezone, work / "turns.xml")
    cands = candidate_routes(network, work / ".cache")
    c0, t0 = _child_cpu(), time.perf_counter()
    run_tool("routeSampler.py", ["-r", str(cands), "-t", str(turns), "-o", str(work / "whole.rou.xml"), "--seed", "1",
                                 "--write-flows", "number", "--optimize", "full",
                                 "--attributes", 'departLane="best" departSpeed="max"',
                                 "--mismatch-output", str(work / "whole-mismatch.xml"), "--geh-ok", str(GEH_OK)])
    base = (_child_cpu() - c0, time.perf_counter() - t0)
    c0, t0 = _child_cpu(), time.perf_counter()
    sample_routes(turns, cands, work / "pieces.rou.xml", 1, mismatch=work / "pieces-mismatch.xml")
    new = (_child_cpu() - c0, time.perf_counter() - t0)
    fb, fn = demand_fit(work / "whole-mismatch.xml"), demand_fit(work / "pieces-mismatch.xml")
    print(f"demand ({day}, {fb.counted:,} counted movements)")
    for name, (cpu, wall), fit in (("one file", base, fb), ("2-hour pieces", new, fn)):
        print(f"  {name:13s}  {cpu:7.1f} CPU-s {wall:7.1f} s wall  short {fit.short:,}  GEH<5 {fit.geh_ok_share:.3f}")
    print(f"  ratio          {new[0] / base[0]:.3f}x CPU  {new[1] / base[1]:.3f}x wall")


def _per_second(sim: Simulation) -> None:
    """The baseline: one Python call per simulated second, teleports counted per step."""
    while sim.time_s < sim.end_s:
        libsumo.simulationStep()
        libsumo.simulation.getStartingTeleportNumber()
        if int(sim.time_s) % QUEUE_SAMPLE_S == 0:
            sim._sample_queues()


def bench_stepping(work: Path, day: dt.date, hour: str) -> None:
    district = load_district()
    network = load_network(district.network_file)
    routes = work / "pieces.rou.xml"
    begin = district.local_day(day).wall_to_elapsed(minutes(hour) * 60)   # the clock time on that day
    out = {}
    for name, drive in (("per second", _per_second), ("SUMO-side", lambda s: s.run_to_end())):
        sim = Simulation(network, routes, [district.incumbent_file], begin, begin + 3600, 1)
        c0, t0 = time.process_time(), time.perf_counter()
        with sim:
            drive(sim)
            res = sim.result()
        out[name] = (time.process_time() - c0, time.perf_counter() - t0, res.network)
    print(f"stepping (incumbent, {hour} + 1 h, {out['SUMO-side'][2].vehicles_loaded:,} vehicles)")
    for name, (cpu, wall, m) in out.items():
        print(f"  {name:12s}  {cpu:7.1f} CPU-s {wall:7.1f} s wall  delay {m.mean_delay_s:.2f} s  "
              f"queue max {m.queue_max_veh:.0f}")
    (bc, bw, bm), (nc, nw, nm) = out["per second"], out["SUMO-side"]
    equal = [(m.mean_delay_s, m.queue_max_veh, m.queue_mean_veh, m.vehicles_arrived) for m in (bm, nm)]
    print(f"  ratio         {nc / bc:.3f}x CPU  {nw / bw:.3f}x wall  equal metrics: {equal[0] == equal[1]}")


def _worker_map(fn, items):
    """Every run in a worker process, as many at once as the nightly's task runner has."""
    from concurrent.futures import ProcessPoolExecutor

    from pipeline.sumo.simulation import cpu_workers
    with ProcessPoolExecutor(max_workers=cpu_workers()) as pool:
        return list(pool.map(fn, list(items)))


def bench_search(work: Path, day: dt.date) -> None:
    from flows.commands.plan import counts_from_routes
    from pipeline.street import street
    from planner.design.periods import periods_from_forecast
    from planner.search.incumbent_search import search_network
    district = load_district()
    routes = work / "pieces.rou.xml"
    on_street = street(district.network_file, district.incumbent_additional, work / "street")
    network = on_street.network
    demand = counts_from_routes(routes, network, day, district.timezone, by_signal=True)
    periods = periods_from_forecast(demand, district.planning.period_boundaries, timezone=district.timezone)
    out = {}
    for at_once in (1, len(periods)):
        t0 = time.perf_counter()
        found = search_network(network, district, demand, day, periods, routes, work / f"search-{at_once}",
                               budget_runs=district.planning.refine_budget_runs, map_fn=_worker_map,
                               counted=True, street=on_street, periods_at_once=at_once)
        out[at_once] = (time.perf_counter() - t0, found)
    print(f"search ({len(periods)} periods, {len(out[1][1].trials)} trials, budget "
          f"{district.planning.refine_budget_runs} runs)")
    for at_once, (wall, _) in out.items():
        print(f"  {at_once} at once  {wall:7.1f} s wall")
    (w1, one), (wn, many) = out[1], out[len(periods)]
    same = ([(t["period"], t["trial"], t.get("mean_delay_s")) for t in one.trials]   # a trial not run has none
            == [(t["period"], t["trial"], t.get("mean_delay_s")) for t in many.trials]
            and {k: p.plan_id for k, p in one.plans.items()} == {k: p.plan_id for k, p in many.plans.items()})
    print(f"  ratio        {wn / w1:.3f}x wall  same plans and trials: {same}")


def set_seeds(cfg: Path, seeds: list[int]) -> None:
    """A district.toml's seeds set to `seeds`; one seed is allowed its verdict (a baseline's)."""
    text = re.sub(r"^single_seed = .*\n", "", cfg.read_text(), flags=re.M)
    one = "\nsingle_seed = true" if len(seeds) == 1 else ""
    cfg.write_text(re.sub(r"^seeds = .*$", f"seeds = {seeds}{one}", text, count=1, flags=re.M))


def _nightly(work: Path, seeds: list[int]) -> dict:
    """One nightly of a copy of the sample district on `seeds`: its summary, command wall seconds and P50 figures."""
    district = work / f"district-{len(seeds)}"
    shutil.copytree(REPO / "districts" / "sample", district)
    set_seeds(district / "district.toml", seeds)
    t0 = time.perf_counter()
    proc = subprocess.run([sys.executable, "-m", "flows.cli", "nightly", "--district", str(district),
                           "--out", str(work / f"runs-{len(seeds)}"), "--json"], capture_output=True, text=True,
                          cwd=REPO)
    wall = time.perf_counter() - t0
    if proc.returncode != 0:
        print(proc.stdout[-2000:], proc.stderr[-2000:])
        raise SystemExit(f"nightly failed ({proc.returncode})")
    summary = json.loads(proc.stdout.strip().splitlines()[-1])
    rows = json.loads((Path(summary["run_dir"]) / "validation.json").read_text())["network"]
    p50 = {v: [r["mean_delay_s"] for r in rows if r["variant"] == v and r["demand"] == "p50"]
           for v in ("incumbent", "candidate")}
    return {"summary": summary, "wall_s": wall, "p50": p50}


def bench_nightly(work: Path, seeds: list[int]) -> None:
    """The nightly on one seed (the baseline) and on `seeds`, in this run: stage seconds and their ratio."""
    out = {}
    for these in ([seeds[0]], seeds):
        got = out[len(these)] = _nightly(work, these)
        stages = got["summary"]["stage_seconds"]
        print(f"nightly (seeds {these}, levels p50 p90): {got['wall_s']:.0f} s wall for the command, "
              f"{sum(stages.values()):.0f} s in stages")
        print("  " + "  ".join(f"{k} {v:.0f}" for k, v in stages.items()) +
              f"   verdict: {got['summary']['verdict']}")
        print("  P50 mean delay per seed: " + "; ".join(
            f"{v} " + ", ".join(f"{x:.2f}" for x in xs) for v, xs in got["p50"].items()))
    one, many = (sum(out[k]["summary"]["stage_seconds"].values()) for k in (1, len(seeds)))
    print(f"  ratio: {len(seeds)} seeds / 1 seed = {many / one:.3f}x stage seconds")


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--day", default="2026-10-12", help="a day of the sample history (default %(default)s)")
    ap.add_argument("--hour", default="07:30", help="start of the stepping hour (default %(default)s)")
    ap.add_argument("--nightly", action="store_true", help="also time whole nightlies on 1 seed and on --seeds")
    ap.add_argument("--nightly-only", action="store_true", help="the nightlies alone")
    ap.add_argument("--seeds", type=int, nargs="+", default=[1, 2, 3])
    args = ap.parse_args()
    with tempfile.TemporaryDirectory(prefix="signalplan-speed-") as tmp:
        work = Path(tmp)
        if not args.nightly_only:
            bench_demand(work, dt.date.fromisoformat(args.day))
            bench_stepping(work, dt.date.fromisoformat(args.day), args.hour)
            bench_search(work, dt.date.fromisoformat(args.day))
        if args.nightly or args.nightly_only:
            bench_nightly(work, args.seeds)
    return 0


if __name__ == "__main__":
    sys.exit(main())
