"""The plan choice: every signal on its own phases by the one search (`choose_on_own_phases`), the
nightly's and, through `planner.judge.keep_or_change`, `plan`'s. The four-phase plans of the plain
crosses are starts of that search, not a planner of their own: the four-phase planner (per-period
screening of four-phase candidates, composition, refinement) measured 74.7 s P50 mean delay on the
sample district's forecast day against the one search's 67.5 s, and was retired.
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
from pipeline.plan import Plan
from pipeline.street import Street
from planner.design.candidates import assert_safe
from planner.search.selection import MapFn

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
