"""Region-parallel simulation of a plan on a day's counts: one task per region, on any task runner.

A large district is split into regions (pipeline.regions) that simulate independently; each
region is one task, so a process pool or a Dask cluster runs them side by side. The flow merges
the per-region rows into district figures. A detector district's regions sample their demand
from the detectors on their own roads.
"""

from __future__ import annotations

import datetime as dt
import os
import time
from pathlib import Path

from prefect import flow, task
from prefect.cache_policies import NO_CACHE

from flows.runners import one_api_server, simulation_slot
from pipeline.detectors import district_detectors
from pipeline.district import load_district
from pipeline.history import read_counts
from pipeline.network import load_network
from pipeline.regions import DEFAULT_MAX_SIGNALS, Region, merge_network_rows, simulate_region, split_regions


def region_run(district_dir: str, region: Region, day: dt.date, begin_s: int, end_s: int, seed: int,
               work_dir: str, cache_dir: str) -> dict:
    """Plain function: one region's demand and simulation, with the process that ran it and its wall time."""
    district = load_district(district_dir)
    counting = district_detectors(district, load_network(district.network_file))
    detectors = set(counting[0].detectors) if counting else None
    counts = read_counts(district.history_dir, None, day, day, detectors=detectors)
    t0 = time.perf_counter()
    with simulation_slot():
        net_row, app_rows = simulate_region(district.network_file, region, counts, day, district.timezone,
                                            district.incumbent_file, begin_s, end_s, seed, Path(work_dir),
                                            Path(cache_dir), counting)
    return {"network": net_row, "approaches": app_rows, "pid": os.getpid(),
            "seconds": round(time.perf_counter() - t0, 3)}


# Each run measures afresh: a cached region would hide the simulation it stands for.
@task(name="simulate-region", cache_policy=NO_CACHE, retries=2, retry_delay_seconds=5)
def region_task(district_dir: str, region: Region, day: dt.date, begin_s: int, end_s: int, seed: int,
                work_dir: str, cache_dir: str) -> dict:
    """One region's routeSampler demand and libsumo run of the district's incumbent programs."""
    return region_run(district_dir, region, day, begin_s, end_s, seed, work_dir, cache_dir)


def regions_of(district_dir: str, max_signals: int = DEFAULT_MAX_SIGNALS) -> list[Region]:
    district = load_district(district_dir)
    return split_regions(load_network(district.network_file), max_signals)


@flow(name="regional-simulation", log_prints=False)
def regional_simulation(district_dir: str, day: str, begin: str = "07:00", end: str = "07:15", seed: int = 1,
                        max_signals: int = DEFAULT_MAX_SIGNALS, out: str = "runs") -> dict:
    """Simulate the incumbent programs on one day's counts, region by region, in parallel."""
    regions = regions_of(district_dir, max_signals)
    begin_s, end_s = load_district(district_dir).local_day(dt.date.fromisoformat(day)).span_s(begin, end)
    root = Path(out).resolve()
    work = root / "regional" / day
    with one_api_server():
        futures = [region_task.submit(district_dir, r, dt.date.fromisoformat(day), begin_s, end_s, seed,
                                      str(work), str(root / ".regions"))
                   for r in regions]
        results = [f.result() for f in futures]
    return {"regions": len(regions), "signals": sum(len(r.intersection_ids) for r in regions),
            "network": merge_network_rows([r["network"] for r in results]),
            "approaches": [a for r in results for a in r["approaches"]],
            "pids": sorted({r["pid"] for r in results}),
            "task_seconds": [r["seconds"] for r in results]}
