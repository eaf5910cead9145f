"""Programs on the incumbent's own phases: every signal of any shape, retimed within its limits.

Each phase group of the incumbent (`pipeline.signals`) keeps its link states and its change
interval; a plan changes its green, the cycle and the offset. Greens come from SUMO's
`tlsCycleAdaptation.py` (Webster on the critical flow of each phase, for any program) and
offsets from `tlsCoordinator.py`; the search in `planner.search.incumbent_search` starts from them.
"""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from collections import Counter
from collections.abc import Mapping
from dataclasses import replace
from functools import lru_cache
from pathlib import Path
from typing import cast

from pipeline.district import SignalSettings
from pipeline.network import Intersection
from pipeline.plan import IntersectionPlan, PeriodProgram, PhaseTiming, Plan, own_gap
from pipeline.signals import PED_PHASE, PhaseGroup, Signal, crossing_seconds, is_green
from pipeline.sumo import run_tool
from pipeline.sumo.programs import skips
from planner.control.phases import paper_groups
from planner.design.actuation import blind_lanes, with_ranges, with_skipping
from planner.judge.constraints import needs_ped_phase


def min_greens(sig: Signal, settings: SignalSettings) -> dict[str, int]:
    """Least green per group: the district's minimum, or the incumbent's own green where the street
    already runs a shorter one (a short leading or clearing phase), raised to the pedestrian time
    of any crosswalk the group gives a green. The exclusive pedestrian interval runs what the street
    gives it: the network may not model the crosswalks it is timed for."""
    out = {}
    for g in sig.groups:
        if g.is_walk:
            out[g.name] = g.green_s
            continue
        ped = crossing_seconds(sig.crossing_time_m(g), settings.pedestrian_walk_s, settings.pedestrian_speed_mps)
        out[g.name] = max(min(settings.min_green_s, max(g.green_s, 1)), ped)
    return out


def walk_left_out(sig: Signal, settings: SignalSettings, start: str, end: str) -> frozenset[str]:
    """The exclusive pedestrian interval where a period's programs leave it out: outside the
    district's pedestrian-phase hours, as the four-phase synthesis does. A district that names no
    such hours keeps the street's interval all day: nothing says when its pedestrians may go without."""
    walks = frozenset(g.name for g in sig.groups if g.is_walk)
    if not walks or not settings.pedestrian_phase_hours or needs_ped_phase(start, end, settings):
        return frozenset()
    return walks


def from_four_phases(sig: Signal, inter: Intersection, prog: PeriodProgram, settings: SignalSettings,
                     start: str, end: str) -> PeriodProgram | None:
    """A program on the paper's four phases (and PED) as the street's own groups, all day: each green
    on the group that serves the same movements (`planner.control.phases.paper_groups`), the program's
    cycle and offset; the walk as period `start`-`end` needs it (`walk_left_out`). None where the
    groups do not map or run in another order (its offset would then mean other instants)."""
    as_group = paper_groups(inter, sig)
    walks = [g.name for g in sig.groups if g.is_walk]
    if not as_group:
        return None
    if walks:
        as_group[PED_PHASE] = walks[0]
    mapped = [as_group.get(ph.name) for ph in prog.phases]
    if None in mapped or mapped != [g.name for g in sig.groups if g.name in mapped]:
        return None
    skip = frozenset(g.name for g in sig.groups) - set(mapped)
    skip -= frozenset(walks) - walk_left_out(sig, settings, start, end)   # the walk the period needs stays
    if skip and not can_skip(sig, skip, settings):
        return None
    greens = {as_group[ph.name]: float(ph.green_s) for ph in prog.phases}
    return program(sig, "00:00", "24:00", greens, settings, cycle_s=prog.cycle_s, offset_s=prog.offset_s, skip=skip)


def _change_s(g: PhaseGroup) -> int:
    return g.yellow_s + g.all_red_s


def floor_cycle_s(sig: Signal, settings: SignalSettings, skip: frozenset[str] = frozenset()) -> int:
    """The shortest cycle the minimum greens and the incumbent's change intervals allow."""
    mins = min_greens(sig, settings)
    return sum(mins[g.name] + _change_s(g) for g in sig.groups if g.name not in skip)


def _served(state: str) -> set[int]:
    return {i for i, c in enumerate(state) if c in "Gg"}


def _end_state(g: PhaseGroup) -> str:
    return g.change[-1][0] if g.change else g.green_state


def can_skip(sig: Signal, skip: frozenset[str], settings: SignalSettings) -> bool:
    """Whether the incumbent may run without the groups in `skip`: every link it ever gives a green
    keeps a green in a group that stays, and every change interval that now leads into another group
    still ends each green it does not carry on (no green straight to red) and holds each foe of a
    green it ends red for the district's all-red (or the street's own, where it runs those two
    links one after the other with less), and turns no yellow straight back to green: the conflict
    monitor's rules. On RESCO's grid4x4, whose changes are yellow only, leaving phases out without
    them gave a plan the monitor refused."""
    kept = [g for g in sig.groups if g.name not in skip]
    timed = [g for g in sig.groups if not g.is_walk]
    if sum(not g.is_walk for g in kept) < min(2, len(timed)):   # a signal always on one phase would stop no one
        return False
    every = set().union(*(_served(g.green_state) for g in sig.groups))
    if not every <= set().union(*(_served(g.green_state) for g in kept)):
        return False
    return all(change_holds(sig, a, b, settings) for a, b in zip(kept, kept[1:] + kept[:1]))


def change_holds(sig: Signal, a: PhaseGroup, b: PhaseGroup, settings: SignalSettings) -> bool:
    """Whether `a`'s change interval may lead straight into `b`'s green by the conflict monitor's
    rules: it ends each green `b` does not carry on (no green straight to red); unless the street
    itself runs `a` then `b`, it turns no yellow back to green that the street does not, and holds
    each foe of a link it ends red for the district's all-red, or the street's own for that pair
    where it runs the two links one after the other with less."""
    if any(c in "Gg" and n not in "Gg" for c, n in zip(_end_state(a), b.green_state)):
        return False
    street, own, own_back = _street_changes(sig.groups, sig.foes)
    if (a, b) in street:
        return True
    if _back_to_green(a, b) - own_back:
        return False
    return all(gap >= min(settings.all_red_s, own.get(pair, settings.all_red_s))
               for pair, gap in _all_red(sig.foes, a, b).items())


@lru_cache(maxsize=1024)
def _street_changes(groups: tuple[PhaseGroup, ...], foes: frozenset[tuple[int, int]]
                    ) -> tuple[frozenset[tuple[PhaseGroup, PhaseGroup]], dict[tuple[int, int], float], frozenset[int]]:
    """The street's own transitions, its all-red per foe pair and the links it turns from yellow back
    to green: read once per signal, as `lean_structures` asks `can_skip` for every combination."""
    street = list(zip(groups, groups[1:] + groups[:1]))
    own: dict[tuple[int, int], float] = {}
    for a, b in street:
        for pair, gap in _all_red(foes, a, b).items():
            own[pair] = min(gap, own.get(pair, gap))
    return frozenset(street), own, frozenset(set().union(*(_back_to_green(x, y) for x, y in street)))


def _back_to_green(a: PhaseGroup, b: PhaseGroup) -> set[int]:
    """Links whose yellow at the end of `a`'s change interval turns green again in `b`."""
    return {i for i, (e, n) in enumerate(zip(_end_state(a), b.green_state)) if e == "y" and n in "Gg"}


def _all_red(foes: frozenset[tuple[int, int]], a: PhaseGroup, b: PhaseGroup) -> dict[tuple[int, int], float]:
    """(link ending, its foe starting) -> seconds the first is red before the second's green, where
    `a`'s change interval leads into `b`."""
    start = _served(b.green_state) - _served(_end_state(a))
    out = {}
    for i in _served(a.green_state) - _served(b.green_state):
        red = 0.0
        for state, dur in reversed(a.change):
            if state[i] in "Ggy":
                break
            red += dur
        for j in start:
            if (min(i, j), max(i, j)) in foes:
                out[(i, j)] = red
    return out


def street_all_red(sig: Signal) -> dict[tuple[int, int], float]:
    """The all-red the street's own program runs between a link ending and its foe starting next."""
    return dict(_street_changes(sig.groups, sig.foes)[1])


def program(sig: Signal, start: str, end: str, greens: Mapping[str, float], settings: SignalSettings,
            cycle_s: int | None = None, offset_s: int = 0, skip: frozenset[str] = frozenset()) -> PeriodProgram:
    """A program on the incumbent's groups from desired greens, within the limits.

    Greens are lifted to their minimums; with `cycle_s` they are rescaled (above the minimums) to
    fill that cycle, else the cycle is what they need. The cycle stays within the district's limits
    unless the minimums alone need more. Groups in `skip` (see `can_skip`) are left out.
    """
    if skip and not can_skip(sig, skip, settings):
        raise ValueError(f"{sig.id}: the incumbent cannot run without {sorted(skip)}")
    groups = [g for g in sig.groups if g.name not in skip]
    mins = {k: v for k, v in min_greens(sig, settings).items() if k not in skip}
    change = sum(_change_s(g) for g in groups)
    floor = sum(mins.values()) + change
    wanted = {g.name: float(mins[g.name]) if g.is_walk else max(float(greens.get(g.name, 0.0)), float(mins[g.name]))
              for g in groups}
    cycle = cycle_s if cycle_s is not None else round(sum(wanted.values())) + change
    cycle = int(max(floor, min(settings.max_cycle_s, max(cycle, settings.min_cycle_s))))
    extra = {g.name: wanted[g.name] - mins[g.name] for g in groups if not g.is_walk}   # the walk stays as it is
    total_extra = sum(extra.values())
    spare = cycle - floor
    raw = {k: spare * (extra[k] / total_extra if total_extra > 0 else 1 / len(extra)) for k in extra}
    split = {**mins, **{k: mins[k] + math.floor(raw[k]) for k in raw}}
    left = cycle - change - sum(split.values())
    for k in sorted(raw, key=lambda k: raw[k] - math.floor(raw[k]), reverse=True)[:left]:
        split[k] += 1
    phases = tuple(PhaseTiming(g.name, split[g.name], g.yellow_s, g.all_red_s) for g in groups)
    return PeriodProgram(start, end, cycle, offset_s % cycle, phases)


def actuated(sig: Signal, prog: PeriodProgram, settings: SignalSettings, factor: float,
             flows: Mapping[str, float] | None = None) -> PeriodProgram:
    """The program's greens actuated from their `min_greens` to `factor` times their fixed length,
    on the street's detectors (an actuated incumbent's position, else SUMO's).

    Given the design hour's lane flows (veh/h), a green that some of its lanes cannot extend
    (`blind_lanes`) runs at least what the busiest of them needs at the program's cycle (up to its
    fixed length): SUMO would end it at its minimum however long their queue. On a random
    netgenerate network (`tools/random_scenario.py --seed 7`) the searched plan's mean time loss went
    from 97.6 s to 49.5 s, and on cologne1 from 22.3 s to 21.6 s (3 seeds)."""
    mins = min_greens(sig, settings)
    if flows:
        for name, lanes in blind_lanes(sig, [p.name for p in prog.phases]).items():
            busiest = max((flows.get(ln, 0.0) for ln in lanes), default=0.0)
            need = math.ceil(busiest / settings.saturation_flow_vphpl * prog.cycle_s)
            green = next(p.green_s for p in prog.phases if p.name == name)
            mins[name] = max(mins[name], min(need, green))
    return with_ranges(prog, mins, settings.max_cycle_s, factor, sig.detector_gap_s)


def skipping(sig: Signal, prog: PeriodProgram, settings: SignalSettings, every: bool = False) -> PeriodProgram:
    """The program's actuated greens skippable where passing one over leaves every link it serves a
    green in another phase (a protected left that is permissive with the through, as actuated
    controllers skip it): no movement, and no crosswalk, loses its green. With `every`, each
    actuated green may be passed over, a road's only green too, as a controller skips a phase with
    no call: its vehicles then wait at most until their detector has waited 180 s. When one is
    passed over, see `planner.design.actuation.with_skipping`. Never skippable: a green that is the only
    green of a crosswalk (no detector calls it for pedestrians) or of a link whose lane cannot call
    it (`blind_lanes`): nothing would bring the sequence back to it (on a random network's six-leg
    junction that starved its busiest approach). Nor one whose passing change would break the
    conflict monitor's clearances (`passable`)."""
    names = [p.name for p in prog.phases]
    if not every:
        return passable(sig, with_skipping(prog, sole_greens(sig, names), settings.all_red_s), settings)
    blind = blind_lanes(sig, names)
    link = {lk.index: lk for lk in sig.links}
    return passable(sig, with_skipping(prog, frozenset(n for n, links in _sole_links(sig, names).items() if any(
        link[i].crossing_m or link[i].from_lane in blind[n] for i in links if i in link)), settings.all_red_s),
        settings)


def passable(sig: Signal, prog: PeriodProgram, settings: SignalSettings) -> PeriodProgram:
    """The program with a green no longer skippable where a change that passes over it (`skips`)
    would not hold by the monitor's rules (`change_holds`): the green passed over last stays in the
    sequence, and the changes are read again until every one holds."""
    while True:
        order = [p.name for p in prog.phases]
        kept: set[str] = set()
        for source, targets in skips(sig, prog).items():
            for target, change in targets:
                if not change_holds(sig, replace(sig.group(source), change=tuple(change)), sig.group(target),
                                    settings):
                    kept.add(order[order.index(target) - 1])
        if not kept:
            return prog
        prog = prog.with_phases(tuple(replace(p, skippable=p.skippable and p.name not in kept) for p in prog.phases))


def resting(sig: Signal, prog: PeriodProgram) -> PeriodProgram:
    """The actuated program resting in green (each green stays on while no other green's detectors
    call), unless some lane it serves cannot call a green (`blind_lanes`): a resting green would
    hold that lane's queue until another lane called. On a random netgenerate network, resting
    everywhere measured 45.4 s and a worst queue of 14-16 vehicles against 43.8 s and 9-10 unrested,
    and resting only where no lane is blind 38.4 s and 9-11 (3 seeds)."""
    if not prog.actuated or any(blind_lanes(sig, [p.name for p in prog.phases]).values()):
        return prog
    return replace(prog, rests=True)


def sole_greens(sig: Signal, names: list[str]) -> frozenset[str]:
    """The groups of a program (`names`) that are the only green of some link."""
    return frozenset(n for n, links in _sole_links(sig, names).items() if links)


def _sole_links(sig: Signal, names: list[str]) -> dict[str, set[int]]:
    """Per group of a program, the links no other of its groups gives a green."""
    out = {}
    for n in names:
        others = [sig.group(m).green_state for m in names if m != n]
        out[n] = {i for i, c in enumerate(sig.group(n).green_state)
                  if c in "Gg" and not any(o[i] in "Gg" for o in others)}
    return out


def skipped(sig: Signal, prog: PeriodProgram) -> frozenset[str]:
    """The incumbent's groups a program leaves out."""
    return frozenset(g.name for g in sig.groups) - {p.name for p in prog.phases}


def incumbent_program(sig: Signal, start: str, end: str) -> PeriodProgram:
    """The incumbent's program as it runs, as one period: actuated where the street's is."""
    phases = tuple(PhaseTiming(g.name, g.green_s, g.yellow_s, g.all_red_s, *(g.green_range_s or (None, None)))
                   for g in sig.groups)
    cycle = sum(p.duration_s for p in phases)
    actuated = any(p.actuated for p in phases)
    return PeriodProgram(start, end, cycle, sig.offset_s % cycle if cycle else 0, phases,
                         sig.detector_gap_s if actuated else None,
                         max_gap_s=own_gap(sig.max_gap_s) if actuated else None)


def lean_structures(sig: Signal, by_green: dict[str, float], settings: SignalSettings,
                    n: int = 2) -> list[frozenset[str]]:
    """Up to `n` sets of groups to leave out: the fewest phases that still serve every movement
    (`can_skip`), those keeping the most of Webster's green first. Searched exhaustively for up to
    12 groups, greedily (least green first) above that."""
    names = [g.name for g in sig.groups if not g.is_walk]   # the walk goes by the hour (`walk_left_out`)
    if len(names) > 12:
        skip: frozenset[str] = frozenset()
        for name in sorted(by_green, key=lambda k: (by_green[k], k)):
            if can_skip(sig, skip | {name}, settings):
                skip = skip | {name}
        return [skip] if skip else []
    from itertools import combinations
    found: list[tuple[int, float, frozenset[str]]] = []
    for size in range(2, len(names)):
        for keep in combinations(names, size):
            skip = frozenset(names) - set(keep)
            if can_skip(sig, skip, settings):
                found.append((size, -sum(by_green.get(k, 0.0) for k in keep), skip))
        if len(found) >= n:
            break
    return [skip for _, _, skip in sorted(found, key=lambda f: (f[0], f[1], sorted(f[2])))[:n]]


def greens(prog: PeriodProgram) -> dict[str, int]:
    return {p.name: p.green_s for p in prog.phases}


def violations(prog: PeriodProgram, sig: Signal, settings: SignalSettings) -> list[str]:
    """Every limit a program on the incumbent's groups breaks, as sentences an engineer can act on."""
    out = []
    names = [p.name for p in prog.phases]
    order = [g.name for g in sig.groups]
    if not set(names) <= set(order) or names != [n for n in order if n in names]:
        out.append(f"{sig.id} {prog.start}-{prog.end}: phases {names} are not the incumbent's {order} in its order")
        return out
    skip = skipped(sig, prog)
    if skip and not can_skip(sig, skip, settings):
        out.append(f"{sig.id} {prog.start}-{prog.end}: without {sorted(skip)} a movement loses its green "
                   "or a green ends without its change interval")
    mins = min_greens(sig, settings)
    for ph in prog.phases:
        g = sig.group(ph.name)
        where = f"{sig.id} {prog.start}-{prog.end} {ph.name}"
        if ph.green_s < mins[g.name]:
            out.append(f"{where}: green {ph.green_s} s below the minimum {mins[g.name]} s")
        if ph.min_green_s is not None and ph.min_green_s < mins[g.name]:
            out.append(f"{where}: actuated minimum green {ph.min_green_s} s below the minimum {mins[g.name]} s")
        if (ph.yellow_s, ph.all_red_s) != (g.yellow_s, g.all_red_s):
            out.append(f"{where}: change interval {ph.yellow_s}+{ph.all_red_s} s, the incumbent runs "
                       f"{g.yellow_s}+{g.all_red_s} s")
    walk = skip & {g.name for g in sig.groups if g.is_walk}
    if walk and walk - walk_left_out(sig, settings, prog.start, prog.end):
        out.append(f"{sig.id} {prog.start}-{prog.end}: the exclusive pedestrian interval {sorted(walk)[0]} is left out "
                   "in the district's pedestrian-phase hours (or a district that names none)")
    if prog.cycle_s > max(settings.max_cycle_s, floor_cycle_s(sig, settings, skip)):
        out.append(f"{sig.id} {prog.start}-{prog.end}: cycle {prog.cycle_s} s above the maximum "
                   f"{settings.max_cycle_s} s")
    return out


def common_yellow_s(signals: dict[str, Signal], default: int) -> int:
    """The yellow most of the incumbent's change intervals use (what tlsCycleAdaptation writes)."""
    yellows = Counter(d for s in signals.values() for g in s.groups for st, d in g.change if "y" in st.lower())
    if not yellows:
        return 0 if any(g.change for s in signals.values() for g in s.groups) else default
    return yellows.most_common(1)[0][0]


def webster_greens(net: Path, signals: dict[str, Signal], vehicles: Path, begin_s: int,
                   settings: SignalSettings, out: Path) -> tuple[dict[str, dict[str, int]], dict[str, str]]:
    """tlsCycleAdaptation.py on one design hour: green seconds per (signal, group), and the signals
    the tool fails on with its reason (it crashes on some junction shapes; it is then run signal by
    signal so that one such junction does not cost the others their Webster greens).

    The tool keeps each program's phase sequence and rewrites green durations, so the k-th green
    phase of its output is group Pk. A signal without traffic in the hour gets no program.
    """
    change = Counter(_change_s(g) for s in signals.values() for g in s.groups).most_common(1)
    args = ["-n", str(net), "-r", str(vehicles), "-b", str(begin_s),
            "-y", str(common_yellow_s(signals, settings.yellow_s)),
            "-l", str(change[0][0] if change else settings.yellow_s + settings.all_red_s),
            "-g", str(settings.min_green_s), "--min-cycle", str(settings.min_cycle_s),
            "--max-cycle", str(settings.max_cycle_s), "-R",
            "-H", f"{3600 / settings.saturation_flow_vphpl:.3f}", "-p", "webster"]
    failed: dict[str, str] = {}
    try:
        run_tool("tlsCycleAdaptation.py", [*args, "-o", str(out)])
        outputs = [out]
    except RuntimeError:
        outputs = []
        for k, sid in enumerate(sorted(signals)):
            one = out.with_name(f"{out.stem}-{k}.xml")
            others = ",".join(s for s in sorted(signals) if s != sid) or "none"
            try:
                run_tool("tlsCycleAdaptation.py", [*args, "-o", str(one), "--skip", others])
                outputs.append(one)
            except RuntimeError as exc:
                failed[sid] = "tlsCycleAdaptation.py fails on it: " + str(exc).strip().splitlines()[-1][:160]
    result: dict[str, dict[str, int]] = {}
    for path in outputs:
        for tl in ET.parse(path).getroot().iter("tlLogic"):
            sig = signals.get(cast(str, tl.get("id")))
            if sig is None:
                continue
            green_phases = [round(float(cast(str, ph.get("duration")))) for ph in tl.iter("phase")
                            if is_green(cast(str, ph.get("state")))]
            timed = [g for g in sig.groups if not g.is_walk]   # an all-red walk is no green to the tool
            if len(green_phases) == len(timed):
                result[sig.id] = {g.name: d for g, d in zip(timed, green_phases)}
    return result, failed


def coordinator_offsets(net: Path, programs: Path, vehicles: Path, out: Path) -> dict[str, int]:
    """tlsCoordinator.py offsets (seconds) for the programs of an additional file on one hour's routes."""
    # the tool reads routes line by line (sumolib's parse_fast): one element per line
    lined = vehicles.with_name(vehicles.stem + ".lined.xml")
    if not lined.is_file():
        tree = ET.parse(vehicles)
        ET.indent(tree)
        tree.write(lined)
    run_tool("tlsCoordinator.py", ["-n", str(net), "-r", str(lined), "-a", str(programs), "-o", str(out)])
    return {cast(str, tl.get("id")): round(float(tl.get("offset", 0)))
            for tl in ET.parse(out).getroot().iter("tlLogic")}


def plan_of(programs: dict[str, list[PeriodProgram]], *, district: str, target_date: str, name: str,
            notes: tuple[str, ...] = ()) -> Plan:
    """A Plan of per-signal period programs (keyed by signal id)."""
    return Plan(district=district, target_date=target_date, name=name, inputs={}, policy={"policy": "none"},
                notes=notes, intersections=tuple(IntersectionPlan(i, tuple(ps)) for i, ps in sorted(programs.items())))
