"""The nightly flow: history -> forecast -> policy rollouts -> plan -> SUMO validation -> report.

Thin orchestration: each task calls plain functions of `pipeline`, `forecasting`, `planner` and
`reports`. Simulations are submitted to Prefect's process-pool task runner, one libsumo
simulation per worker process.
"""

from __future__ import annotations

import datetime as dt
import json
import logging
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import pandas as pd
from prefect import flow, task
from prefect.cache_policies import NO_CACHE
from prefect.task_runners import ProcessPoolTaskRunner

from flows.caching import STAGE_CACHE
from flows.runners import one_api_server, simulation_slot
from flows.runtime import one_line_user_errors, retry_unless_user_error
from pipeline import runfolder as rf
from pipeline.detectors import district_detectors, movement_volumes
from pipeline.district import District, load_district
from pipeline.errors import UserError
from pipeline.history import history_window, partition_dates, series_keys
from pipeline.network import Network, load_network
from pipeline.regions import demand_regions, region_demand
from pipeline.runstate import set_aside_previous, write_state
from pipeline.schema import FORECAST, arrow_table
from pipeline.street import street as street_of
from pipeline.sumo.demand import (
    Piece,
    candidate_routes,
    day_counts,
    day_pieces,
    demand_fit,
    join_routes,
    sample_piece,
    sampling_candidates,
)
from pipeline.sumo.fresh import first_in_process
from pipeline.sumo.programs import on_day, plan_to_additional
from pipeline.sumo.simulation import cpu_workers
from pipeline.sumo.stitching import stitch
from planner.policies.base import Policy

LOG = logging.getLogger("signalplan.nightly")
STAGES = ("load", "forecast", "demand", "plan", "validate", "report")
REPAIRED_HISTORY = "history-repaired.parquet"   # the checked history the forecast was trained on
# Worth a retry: a SUMO crash, a model server timeout. Data and config errors are not.
TRANSIENT_RETRIES = 2
RETRY_DELAY_S = 5
RETRY: dict[str, Any] = {"retries": TRANSIENT_RETRIES, "retry_delay_seconds": RETRY_DELAY_S,
                         "retry_condition_fn": retry_unless_user_error}
one_line_user_errors()   # here too: task runs log from the pool's worker processes


@dataclass
class StageClock:
    """Wall seconds per stage, printed as the run goes so an operator sees progress."""

    echo: bool = True
    seconds: dict[str, float] = field(default_factory=dict)
    _t0: float = 0.0

    run: Path | None = None      # where the run state is kept, once the folder is known

    def start(self, stage: str) -> None:
        self._t0 = time.perf_counter()
        if self.run is not None:
            write_state(self.run, "running", stage=stage)
        if self.echo:
            print(f"[{STAGES.index(stage) + 1}/{len(STAGES)}] {stage} ...", flush=True, end="")

    def stop(self, stage: str, detail: str = "") -> None:
        self.seconds[stage] = round(time.perf_counter() - self._t0, 2)
        LOG.info("stage %s: %.1f s %s", stage, self.seconds[stage], detail)
        if self.echo:
            print(f" {self.seconds[stage]:.1f} s {detail}", flush=True)


def preflight(district_dir: str | None, target_date: str | None) -> dt.date:
    """Every check of the user's inputs, before Prefect starts: a mistake is one line, not a traceback."""
    district = load_district(district_dir)
    network = load_network(district.network_file)
    if not district.incumbent_file.is_file():
        raise UserError(f"{district.incumbent_file}: incumbent plan not found ([district] incumbent)")
    check_policy_config(district)
    target = dt.date.fromisoformat(target_date) if target_date else default_target_date(district)
    history_window(district.history_dir, target, district.planning.history_days, network,
                   detectors=detector_ids(district, network))
    return target


def detector_ids(district: District, network) -> set[str] | None:
    """A detector district's detector ids (its history's series), checked against the network."""
    counting = district_detectors(district, network)
    return set(counting[0].detectors) if counting is not None else None


def default_target_date(district: District) -> dt.date:
    """The day after the last day of history: what a nightly run plans for."""
    dates = partition_dates(district.history_dir)
    if not dates:
        raise UserError(f"{district.history_dir}: no history partitions (expected date=YYYY-MM-DD folders)")
    return dates[-1] + dt.timedelta(days=1)


def policy_model(district: District) -> str | None:
    """The configured model: a path relative to the district folder when it names one there; for the
    openai backend, the served model's name as written."""
    model = district.planning.model
    if model and district.planning.backend != "openai" and not Path(model).is_absolute() \
            and (district.root / model).exists():
        return str((district.root / model).resolve())
    return model


def check_policy_config(district: District) -> None:
    """The configured policy, backend and model path, checked before any model loads or Prefect starts."""
    from planner.policies.registry import check_policy
    p = district.planning
    try:
        check_policy(p.policy, p.backend, policy_model(district))
    except UserError as exc:
        raise UserError(f"{district.root / 'district.toml'}: [planning] {exc}") from None
    if p.max_new_tokens < 1 or p.rollout_minutes < 1:
        raise UserError(f"{district.root / 'district.toml'}: [planning] max_new_tokens and rollout_minutes "
                        "must be at least 1")


def _policy(district: District) -> Policy:
    """The policy that drives the planning rollouts, as the district config names it, built once per run."""
    from planner.policies.llm import Sampling
    from planner.policies.registry import DEFAULT_SERVER, make_policy
    p = district.planning
    return make_policy(p.policy, backend=p.backend, model=policy_model(district),
                       sampling=Sampling(max_new_tokens=p.max_new_tokens), server=p.server or DEFAULT_SERVER)


def _in_flow_process(policy: Policy) -> bool:
    """A model policy stays in the flow's process: loaded once, it drives every period's rollout in turn
    (a model does not travel to pool workers, and one libsumo simulation runs per process)."""
    return policy.name == "llm"


# -- tasks: each a thin wrapper of plain functions ------------------------------------------
@task(name="load-and-check-history", cache_policy=STAGE_CACHE)
def load_and_check(district_dir: str | None, target: dt.date, run: Path) -> tuple[str, list[dict]]:
    """Checked and repaired history, written to the run folder; the run id already hashes the input."""
    from forecasting.quality import check_and_repair
    district = load_district(district_dir)
    network = load_network(district.network_file)
    counts = history_window(district.history_dir, target, district.planning.history_days, network,
                            district.data.off_grid, detector_ids(district, network))
    repaired, findings = check_and_repair(counts, district, network,
                                          expected=series_keys(district.history_dir))
    rf.write_json(run / rf.FINDINGS, findings)
    out = run / REPAIRED_HISTORY
    repaired.to_parquet(out.with_suffix(".tmp"), index=False)
    out.with_suffix(".tmp").replace(out)
    return str(out), findings


@task(name="forecast", cache_policy=STAGE_CACHE)
def forecast_task(district_dir: str | None, history: str, target: dt.date, run: Path) -> tuple[str, str]:
    """Train and forecast the target day's series (movements or detectors), cached on the repaired
    history's content; returns the forecast and the movement forecast the planner designs for
    (the same file in a movement district)."""
    from forecasting.fallback import forecast_with_fallbacks
    district = load_district(district_dir)
    network = load_network(district.network_file)
    findings = json.loads((run / rf.FINDINGS).read_text())   # which series the checks excluded
    fc = forecast_with_fallbacks(pd.read_parquet(history), findings, target, district, network)
    out = _write_forecast(fc, run / rf.FORECAST)
    counting = district_detectors(district, network)
    if counting is None:
        return out, out
    # the detectors' volumes as movements: the planner's periods and Webster design for movements
    return out, _write_forecast(movement_volumes(fc, counting[1], ["p10", "p50", "p90"]), run / rf.MOVEMENT_FORECAST)


def _write_forecast(fc: pd.DataFrame, out: Path) -> str:
    """A forecast as the Forecast contract's parquet file, replaced atomically."""
    import pyarrow.parquet as pq
    pq.write_table(arrow_table(fc, FORECAST), out.with_suffix(".tmp"))
    out.with_suffix(".tmp").replace(out)
    return str(out)


@task(name="demand-counts", cache_policy=STAGE_CACHE, **RETRY)
def demand_counts_task(district_dir: str | None, forecast: str, target: dt.date, level: str, run: Path,
                       cache: Path) -> list[dict[str, Any]]:
    """The target day's routeSampler inputs at one forecast level, in two-hour pieces: turn counts in
    a movement district, edge counts and turning ratios in a detector district; in a district of
    more than `demand_region_signals` signals, the pieces of each region on its own network."""
    district = load_district(district_dir)
    network = load_network(district.network_file)
    folder = run / "demand"
    folder.mkdir(exist_ok=True)
    forecast_rows, counting = pd.read_parquet(forecast), district_detectors(district, network)
    pieces = []
    for region, net in demand_regions(network, district.planning.demand_region_signals, cache):
        where, counts, own = ((folder, forecast_rows, counting) if region is None else
                              (folder / "regions" / region.name, *region_demand(network, region, forecast_rows,
                                                                                counting)))
        where.mkdir(parents=True, exist_ok=True)
        day = day_counts(counts, net, own, target, district.timezone, where, level, value=level)
        cands = sampling_candidates(day, candidate_routes(net, cache), net)
        pieces += [{"region": region.name if region else None, "key": p.key, "candidates": str(cands),
                    **{k: str(v) if v else None for k, v in (
                        ("turns", p.turn_counts), ("edges", p.edge_counts), ("ratios", p.turn_ratios))}}
                   for p in day_pieces(day, where / f"pieces-{level}")]
    return pieces


@task(name="demand-piece", cache_policy=STAGE_CACHE, **RETRY)
def demand_piece_task(turns: str | None, edges: str | None, ratios: str | None, candidates: str, folder: str,
                      key: int, seed: int) -> tuple[str, str]:
    """routeSampler on one two-hour piece of the day for one seed: its routes and what it could not
    match. Each piece is a task of its own, so a large district's day spreads over the workers."""
    out = Path(folder)
    out.mkdir(parents=True, exist_ok=True)
    piece = Piece(key, *(Path(f) if f else None for f in (turns, edges, ratios)))
    routes, mismatch = out / f"routes-{key}.rou.xml", out / f"mismatch-{key}.xml"
    sample_piece(piece, Path(candidates), routes, seed, mismatch=mismatch)
    return str(routes), str(mismatch)


@task(name="demand-join", cache_policy=NO_CACHE, **RETRY)
def demand_join_task(parts: list[tuple[str | None, str, str]], run: Path, level: str, seed: int,
                     counts_kind: str, network_file: str) -> str:
    """One route set: the pieces' routes joined in time order (each region's, then the regions'
    trips joined across their boundaries), and how well they fit the counts."""
    folder = run / "demand"
    out, mismatch = folder / f"routes-{level}-s{seed}.rou.xml", folder / f"mismatch-{level}-s{seed}.xml"
    join_routes([Path(m) for _, _, m in parts], mismatch)
    regions = list(dict.fromkeys(r for r, _, _ in parts))
    stitched: dict[str, Any] = {}
    if regions == [None]:
        join_routes([Path(r) for _, r, _ in parts], out)
    else:
        own = {}
        for name in regions:
            own[str(name)] = folder / "regions" / str(name) / f"routes-{level}-s{seed}.rou.xml"
            join_routes([Path(r) for reg, r, _ in parts if reg == name], own[str(name)])
        stitched = {"regions": stitch(own, Path(network_file), out).to_dict()}
    rf.write_json(run / rf.DEMAND_FIT.format(level=level, seed=seed),
                  {"level": level, "seed": seed, "counts_kind": counts_kind, **demand_fit(mismatch).to_dict(),
                   **stitched})
    return str(out)


@task(name="policy-rollout", cache_policy=STAGE_CACHE, **RETRY)
def rollout_task(network_file: str, routes: str, begin_s: int, end_s: int, seed: int,
                 period: str, policy: Policy) -> dict:
    """Closed-loop policy run of one period's design hour: green seconds per phase and decisions,
    every signal on its own phases (four-leg crosses on the paper's)."""
    from planner.control.rollout import RolloutJob, rollout_job
    from planner.policies.fixed_time import FixedTimePolicy
    from planner.policies.max_pressure import MaxPressurePolicy
    job = RolloutJob(network_file, routes, begin_s, end_s, policy, seed, period, every_signal=True)
    with simulation_slot():
        # a rule policy travels to a fresh process like a fixed-time run; a model stays where it is loaded
        rule = isinstance(policy, (MaxPressurePolicy, FixedTimePolicy))
        res = first_in_process(rollout_job, job) if rule else rollout_job(job)
    return {"period": period, "begin_s": begin_s, "end_s": end_s, "green_s": res.green_s,
            "decisions": res.decisions, "fallbacks": res.fallbacks, "cache_hits": res.cache_hits,
            "fallback_reasons": res.fallback_reasons, "policy": res.policy_identity,
            "att_s": res.att_s, "awt_s": res.awt_s}


@task(name="simulate-plan", cache_policy=STAGE_CACHE, **RETRY)
def simulate_task(district_dir: str | None, variant: str, additional: str, routes: str, demand: str,
                  seed: int, target: dt.date) -> tuple[dict, list[dict]]:
    """One fixed-time simulation of a plan variant over the district's validation span, local time
    on the target day (00:00-24:00 is 23 or 25 hours on a clock-change day)."""
    from planner.search.selection import SimJob, simulate_job
    district = load_district(district_dir)
    begin, end = district.local_day(target).span_s(*district.planning.validation_span)
    job = SimJob(str(district.network_file), routes, (additional,), begin, end, seed,
                 {"variant": variant, "demand": demand, "seed": seed})
    with simulation_slot():
        return simulate_job(job)   # as its process's first simulation, like every fixed-time run


# Cached by what the job simulates (its files' content), so a rerun after a stop in the plan or
# validation stage replays the search's finished trials instead of running them again.
@task(name="simulate-candidate", cache_policy=STAGE_CACHE, **RETRY)
def simulate_job_task(job) -> tuple[dict, list[dict]]:
    """One screening or refinement run of a candidate plan (a planner.search.selection.SimJob)."""
    from planner.search.selection import simulate_job
    with simulation_slot():
        return simulate_job(job)


def _prefect_map(fn, items) -> list:
    """The planner's parallel map, through this flow's task runner (threads, processes or Dask)."""
    from planner.search.selection import simulate_job
    assert fn is simulate_job, "the flow's map runs planner simulation jobs only"
    futures = [simulate_job_task.submit(item) for item in items]
    return [f.result() for f in futures]


# -- the flow -------------------------------------------------------------------------------
@flow(name="nightly-plan", log_prints=False,
      task_runner=ProcessPoolTaskRunner(max_workers=cpu_workers()))
def nightly(district_dir: str | None = None, target_date: str | None = None, out: str = "runs",
            echo: bool = True) -> dict:
    """Plan tomorrow's signal timings for one district and write the run folder and report."""
    clock = StageClock(echo)
    district = load_district(district_dir)
    network = load_network(district.network_file)
    target = dt.date.fromisoformat(target_date) if target_date else default_target_date(district)
    seeds = list(district.planning.seeds)
    levels: list[str] = list(district.planning.demand_levels)
    inputs = {"network": rf.sha256_file(district.network_file),
              "incumbent": rf.sha256_file(district.incumbent_file),
              "history": rf.sha256_tree(district.history_dir),
              "config": rf.sha256_file(district.root / "district.toml")}
    for name, f in (("detectors", district.detectors_file), ("turns", district.turns_file)):
        if f is not None:   # a new detector map or survey is new input: a new run id
            inputs[name] = rf.sha256_file(f)
    settings = {"target_date": target.isoformat(), "seeds": seeds, "levels": levels,
                "validation_span": district.planning.validation_span}
    run_id = rf.run_id_for(inputs, settings)
    run = rf.run_dir(Path(out), district.name, target.isoformat(), run_id)
    write_state(run, "running", stage="start")
    clock.run = run
    from flows.reaper import stop_on_signal
    try:
        with one_api_server(), stop_on_signal(lambda signum: _stopped(run, signum)):
            summary = _run_stages(district_dir, district, network, target, inputs, run, run_id, seeds, levels,
                                  out, clock)
    except BaseException as exc:
        write_state(run, "interrupted", stage=_stage_of(run), detail=_one_line(exc))
        if not isinstance(exc, Exception):   # a signal (Prefect's TerminationSignal) or an exit
            from flows.reaper import stop_workers
            stop_workers()
        raise
    # From a deployment the run now pauses until `signalplan approve|reject` resumes it; standalone
    # it ends here and the command line records the decision itself.
    from flows.pause_for_approval import wait_and_record
    decision = wait_and_record(run)
    if decision is not None:
        summary["approval"] = {k: decision.get(k) for k in ("decision", "reviewer", "time")}
        rf.write_json(run / rf.SUMMARY, summary)
    return summary


def _stage_of(run: Path) -> str | None:
    from pipeline.runstate import read_state
    return (read_state(run) or {}).get("stage")


def _stopped(run: Path, signum: int) -> None:
    """A signal stopped the run: its state, its log and the terminal say so in one line each."""
    import signal
    import sys
    stage = _stage_of(run)
    detail = f"{signal.Signals(signum).name}: stopped by a signal in stage {stage}; a rerun resumes from the " \
             "stages and simulations that finished"
    write_state(run, "interrupted", stage=stage, detail=detail)
    LOG.warning("%s", detail)
    print(f"\nsignalplan nightly: {detail} ({run})", file=sys.stderr, flush=True)


def _one_line(exc: BaseException) -> str:
    """The exception in one line; a signal that surfaced wrapped in another error (Prefect raises its
    TerminationSignal wherever the main thread is, a serializer too) is named as the signal."""
    from prefect.exceptions import TerminationSignal
    seen: set[int] = set()
    cause: BaseException | None = exc
    while cause is not None and id(cause) not in seen:
        if isinstance(cause, TerminationSignal):
            exc = cause
            break
        seen.add(id(cause))
        cause = cause.__cause__ or cause.__context__
    return f"{type(exc).__name__}: {str(exc).splitlines()[0] if str(exc) else ''}"[:300]


def _run_stages(district_dir: str | None, district: District, network, target: dt.date, inputs: dict,
                run: Path, run_id: str, seeds: list[int], levels: list[str], out: str, clock: StageClock) -> dict:
    """The stages, in order, into the run folder; an earlier run's later outputs are set aside first."""
    moved = set_aside_previous(run)
    _log_to(run / rf.LOG)
    if moved:
        LOG.info("an earlier run's %s moved to %s/", ", ".join(moved), "previous")
    check_policy_config(district)
    # Until the plan stage builds it, the policy is known by its settings: a model loads only where it
    # drives rollouts (with torch loaded in this process the forecast took over 20 min instead of ~1 here).
    configured = {"policy": district.planning.policy, "backend": district.planning.backend,
                  "model": district.planning.model}
    rf.write_json(run / rf.INPUTS, {
        "run_id": run_id, "district": district.name, "target_date": target.isoformat(),
        "inputs": inputs, "versions": _versions(), "policy": configured, "seeds": seeds,
        "demand_levels": levels, "history": str(district.history_dir.resolve()),
        "counts_kind": district.counts_kind, "incumbent_source": district.incumbent_provenance,
        "district_dir": str(district.root.resolve()), "network_file": str(district.network_file.resolve()),
        "created_utc": dt.datetime.now(dt.UTC).isoformat(timespec="seconds"),
        "flow_run_id": _flow_run_id()})

    clock.start("load")
    history, findings = load_and_check(district_dir, target, run)
    clock.stop("load", f"({len(findings)} findings)")

    clock.start("forecast")
    fc_path, _ = forecast_task(district_dir, history, target, run)   # and per movement, for the report
    counted = pd.read_parquet(fc_path)["p50"].sum()
    clock.stop("forecast", f"({counted:,.0f} {district.counts_kind}-vehicles at P50)")

    clock.start("demand")
    cache = Path(out) / ".cache"
    for _, net in demand_regions(network, district.planning.demand_region_signals, cache):
        candidate_routes(net, cache)  # once, before the parallel demand tasks read it
    counts = {lvl: demand_counts_task.submit(district_dir, fc_path, target, lvl, run, cache) for lvl in levels}
    pieces = {(lvl, s): [(p["region"], demand_piece_task.submit(
                             p["turns"], p["edges"], p["ratios"], p["candidates"],
                             str(run / "demand" / f"pieces-{lvl}-s{s}" / (p["region"] or "")), p["key"], s))
                         for p in counts[lvl].result()]
              for lvl in levels for s in seeds}
    parts = {k: [(region, *f.result()) for region, f in fs] for k, fs in pieces.items()}
    joins = {k: demand_join_task.submit(v, run, *k, district.counts_kind, str(district.network_file))
             for k, v in parts.items()}
    routes = {k: f.result() for k, f in joins.items()}
    regions = {r for v in parts.values() for r, _, _ in v} - {None}
    clock.stop("demand", f"({len(routes)} route sets, {sum(map(len, parts.values()))} pieces"
                         + (f", {len(regions)} regions joined)" if regions else ")"))

    clock.start("plan")
    from planner.design.periods import periods_from_forecast
    routes_p50 = Path(routes[("p50", seeds[0])])
    policy = _policy(district)
    rf.write_json(run / rf.INPUTS, {**rf.read_json(run / rf.INPUTS), "policy": policy.identity()})   # what ran
    # the signals' phases as the street runs them, the incumbent file's programs, not the network's own
    street = street_of(district.network_file, district.incumbent_additional, run / "street")
    network = street.network
    from flows.commands.plan import counts_from_routes
    from planner.search.choose import choose_on_own_phases
    # the forecast as SUMO drives it: each signal's turns in the routes sampled from it
    demand = counts_from_routes(routes_p50, network, target, district.timezone, by_signal=True)
    periods = periods_from_forecast(demand, district.planning.period_boundaries, timezone=district.timezone)
    # the policy drives every signal on its own phases; its greens are one start of the search
    rollouts = _rollouts(district_dir, district, network, demand, target, periods, routes_p50, seeds[0],
                         policy, run)
    # on the plain crosses among them, the four-phase progression plan is a start of the search too
    from planner.design.candidates import four_phase_starts
    four_phase = four_phase_starts(network, district, counts_from_routes(routes_p50, network, target,
                                                                         district.timezone),
                                   target, periods, routes_p50, run / "candidates")
    choice = choose_on_own_phases(network, district, demand, target, periods, routes_p50, inputs=inputs,
                                  policy=policy.identity(), work_dir=run / "candidates", map_fn=_prefect_map,
                                  policy_greens={ro["period"]: ro["green_s"] for ro in rollouts},
                                  four_phase=four_phase, street=street,
                                  # periods one after another: side by side measured 1.43x the wall on
                                  # 2 cores (benchmarks/nightly_speed.py), the tools crowding the workers
                                  routes_p90=Path(routes[("p90", seeds[0])]) if "p90" in levels else None)
    plan = choice.plan
    plan.write(run / rf.PLAN)
    plan_to_additional(plan, network, run / rf.PLAN_SUMO, timezone=district.timezone)
    from pipeline.timing_sheets import write_plan_sheets
    write_plan_sheets(plan, network, district, run / rf.TIMING_SHEETS)   # what an engineer keys into a controller
    from planner.judge.monitor import check_file
    faults = check_file(run / rf.PLAN_SUMO, network.path, district.signal, network=network)
    rf.write_json(run / rf.MONITOR, {"plan_id": plan.plan_id, "sumo_sha256": rf.sha256_file(run / rf.PLAN_SUMO),
                                     "faults": faults})
    for fault in faults:   # the verdict refuses the plan with these; the log says so at once
        LOG.warning("conflict monitor: %s", fault)
    for name, cand in choice.candidates.items():
        cand.write(run / "candidates" / f"{name}.json")
    rf.write_json(run / rf.SCREENING, {
        "per_period": choice.per_period, "reasons": choice.reasons, "network": choice.screening,
        "refinements": choice.refinements, "kept": choice.kept, "notes": choice.notes,
        **({"policy_start": choice.policy_start} if choice.policy_start else {})})
    from planner.judge.keep_or_change import incumbent_plan
    # the street's programs as the search read them, every signal included
    incumbent_plan(network, district, target, periods, street).write(run / rf.INCUMBENT)
    n_decisions = sum(ro["n_decisions"] for ro in rollouts)
    driven = (f"{sum(r['fallbacks'] for r in rollouts)} fallbacks of {n_decisions} decisions, every signal "
              f"searched on its own phases, {len(choice.kept)} kept on its current program")
    clock.stop("plan", f"({len(periods)} periods, plan {plan.plan_id}, {driven})")

    clock.start("validate")
    reference = choice.reference
    webster = choice.candidates.get(reference) if reference else None
    # the street's WAUT switches at this day's local hours (a file of its own only on a 23- or 25-hour day)
    on_street = on_day(district.incumbent_file, district.local_day(target), run / "candidates" / "incumbent.add.xml")
    variants = {"incumbent": str(on_street), "candidate": str(run / rf.PLAN_SUMO)}
    jobs = [(v, add, lvl, s) for v, add in variants.items() for lvl in levels for s in seeds]
    if webster is not None:  # the textbook reference beside the plan, at P50
        add = plan_to_additional(webster, network, run / "candidates" / f"{reference}.add.xml",
                                 timezone=district.timezone)
        jobs += [(str(reference), str(add), "p50", s) for s in seeds]
    sims = [simulate_task.submit(district_dir, v, add, routes[(lvl, s)], lvl, s, target) for v, add, lvl, s in jobs]
    net_rows, app_rows = [], []
    for fut in sims:
        n, a = fut.result()
        net_rows.append(n)
        app_rows += a
    seal = rf.plan_seal(run, plan.plan_id)   # what was simulated: approve checks it again
    rf.write_json(run / rf.VALIDATION, {"network": net_rows, "approaches": app_rows, **seal})
    from planner.judge.verdict import judge
    verdict = judge(plan, network, district, net_rows, app_rows, programs=run / rf.PLAN_SUMO)
    verdict["notes"] = [*verdict["notes"], *choice.notes,
                        *(f"{s}: runs its current program ({why})" for s, why in sorted(choice.kept.items()))]
    rf.write_json(run / rf.VERDICT, {**verdict, **seal})
    clock.stop("validate", f"({verdict['verdict']})")

    clock.start("report")
    summary = {"run_dir": str(run), "run_id": run_id, "plan_id": plan.plan_id,
               "target_date": target.isoformat(), "verdict": verdict["verdict"],
               "reasons": verdict["reasons"], "stage_seconds": clock.seconds}
    rf.write_json(run / rf.SUMMARY, summary)
    report = _render(run)
    clock.stop("report")
    summary["stage_seconds"] = clock.seconds
    summary["report"] = str(report) if report else None
    rf.write_json(run / rf.SUMMARY, summary)
    from flows.artifacts import publish_run_artifacts
    publish_run_artifacts(run, summary, district.name)
    clock.run = None
    write_state(run, "complete", stage="report")   # before a served run pauses for the decision
    return summary


def _rollouts(district_dir: str | None, district: District, network: Network, fc: pd.DataFrame, target: dt.date,
              periods: list[tuple[str, str]], routes_p50: Path, seed: int, policy: Policy, run: Path) -> list[dict]:
    """The policy's closed-loop runs of each period's design hour (`fc`'s busiest hour in the period);
    decisions and green seconds written."""
    from planner.design.distill import design_hour
    day = district.local_day(target)
    spans = []
    for start, end in periods:
        b, e = design_hour(fc, start, end, day)
        spans.append((b, min(e, b + 60 * district.planning.rollout_minutes), f"{start}-{end}"))
    args = [(str(network.path), str(routes_p50), b, e, seed, name, policy) for b, e, name in spans]
    t_rollouts = time.perf_counter()
    if _in_flow_process(policy):
        try:
            rollouts = [rollout_task(*a) for a in args]
        finally:
            close = getattr(getattr(policy, "generator", None), "close", None)
            if close:
                close()
    else:
        rollouts = [f.result() for f in [rollout_task.submit(*a) for a in args]]
    LOG.info("policy rollouts: %.1f s (%d periods)", time.perf_counter() - t_rollouts, len(rollouts))
    with open(run / rf.DECISIONS, "w") as f:
        for ro in rollouts:
            ro["n_decisions"] = len(ro["decisions"])
            for d in ro.pop("decisions"):
                f.write(json.dumps(d, default=str) + "\n")
    rf.write_json(run / rf.ROLLOUTS, rollouts)
    return rollouts


def _render(run: Path) -> Path | None:
    """The run's own report, rendered in its report stage: it shows the verdict the run has just written."""
    from reports.render import render_report
    return render_report(run, final=True)


def _versions() -> dict[str, str]:
    from importlib.metadata import PackageNotFoundError, version
    out = {}
    for pkg in ("signalplan", "eclipse-sumo", "lightgbm", "prefect", "pandas", "pyarrow"):
        try:
            out[pkg] = version(pkg)
        except PackageNotFoundError:
            out[pkg] = "not installed"
    return out


def _flow_run_id() -> str | None:
    try:
        from prefect.runtime import flow_run
        return str(flow_run.id) if flow_run.id else None
    except Exception:
        return None


def _log_to(path: Path) -> None:
    handler = logging.FileHandler(path)
    handler.setFormatter(logging.Formatter("%(asctime)s %(levelname)s %(name)s %(message)s"))
    for name in ("prefect", "signalplan"):
        logger = logging.getLogger(name)
        if not any(getattr(h, "baseFilename", None) == handler.baseFilename for h in logger.handlers):
            logger.addHandler(handler)
    product = logging.getLogger("signalplan")
    product.setLevel(logging.INFO)
    product.propagate = False  # the terminal already shows the stage lines; the file keeps them
