"""The plan choice: every signal on its own phases by the one search (`choose_on_own_phases`, what the
nightly runs), or on the paper's four phases (`choose_plan`, `plan --four-phase`).

On the four phases each period's programs run independently under WAUT switching, so the choice is
made per period: the coordinated candidates (Webster + offsets, Webster on a progression cycle, policy-distilled +
offsets) and the incumbent are simulated on the period's design hour, the best within the
max-queue guard wins that period, and the day's plan is the composition, refined within the
configured budget of SUMO runs. The uncoordinated twins are kept with the run but not screened:
on the arterial districts this product plans, offsets took 17-20 % off their delay, and each
screened variant costs one SUMO run per period.
"""

from __future__ import annotations

import datetime as dt
import logging
import time
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path

import pandas as pd

from pipeline.district import District
from pipeline.network import Network
from pipeline.plan import IntersectionPlan, Plan
from pipeline.street import Street
from pipeline.sumo.programs import on_day
from planner.design.candidates import assert_safe, build_candidates, is_coordinated, is_screened
from planner.design.distill import design_hour
from planner.search.refine import refine
from planner.search.rules import design_window
from planner.search.selection import MapFn, by_variant, evaluate_windows, select_plan

CHOSEN = "candidate"
LOG = logging.getLogger("signalplan.plan")


@dataclass
class Choice:
    """The chosen plan with the evidence: every candidate and how each period was decided."""

    plan: Plan
    candidates: dict[str, Plan]
    screening: list[dict] = field(default_factory=list)   # network rows tagged with the period
    per_period: dict[str, str] = field(default_factory=dict)  # period -> winning candidate
    reasons: dict[str, list[str]] = field(default_factory=dict)
    refinements: list[dict] = field(default_factory=list)
    reference: str | None = "webster+offsets"   # the textbook plan validated beside the chosen one
    kept: dict[str, str] = field(default_factory=dict)    # signal -> why it runs its current program
    notes: list[str] = field(default_factory=list)
    policy_start: str | None = None   # the search's trial that is the policy's rollout greens, if it had one


def compose(candidates: dict[str, Plan], per_period: dict[str, str], periods: list[tuple[str, str]],
            name: str = CHOSEN) -> Plan:
    """One plan taking each period's programs from the candidate that won that period."""
    first = next(iter(candidates.values()))
    inters = []
    for ip in first.intersections:
        progs = []
        for k, (start, end) in enumerate(periods):
            winner = candidates[per_period[f"{start}-{end}"]]
            progs.append(winner.intersection(ip.intersection_id).periods[k])
        inters.append(IntersectionPlan(ip.intersection_id, tuple(progs)))
    sources = ", ".join(f"{p} from {v}" for p, v in per_period.items())
    return Plan(district=first.district, target_date=first.target_date, name=name, inputs=first.inputs,
                policy=first.policy, intersections=tuple(inters),
                notes=(f"periods: {sources}",))


def choose_plan(network: Network, district: District, forecast: pd.DataFrame, target_date: dt.date,
                periods: list[tuple[str, str]], routes_p50: Path,
                green_by_period: dict[str, dict[str, dict[str, float]]], *, inputs: dict[str, str],
                policy: dict, work_dir: Path, map_fn: MapFn | None = None) -> Choice:
    """Candidates, per-period screening against the incumbent, composition, refinement."""
    work_dir.mkdir(parents=True, exist_ok=True)
    t0 = time.perf_counter()
    candidates = build_candidates(network, district, forecast, target_date, periods, routes_p50,
                                  green_by_period, inputs=inputs, policy=policy, work_dir=work_dir)
    day = district.local_day(target_date)
    seed = district.planning.seeds[0]
    choice = Choice(plan=next(iter(candidates.values())), candidates=candidates)
    screened = {k: v for k, v in candidates.items() if is_screened(k)} or candidates
    incumbent = district.incumbent_additional
    if incumbent is not None:   # the street's switch times at this day's local hours
        incumbent = on_day(incumbent, day, work_dir / "incumbent-on-day.add.xml")
    variants = {"incumbent": incumbent, **screened}
    windows = {}
    for start, end in periods:
        b, e = design_hour(forecast, start, end, day)
        windows[f"{start}-{end}"] = design_window(b, e)
    t1 = time.perf_counter()
    rows, _ = evaluate_windows(variants, network, {"p50": routes_p50}, [seed], windows, work_dir / "screen", map_fn,
                                 timezone=district.timezone)
    t2 = time.perf_counter()
    choice.screening = rows
    for label in windows:
        winner, why = select_plan(by_variant(r for r in rows if r["period"] == label))
        choice.per_period[label], choice.reasons[label] = winner, why
    composed = compose(screened, choice.per_period, periods)
    refined, evaluations = refine(composed, network, district, forecast, target_date, routes_p50,
                                  coordinated=any(is_coordinated(v) for v in choice.per_period.values()),
                                  map_fn=map_fn, work_dir=work_dir / "refine", name=CHOSEN)
    choice.refinements = evaluations
    LOG.info("plan choice: candidates %.1f s, screening %.1f s (%d runs), refinement %.1f s (%d runs)",
             t1 - t0, t2 - t1, len(rows), time.perf_counter() - t2, len(evaluations))
    choice.plan = Plan(district=refined.district, target_date=refined.target_date, name=CHOSEN,
                       inputs=inputs, policy=policy, intersections=refined.intersections,
                       notes=composed.notes + (f"refined within {district.planning.refine_budget_runs} "
                                               f"SUMO runs ({len(evaluations)} evaluations)",))
    assert_safe(choice.plan, network, district)
    return choice


def choose_on_own_phases(network: Network, district: District, demand: pd.DataFrame, target_date: dt.date,
                         periods: list[tuple[str, str]], routes_p50: Path, *, inputs: dict[str, str],
                         policy: dict, work_dir: Path, map_fn: MapFn | None = None,
                         policy_greens: Mapping[str, Mapping[str, Mapping[str, float]]] | None = None,
                         four_phase: Mapping[str, Plan] | None = None, routes_p90: Path | None = None,
                         street: Street | None = None, periods_at_once: int = 1) -> Choice:
    """Every signal of any shape planned on its incumbent's own phases by `plan`'s search
    (`planner.search.incumbent_search`) on each period's design hour of the forecast demand; the policy's
    rollout greens per period (`policy_greens`) and the `four_phase` plans are starts of the search. A
    period whose counts load the street near its capacity is searched on `routes_p90` where given:
    loops count what a signal serves, and the demand queued behind it is unseen. Where the street
    switches patterns by time of day, each period is searched against its own (`street`). Through a
    `map_fn`, `periods_at_once` periods are searched side by side (`search_network`)."""
    from planner.judge.keep_or_change import kept_as_is
    from planner.search.incumbent_search import CANDIDATE, COORDINATED, POLICY_GREENS, WEBSTER, search_network
    from planner.search.probe import design_hour_runs
    t0 = time.perf_counter()
    frozen = kept_as_is(network)
    search = search_network(network, district, demand, target_date, periods, routes_p50, work_dir / "search",
                            budget_runs=district.planning.refine_budget_runs, map_fn=map_fn, frozen=set(frozen),
                            policy_greens=policy_greens, four_phase=four_phase, counted=True, high=routes_p90,
                            street=street, periods_at_once=periods_at_once)
    LOG.info("plan search on the signals' own phases: %.1f s (%d design-hour runs)",
             time.perf_counter() - t0, design_hour_runs(search.trials))
    found = search.plans[CANDIDATE]
    plan = Plan(district=found.district, target_date=found.target_date, name=CHOSEN, inputs=inputs, policy=policy,
                intersections=found.intersections, notes=found.notes)
    assert_safe(plan, network, district)
    reference = COORDINATED if len(network.signals) > 1 else WEBSTER
    candidates = {k: v for k, v in search.plans.items() if k != CANDIDATE}
    started = any(t["trial"] == POLICY_GREENS for t in search.trials)
    return Choice(plan=plan, candidates=candidates, screening=search.trials, reference=reference,
                  kept={**frozen, **search.kept}, notes=list(search.notes),
                  policy_start=POLICY_GREENS if started else None)
