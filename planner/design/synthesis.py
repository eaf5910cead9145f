"""Fixed-time programs from forecast flows and the policy's green time.

Per intersection and period: Webster's optimum cycle from the critical flow ratios of the
period's design hour, bounded by the district's cycle limits; effective green shared out in
proportion to a blend of the green the policy gave each phase in its rollout and the phase's
critical flow ratio; every phase lifted to its safety minimum; an exclusive pedestrian phase
added in the mandatory windows.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass

import pandas as pd

from pipeline.district import SignalSettings
from pipeline.network import PHASE_MOVEMENTS, PHASES, Intersection
from pipeline.plan import PeriodProgram, PhaseTiming
from pipeline.signals import PED_PHASE
from planner.judge.constraints import minimum_greens, needs_ped_phase, ped_phase_green_s

PHASE_ORDER = ("ETWT", "ELWL", "NTST", "NLSL")   # arterial first: the coordinated phase
POLICY_WEIGHT = 0.5                              # share of the split taken from the policy's green


@dataclass(frozen=True)
class DesignFlows:
    """Hourly flow rate per (approach, movement) in a period's busiest hour at one intersection."""

    vph: dict[tuple[str, str], float]


def design_flows(forecast: pd.DataFrame, intersection_id: str, start_s: int, end_s: int,
                 midnight: pd.Timestamp, value: str = "p50") -> DesignFlows:
    """Busiest rolling hour of the period at one intersection, per movement, in veh/h."""
    df = forecast[forecast["intersection_id"] == intersection_id].copy()
    df["t"] = (df["interval_start"] - midnight).dt.total_seconds()
    df = df[(df["t"] >= start_s) & (df["t"] < end_s)]
    if df.empty:
        return DesignFlows({})
    wide = df.pivot_table(index="t", columns=["approach", "movement"], values=value, aggfunc="sum").sort_index()
    per_hour = 3600 / int(forecast["interval_s"].iloc[0])
    window = max(1, min(len(wide), int(per_hour)))
    rolled = wide.rolling(window, min_periods=1).sum() * (per_hour / window)
    peak = rolled.sum(axis=1).idxmax()
    return DesignFlows({k: float(v) for k, v in rolled.loc[peak].items()})


def critical_ratios(flows: DesignFlows, inter: Intersection, signal: SignalSettings) -> dict[str, float]:
    """y = flow / saturation flow of the busier movement each phase serves."""
    out = {}
    for phase, (approaches, mov) in PHASE_MOVEMENTS.items():
        ys = []
        for app in approaches:
            lanes = max(1, len(inter.movement_lanes(app, mov)))
            flow = flows.vph.get((app, mov), 0.0)
            if mov == "T":  # the shared right lane carries right turns too
                flow += flows.vph.get((app, "R"), 0.0)
                lanes = max(1, len(set(inter.movement_lanes(app, "T")) | set(inter.movement_lanes(app, "R"))))
            ys.append(flow / (signal.saturation_flow_vphpl * lanes))
        out[phase] = max(ys)
    return out


def webster_cycle(y: dict[str, float], lost_s: float, signal: SignalSettings) -> int:
    """Webster's optimum cycle (1.5 L + 5) / (1 - Y), within the district's limits."""
    total = sum(y.values())
    if total >= 0.95:
        return signal.max_cycle_s
    c = (1.5 * lost_s + 5) / (1 - total)
    return int(min(signal.max_cycle_s, max(signal.min_cycle_s, round(c / 5) * 5)))


def synthesize_program(inter: Intersection, start: str, end: str, flows: DesignFlows,
                       policy_green: dict[str, float] | None, signal: SignalSettings,
                       offset_s: int = 0, cycle_s: int | None = None) -> PeriodProgram:
    """One period's program that satisfies every constraint by construction."""
    ped = needs_ped_phase(start, end, signal)
    change = signal.yellow_s + signal.all_red_s
    ped_s = ped_phase_green_s(inter, signal) + signal.all_red_s if ped else 0
    lost = len(PHASES) * change + ped_s
    y = critical_ratios(flows, inter, signal)
    mins = minimum_greens(inter, signal, exclusive_ped=ped)
    cycle = cycle_s or webster_cycle(y, lost, signal)
    cycle = max(cycle, sum(mins.values()) + lost)
    if cycle > signal.max_cycle_s:
        raise ValueError(f"{inter.id} {start}-{end}: minimum greens need a {cycle} s cycle")
    share = _blend(y, policy_green)
    greens = _apportion(cycle - lost, share, mins)
    phases = [PhaseTiming(p, greens[p], signal.yellow_s, signal.all_red_s) for p in PHASE_ORDER]
    if ped:
        phases.append(PhaseTiming(PED_PHASE, ped_phase_green_s(inter, signal), 0, signal.all_red_s))
    return PeriodProgram(start, end, cycle, offset_s % cycle, tuple(phases))


def _blend(y: dict[str, float], policy_green: dict[str, float] | None) -> dict[str, float]:
    ysum = sum(y.values()) or 1.0
    share = {p: y[p] / ysum if sum(y.values()) else 0.25 for p in PHASES}
    if policy_green and sum(policy_green.values()) > 0:
        gsum = sum(policy_green.values())
        share = {p: (1 - POLICY_WEIGHT) * share[p] + POLICY_WEIGHT * policy_green.get(p, 0.0) / gsum
                 for p in PHASES}
    return share


def _apportion(total: int, share: dict[str, float], mins: dict[str, int]) -> dict[str, int]:
    """Integer greens summing to `total`, proportional to `share`, none below its minimum."""
    greens = {p: mins[p] for p in PHASES}
    spare = total - sum(greens.values())
    raw = {p: spare * share[p] for p in PHASES}
    for p in PHASES:
        greens[p] += math.floor(raw[p])
    left = total - sum(greens.values())
    for p in sorted(PHASES, key=lambda p: raw[p] - math.floor(raw[p]), reverse=True)[:left]:
        greens[p] += 1
    return greens


def program_from_greens(inter: Intersection, start: str, end: str, greens: Mapping[str, float],
                        signal: SignalSettings, cycle_s: int | None = None, offset_s: int = 0) -> PeriodProgram:
    """A constraint-abiding program from desired greens per phase (any source: Webster, a search).

    Greens are lifted to their minimums and the district's yellow, all-red and mandatory pedestrian
    phase are added. With `cycle_s` the greens are rescaled to fill exactly that cycle; without it
    the cycle is whatever the greens need, shrunk to the maximum cycle when they need more.
    """
    ped = needs_ped_phase(start, end, signal)
    change = signal.yellow_s + signal.all_red_s
    lost = len(PHASES) * change + (ped_phase_green_s(inter, signal) + signal.all_red_s if ped else 0)
    mins = minimum_greens(inter, signal, exclusive_ped=ped)
    wanted = {p: max(float(greens.get(p, 0.0)), float(mins[p])) for p in PHASES}
    floor = sum(mins.values()) + lost
    if floor > signal.max_cycle_s:
        raise ValueError(f"{inter.id} {start}-{end}: minimum greens need a {floor} s cycle")
    cycle = cycle_s if cycle_s is not None else round(sum(wanted.values())) + lost
    cycle = int(min(signal.max_cycle_s, max(cycle, floor, signal.min_cycle_s if cycle_s is None else floor)))
    extra = {p: wanted[p] - mins[p] for p in PHASES}
    total_extra = sum(extra.values())
    share = {p: (extra[p] / total_extra) if total_extra > 0 else 0.25 for p in PHASES}
    split = _apportion(cycle - lost, share, mins)
    phases = [PhaseTiming(p, split[p], signal.yellow_s, signal.all_red_s) for p in PHASE_ORDER]
    if ped:
        phases.append(PhaseTiming(PED_PHASE, ped_phase_green_s(inter, signal), 0, signal.all_red_s))
    return PeriodProgram(start, end, cycle, offset_s % cycle, tuple(phases))


def greens_of(program: PeriodProgram) -> dict[str, int]:
    """Green seconds per vehicle phase of a program."""
    return {p.name: p.green_s for p in program.phases if p.name in PHASES}


def retime(program: PeriodProgram, inter: Intersection, signal: SignalSettings, cycle_s: int,
           offset_s: int | None = None) -> PeriodProgram:
    """The same split proportions (above each minimum) stretched or shrunk to another cycle."""
    return program_from_greens(inter, program.start, program.end, greens_of(program), signal,
                               cycle_s=cycle_s, offset_s=program.offset_s if offset_s is None else offset_s)
