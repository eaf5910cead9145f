"""Signal safety constraints, in one place: every program is checked here before it is emitted.

Minimum green per phase, the district's yellow and all-red, pedestrian minimums from each
crosswalk's length (walk plus clearance at the design walking speed), maximum cycle, and an
exclusive pedestrian phase in the hours the district names.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from collections.abc import Set as AbstractSet

from pipeline.district import SignalSettings, check_signal_settings
from pipeline.errors import UserError
from pipeline.network import PHASES, Intersection, Network
from pipeline.plan import PeriodProgram, Plan, minutes
from pipeline.signals import PED_PHASE

# Pedestrians walking beside a through phase cross the two legs of the other road.
_CROSSED_LEGS = {"NTST": ("E", "W"), "ETWT": ("N", "S")}


def pedestrian_time_s(crossing_m: float, signal: SignalSettings) -> int:
    """Walk interval plus clearance to cross `crossing_m` at the design walking speed."""
    return signal.pedestrian_walk_s + math.ceil(crossing_m / signal.pedestrian_speed_mps)


def ped_phase_green_s(inter: Intersection, signal: SignalSettings) -> int:
    """Green of the exclusive pedestrian phase: long enough for the longest crosswalk."""
    return pedestrian_time_s(max(inter.crossing_m.values(), default=0.0), signal)


def minimum_greens(inter: Intersection, signal: SignalSettings, exclusive_ped: bool) -> dict[str, int]:
    """Least green per phase; through phases carry concurrent pedestrians unless a PED phase does."""
    mins = {p: signal.min_green_s for p in ("NTST", "NLSL", "ETWT", "ELWL")}
    if not exclusive_ped:
        for phase, legs in _CROSSED_LEGS.items():
            crossing = max(inter.crossing_m.get(leg, 0.0) for leg in legs)
            mins[phase] = max(mins[phase], pedestrian_time_s(crossing, signal))
    return mins


def program_minimum_greens(program: PeriodProgram, inter: Intersection, signal: SignalSettings) -> dict[str, int]:
    """`minimum_greens` for a program's own phase set, with its exclusive pedestrian phase's green."""
    mins = minimum_greens(inter, signal, any(p.name == PED_PHASE for p in program.phases))
    mins[PED_PHASE] = ped_phase_green_s(inter, signal)
    return mins


def needs_ped_phase(start: str, end: str, signal: SignalSettings) -> bool:
    """Whether a period overlaps one of the district's mandatory pedestrian-phase windows."""
    s, e = minutes(start), minutes(end)
    for window in signal.pedestrian_phase_hours:
        ws, we = (minutes(t) for t in window.split("-"))
        if s < we and ws < e:
            return True
    return False


def plan_violations(plan: Plan, network: Network, signal: SignalSettings,
                    skip: AbstractSet[str] = frozenset()) -> list[str]:
    """Every constraint a plan breaks (`program_violations` over its signals)."""
    return program_violations({ip.intersection_id: ip.periods for ip in plan.intersections}, network, signal, skip)


def program_violations(programs: Mapping[str, Sequence[PeriodProgram]], network: Network, signal: SignalSettings,
                       skip: AbstractSet[str] = frozenset()) -> list[str]:
    """Every constraint the programs of each signal break: a program on the four planner phases of a
    plain cross is held to them, any other to its signal's own phase groups (`planner.design.retiming`). The
    street's own program, unchanged, is not: the plan keeps what the street runs today there."""
    from planner.design.retiming import incumbent_program
    from planner.design.retiming import violations as own_phase_violations
    tls_of = {i.id: i.tls_id for i in network.intersections.values()}
    out = []
    for sid, progs in programs.items():
        if sid in skip:
            continue
        on_four = sid in network.intersections and all(ph.name in (*PHASES, PED_PHASE)
                                                       for prog in progs for ph in prog.phases)
        for prog in progs:
            if on_four:
                out += violations(prog, network.intersections[sid], signal)
                continue
            sig = network.signals[tls_of.get(sid, sid)]
            if prog != incumbent_program(sig, prog.start, prog.end):
                out += own_phase_violations(prog, sig, signal)
    return out


def violations(program: PeriodProgram, inter: Intersection, signal: SignalSettings) -> list[str]:
    """Every constraint a period program breaks, as sentences an engineer can act on."""
    out = []
    names = [p.name for p in program.phases]
    has_ped = PED_PHASE in names
    if needs_ped_phase(program.start, program.end, signal) and not has_ped:
        out.append(f"{inter.id} {program.start}-{program.end}: no pedestrian phase in a mandatory window")
    for name in ("NTST", "NLSL", "ETWT", "ELWL"):
        if name not in names:
            out.append(f"{inter.id} {program.start}-{program.end}: phase {name} missing")
    mins = program_minimum_greens(program, inter, signal)
    for ph in program.phases:
        where = f"{inter.id} {program.start}-{program.end} {ph.name}"
        if ph.name not in mins:
            out.append(f"{where}: not a phase of the plan (expected {', '.join(mins)})")
        elif ph.green_s < mins[ph.name]:
            out.append(f"{where}: green {ph.green_s} s below the minimum {mins[ph.name]} s")
        elif ph.min_green_s is not None and ph.min_green_s < mins[ph.name]:
            out.append(f"{where}: actuated minimum green {ph.min_green_s} s below the minimum {mins[ph.name]} s")
        if ph.name != PED_PHASE and ph.yellow_s != signal.yellow_s:
            out.append(f"{where}: yellow {ph.yellow_s} s, the district sets {signal.yellow_s} s")
        if ph.all_red_s < signal.all_red_s:
            out.append(f"{where}: all-red {ph.all_red_s} s below {signal.all_red_s} s")
    if program.longest_cycle_s > max(program.cycle_s, signal.max_cycle_s):
        out.append(f"{inter.id} {program.start}-{program.end}: every green at its maximum makes a "
                   f"{program.longest_cycle_s} s "
                   f"cycle, above the maximum {signal.max_cycle_s} s")
    if program.cycle_s > signal.max_cycle_s:
        out.append(f"{inter.id} {program.start}-{program.end}: cycle {program.cycle_s} s above the "
                   f"maximum {signal.max_cycle_s} s")
    return out


def check_settings(signal: SignalSettings, inter: Intersection | None = None) -> None:
    """Refuse settings no plan can satisfy, naming the setting: the settings' own limits
    (`pipeline.district.check_signal_settings`), and at `inter` its pedestrian phase with them."""
    check_signal_settings(signal)
    lost = 4 * (signal.yellow_s + signal.all_red_s)
    if inter is not None and signal.pedestrian_phase_hours:
        need = 4 * signal.min_green_s + lost + ped_phase_green_s(inter, signal) + signal.all_red_s
        if need > signal.max_cycle_s:
            raise UserError(f"[signal] pedestrian_phase_hours: at {inter.id} the pedestrian phase "
                            f"({ped_phase_green_s(inter, signal)} s) and four minimum greens need {need} s, "
                            f"above max_cycle_s={signal.max_cycle_s}")
