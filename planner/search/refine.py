"""SUMO-in-the-loop refinement of a plan: a small pattern search over cycle and splits per period.

Each period is judged on its own design hour (with a warm-up), so a change to one period is
measured where it matters and periods are searched side by side in parallel processes. A
period's state is four numbers applied to the starting plan's programs: cycle change, green
moved from the cross street to the arterial, green moved from throughs to lefts, and the
progression speed of the green wave (when the plan is coordinated). Each round tries one step
up and down in every direction for the periods with the most total delay (design-hour delay
times the period's forecast volume), keeps the best move
that lowers mean delay without raising the worst queue, and halves the steps of a period where
nothing helps. The budget counts SUMO runs.
"""

from __future__ import annotations

import datetime as dt
from dataclasses import dataclass, replace
from pathlib import Path

import pandas as pd

from pipeline.district import District
from pipeline.network import Network
from pipeline.plan import IntersectionPlan, PeriodProgram, Plan
from pipeline.sumo.programs import plan_to_additional
from planner.design.actuation import factor_of, with_ranges
from planner.design.distill import design_hour
from planner.design.offsets import align_arterials, arterials, coordinate_period
from planner.design.progression import cross_flows, through_flows
from planner.design.synthesis import DesignFlows, design_flows, greens_of, program_from_greens
from planner.judge.constraints import program_minimum_greens
from planner.search.rules import cuts_delay, design_window
from planner.search.selection import MapFn, SimJob, loads, parallel_map, scratch_dir, simulate_job

MIN_SHARE_OF_DELAY = 0.05   # periods with less of the day's total delay are left as they are


@dataclass(frozen=True)
class Knobs:
    """What the search changes in one period, relative to the starting plan."""

    cycle_s: int = 0
    arterial_s: int = 0     # green moved from NTST to ETWT
    left_s: int = 0         # green moved from each through phase to its left phase
    speed: float = 1.0      # progression speed factor of the green wave


@dataclass(frozen=True)
class Steps:
    cycle_s: int = 10
    arterial_s: int = 4
    left_s: int = 2
    speed: float = 0.1

    def halved(self) -> Steps:
        return Steps(max(self.cycle_s // 2, 5), max(self.arterial_s // 2, 2), max(self.left_s // 2, 1),
                     max(self.speed / 2, 0.05))

    @property
    def finest(self) -> bool:
        return self == self.halved()


def moves(k: Knobs, s: Steps, coordinated: bool) -> list[Knobs]:
    """One step up and down along every direction of the search."""
    out = [replace(k, cycle_s=k.cycle_s + s.cycle_s), replace(k, cycle_s=k.cycle_s - s.cycle_s),
           replace(k, arterial_s=k.arterial_s + s.arterial_s), replace(k, arterial_s=k.arterial_s - s.arterial_s),
           replace(k, left_s=k.left_s + s.left_s), replace(k, left_s=k.left_s - s.left_s)]
    if coordinated:
        out += [replace(k, speed=round(k.speed + s.speed, 3)), replace(k, speed=round(k.speed - s.speed, 3))]
    return out


def apply_knobs(programs: dict[str, PeriodProgram], k: Knobs, network: Network, district: District,
                design: dict[str, DesignFlows], coordinated: bool) -> dict[str, PeriodProgram]:
    """One period's programs with the knobs turned, rebuilt within the constraints."""
    out = {}
    for iid, prog in programs.items():
        g = {p: float(v) for p, v in greens_of(prog).items()}
        g["ETWT"] += k.arterial_s
        g["NTST"] -= k.arterial_s
        for through, left in (("ETWT", "ELWL"), ("NTST", "NLSL")):
            g[through] -= k.left_s
            g[left] += k.left_s
        cycle = min(max(prog.cycle_s + k.cycle_s, district.signal.min_cycle_s), district.signal.max_cycle_s)
        if coordinated:   # a longer coordinated cycle is bought for the green wave: its slack goes to the arterial
            g["ETWT"] += max(0, cycle - prog.cycle_s)
        new = program_from_greens(network.intersections[iid], prog.start, prog.end, g, district.signal,
                                  cycle_s=cycle, offset_s=prog.offset_s)
        if prog.actuated:   # the greens the controller starts from move; each maximum moves with its green
            mins = program_minimum_greens(new, network.intersections[iid], district.signal)
            new = with_ranges(new, mins, district.signal.max_cycle_s, factor_of(prog), prog.detector_gap_s)
        out[iid] = new
    if coordinated and not any(p.actuated for p in out.values()):   # actuated signals run free
        out = coordinate_period(network, out, district.signal, through_flows(design), speed_factor=k.speed)
        out = align_arterials(network, arterials(network), out, cross_flows(design))
    return out


def refine(plan: Plan, network: Network, district: District, forecast: pd.DataFrame, target_date: dt.date,
           routes_p50: Path, *, budget_runs: int | None = None, seeds: tuple[int, ...] | None = None,
           coordinated: bool = True, map_fn: MapFn | None = None, work_dir: Path | None = None,
           name: str = "refined") -> tuple[Plan, list[dict]]:
    """The plan after a budgeted search, and every evaluation made (period, knobs, metrics)."""
    budget = district.planning.refine_budget_runs if budget_runs is None else budget_runs
    seeds = tuple(seeds or district.planning.seeds[:1])
    work = Path(work_dir) if work_dir else scratch_dir("signalplan-refine-")
    work.mkdir(parents=True, exist_ok=True)
    day = district.local_day(target_date)
    base = {ip.intersection_id: list(ip.periods) for ip in plan.intersections}
    n_periods = len(next(iter(base.values())))
    period_programs = [{i: ps[k] for i, ps in base.items()} for k in range(n_periods)]
    windows, design, volumes = [], [], []
    t = (forecast["interval_start"] - day.midnight).dt.total_seconds()
    for progs in period_programs:
        p0 = next(iter(progs.values()))
        b, e = design_hour(forecast, p0.start, p0.end, day)
        s0, e0 = day.span_s(p0.start, p0.end)
        volumes.append(float(forecast["p50"][(t >= s0) & (t < e0)].sum()))
        windows.append(design_window(b, e))
        design.append({iid: design_flows(forecast, iid, s0, e0, day.midnight) for iid in progs})
    history: list[dict] = []
    counter = iter(range(10 ** 9))

    def run_batch(trials: list[tuple[int, Knobs]]) -> list[tuple[float, float, float]]:
        jobs = []
        for k, knobs in trials:
            progs = apply_knobs(period_programs[k], knobs, network, district, design[k], coordinated)
            trial = _with_period(plan, k, progs, name)
            add = plan_to_additional(trial, network, work / f"trial-{next(counter)}.add.xml",
                                     timezone=district.timezone)
            for seed in seeds:
                jobs.append(SimJob(str(network.path), str(routes_p50), loads(network, [str(add)]),
                                   *windows[k], seed, {}))
        rows = [n for n, _ in parallel_map(simulate_job, jobs, map_fn)]
        out = []
        for t, (k, knobs) in enumerate(trials):
            mine = rows[t * len(seeds):(t + 1) * len(seeds)]
            delay = sum(r["mean_delay_s"] for r in mine) / len(mine)
            queue = sum(r["queue_max_veh"] for r in mine) / len(mine)
            vehicles = sum(r["vehicles_loaded"] for r in mine) / len(mine)
            history.append({"period": f"{period_programs[k][next(iter(base))].start}", "knobs": knobs.__dict__,
                            "mean_delay_s": delay, "queue_max_veh": queue, "vehicles": vehicles})
            out.append((delay, queue, vehicles))
        return out

    per_trial = len(seeds)
    if budget < n_periods * per_trial:
        return plan, history
    best = [Knobs() for _ in range(n_periods)]
    scores = run_batch([(k, best[k]) for k in range(n_periods)])
    budget -= n_periods * per_trial
    # a period's weight is its design-hour delay times the whole period's forecast volume
    weight = [scores[k][0] * volumes[k] for k in range(n_periods)]
    total = sum(weight) or 1.0
    steps = [Steps() for _ in range(n_periods)]
    active = sorted((k for k in range(n_periods) if weight[k] / total >= MIN_SHARE_OF_DELAY), key=lambda k: -weight[k])
    def programs(k: int, knobs: Knobs) -> dict[str, PeriodProgram]:
        return apply_knobs(period_programs[k], knobs, network, district, design[k], coordinated)

    def shrink(k: int) -> None:
        if steps[k].finest:
            active.remove(k)
        else:
            steps[k] = steps[k].halved()

    while active and budget >= per_trial:
        trials: list[tuple[int, Knobs]] = []
        shrunk = False
        for k in list(active):
            current = programs(k, best[k])
            # a move the constraints absorb (green already at its minimum) would spend a run on nothing
            fresh = [m for m in moves(best[k], steps[k], coordinated) if programs(k, m) != current]
            if not fresh:
                shrink(k)
                shrunk = True
            for m in fresh:
                if budget >= per_trial * (len(trials) + 1):
                    trials.append((k, m))
        if not trials:
            if shrunk:
                continue
            break
        budget -= per_trial * len(trials)
        results = run_batch(trials)
        for k in list(active):
            mine = [(r, m) for (kk, m), r in zip(trials, results) if kk == k]
            d0, q0, _ = scores[k]
            good = [(r, m) for r, m in mine if cuts_delay((r[0], r[1]), (d0, q0))]
            if good:
                r, m = min(good, key=lambda x: x[0][0])
                best[k], scores[k] = m, r
            elif mine:
                shrink(k)
    final = plan
    for k in range(n_periods):
        final = _with_period(final, k, apply_knobs(period_programs[k], best[k], network, district, design[k],
                                                   coordinated), name)
    notes = (*plan.notes, f"refined in SUMO from {plan.name}: {len(history)} evaluations of period design hours")
    return replace(final, name=name, notes=notes), history


def _with_period(plan: Plan, k: int, programs: dict[str, PeriodProgram], name: str) -> Plan:
    """The plan with period k of every intersection replaced."""
    inters = []
    for ip in plan.intersections:
        periods = list(ip.periods)
        if ip.intersection_id in programs:
            periods[k] = programs[ip.intersection_id]
        inters.append(IntersectionPlan(ip.intersection_id, tuple(periods)))
    return replace(plan, name=name, intersections=tuple(inters))
