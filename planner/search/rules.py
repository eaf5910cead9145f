"""The planner's rules in one place: how a design-hour run is scored, the max-queue guard, and when
a search keeps a move. Every search (`incumbent_search`, `period_search`, `tpe_search`), the screening
(`selection`) and the keep-or-change choice read them from here, so that no two of them drift apart.
"""

from __future__ import annotations

from typing import NamedTuple

WARMUP_S = 600          # simulated before a design hour, so that its queues have formed when it is measured
MIN_GAIN = 0.005        # a move must cut mean delay by this share to be kept
QUEUE_SLACK = 0.10      # and may not raise the worst queue by more than this share


def design_window(begin_s: int, end_s: int) -> tuple[int, int]:
    """The simulated span that scores a design hour: the hour and its warm-up. Run 900 s past the
    hour, as `plan` evaluates, the search chose the same plans on cologne1 and atlanta_1x5 (26.0 and
    121.0 s mean time loss over seeds 1-3, as before) at a fifth more SUMO time a trial."""
    return max(0, begin_s - WARMUP_S), end_s


class Score(NamedTuple):
    """One run's (or runs' mean) figures a search compares: mean delay and the worst queue."""

    delay_s: float
    queue_veh: float


def queue_guard(incumbent_queue_veh: float) -> float:
    """The worst queue a plan may have: the street's, plus the slack. The verdict refuses a plan
    over it, so the searches keep to it first and cut delay second."""
    return incumbent_queue_veh * (1 + QUEUE_SLACK)


def rank(score: Score | tuple[float, float], guard: float) -> tuple[float, float]:
    """A sort key: how far over the guard first, then delay."""
    delay, queue = score
    return (max(0.0, queue - guard), delay)


def cuts_delay(trial: Score | tuple[float, float], current: Score | tuple[float, float]) -> bool:
    """The trial cuts the current delay by `MIN_GAIN` and raises its worst queue by no more than the slack."""
    return trial[0] < current[0] * (1 - MIN_GAIN) and trial[1] <= current[1] * (1 + QUEUE_SLACK)


def no_worse(trial: Score | tuple[float, float], current: Score | tuple[float, float]) -> bool:
    """Less delay, the worst queue within the slack: what puts a signal back on its street program."""
    return trial[0] < current[0] and trial[1] <= current[1] * (1 + QUEUE_SLACK)


def better(trial: Score | tuple[float, float], current: Score | tuple[float, float], guard: float) -> bool:
    """The acceptance rule of a search's move. Over the guard, a move is kept when it brings the worst
    queue down at no more than the slack in added delay, or cuts delay by `MIN_GAIN` without raising
    the queue. Within the guard, when it cuts delay by `MIN_GAIN` and lets the worst queue grow by no
    more than the slack (or one vehicle), never over the guard."""
    (delay, queue), (d0, q0) = trial, current
    if q0 > guard:
        return (queue < q0 - 0.5 and delay <= d0 * (1 + QUEUE_SLACK)) or (queue <= q0 and delay < d0 * (1 - MIN_GAIN))
    # a queue is a count: on a junction whose worst queue is 9 vehicles, 10 % is less than one more car
    return delay < d0 * (1 - MIN_GAIN) and queue <= min(max(q0 * (1 + QUEUE_SLACK), q0 + 1), guard)


def boldest(scores: list[Score] | list[tuple[float, float]], delay: float, guard: float) -> int | None:
    """The score with the least delay among those within the guard that cut `delay` by `MIN_GAIN`,
    whatever the queue they started from (a new controller, not a step)."""
    ok = [k for k, (d, q) in enumerate(scores) if q <= guard and d < delay * (1 - MIN_GAIN)]
    return min(ok, key=lambda k: scores[k][0]) if ok else None


def mean_of(a: Score | tuple[float, float], b: Score | tuple[float, float]) -> Score:
    """Two runs' scores, averaged."""
    return Score((a[0] + b[0]) / 2, (a[1] + b[1]) / 2)
