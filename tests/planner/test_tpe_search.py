"""The TPE stage of the cycle and split search: optuna's sampler on a landscape whose best cycle
is far from where the walk ended, its start measured first, its queue guard and its budget."""

from __future__ import annotations

from pipeline.district import SignalSettings
from planner.design.retiming import greens, incumbent_program
from planner.search.tpe_search import tpe_search

SETTINGS = SignalSettings()


def _start(sample_network):
    sid, sig = sorted(sample_network.signals.items())[0]
    prog = incumbent_program(sig, "00:00", "24:00")
    return {sid: sig}, {sid: prog.cycle_s}, {sid: {k: float(v) for k, v in greens(prog).items()}}


def test_tpe_finds_a_far_cycle_within_its_budget(sample_network):
    signals, cycles, splits = _start(sample_network)
    sid = next(iter(signals))
    best_cycle = SETTINGS.max_cycle_s - 10          # far from the start's cycle
    seen: list[int] = []

    def evaluate(trials):
        out = []
        for _name, cyc, _spl in trials:
            seen.append(cyc[sid])
            out.append((20.0 + abs(cyc[sid] - best_cycle) * 0.5, 10.0))
        return out

    start_score = (20.0 + abs(cycles[sid] - best_cycle) * 0.5, 10.0)
    found = tpe_search(signals, cycles, splits, start_score, evaluate, SETTINGS, budget=16, seed=1)
    assert seen[0] == min(SETTINGS.max_cycle_s, max(SETTINGS.min_cycle_s, cycles[sid]))   # the start first
    assert found.runs == len(seen) == 16
    assert found.name is not None and found.score[0] < start_score[0] * 0.8
    assert abs(found.cycles[sid] - best_cycle) < abs(cycles[sid] - best_cycle)
    assert all(SETTINGS.min_cycle_s <= c <= SETTINGS.max_cycle_s for c in seen)
    assert set(found.splits[sid]) == set(splits[sid])       # the signal's groups, none added or left out


def test_a_trial_over_the_queue_guard_never_replaces_the_start(sample_network):
    signals, cycles, splits = _start(sample_network)

    def evaluate(trials):        # every trial has less delay, but a queue 50 % over the start's
        return [(5.0, 15.0) for _ in trials]

    found = tpe_search(signals, cycles, splits, (30.0, 10.0), evaluate, SETTINGS, budget=4, seed=1)
    assert found.name is None and found.score == (30.0, 10.0) and found.runs == 4
