"""The planner's rules: the max-queue guard first, delay second, in every search and screening."""

from __future__ import annotations

from planner.search.rules import QUEUE_SLACK, Score, better, boldest, cuts_delay, mean_of, no_worse, queue_guard, rank
from planner.search.selection import select_plan

GUARD = 41.8   # an incumbent's worst queue of 38 veh, plus the 10 % slack


def test_within_the_guard_a_move_must_cut_delay_and_stay_within_it():
    assert better((190.0, 36), (200.0, 35), GUARD)
    assert not better((199.5, 35), (200.0, 35), GUARD)      # under the 0.5 % least gain
    assert not better((150.0, 45), (200.0, 40), GUARD)      # much less delay, but over the guard: refused
    assert better((24.2, 10), (27.6, 9), GUARD)             # one more car on a queue of 9 is within the slack
    assert not better((24.2, 11), (27.6, 9), GUARD)         # two more is not


def test_over_the_guard_a_move_that_brings_the_queue_down_is_kept_at_a_small_delay_cost():
    assert better((175.0, 55), (170.0, 62), GUARD)          # the queue falls, delay rises 3 %
    assert not better((200.0, 50), (170.0, 62), GUARD)      # delay up 18 %: not worth it
    assert better((160.0, 62), (170.0, 62), GUARD)          # less delay, the queue no higher
    assert not better((160.0, 64), (170.0, 62), GUARD)      # less delay, but further over the guard


def test_a_new_controller_form_may_use_the_guard_whatever_queue_the_start_had():
    # the start ran 319.6 s at a worst queue of 37: a step could raise it to 40.7 at most
    forms = [(268.6, 40), (266.2, 43), (244.8, 47), (230.0, 49)]
    assert not better(forms[2], (319.6, 37), 48.4)
    assert boldest(forms, 268.6, 48.4) == 2          # the least delay within the guard (49 is over it)
    assert boldest(forms, 244.0, 48.4) is None       # none cuts the delay of the form kept
    assert boldest([(244.8, 48.5)], 268.6, 48.4) is None



def test_the_guard_is_the_incumbents_worst_queue_plus_the_slack_and_ranks_before_delay():
    assert queue_guard(38) == 38 * (1 + QUEUE_SLACK)
    # a plan over the guard ranks behind every plan within it, whatever its delay
    scores = [Score(150.0, 45), Score(200.0, 40), Score(190.0, 41)]
    assert min(scores, key=lambda s: rank(s, GUARD)) == Score(190.0, 41)
    assert mean_of((10.0, 4), (20.0, 6)) == Score(15.0, 5.0)


def test_a_step_and_a_street_program_put_back_follow_the_same_slack():
    assert cuts_delay((99.0, 11), (100.0, 10))
    assert not cuts_delay((99.8, 10), (100.0, 10))        # under the least gain
    assert not cuts_delay((90.0, 11.5), (100.0, 10))      # the queue over the slack
    assert no_worse((99.8, 11), (100.0, 10)) and not no_worse((99.8, 11.5), (100.0, 10))


def test_the_screening_uses_the_same_guard_as_the_search():
    rows = {"incumbent": [{"mean_delay_s": 100.0, "queue_max_veh": 20}],
            "a": [{"mean_delay_s": 60.0, "queue_max_veh": queue_guard(20) + 0.5}],
            "b": [{"mean_delay_s": 80.0, "queue_max_veh": queue_guard(20)}]}
    name, reasons = select_plan(rows)
    assert name == "b" and "above the queue guard" in " ".join(reasons)
