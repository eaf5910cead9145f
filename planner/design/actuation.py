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
import xml.etree.ElementTree as ET
from collections import Counter
from collections.abc import Mapping, Sequence
from collections.abc import Set as AbstractSet
from dataclasses import replace
from pathlib import Path

from pipeline.plan import PeriodProgram
from pipeline.signals import PED_PHASE, Signal

FIXED_PHASES = (PED_PHASE,)   # an exclusive walk has no vehicle detector to end it: it stays fixed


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
    return prog.with_phases(tuple(phases), detector_gap_s=detector_gap_s if ranged else None)


def fixed(prog: PeriodProgram) -> PeriodProgram:
    """The program with every green fixed at its nominal length."""
    return replace(prog, detector_gap_s=None, passing_all_red_s=0, max_gap_s=None, phases=tuple(
        replace(p, min_green_s=None, max_green_s=None, skippable=False) for p in prog.phases))


def with_skipping(prog: PeriodProgram, needed: AbstractSet[str], all_red_s: int) -> PeriodProgram:
    """Every actuated green skippable but those `needed` (the only green of some link), a change
    that passes over them holding a foe of each link it ends red for at least `all_red_s`.

    SUMO's actuated controller then chooses among the next green and the skippable ones after it by
    the detectors with a vehicle waiting: a skippable green is passed over when none waits for it,
    or when fewer of its detectors have one waiting than a later green's, and a detector that has
    waited 180 s (its `inactive-threshold`) brings the sequence back round to it. On cologne1 the
    street's four phases actuated measured 32.0 s mean time loss, and 21.6 s with the protected
    left-turn phases skippable (3 seeds; max-pressure 20.9 s); on kn-hz, where every link is green
    in two of eight phases, 30.6 s against 73.2 s, so the search keeps it only where it measures
    better."""
    phases = tuple(replace(p, skippable=p.actuated and p.name not in needed) for p in prog.phases)
    return prog.with_phases(phases, all_red_s)


def factor_of(prog: PeriodProgram) -> float:
    """The largest maximum-over-green of the program's actuated greens (0 for a fixed program)."""
    return max((p.max_green_s / p.green_s for p in prog.phases if p.max_green_s and p.green_s), default=0.0)


def blind_lanes(sig: Signal, names: Sequence[str]) -> dict[str, frozenset[str]]:
    """For each green of a program (its groups `names`, in order), the lanes it serves that cannot
    extend it.

    SUMO's actuated controller lets a lane's detector extend a green only when every link from that
    lane is green in it: a permissive `g` counts only where it is never a priority green, or is a
    U-turn, and the lane has a priority green too, or where its road has a single lane; and a detector
    whose lane leads on to another detected lane of the signal needs that lane's links green as well
    (`MSActuatedTrafficLightLogic::init`). A shared through-and-left lane whose left turn has its own
    protected phase extends neither phase, so each ends at its minimum however long that lane's
    queue: on a random netgenerate network the heaviest approach of a six-leg junction waited 163 s
    a vehicle. A link green in every phase (a right turn that never stops) makes no lane blind."""
    states = {n: sig.group(n).green_state for n in names}
    vehicle = [lk for lk in sig.links if not lk.crossing_m]
    lane_of = {lk.index: lk.from_lane for lk in vehicle}
    links_of: dict[str, list[int]] = {}
    for lk in vehicle:
        links_of.setdefault(lk.from_lane, []).append(lk.index)
    never_major = {i for i in lane_of if all(st[i] != "G" for st in states.values())}
    u_turn = {lk.index for lk in vehicle if lk.direction == "t"}
    one_lane = {lk.index for lk in vehicle if lk.from_edge in sig.one_lane_edges}
    always = {i for i in lane_of if all(st[i] in "Gg" for st in states.values())}
    onward = {ln: {lk.to_lane for lk in vehicle if lk.from_lane == ln and lk.direction != "t"} & set(links_of)
              for ln in links_of}
    out = {}
    for name, st in states.items():
        major = {ln for ln, idx in links_of.items() if any(st[i] == "G" for i in idx)}
        green = {i for i in lane_of if st[i] == "G" or (st[i] == "g" and (
            (i in never_major or i in u_turn) and lane_of[i] in major or i in one_lane))}
        usable = {ln for ln, idx in links_of.items() if all(i in green for i in idx)}
        usable = {ln for ln in usable if onward[ln] <= usable}
        out[name] = frozenset(lane_of[i] for i in lane_of
                              if st[i] in "Gg" and i not in always and lane_of[i] not in usable)
    return out


def lane_flows(signals: Mapping[str, Signal], vehicles: Path) -> dict[str, float]:
    """Vehicles per hour on each signal's incoming lanes in a design hour's routes: each movement's
    vehicles shared evenly among the lanes it may use."""
    lanes: dict[tuple[str, str], set[str]] = {}
    for sig in signals.values():
        for lk in sig.links:
            if not lk.crossing_m:
                lanes.setdefault((lk.from_edge, lk.to_edge), set()).add(lk.from_lane)
    moves: Counter[tuple[str, str]] = Counter()
    for _, el in ET.iterparse(vehicles):
        if el.tag == "route" and el.get("edges"):
            route = (el.get("edges") or "").split()
            moves.update(m for m in zip(route, route[1:]) if m in lanes)
        if el.tag == "vehicle":
            el.clear()
    out: dict[str, float] = {}
    for move, n in moves.items():
        for ln in lanes[move]:
            out[ln] = out.get(ln, 0.0) + n / len(lanes[move])
    return out
