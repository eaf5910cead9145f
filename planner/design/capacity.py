"""A fixed-time program's capacity for the design hour: each incoming lane's degree of saturation.

A lane's capacity is its saturation flow times the share of the cycle its links show a green, in
every phase that gives one. A program on which some lane is offered more vehicles than that builds
a queue all hour, whatever SUMO draws: the search's shorter-cycle starts on the sample district's
peak hours ran 1.5 to 3.3 times over capacity at their busiest lane and measured 287-441 s mean
delay against Webster's 117-142 s, so the screen does not spend a run on them.

Counts near a program's capacity are a warning about the counts themselves: a detector counts the
vehicles its signal serves, so behind a signal at capacity the demand queued is unseen. On hangzhou
bc-tyc the loops' peak hour counted 1,545-1,697 vehicles on weekdays where the scenario sends 2,021,
its through lanes at 0.83-0.88 of the street's capacity, and the nightly's plan, designed for what
was counted, lost to max-pressure on the scenario's own routes.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass

from pipeline.plan import PeriodProgram
from pipeline.signals import Signal

COUNTED_NEAR_CAPACITY_X = 0.85   # a busiest lane counted at this share of the street's capacity, or more


@dataclass(frozen=True)
class Saturation:
    """The busiest lane of a program against its capacity: degree of saturation x = flow / capacity."""

    signal: str
    lane: str
    flow_vph: float
    capacity_vph: float

    @property
    def x(self) -> float:
        return self.flow_vph / self.capacity_vph if self.capacity_vph else float("inf")

    def __str__(self) -> str:
        return (f"{self.signal} lane {self.lane}: {self.flow_vph:.0f} veh/h against a capacity of "
                f"{self.capacity_vph:.0f} (x = {self.x:.2f})")


def lane_greens(sig: Signal) -> dict[str, frozenset[str]]:
    """The phase groups in which each incoming vehicle lane has a green on some link."""
    out: dict[str, set[str]] = {}
    for g in sig.groups:
        for lk in sig.links:
            if not lk.crossing_m and lk.index < len(g.green_state) and g.green_state[lk.index] in "Gg":
                out.setdefault(lk.from_lane, set()).add(g.name)
    return {ln: frozenset(gs) for ln, gs in out.items()}


def busiest_lane(sig: Signal, prog: PeriodProgram, flows: Mapping[str, float],
                 saturation_flow_vphpl: float) -> Saturation | None:
    """The lane of `sig` with the highest degree of saturation under `prog` (None: no lane has traffic)."""
    green = {p.name: p.green_s for p in prog.phases}
    worst: Saturation | None = None
    for lane, groups in lane_greens(sig).items():
        flow = flows.get(lane, 0.0)
        if flow <= 0:
            continue
        here = Saturation(sig.id, lane, flow,
                          saturation_flow_vphpl * sum(green.get(g, 0) for g in groups) / prog.cycle_s)
        if worst is None or here.x > worst.x:
            worst = here
    return worst


def worst_saturation(signals: Mapping[str, Signal], programs: Mapping[str, PeriodProgram],
                     flows: Mapping[str, float], saturation_flow_vphpl: float) -> Saturation | None:
    """The busiest lane over every signal of `programs`."""
    found = [busiest_lane(signals[s], p, flows, saturation_flow_vphpl) for s, p in programs.items()]
    return max((f for f in found if f is not None), key=lambda f: f.x, default=None)


def near_capacity(signals: Mapping[str, Signal], programs: Mapping[str, PeriodProgram], flows: Mapping[str, float],
                  saturation_flow_vphpl: float, x: float = COUNTED_NEAR_CAPACITY_X) -> list[Saturation]:
    """Each signal's busiest lane where `flows` load it to `x` of its capacity under `programs` or more,
    busiest first."""
    found = [busiest_lane(signals[s], p, flows, saturation_flow_vphpl) for s, p in programs.items()]
    return sorted((f for f in found if f is not None and f.x >= x), key=lambda f: -f.x)
