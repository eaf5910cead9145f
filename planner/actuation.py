"""Actuated greens: each green of a program given a range, from its minimum to a multiple of its
fixed length, that the controller ends early when its approaches' detectors see a gap.

A fixed-time program serves the design hour's average; a green that ends when its queue has gone
gives the time to the other approaches on every cycle where arrivals run light, which is where
adaptive control beats fixed time. On atlanta_1x5 the street's own phases actuated up to 3x
measured 117 s mean time loss against 210 s fixed (SUMO's `actuated` controller).

The detectors are where the street has them: an actuated incumbent's own `detector-gap`, else
SUMO's default position. Moving them is not searched: with the maximums capped to the longest
cycle, detectors 1 s instead of 2 s ahead of the stop line measured within 1 % on the design
hours of all six shared networks, and worse on five (`benchmarks/plan_quality_networks.py`).
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from collections.abc import Set as AbstractSet
from dataclasses import replace

from pipeline.plan import PeriodProgram

FIXED_PHASES = ("PED",)   # an exclusive walk has no vehicle detector to end it: it stays fixed


def with_ranges(prog: PeriodProgram, mins: Mapping[str, int], max_cycle_s: int, factor: float,
                detector_gap_s: float | None = None) -> PeriodProgram:
    """Each green from its minimum to `factor` times its fixed length, on detectors `detector_gap_s`
    ahead of the stop line (None: SUMO's position). The maximums are scaled down, never below the
    fixed greens, so that a cycle of every green at its maximum stays within `max_cycle_s` (or the
    program's own cycle where that is longer)."""
    change = sum(p.yellow_s + p.all_red_s for p in prog.phases)
    room = max(max_cycle_s, prog.cycle_s) - change
    want = {p.name: p.green_s if p.name in FIXED_PHASES else max(p.green_s, round(p.green_s * factor))
            for p in prog.phases}
    extra = sum(want[p.name] - p.green_s for p in prog.phases)
    fit = min(1.0, (room - sum(p.green_s for p in prog.phases)) / extra) if extra > 0 else 1.0
    phases = []
    for p in prog.phases:
        lo = min(mins.get(p.name, p.green_s), p.green_s)
        hi = p.green_s + math.floor((want[p.name] - p.green_s) * fit)
        phases.append(replace(p, min_green_s=lo, max_green_s=hi) if hi > lo and p.name not in FIXED_PHASES
                      else replace(p, min_green_s=None, max_green_s=None, skippable=False))
    ranged = any(p.actuated for p in phases)
    return replace(prog, phases=tuple(phases), detector_gap_s=detector_gap_s if ranged else None)


def fixed(prog: PeriodProgram) -> PeriodProgram:
    """The program with every green fixed at its nominal length."""
    return replace(prog, detector_gap_s=None, phases=tuple(
        replace(p, min_green_s=None, max_green_s=None, skippable=False) for p in prog.phases))


def with_skipping(prog: PeriodProgram, needed: AbstractSet[str]) -> PeriodProgram:
    """Every actuated green skippable but those `needed` (the only green of some link).

    SUMO's actuated controller then chooses among the next green and the skippable ones after it by
    the detectors with a vehicle waiting: a skippable green is passed over when none waits for it,
    or when fewer of its detectors have one waiting than a later green's, and a detector that has
    waited 180 s (its `inactive-threshold`) brings the sequence back round to it. On cologne1 the
    street's four phases actuated measured 32.0 s mean time loss, and 21.6 s with the protected
    left-turn phases skippable (3 seeds; max-pressure 20.9 s); on kn-hz, where every link is green
    in two of eight phases, 30.6 s against 73.2 s, so the search keeps it only where it measures
    better."""
    return replace(prog, phases=tuple(replace(p, skippable=p.actuated and p.name not in needed)
                                      for p in prog.phases))


def factor_of(prog: PeriodProgram) -> float:
    """The largest maximum-over-green of the program's actuated greens (0 for a fixed program)."""
    return max((p.max_green_s / p.green_s for p in prog.phases if p.max_green_s and p.green_s), default=0.0)
