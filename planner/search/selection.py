"""Simulating plan variants in parallel processes, and choosing among them.

One libsumo simulation per process: each job is a plain, picklable description that a worker
turns into one `run_fixed_time`. The map callable is a parameter so the nightly flow can hand
in its task runner; the default is a process pool.
"""

from __future__ import annotations

import contextvars
import tempfile
from collections.abc import Callable, Iterable, Mapping, Sequence
from concurrent.futures import ProcessPoolExecutor, ThreadPoolExecutor
from dataclasses import dataclass, field
from pathlib import Path
from statistics import mean
from typing import TypeVar

from pipeline.network import Network, load_network
from pipeline.plan import Plan
from pipeline.sumo.fresh import first_in_process
from pipeline.sumo.programs import plan_to_additional
from pipeline.sumo.simulation import cpu_workers, run_fixed_time
from planner.search.rules import queue_guard

MapFn = Callable[[Callable, Iterable], Iterable]
INCUMBENT = "incumbent"
T = TypeVar("T")


@dataclass(frozen=True)
class SimJob:
    """One fixed-time simulation: network, demand, programs (none: the network's own), window, seed."""

    net: str
    routes: str
    additional: tuple[str, ...]
    begin_s: int
    end_s: int
    seed: int
    labels: dict = field(default_factory=dict)


def loads(network: Network, programs: Sequence[str] = ()) -> tuple[str, ...]:
    """The additional files of a run: the scenario's own (vehicle types, stops, detectors, the
    street's programs) and then the variant's `programs`, which SUMO runs since it loads them last."""
    return (*(str(a) for a in network.additional), *programs)


def simulate_job(job: SimJob) -> tuple[dict, list[dict]]:
    """Run one job as the first simulation of a process (`pipeline.sumo.fresh`); validation rows
    tagged with the job's labels."""
    return first_in_process(_run_job, job)


def _run_job(job: SimJob) -> tuple[dict, list[dict]]:
    network = load_network(Path(job.net))
    res = run_fixed_time(network, Path(job.routes), [Path(a) for a in job.additional],
                         job.begin_s, job.end_s, job.seed)
    return res.to_rows(**job.labels)


def parallel_map(fn: Callable, items: Sequence, map_fn: MapFn | None = None) -> list:
    """`fn` over `items` in worker processes (or through the given map), results in order."""
    items = list(items)
    if map_fn is not None:
        return list(map_fn(fn, items))
    if len(items) <= 1:
        return [fn(x) for x in items]
    with ProcessPoolExecutor(max_workers=min(cpu_workers(), len(items))) as pool:
        return list(pool.map(fn, items))


def side_by_side(fn: Callable[[int], T], items: Iterable[int], at_once: int) -> list[T]:
    """`fn` over `items`, `at_once` in threads, results in order. Each thread runs in a copy of the
    caller's context, so a Prefect task it submits belongs to the caller's flow run."""
    items = list(items)
    if at_once <= 1 or len(items) <= 1:
        return [fn(x) for x in items]
    with ThreadPoolExecutor(max_workers=min(at_once, len(items))) as pool:
        futures = [pool.submit(contextvars.copy_context().run, fn, x) for x in items]
        return [f.result() for f in futures]


def evaluate(variants: Mapping[str, Plan | Path | None], network: Network, routes: Mapping[str, Path],
             seeds: Sequence[int], begin_s: int, end_s: int, work_dir: Path,
             map_fn: MapFn | None = None, *, timezone: str) -> tuple[list[dict], list[dict]]:
    """Every variant on every demand and seed: (network rows, approach rows).

    A variant is a Plan (written as a SUMO additional switching at local times in `timezone`),
    an additional file, or None for the network's own programs.
    """
    return evaluate_windows(variants, network, routes, seeds, {"": (begin_s, end_s)}, work_dir, map_fn,
                            timezone=timezone)


def evaluate_windows(variants: Mapping[str, Plan | Path | None], network: Network, routes: Mapping[str, Path],
                     seeds: Sequence[int], windows: Mapping[str, tuple[int, int]], work_dir: Path,
                     map_fn: MapFn | None = None, *, timezone: str) -> tuple[list[dict], list[dict]]:
    """`evaluate` over several named windows (periods) in one parallel batch, so that no worker
    waits for the slowest run of a window before the next window starts; rows carry `period`."""
    work_dir.mkdir(parents=True, exist_ok=True)
    adds: dict[str, tuple[str, ...]] = {}
    for name, v in variants.items():
        if isinstance(v, Plan):
            adds[name] = (str(plan_to_additional(v, network, work_dir / f"{_slug(name)}.add.xml",
                                                    timezone=timezone)),)
        else:
            adds[name] = (str(v),) if v is not None else ()
    jobs = [SimJob(str(network.path), str(r), loads(network, adds[name]), b, e, seed,
                   {"variant": name, "demand": demand, "seed": seed, **({"period": label} if label else {})})
            for label, (b, e) in windows.items() for name in variants
            for demand, r in routes.items() for seed in seeds]
    net_rows, app_rows = [], []
    for n, a in parallel_map(simulate_job, jobs, map_fn):
        net_rows.append(n)
        app_rows += a
    return net_rows, app_rows


def stranded(network_rows: Iterable[dict], variants: Sequence[str] | None = None) -> list[str]:
    """One note per variant (of `variants`, else all) whose runs teleported or left vehicles
    unfinished, over every demand: a teleport is a vehicle SUMO moved on after it stood for
    minutes, and its delay is cut short there."""
    runs: dict[str, list[dict]] = {}
    for r in network_rows:
        runs.setdefault(r["variant"], []).append(r)
    notes = []
    for v in variants if variants is not None else sorted(runs):
        rows = runs.get(v, [])
        teleports, unfinished = sum(r["teleports"] for r in rows), sum(r["unfinished"] for r in rows)
        if teleports or unfinished:
            notes.append(f"{v}: {teleports} teleported and {unfinished} unfinished vehicles over {len(rows)} run(s)")
    return notes


def by_variant(rows: Iterable[dict], demand: str = "p50") -> dict[str, list[dict]]:
    """Network rows of one demand grouped by variant: the input of `select_plan`."""
    out: dict[str, list[dict]] = {}
    for r in rows:
        if r.get("demand", demand) == demand:
            out.setdefault(r["variant"], []).append(r)
    return out


def select_plan(results_by_variant: Mapping[str, Sequence[Mapping]], exclude: Iterable[str] = (INCUMBENT,)
                ) -> tuple[str, list[str]]:
    """The variant with the least mean delay among those within the max-queue guard
    (`rules.queue_guard`) of the incumbent's worst queue (of the best queue when there is no incumbent)."""
    excluded = set(exclude)
    stats = {v: (mean(r["mean_delay_s"] for r in rows), mean(r["queue_max_veh"] for r in rows))
             for v, rows in results_by_variant.items() if rows}
    plans = {v: s for v, s in stats.items() if v not in excluded}
    if not plans:
        raise ValueError("no candidate plan among the results")
    ref_queue = stats[INCUMBENT][1] if INCUMBENT in stats else min(q for _, q in plans.values())
    limit = queue_guard(ref_queue)
    ok = {v: s for v, s in plans.items() if s[1] <= limit}
    reasons = [f"{v}: mean delay {d:.1f} s, max queue {q:.0f} veh" + ("" if v in ok else
               f" (above the queue guard {limit:.0f} veh)") for v, (d, q) in sorted(plans.items())]
    if ok:
        name = min(ok, key=lambda v: (ok[v][0], v))
        reasons.insert(0, f"{name}: least mean delay among plans within the max-queue guard")
    else:
        name = min(plans, key=lambda v: (plans[v][1], v))
        reasons.insert(0, f"{name}: no plan within the max-queue guard; least max queue chosen")
    return name, reasons


def _slug(name: str) -> str:
    return "".join(c if c.isalnum() or c in "-_" else "_" for c in name)


def scratch_dir(prefix: str = "signalplan-eval-") -> Path:
    """A fresh temporary folder for evaluation files."""
    return Path(tempfile.mkdtemp(prefix=prefix))
