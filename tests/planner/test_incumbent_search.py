"""Which signals keep the street's program in a searched plan."""

from __future__ import annotations

import pytest
from conftest import SAMPLE, random_routes

from pipeline.district import SignalSettings
from planner.design.retiming import program
from planner.search.period_search import (
    APPROACH_KEEP_RUNS,
    PER_SIGNAL_TRIALS_MAX,
    keep_back_runs,
    keep_where_better,
    street_program,
)
from planner.search.probe import Probe


@pytest.mark.slow
def test_a_large_network_puts_back_the_signals_its_approaches_name_in_three_runs(sample_network, tmp_path):
    """Above the per-signal size the check reads each signal's own approaches: the signal whose
    retiming starves all but its first phase is put back, after one run, not one per signal: the
    street and the plan were measured on the probe's seed already, and are not run again."""
    signals = dict(sample_network.signals)
    street = {s: street_program(sig) for s, sig in signals.items()}
    bad = sorted(signals)[0]
    first = signals[bad].groups[0].name
    starved = program(signals[bad], "00:00", "24:00",
                      {g.name: 90.0 if g.name == first else 0.0 for g in signals[bad].groups},
                      SignalSettings(), cycle_s=150)
    plan = {**street, bad: starved}
    probe = Probe(sample_network, random_routes(tmp_path, 900, 1.2, 3), (0, 900), 1, tmp_path, None, [],
                   "t", "UTC")
    on_plan, on_street = probe([("plan", plan), ("street", None)])
    assert on_street[0] < on_plan[0]          # the starved signal costs the network delay
    probe.runs = 0
    kept = keep_where_better(signals, plan, on_plan, on_street, probe, sample_network,
                              per_signal_max=len(signals) - 1)
    assert probe.runs == 1
    assert [t["trial"] for t in probe.log] == ["plan", "street", "1 signals kept together"]
    assert bad in kept and "its approaches measured" in kept[bad]
    assert set(kept) == {bad}                # its unchanged neighbours stay as they are


def test_the_keep_back_runs_a_trial_per_signal_only_where_the_walk_keeps_as_many_runs():
    """Nine signals with 20 runs left: a run each and one together, and the walk keeps 10; with 19
    left, or thirteen signals, the signals' own approaches decide in one run."""
    assert keep_back_runs(1, 0) == (PER_SIGNAL_TRIALS_MAX, 0)
    assert keep_back_runs(9, 20) == (PER_SIGNAL_TRIALS_MAX, 10)
    assert keep_back_runs(9, 19) == (0, APPROACH_KEEP_RUNS)
    assert keep_back_runs(PER_SIGNAL_TRIALS_MAX + 1, 1000) == (0, APPROACH_KEEP_RUNS)


def _process_map(fn, items):
    """Every run in a worker process, as the nightly's task runner sends them."""
    from concurrent.futures import ProcessPoolExecutor
    with ProcessPoolExecutor(max_workers=2) as pool:
        return list(pool.map(fn, list(items)))


@pytest.mark.slow
def test_periods_searched_side_by_side_give_the_plans_and_trials_of_one_after_another(sample_network, tmp_path):
    """The nightly searches its periods at once so the workers stay busy while one period runs
    SUMO's tools; each period's search is its own, so the plans, the trials and their order are
    those of the periods searched one after another."""
    import datetime as dt

    from flows.commands.plan import counts_from_routes
    from pipeline.district import load_district
    from planner.search.incumbent_search import search_network
    from planner.search.selection import side_by_side

    district = load_district(str(SAMPLE))
    day = dt.date(2026, 10, 19)
    routes = random_routes(tmp_path, 1800, 1.5, 3)
    demand = counts_from_routes(routes, sample_network, day, "UTC", by_signal=True)
    periods = [("00:00", "00:15"), ("00:15", "24:00")]
    found = {at_once: search_network(sample_network, district, demand, day, periods, routes,
                                     tmp_path / f"search-{at_once}", budget_runs=4, map_fn=_process_map,
                                     periods_at_once=at_once)
             for at_once in (1, 2)}
    one, two = found[1], found[2]
    assert [(t["period"], t["trial"], t["mean_delay_s"]) for t in one.trials] == \
        [(t["period"], t["trial"], t["mean_delay_s"]) for t in two.trials]
    assert {t["period"] for t in one.trials} == {"0000", "0015"}
    assert {k: p.plan_id for k, p in one.plans.items()} == {k: p.plan_id for k, p in two.plans.items()}
    assert one.notes == two.notes and one.kept == two.kept
    with pytest.raises(ValueError, match="only through a map_fn"):
        search_network(sample_network, district, demand, day, periods, routes, tmp_path / "no-map",
                       budget_runs=4, periods_at_once=2)
    assert side_by_side(lambda k: k * k, range(5), 3) == [0, 1, 4, 9, 16]
