"""Plan <-> SUMO additional file: one `tlLogic` per (intersection, period), `WAUT` switching.

Phase names carry the plan's phase and its part (`NTST`, `NTST:y`, `NTST:r`), so the file converts
back to the same plan without loss. Simulation time 0 is local midnight of the plan's day: each
`wautSwitch` is its period's local start as seconds elapsed since then (`pipeline.daytime`), so on
a clock-change day 07:00 switches at 6 h or 8 h; the periods themselves are read back from each
program's `period` parameter, local wall-clock time as in the plan.
"""

from __future__ import annotations

import xml.etree.ElementTree as ET
from dataclasses import replace
from pathlib import Path
from typing import IO, cast

from sumolib.miscutils import parseTime

from pipeline.daytime import WALL_DAY_S, LocalDay, local_day
from pipeline.errors import UserError
from pipeline.network import PHASES, Network
from pipeline.plan import SUMO_MAX_GAP_S, IntersectionPlan, PeriodProgram, PhaseTiming, Plan, minutes, own_gap
from pipeline.signals import PED_PHASE, Signal

MAX_GAP_S = SUMO_MAX_GAP_S   # written out where the plan sets no gap, so that the file says what it means


def program_id(plan_name: str, period: PeriodProgram) -> str:
    return f"{plan_name}@{period.start}"


def plan_to_additional(plan: Plan, network: Network, out: Path, *, timezone: str) -> Path:
    """Write the plan as a SUMO additional file that `sumo -a` loads, its periods switching at their
    local start on the plan's day in `timezone` (the district's zone)."""
    root = ET.Element("additional")
    root.set("plan_id", plan.plan_id)
    for ip in plan.intersections:
        inter = network.intersections.get(ip.intersection_id)
        if inter is None or not _four_phase(ip):
            sig = network.signals.get(ip.intersection_id)
            if sig is None:
                raise UserError(f"plan {plan.plan_id}: intersection {ip.intersection_id!r} is not a "
                                f"signal of {network.path.name}")
            for period in ip.periods:
                _write_on_groups(root, sig, period, program_id(plan.name, period))
            _write_waut(root, plan, ip, sig.id, timezone)
            continue
        for period in ip.periods:
            if any(ph.skippable for ph in period.phases) or period.rests:
                raise ValueError(f"{ip.intersection_id} {period.start}: skippable or resting greens are written "
                                 "on the incumbent's phases only, not on the four phases")
            tl = _tl_logic(root, inter.tls_id, period, program_id(plan.name, period))
            for ph in period.phases:
                if ph.name == PED_PHASE:  # exclusive walk: no right turn on red across the crosswalks
                    green = yellow = "r" * inter.n_links
                else:
                    green, yellow = inter.green_state(ph.name), inter.yellow_state(ph.name)
                _green_phase(tl, ph, green)
                if ph.yellow_s:
                    ET.SubElement(tl, "phase", duration=str(ph.yellow_s), state=yellow, name=f"{ph.name}:y")
                if ph.all_red_s:
                    ET.SubElement(tl, "phase", duration=str(ph.all_red_s), state=inter.red_state(),
                                  name=f"{ph.name}:r")
            ET.SubElement(tl, "param", key="period", value=f"{period.start}-{period.end}")
        _write_waut(root, plan, ip, inter.tls_id, timezone)
    ET.indent(root)
    out.write_text(ET.tostring(root, encoding="unicode") + "\n")
    return out


def _tl_logic(root: ET.Element, tls_id: str, period: PeriodProgram, prog_id: str) -> ET.Element:
    """A period's program element: SUMO's `actuated` type (detectors it places on every incoming
    lane, `detector-gap` seconds ahead of the stop line, a green ended at the period's gap or
    `MAX_GAP_S`) where the period's greens have ranges, else `static`."""
    tl = ET.SubElement(root, "tlLogic", id=tls_id, type="actuated" if period.actuated else "static",
                       programID=prog_id, offset=str(period.offset_s))
    if period.actuated:
        ET.SubElement(tl, "param", key="max-gap", value=str(period.max_gap_s or MAX_GAP_S))
    if period.detector_gap_s is not None:
        ET.SubElement(tl, "param", key="detector-gap", value=str(period.detector_gap_s))
    return tl


def _green_phase(tl: ET.Element, ph: PhaseTiming, state: str) -> None:
    attrs = {"duration": str(ph.green_s), "state": state, "name": ph.name}
    if ph.actuated:
        attrs.update(minDur=str(ph.min_green_s), maxDur=str(ph.max_green_s))
    ET.SubElement(tl, "phase", attrs)


def _four_phase(ip: IntersectionPlan) -> bool:
    """Whether a junction's plan is on the product's four phases (else on the incumbent's groups)."""
    return all(ph.name in (*PHASES, PED_PHASE) for period in ip.periods for ph in period.phases)


def _write_waut(root: ET.Element, plan: Plan, ip: IntersectionPlan, tls_id: str, timezone: str) -> None:
    if len(ip.periods) > 1:
        day = local_day(plan.target_date, timezone)
        waut = ET.SubElement(root, "WAUT", id=f"waut_{tls_id}", refTime="0",
                             startProg=program_id(plan.name, ip.periods[0]))
        for period in ip.periods:
            begin, end = day.span_s(period.start, period.end)
            if begin < end:   # a period inside the hour a spring-forward skips never runs
                ET.SubElement(waut, "wautSwitch", time=str(begin), to=program_id(plan.name, period))
        ET.SubElement(root, "wautJunction", wautID=f"waut_{tls_id}", junctionID=tls_id)


def _write_on_groups(root: ET.Element, sig: Signal, period: PeriodProgram, prog_id: str) -> None:
    """One period on the incumbent's phase groups: each green with its own states, then the
    incumbent's change interval as it is (`P0`, `P0:y`, `P0:r`, `P0:r2`...); where greens are
    skippable, the changes that pass over them follow (`skips`)."""
    tl = _tl_logic(root, sig.id, period, prog_id)
    first: list[int] = []   # per green: its index, then the index of what follows it in the sequence
    for ph in period.phases:
        g = sig.group(ph.name)
        if (ph.yellow_s, ph.all_red_s) != (g.yellow_s, g.all_red_s):
            raise ValueError(f"{sig.id} {ph.name}: change interval {ph.yellow_s}+{ph.all_red_s} s differs "
                             f"from the incumbent's {g.yellow_s}+{g.all_red_s} s")
        first.append(len(tl.findall("phase")))
        _green_phase(tl, ph, g.green_state)
        seen: dict[str, int] = {}
        for state, dur in g.change:
            kind = "y" if "y" in state.lower() else "r"
            seen[kind] = seen.get(kind, 0) + 1
            suffix = kind if seen[kind] == 1 else f"{kind}{seen[kind]}"
            ET.SubElement(tl, "phase", duration=str(dur), state=state, name=f"{ph.name}:{suffix}")
    if any(ph.skippable for ph in period.phases):
        _write_skips(tl, sig, period, first)
        ET.SubElement(tl, "param", key="skippable", value=" ".join(p.name for p in period.phases if p.skippable))
        if period.passing_all_red_s:
            ET.SubElement(tl, "param", key="passing-all-red", value=str(period.passing_all_red_s))
    if period.rests:
        _write_rests(tl, period, first)
    ET.SubElement(tl, "param", key="period", value=f"{period.start}-{period.end}")


def _write_rests(tl: ET.Element, period: PeriodProgram, first: list[int]) -> None:
    """Each actuated green lists itself first among where it may go next: SUMO's actuated controller
    then keeps it while no other green's detectors call (its default target when none does), and
    goes on to a called one as it would have (`MSActuatedTrafficLightLogic::decideNextPhase`)."""
    phases = tl.findall("phase")
    for k, ph in enumerate(period.phases):
        if ph.actuated:
            green = phases[first[k]]
            green.set("next", f"{first[k]} {green.get('next') or _following(first[k], len(phases))}")
    ET.SubElement(tl, "param", key="rests", value="true")


def skips(sig: Signal, period: PeriodProgram) -> dict[str, list[tuple[str, list[tuple[str, int]]]]]:
    """Per green, the greens it may go to instead of the next when those between are skippable and
    see no vehicle, each with its `passing_change`: its yellow and red each as long as the longest of
    the changes it stands for (on a street whose changes are yellow only, they stand for no red at
    all), the red at least the period's `passing_all_red_s` where a foe turns green."""
    phases = period.phases
    n = len(phases)
    out: dict[str, list[tuple[str, list[tuple[str, int]]]]] = {}
    for k, ph in enumerate(phases):
        t = (k + 1) % n
        while phases[t].skippable and (t + 1) % n != k:
            t = (t + 1) % n
            between = [phases[(k + i) % n] for i in range((t - k) % n)]   # the source and those passed over
            change = passing_change(sig, ph.name, phases[t].name, max(p.yellow_s for p in between),
                                    max(p.all_red_s for p in between), period.passing_all_red_s)
            out.setdefault(ph.name, []).append((phases[t].name, change))
    return out


def passing_change(sig: Signal, source: str, target: str, yellow_s: int, all_red_s: int,
                   passing_all_red_s: int) -> list[tuple[str, int]]:
    """The change interval from one green straight to another the street does not run next: a yellow
    for every link the target does not serve, then red-only, the red at least `passing_all_red_s`
    where a foe of a link it ends turns green in the target. Every state is the source green's with
    links taken away, so it holds no conflict the source did not."""
    src, dst = sig.group(source).green_state, sig.group(target).green_state
    keep = [a in "Gg" and b in "Gg" for a, b in zip(src, dst)]
    yellow = "".join(a if kp else ("y" if a in "Gg" else "r") for a, kp in zip(src, keep))
    red = "".join(a if kp else "r" for a, kp in zip(src, keep))
    ending = {i for i, (a, kp) in enumerate(zip(src, keep)) if a in "Gg" and not kp}
    starting = {j for j, (a, b) in enumerate(zip(src, dst)) if b in "Gg" and a not in "Gg"}
    foe_starts = any((min(i, j), max(i, j)) in sig.foes for i in ending for j in starting)
    red_s = max(all_red_s, passing_all_red_s if foe_starts else 0)
    return [(s, d) for s, d in ((yellow, yellow_s), (red, red_s)) if d > 0 and s != src]


def _write_skips(tl: ET.Element, sig: Signal, period: PeriodProgram, first: list[int]) -> None:
    """The changes that pass over skippable greens, after the sequence; each green lists where it may
    go next (the sequence first, SUMO's actuated controller choosing a target with a vehicle waiting)."""
    phases = tl.findall("phase")
    phases[-1].set("next", "0")   # the sequence closes on its first green, not on the changes after it
    index = {p.name: first[k] for k, p in enumerate(period.phases)}
    by_source = skips(sig, period)
    for k, source in enumerate(p.name for p in period.phases):
        targets = by_source.get(source, [])
        if not targets:
            continue
        nxt = [_following(first[k], len(phases))]
        for target, change in targets:
            start = len(tl.findall("phase"))
            for state, dur in change:
                part = "y" if "y" in state else "r"
                ET.SubElement(tl, "phase", duration=str(dur), state=state, name=f"{source}>{target}:{part}")
            added = tl.findall("phase")[start:]
            if added:
                added[-1].set("next", str(index[target]))
                nxt.append(str(start))
            else:
                nxt.append(str(index[target]))
        phases[first[k]].set("next", " ".join(nxt))


def _following(index: int, n: int) -> str:
    """The phase SUMO runs after `index` of `n` when no `next` says otherwise."""
    return str(index + 1 if index + 1 < n else 0)


def additional_to_periods(path: Path | IO[bytes], network: Network,
                          skip_unnamed: bool = False) -> dict[str, list[PeriodProgram]]:
    """Read the programs of a SUMO additional file back as periods per intersection; with
    `skip_unnamed`, a program whose phases carry no names (a network's own, copied as it is) is left
    out for the caller to read from the network, instead of refused."""
    try:
        root = ET.parse(path).getroot()
    except (OSError, ET.ParseError) as exc:
        raise UserError(f"{path}: not a readable SUMO additional file ({exc})") from exc
    # signals the four-phase reading skips are read on their own phases (none on plain crosses)
    by_tls = {s: s for s in network.signals} if network.skipped else {}
    by_tls.update({i.tls_id: i.id for i in network.intersections.values()})
    out: dict[str, list[PeriodProgram]] = {}
    for tl in root.iter("tlLogic"):
        iid = by_tls.get(tl.get("id", ""))
        if iid is None:
            continue
        params = {p.get("key"): p.get("value") for p in tl.iter("param")}
        start, end = cast(str, params.get("period", "00:00-24:00")).split("-")
        phases: list[PhaseTiming] = []
        for ph in tl.iter("phase"):
            name = ph.get("name") or ""
            dur = int(float(cast(str, ph.get("duration"))))
            base, _, part = name.partition(":")
            if ">" in base:   # a change that passes over skippable greens: written from them, not read
                continue
            if not part:
                actuated = tl.get("type") == "actuated" and ph.get("maxDur") is not None
                lo, hi = ((int(float(cast(str, ph.get("minDur", dur)))), int(float(cast(str, ph.get("maxDur")))))
                          if actuated else (None, None))
                phases.append(PhaseTiming(base, dur, 0, 0, lo, hi))
            elif part.startswith("y"):
                phases[-1] = replace(phases[-1], yellow_s=phases[-1].yellow_s + dur)
            elif part.startswith("r"):
                phases[-1] = replace(phases[-1], all_red_s=phases[-1].all_red_s + dur)
        if not phases or any(not p.name for p in phases):
            if skip_unnamed:
                continue
            raise UserError(f"{path}: program {tl.get('programID')!r} of {tl.get('id')} has unnamed "
                            "phases; expected names NTST/NLSL/ETWT/ELWL with :y and :r parts")
        phases = _skippable(path, tl, params, phases)
        cycle = sum(p.duration_s for p in phases)
        actuated = any(p.actuated for p in phases)
        gap = _seconds_param(path, tl, params, "detector-gap") if actuated else None
        ends = _seconds_param(path, tl, params, "max-gap") if actuated else None
        rests = params.get("rests") == "true" and actuated
        passing = _passing_all_red(path, tl, params) if any(p.skippable for p in phases) else 0
        out.setdefault(iid, []).append(PeriodProgram(start, end, cycle, int(float(tl.get("offset", 0))),
                                                     tuple(phases), gap, rests, passing,
                                                     own_gap(ends)))
    for periods in out.values():
        periods.sort(key=lambda p: minutes(p.start))
    return out


def _skippable(path: Path | IO[bytes], tl: ET.Element, params: dict, phases: list[PhaseTiming]) -> list[PhaseTiming]:
    """The phases with the `skippable` parameter's greens marked; each must be an actuated green."""
    names = set(str(params.get("skippable") or "").split())
    for name in sorted(names - {p.name for p in phases if p.actuated}):
        raise UserError(f"{path}: program {tl.get('programID')!r} of {tl.get('id')}: skippable phase {name!r} is "
                        "not one of its actuated greens; expected names of greens with minDur and maxDur")
    return [replace(p, skippable=p.name in names) for p in phases]


def _passing_all_red(path: Path | IO[bytes], tl: ET.Element, params: dict) -> int:
    """The `passing-all-red` parameter: whole seconds, 0 or more (0 where it is not set)."""
    value = str(params.get("passing-all-red") or "0")
    if not value.isdigit():
        raise UserError(f"{path}: program {tl.get('programID')!r} of {tl.get('id')}: passing-all-red {value!r} is "
                        "not a whole number of seconds")
    return int(value)


def _seconds_param(path: Path | IO[bytes], tl: ET.Element, params: dict, key: str) -> float | None:
    """An actuated program's `detector-gap` or `max-gap` parameter, where it has one."""
    value = params.get(key)
    if value is None:
        return None
    try:
        gap = float(value)
    except ValueError:
        gap = 0.0
    if gap <= 0:
        raise UserError(f"{path}: program {tl.get('programID')!r} of {tl.get('id')}: {key} {value!r}; "
                        "expected a positive number of seconds")
    return gap


def plan_from_additional(path: Path, network: Network, *, district: str, target_date: str, name: str,
                         inputs: dict[str, str] | None = None, policy: dict[str, str] | None = None) -> Plan:
    """A Plan from a SUMO additional file written by `plan_to_additional` (or an incumbent file)."""
    periods = additional_to_periods(path, network)
    return Plan(district=district, target_date=target_date, name=name, inputs=inputs or {},
                policy=policy or {}, intersections=tuple(
                    IntersectionPlan(iid, tuple(ps)) for iid, ps in sorted(periods.items())))


def on_day(additional: Path, day: LocalDay, out: Path) -> Path:
    """An incumbent's programs for `day`: its WAUT switch times, wall-clock seconds of a 24-hour day,
    moved to the seconds they fall at on a 23- or 25-hour day (`out`); the file itself otherwise."""
    try:
        root = ET.parse(additional).getroot()
    except (OSError, ET.ParseError) as exc:
        raise UserError(f"{additional}: not a readable SUMO additional file ({exc})") from exc
    switches = list(root.iter("wautSwitch"))
    if day.length_s == WALL_DAY_S or not switches:
        return Path(additional)
    for sw in switches:
        sw.set("time", str(day.wall_to_elapsed(switch_time_s(sw, additional))))
    out.parent.mkdir(parents=True, exist_ok=True)
    ET.ElementTree(root).write(out, encoding="unicode")
    return out


def switch_time_s(switch: ET.Element, additional: Path) -> int:
    """A `wautSwitch`'s time: wall-clock seconds after local midnight, or one line naming the file."""
    try:
        wall = int(parseTime(cast(str, switch.get("time"))))
    except (TypeError, ValueError):
        raise UserError(f"{additional}: wautSwitch to {switch.get('to')!r} has time {switch.get('time')!r}; "
                        "expected seconds after local midnight") from None
    if not 0 <= wall <= WALL_DAY_S:
        raise UserError(f"{additional}: wautSwitch time {wall} s to {switch.get('to')!r} is outside the day "
                        "(0-86400 s after local midnight)")
    return wall
