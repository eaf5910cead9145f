"""The search's rule for keeping a move (the verdict's max-queue guard first, delay second), and
which signals keep the street's program."""

from __future__ import annotations

import pytest
from conftest import random_routes

from pipeline.district import SignalSettings
from planner.incumbent_search import _better, _bolder, _keep_where_better, _Probe, _street
from planner.retiming import program

GUARD = 41.8   # an incumbent's worst queue of 38 veh, plus the 10 % slack


def test_within_the_guard_a_move_must_cut_delay_and_stay_within_it():
    assert _better((190.0, 36), (200.0, 35), GUARD)
    assert not _better((199.5, 35), (200.0, 35), GUARD)      # under the 0.5 % least gain
    assert not _better((150.0, 45), (200.0, 40), GUARD)      # much less delay, but over the guard: refused
    assert _better((24.2, 10), (27.6, 9), GUARD)             # one more car on a queue of 9 is within the slack
    assert not _better((24.2, 11), (27.6, 9), GUARD)         # two more is not


def test_over_the_guard_a_move_that_brings_the_queue_down_is_kept_at_a_small_delay_cost():
    assert _better((175.0, 55), (170.0, 62), GUARD)          # the queue falls, delay rises 3 %
    assert not _better((200.0, 50), (170.0, 62), GUARD)      # delay up 18 %: not worth it
    assert _better((160.0, 62), (170.0, 62), GUARD)          # less delay, the queue no higher
    assert not _better((160.0, 64), (170.0, 62), GUARD)      # less delay, but further over the guard


def test_a_new_controller_form_may_use_the_guard_whatever_queue_the_start_had():
    # the start ran 319.6 s at a worst queue of 37: a step could raise it to 40.7 at most
    forms = [(268.6, 40), (266.2, 43), (244.8, 47), (230.0, 49)]
    assert not _better(forms[2], (319.6, 37), 48.4)
    assert _bolder(forms, 268.6, 48.4) == 2          # the least delay within the guard (49 is over it)
    assert _bolder(forms, 244.0, 48.4) is None       # none cuts the delay of the form kept
    assert _bolder([(244.8, 48.5)], 268.6, 48.4) is None


@pytest.mark.slow
def test_a_large_network_puts_back_the_signals_its_approaches_name_in_three_runs(sample_network, tmp_path):
    """Above the per-signal size the check reads each signal's own approaches: the signal whose
    retiming starves all but its first phase is put back, after one run, not one per signal: the
    street and the plan were measured on the probe's seed already, and are not run again."""
    signals = dict(sample_network.signals)
    street = {s: _street(sig) for s, sig in signals.items()}
    bad = sorted(signals)[0]
    first = signals[bad].groups[0].name
    starved = program(signals[bad], "00:00", "24:00",
                      {g.name: 90.0 if g.name == first else 0.0 for g in signals[bad].groups},
                      SignalSettings(), cycle_s=150)
    plan = {**street, bad: starved}
    probe = _Probe(sample_network, random_routes(tmp_path, 900, 1.2, 3), (0, 900), 1, tmp_path, None, [],
                   "t", "UTC")
    on_plan, on_street = probe([("plan", plan), ("street", None)])
    assert on_street[0] < on_plan[0]          # the starved signal costs the network delay
    probe.runs = 0
    kept = _keep_where_better(signals, plan, on_plan, on_street, probe, sample_network,
                              per_signal_max=len(signals) - 1)
    assert probe.runs == 1
    assert [t["trial"] for t in probe.log] == ["plan", "street", "1 signals kept together"]
    assert bad in kept and "its approaches measured" in kept[bad]
    assert set(kept) == {bad}                # its unchanged neighbours stay as they are
