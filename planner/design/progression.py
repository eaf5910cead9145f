"""The common cycle of the coordinated arterials: the one whose green waves give the least estimated delay.

Webster's cycle is the shortest that serves each intersection on its own. On an arterial the
cycle also decides whether the platoon released by one signal meets the next one's green: with
links of 45-55 s, a cycle near twice the travel time lets both directions progress. So each
candidate cycle from the arterial's Webster cycle up to the district's maximum is given its
green wave (slack above an intersection's own cycle goes to the coordinated phase, as engineers
do), and scored with the HCM signalised-intersection delay: uniform delay times the progression
factor (1 - P) / (1 - g/C) for arterial through traffic, where P is the share arriving on green,
plus the incremental (random and overflow) delay. The flow-weighted least-delay cycle, one for
all arterials, wins; the arterials are then shifted against each other so that cross-street
platoons progress as well.
"""

from __future__ import annotations

import math

import numpy as np

from pipeline.district import SignalSettings
from pipeline.network import PHASE_MOVEMENTS, Intersection, Network
from pipeline.plan import PeriodProgram
from planner.design.offsets import (
    COORDINATED,
    START_UP_S,
    align_arterials,
    arterial_links,
    arterials,
    coordinate_chain,
    coordinated_green_start,
)
from planner.design.synthesis import DesignFlows, greens_of, program_from_greens

ANALYSIS_H = 0.25          # HCM analysis period T, hours
CYCLE_STEP_S = 2


def with_slack(program: PeriodProgram, inter: Intersection, signal: SignalSettings, cycle_s: int) -> PeriodProgram:
    """The program stretched to a longer common cycle, the extra seconds all on the coordinated phase."""
    greens = {p: float(g) for p, g in greens_of(program).items()}
    greens[COORDINATED] += max(0, cycle_s - program.cycle_s)
    return program_from_greens(inter, program.start, program.end, greens, signal, cycle_s=cycle_s,
                               offset_s=program.offset_s)


def movement_delay_s(cycle_s: float, green_s: float, flow_vph: float, saturation_vph: float,
                     arrive_on_green: float | None = None) -> float:
    """HCM control delay per vehicle (uniform x progression factor + incremental), seconds."""
    gc = min(green_s / cycle_s, 0.99)
    capacity = max(saturation_vph * gc, 1.0)
    x = flow_vph / capacity
    uniform = 0.5 * cycle_s * (1 - gc) ** 2 / (1 - min(1.0, x) * gc)
    if arrive_on_green is not None:
        uniform *= max(0.0, 1 - arrive_on_green) / (1 - gc)
    incremental = 900 * ANALYSIS_H * ((x - 1) + math.sqrt((x - 1) ** 2 + 4 * x / (capacity * ANALYSIS_H)))
    return uniform + incremental


def _on_green_share(cycle: int, release_start: float, release_s: int, travel_s: float,
                    green_start: float, green_s: int) -> float:
    """Share of a platoon released over [release_start, +release_s) that reaches a green downstream."""
    t = np.arange(cycle)
    arrive = ((t - release_start - travel_s) % cycle) < release_s
    green = ((t - green_start) % cycle) < green_s
    return float((arrive & green).sum()) / max(release_s, 1)


def arterial_delay(network: Network, chain: list[str], programs: dict[str, PeriodProgram],
                   design: dict[str, DesignFlows], signal: SignalSettings, speed_factor: float = 1.0) -> float:
    """Vehicle-seconds of delay per hour over the arterial's intersections under coordinated programs."""
    cycle = programs[chain[0]].cycle_s
    green_at = {i: (programs[i].offset_s + coordinated_green_start(programs[i])) % cycle for i in chain}
    coord_green = {i: greens_of(programs[i])[COORDINATED] for i in chain}
    platoon: dict[tuple[str, str], float] = {}     # (intersection, approach) -> arrival-on-green share
    for link in arterial_links(network, chain, speed_factor):
        for up, down, approach, travel in ((link.west, link.east, "W", link.eastbound_s),
                                           (link.east, link.west, "E", link.westbound_s)):
            share = _on_green_share(cycle, green_at[up] + START_UP_S, coord_green[up], travel,
                                    green_at[down], coord_green[down])
            # only the upstream through stream travels as a platoon; turners in from the side street do not
            vph = design[down].vph
            arriving = sum(vph.get((approach, m), 0.0) for m in ("L", "T", "R"))
            through_up = design[up].vph.get((approach, "T"), 0.0)
            platooned = min(1.0, through_up / arriving) if arriving > 0 else 0.0
            gc = coord_green[down] / cycle
            platoon[(down, approach)] = platooned * share + (1 - platooned) * gc
    total = 0.0
    for iid in chain:
        inter, greens = network.intersections[iid], greens_of(programs[iid])
        for phase, (approaches, movement) in PHASE_MOVEMENTS.items():
            for approach in approaches:
                lanes = max(1, len(inter.movement_lanes(approach, movement)))
                flow = design[iid].vph.get((approach, movement), 0.0)
                if flow <= 0:
                    continue
                p = platoon.get((iid, approach)) if phase == COORDINATED else None
                total += flow * movement_delay_s(cycle, greens[phase], flow,
                                                 signal.saturation_flow_vphpl * lanes, p)
    return total


def through_flows(design: dict[str, DesignFlows]) -> dict[str, tuple[float, float]]:
    """(eastbound, westbound) through flow entering each intersection: the green wave's weights."""
    return {i: (d.vph.get(("W", "T"), 0.0), d.vph.get(("E", "T"), 0.0)) for i, d in design.items()}


def cross_flows(design: dict[str, DesignFlows]) -> dict[str, tuple[float, float]]:
    """(northbound, southbound) through flow entering each intersection: the cross streets' weights."""
    return {i: (d.vph.get(("S", "T"), 0.0), d.vph.get(("N", "T"), 0.0)) for i, d in design.items()}


def progression_cycle(network: Network, chains: list[list[str]], programs: dict[str, PeriodProgram],
                      design: dict[str, DesignFlows], signal: SignalSettings,
                      speed_factor: float = 1.0) -> tuple[int, dict[int, float]]:
    """The least-delay cycle common to the arterials, and the delay estimate of every cycle tried.

    One cycle for all of them, so that the arterials can also be aligned along their cross streets.
    """
    lowest = max(programs[i].cycle_s for chain in chains for i in chain)
    flows = through_flows(design)
    scores: dict[int, float] = {}
    for cycle in range(lowest, signal.max_cycle_s + 1, CYCLE_STEP_S):
        scores[cycle] = 0.0
        for chain in chains:
            stretched = {i: with_slack(programs[i], network.intersections[i], signal, cycle) for i in chain}
            coordinated = coordinate_chain(network, chain, stretched, signal, flows, cycle, speed_factor)
            scores[cycle] += arterial_delay(network, chain, coordinated, design, signal, speed_factor)
    return min(scores, key=lambda k: scores[k]), scores


def progress_period(network: Network, programs: dict[str, PeriodProgram], signal: SignalSettings,
                    design: dict[str, DesignFlows], speed_factor: float = 1.0) -> dict[str, PeriodProgram]:
    """One period's programs on the arterials' least-delay common cycle, green waves and cross alignment."""
    out = dict(programs)
    chains = [c for c in ([i for i in chain if i in programs] for chain in arterials(network)) if len(c) >= 2]
    if not chains:
        return out
    flows = through_flows(design)
    cycle, _ = progression_cycle(network, chains, programs, design, signal, speed_factor)
    for chain in chains:
        stretched = {i: with_slack(programs[i], network.intersections[i], signal, cycle) for i in chain}
        out.update(coordinate_chain(network, chain, stretched, signal, flows, cycle, speed_factor))
    return align_arterials(network, chains, out, cross_flows(design))
