"""The search's rule for keeping a move: the verdict's max-queue guard first, delay second."""

from __future__ import annotations

from planner.incumbent_search import _better

GUARD = 41.8   # an incumbent's worst queue of 38 veh, plus the 10 % slack


def test_within_the_guard_a_move_must_cut_delay_and_stay_within_it():
    assert _better((190.0, 36), (200.0, 35), GUARD)
    assert not _better((199.5, 35), (200.0, 35), GUARD)      # under the 0.5 % least gain
    assert not _better((150.0, 45), (200.0, 40), GUARD)      # much less delay, but over the guard: refused


def test_over_the_guard_a_move_that_brings_the_queue_down_is_kept_at_a_small_delay_cost():
    assert _better((175.0, 55), (170.0, 62), GUARD)          # the queue falls, delay rises 3 %
    assert not _better((200.0, 50), (170.0, 62), GUARD)      # delay up 18 %: not worth it
    assert _better((160.0, 62), (170.0, 62), GUARD)          # less delay, the queue no higher
    assert not _better((160.0, 64), (170.0, 62), GUARD)      # less delay, but further over the guard
