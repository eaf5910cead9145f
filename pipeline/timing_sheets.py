"""Timing sheets: a plan as the CSV set an engineer reads, edits in a spreadsheet and keys into a
controller, and the same sheets read back as a plan (the format is documented in the README).

Four files in one folder:

- `phases.csv`    per signal, one row per phase: its number, name, ring, the movements and
                  crosswalks it serves, the longest crosswalk, minimum green, yellow, all-red,
                  walk and pedestrian clearance
- `patterns.csv`  per signal, one row per pattern (a period's program): cycle, offset and the point
                  it refers to, the phase sequence, the split of every phase (green + yellow +
                  all-red), whether its greens are actuated, and what changed against the incumbent
- `schedule.csv`  per signal: day type, start time, pattern (the time-of-day table)
- `actuation.csv` per actuated phase of a pattern: minimum and maximum green, whether it may be skipped

Phase numbers: on a plain four-leg cross planned on the product's four phases (NTST, NLSL, ETWT,
ELWL), NEMA dual-ring numbering with the east-west road as the main street: ring 1 holds 1
(westbound left), 2 (eastbound through), 3 (northbound left), 4 (southbound through); ring 2 holds
5 (eastbound left), 6 (westbound through), 7 (southbound left), 8 (northbound through); each of the
product's phases runs a concurrent pair (ETWT is 2+6, ELWL 1+5, NTST 4+8, NLSL 3+7), and the exclusive
pedestrian phase is 9, across both rings. Any other signal keeps its street program's own phase
order: phase n is the program's n-th green (`P{n-1}` in the plan).

Every figure is whole seconds. Walk is the district's walk interval; pedestrian clearance is the
longest crosswalk the phase serves at the district's walking speed. The offset refers to the start
of the green (or, as the district's `offset_reference` sets, of the yellow) of the reference phase,
counted from local midnight; an export refers to the main street's through (2+6) where the pattern
runs it, else to the pattern's first phase. The sheets carry no plan id: the same timings give the
same bytes.
"""

from __future__ import annotations

import csv
import io
import math
import re
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass, replace
from pathlib import Path

from pipeline.district import District, SignalSettings
from pipeline.errors import UserError
from pipeline.network import PHASES, Intersection, Network
from pipeline.plan import SUMO_MAX_GAP_S, IntersectionPlan, PeriodProgram, PhaseTiming, Plan, minutes, own_gap
from pipeline.signals import PED_PHASE, Signal

PHASES_CSV = "phases.csv"
PATTERNS_CSV = "patterns.csv"
SCHEDULE_CSV = "schedule.csv"
ACTUATION_CSV = "actuation.csv"
FILES = (PHASES_CSV, PATTERNS_CSV, SCHEDULE_CSV, ACTUATION_CSV)

PED = PED_PHASE
GREEN_START, YELLOW_START = "green_start", "yellow_start"
# NEMA number -> (the product's phase, the approach it serves, ring, the leg its pedestrians cross)
NEMA: dict[int, tuple[str, str, str, str]] = {
    1: ("ELWL", "E", "1", ""), 2: ("ETWT", "W", "1", "S"), 3: ("NLSL", "S", "1", ""), 4: ("NTST", "N", "1", "W"),
    5: ("ELWL", "W", "2", ""), 6: ("ETWT", "E", "2", "N"), 7: ("NLSL", "N", "2", ""), 8: ("NTST", "S", "2", "E"),
    9: (PED, "", "1+2", "N E S W"),
}
NEMA_PAIR = {"ETWT": (2, 6), "ELWL": (1, 5), "NTST": (4, 8), "NLSL": (3, 7), PED: (9,)}
MAIN_THROUGH = "ETWT"
_DIRECTION = {"N": "southbound", "S": "northbound", "E": "westbound", "W": "eastbound"}

PHASE_FIELDS = ["signal", "phase", "name", "ring", "movements", "crosswalks", "crosswalk_m", "min_green_s",
                "yellow_s", "all_red_s", "walk_s", "ped_clearance_s"]
SCHEDULE_FIELDS = ["signal", "day_type", "start", "pattern"]
ACTUATION_FIELDS = ["signal", "pattern", "phase", "min_green_s", "max_green_s", "skippable"]
_PATTERN_HEAD = ["signal", "pattern", "cycle_s", "offset_s", "offset_reference", "sequence"]
_PATTERN_TAIL = ["mode", "detector_gap_s", "max_gap_s", "rests", "changed_from_incumbent"]
_REFERENCE = re.compile(r"^start of ([0-9+]+) (green|yellow)$")


@dataclass(frozen=True)
class SheetPhase:
    """One phase of a signal as a controller's phase table holds it."""

    signal: str
    number: int
    name: str               # the plan's phase: NTST/NLSL/ETWT/ELWL/PED, or P0, P1... on a street program
    ring: str
    movements: str          # "W T; W R": approach and movement; "(permissive)" where the green is `g`
    crosswalks: str         # legs (a cross) or crossing edges (a street program) its pedestrians walk
    crosswalk_m: float      # the longest of them
    min_green_s: int
    yellow_s: int
    all_red_s: int
    walk_s: int
    ped_clearance_s: int


@dataclass(frozen=True)
class SheetPattern:
    """One period's program: cycle, referenced offset, sequence of phase groups, a split per phase."""

    signal: str
    pattern: int
    cycle_s: int
    offset_s: int
    offset_reference: str          # "start of 2+6 green"
    sequence: tuple[tuple[int, ...], ...]   # concurrent phase numbers, in the order they run
    splits: dict[int, int]
    actuated: bool
    detector_gap_s: float | None
    max_gap_s: float | None        # the gap that ends an actuated green (a controller's passage time)
    rests: bool
    changed: dict[str, str]        # field -> the incumbent's value ("none": it has no such phase)


@dataclass(frozen=True)
class ScheduleEntry:
    signal: str
    day_type: str
    start: str
    pattern: int


@dataclass(frozen=True)
class ActuatedPhase:
    signal: str
    pattern: int
    phase: int
    min_green_s: int
    max_green_s: int
    skippable: bool


@dataclass(frozen=True)
class TimingSheets:
    phases: tuple[SheetPhase, ...]
    patterns: tuple[SheetPattern, ...]
    schedule: tuple[ScheduleEntry, ...]
    actuation: tuple[ActuatedPhase, ...]

    def files(self) -> dict[str, bytes]:
        """Each CSV file's bytes (Unix line ends, a header row, rows in signal and number order)."""
        numbers = sorted({n for p in self.patterns for n in p.splits})
        pattern_fields = [*_PATTERN_HEAD, *(f"split_{n}" for n in numbers), *_PATTERN_TAIL]
        return {
            PHASES_CSV: _csv(PHASE_FIELDS, ([p.signal, p.number, p.name, p.ring, p.movements, p.crosswalks,
                                             _num(p.crosswalk_m), p.min_green_s, p.yellow_s, p.all_red_s, p.walk_s,
                                             p.ped_clearance_s] for p in self.phases)),
            PATTERNS_CSV: _csv(pattern_fields, ([p.signal, p.pattern, p.cycle_s, p.offset_s, p.offset_reference,
                                                 _sequence_text(p.sequence),
                                                 *(p.splits.get(n, "") for n in numbers),
                                                 "actuated" if p.actuated else "fixed",
                                                 "" if p.detector_gap_s is None else _num(p.detector_gap_s),
                                                 "" if p.max_gap_s is None else _num(p.max_gap_s),
                                                 "yes" if p.rests else "",
                                                 "; ".join(f"{k} {v}" for k, v in p.changed.items())]
                                                for p in self.patterns)),
            SCHEDULE_CSV: _csv(SCHEDULE_FIELDS, ([e.signal, e.day_type, e.start, e.pattern] for e in self.schedule)),
            ACTUATION_CSV: _csv(ACTUATION_FIELDS, ([a.signal, a.pattern, a.phase, a.min_green_s, a.max_green_s,
                                                    "yes" if a.skippable else ""] for a in self.actuation)),
        }

    def write(self, folder: Path) -> list[Path]:
        """Write the four files into `folder` (created); each is written whole, then moved in place."""
        folder = Path(folder)
        folder.mkdir(parents=True, exist_ok=True)
        out = []
        for name, data in self.files().items():
            tmp = folder / f".{name}.tmp"
            tmp.write_bytes(data)
            tmp.replace(folder / name)
            out.append(folder / name)
        return out


def _csv(fields: Sequence[str], rows: Iterable[Sequence[object]]) -> bytes:
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(fields)
    for row in rows:
        w.writerow(row)
    return buf.getvalue().encode()


def _num(x: float) -> str:
    return str(int(x)) if float(x).is_integer() else str(x)


def _sequence_text(seq: Sequence[Sequence[int]]) -> str:
    return ", ".join("+".join(str(n) for n in grp) for grp in seq)


def is_nema(ip: IntersectionPlan, network: Network) -> bool:
    """Whether a signal's plan is on the product's four phases of a plain cross (NEMA numbering)."""
    return ip.intersection_id in network.intersections and all(
        ph.name in (*PHASES, PED) for period in ip.periods for ph in period.phases)


def walk_and_clearance(crossing_m: float, signal: SignalSettings) -> tuple[int, int]:
    """Walk interval and pedestrian clearance over a crosswalk of `crossing_m` (none: 0 and 0);
    together they are `planner.judge.constraints.pedestrian_time_s`."""
    if not crossing_m:
        return 0, 0
    return signal.pedestrian_walk_s, math.ceil(crossing_m / signal.pedestrian_speed_mps)


# --- export ----------------------------------------------------------------------------------------

def _nema_phases(inter: Intersection, signal: SignalSettings, change: Mapping[str, tuple[int, int]],
                 used: set[str]) -> list[SheetPhase]:
    rows = []
    for number, (name, app, ring, legs) in NEMA.items():
        if name not in used:
            continue
        if name == PED:
            movements, crossing = "", max(inter.crossing_m.values(), default=0.0)
            walks = ", ".join(f"{leg} leg" for leg in legs.split())
            min_green = 0
        else:
            mov = name[1]
            movements = "; ".join(f"{app} {m}" for m in (mov, "R") if (app, m) in inter.exit_edges
                                  and (m != "R" or mov == "T"))
            crossing = inter.crossing_m.get(legs, 0.0) if legs else 0.0
            walks = f"{legs} leg" if legs else ""
            min_green = signal.min_green_s
        walk, clear = walk_and_clearance(crossing, signal)
        yellow, all_red = change[name]
        rows.append(SheetPhase(inter.id, number, name, ring, movements, walks, crossing, min_green, yellow, all_red,
                               walk, clear))
    return rows


def _group_movements(sig: Signal, state: str) -> tuple[str, str, float]:
    """What a green state serves: vehicle movements by approach, and the crosswalks with the longest."""
    movements: list[str] = []
    crossings: list[str] = []
    longest = 0.0
    for lk in sig.links:
        if lk.index >= len(state) or state[lk.index] not in "Gg":
            continue
        if lk.crossing_m:
            edge = lk.to_edge if ":" in lk.to_edge and "_c" in lk.to_edge else lk.from_edge
            if edge not in crossings:
                crossings.append(edge)
            longest = max(longest, lk.crossing_m)
            continue
        side = sig.approaches.get(lk.from_edge, lk.from_edge)
        text = f"{side} {lk.movement}" + (" (permissive)" if state[lk.index] == "g" else "")
        if text not in movements:
            movements.append(text)
    return "; ".join(movements), " ".join(crossings), longest


def _group_phases(sig: Signal, signal: SignalSettings) -> list[SheetPhase]:
    rows = []
    for k, g in enumerate(sig.groups):
        movements, crossings, longest = _group_movements(sig, g.green_state)
        walk, clear = walk_and_clearance(longest, signal)
        least = g.green_s if g.is_walk else min(signal.min_green_s, max(g.green_s, 1))   # a walk: the street's
        rows.append(SheetPhase(sig.id, k + 1, g.name, "", movements, crossings, longest,
                               least, g.yellow_s, g.all_red_s, walk, clear))
    return rows


def _change_intervals(ip: IntersectionPlan) -> dict[str, tuple[int, int]]:
    """Each phase's yellow and all-red: one per phase in every period, as a phase table holds them."""
    out: dict[str, tuple[int, int]] = {}
    for period in ip.periods:
        for ph in period.phases:
            if out.setdefault(ph.name, (ph.yellow_s, ph.all_red_s)) != (ph.yellow_s, ph.all_red_s):
                raise ValueError(f"{ip.intersection_id} {ph.name}: yellow and all-red {out[ph.name]} in one period "
                                 f"and {(ph.yellow_s, ph.all_red_s)} in another; a phase table holds one of each")
    return out


def _groups_of(period: PeriodProgram, numbers: Mapping[str, tuple[int, ...]]) -> tuple[tuple[int, ...], ...]:
    return tuple(numbers[ph.name] for ph in period.phases)


def _reference(period: PeriodProgram, nema: bool) -> str:
    """The phase the offset refers to: the main street's through on a NEMA cross, else the first."""
    if nema and any(ph.name == MAIN_THROUGH for ph in period.phases):
        return MAIN_THROUGH
    return period.phases[0].name


def _referenced_offset(period: PeriodProgram, ref: str, point: str) -> int:
    """SUMO's offset (the first phase's green starts then) moved to the start of `ref`'s green or yellow."""
    start = 0
    for ph in period.phases:
        if ph.name == ref:
            break
        start += ph.duration_s
    else:
        raise KeyError(ref)
    if point == YELLOW_START:
        start += next(ph.green_s for ph in period.phases if ph.name == ref)
    return (period.offset_s + start) % period.cycle_s


def _at(programs: Sequence[PeriodProgram], hhmm: str) -> PeriodProgram | None:
    t = minutes(hhmm)
    return next((p for p in programs if minutes(p.start) <= t < minutes(p.end)), None)


def sheets_from_plan(plan: Plan, network: Network, signal: SignalSettings,
                     incumbent: Mapping[str, Sequence[PeriodProgram]] | None = None) -> TimingSheets:
    """The plan as timing sheets; each pattern's cycle, offset and splits that differ from the
    incumbent's program in force at the pattern's start are marked with the incumbent's value."""
    point = signal.offset_reference
    phases: list[SheetPhase] = []
    patterns: list[SheetPattern] = []
    schedule: list[ScheduleEntry] = []
    actuation: list[ActuatedPhase] = []
    for ip in sorted(plan.intersections, key=lambda i: i.intersection_id):
        sid = ip.intersection_id
        nema = is_nema(ip, network)
        change = _change_intervals(ip)
        if nema:
            rows = _nema_phases(network.intersections[sid], signal, change, set(change))
            numbers = {name: NEMA_PAIR[name] for name in change}
        else:
            sig = network.signals.get(network.intersections[sid].tls_id if sid in network.intersections else sid)
            if sig is None:
                raise UserError(f"plan {plan.plan_id}: intersection {sid!r} is not a signal of {network.path.name}")
            rows = _group_phases(sig, signal)
            numbers = {r.name: (r.number,) for r in rows}
        phases += rows
        theirs = list((incumbent or {}).get(sid, ()))
        if not nema and any(ph.name not in numbers for prog in theirs for ph in prog.phases):
            # an incumbent file on the four NEMA phases, against a plan on the street's groups: the street
            # program those groups come from is the one to mark changes against
            theirs = [street] if sig is not None and (street := _street_program(sig)) is not None else []
        for k, period in enumerate(ip.periods, start=1):
            ref = _reference(period, nema)
            seq = _groups_of(period, numbers)
            splits = {n: ph.duration_s for ph in period.phases for n in numbers[ph.name]}
            offset = _referenced_offset(period, ref, point)
            pattern = SheetPattern(sid, k, period.cycle_s, offset,
                                   f"start of {'+'.join(map(str, numbers[ref]))} {point.split('_')[0]}", seq, splits,
                                   period.actuated, period.detector_gap_s,
                                   (period.max_gap_s or SUMO_MAX_GAP_S) if period.actuated else None, period.rests,
                                   _changes(period, _at(theirs, period.start), ref, point, numbers, offset, splits))
            patterns.append(pattern)
            schedule.append(ScheduleEntry(sid, plan.target_date, period.start, k))
            for ph in period.phases:
                if ph.actuated:
                    for n in numbers[ph.name]:
                        actuation.append(ActuatedPhase(sid, k, n, int(ph.min_green_s or 0), int(ph.max_green_s or 0),
                                                       ph.skippable))
    return TimingSheets(tuple(phases), tuple(patterns), tuple(schedule), tuple(actuation))


def _changes(period: PeriodProgram, street: PeriodProgram | None, ref: str, point: str,
             numbers: Mapping[str, tuple[int, ...]], offset: int, splits: Mapping[int, int]) -> dict[str, str]:
    """Field -> the incumbent's value, for the fields the pattern changes (none without an incumbent)."""
    if street is None:
        return {}
    out: dict[str, str] = {}
    if street.cycle_s != period.cycle_s:
        out["cycle_s"] = str(street.cycle_s)
    try:
        theirs = _referenced_offset(street, ref, point)
    except KeyError:
        theirs = None
    if theirs is not None and theirs != offset:
        out["offset_s"] = str(theirs)
    old = {n: ph.duration_s for ph in street.phases if ph.name in numbers for n in numbers[ph.name]}
    for n in sorted(set(old) | set(splits)):
        if old.get(n) != splits.get(n):   # a changed split, a phase left out or one the incumbent lacks
            out[f"split_{n}"] = str(old[n]) if n in old else "none"
    return out


def street_incumbent(network: Network, incumbent_file: Path | None) -> dict[str, list[PeriodProgram]]:
    """The programs on the street today, per signal: the incumbent file's periods where it names
    the product's phases, else the street program each signal runs (one period, all day)."""
    from pipeline.sumo.programs import additional_to_periods
    out: dict[str, list[PeriodProgram]] = {}
    if incumbent_file is not None and Path(incumbent_file).is_file():
        out = additional_to_periods(incumbent_file, network, skip_unnamed=True)
    ids = {i.tls_id: i.id for i in network.intersections.values()}
    for tls, sig in network.signals.items():
        sid = ids.get(tls, tls)
        if sid in out or not sig.groups or sig.cycle_s <= 0:
            continue
        if (street := _street_program(sig)) is not None:
            out[sid] = [street]
    return out


def _street_program(sig: Signal) -> PeriodProgram | None:
    """The program a signal runs, on its own groups, all day (None where it cannot be one)."""
    phases = tuple(PhaseTiming(g.name, g.green_s, g.yellow_s, g.all_red_s) for g in sig.groups)
    try:
        return PeriodProgram("00:00", "24:00", sig.cycle_s, sig.offset_s % sig.cycle_s, phases)
    except ValueError:
        return None


def district_sheets(plan: Plan, network: Network, district: District) -> TimingSheets:
    """The plan's sheets with the district's settings, marked against its incumbent."""
    return sheets_from_plan(plan, network, district.signal, street_incumbent(network, district.incumbent_file))


def write_plan_sheets(plan: Plan, network: Network, district: District, folder: Path) -> list[Path]:
    """Write the plan's timing sheets (the four CSV files) into `folder`."""
    return district_sheets(plan, network, district).write(folder)


# --- import ----------------------------------------------------------------------------------------

class _Errors:
    """Every defect of a sheet set, one line each naming the file, row and field."""

    def __init__(self, folder: Path) -> None:
        self.folder = folder
        self.lines: list[str] = []

    def add(self, file: str, row: int | None, fld: str | None, msg: str) -> None:
        where = f"{self.folder / file}" + (f" row {row}" if row is not None else "") + (f" {fld}" if fld else "")
        self.lines.append(f"{where}: {msg}")

    def raise_any(self) -> None:
        if self.lines:
            raise UserError("\n".join(self.lines))


def _read(folder: Path, name: str, fields: Sequence[str], errors: _Errors,
          required: bool = True) -> list[tuple[int, dict[str, str]]]:
    """(row number as a spreadsheet shows it, row) of one file; the header is row 1."""
    path = folder / name
    if not path.is_file():
        if required:
            errors.add(name, None, None, "no such file; a timing sheet set has " + ", ".join(FILES[:3]))
        return []
    with open(path, newline="", encoding="utf-8-sig") as f:
        reader = csv.DictReader(f)
        lacking = [c for c in fields if c not in (reader.fieldnames or [])]
        if lacking:
            errors.add(name, 1, None, f"no column {', '.join(lacking)}; expected {', '.join(fields)}")
            return []
        return [(k, {key: (v or "").strip() for key, v in row.items() if key is not None})
                for k, row in enumerate(reader, start=2) if any((v or "").strip() for v in row.values() if v)]


def _int(errors: _Errors, file: str, row: int, rec: Mapping[str, str], fld: str, *, blank: int | None = None,
         lo: int = 0) -> int | None:
    text = rec.get(fld, "")
    if text == "" and blank is not None:
        return blank
    try:
        value = int(text)
    except ValueError:
        errors.add(file, row, fld, f"{text!r}; expected whole seconds")
        return None
    if value < lo:
        errors.add(file, row, fld, f"{value}; expected at least {lo}")
        return None
    return value


def _movement_set(inter: Intersection | None, sig: Signal | None) -> set[str]:
    """Every "approach movement" the signal has (what a phase's movements may name)."""
    if inter is not None:
        return {f"{a} {m}" for a, m in inter.exit_edges}
    assert sig is not None
    return {f"{sig.approaches.get(lk.from_edge, lk.from_edge)} {lk.movement}" for lk in sig.links if not lk.crossing_m}


def plan_from_sheets(folder: Path, network: Network, signal: SignalSettings, *, district: str, target_date: str,
                     name: str = "incumbent", inputs: dict[str, str] | None = None) -> Plan:
    """Read a timing sheet set back as a plan, checked against the network: every signal, phase and
    movement exists, splits sum to the cycle and hold each phase's minimum green (or walk and
    clearance) with its yellow and all-red, each signal's schedule covers the day once. Any defect is
    one UserError, a line per defect naming the file, row and field."""
    folder = Path(folder)
    errors = _Errors(folder)
    phase_rows = _read(folder, PHASES_CSV, PHASE_FIELDS, errors)
    pattern_rows = _read(folder, PATTERNS_CSV, [*_PATTERN_HEAD, "mode"], errors)
    schedule_rows = _read(folder, SCHEDULE_CSV, SCHEDULE_FIELDS, errors)
    actuation_rows = _read(folder, ACTUATION_CSV, ACTUATION_FIELDS, errors, required=False)
    errors.raise_any()

    # phases
    table: dict[str, dict[int, SheetPhase]] = {}
    # a sheet on the street's own groups may have its walk (PED) too, numbered in the street's order
    nema_named = {rec["signal"] for _, rec in phase_rows if rec["name"] in PHASES}
    for row, rec in phase_rows:
        sid = rec["signal"]
        inter = network.intersections.get(sid)
        sig = network.signals.get(inter.tls_id if inter else sid)
        if sig is None:
            errors.add(PHASES_CSV, row, "signal", f"{rec['signal']!r} is not a signal of {network.path.name}")
            continue
        number = _int(errors, PHASES_CSV, row, rec, "phase", lo=1)
        nums = {f: _int(errors, PHASES_CSV, row, rec, f, blank=0) for f in
                ("min_green_s", "yellow_s", "all_red_s", "walk_s", "ped_clearance_s")}
        if number is None or any(v is None for v in nums.values()):
            continue
        pname = rec["name"]
        on_nema = inter is not None and (pname in PHASES or (pname == PED and sid in nema_named))
        if on_nema:
            if NEMA.get(number, ("",))[0] != pname:
                errors.add(PHASES_CSV, row, "phase", f"phase {number} named {pname}; NEMA numbering gives {pname} "
                           f"phase {'+'.join(map(str, NEMA_PAIR.get(pname, ())))}")
                continue
        elif not any(g.name == pname for g in sig.groups):
            errors.add(PHASES_CSV, row, "name", f"{pname!r} is not a phase of signal {rec['signal']} (it has "
                       f"{', '.join([*PHASES, PED] if inter is not None else [])}"
                       f"{', ' if inter is not None else ''}{', '.join(g.name for g in sig.groups)})")
            continue
        have = _movement_set(inter, sig) if on_nema else _movement_set(None, sig)
        for mv in (m.strip() for m in rec["movements"].split(";") if m.strip()):
            if mv.removesuffix(" (permissive)") not in have:
                errors.add(PHASES_CSV, row, "movements", f"{mv!r}: signal {rec['signal']} has no such movement "
                           f"(it has {', '.join(sorted(have))})")
        if number in table.setdefault(sid, {}):
            errors.add(PHASES_CSV, row, "phase", f"phase {number} of {rec['signal']} given twice")
            continue
        try:
            crossing = float(rec["crosswalk_m"] or 0)
        except ValueError:
            errors.add(PHASES_CSV, row, "crosswalk_m", f"{rec['crosswalk_m']!r}; expected metres")
            crossing = 0.0
        table[sid][number] = SheetPhase(sid, number, pname, rec["ring"], rec["movements"], rec["crosswalks"],
                                        crossing, *(int(nums[f] or 0) for f in ("min_green_s", "yellow_s",
                                                                                "all_red_s", "walk_s",
                                                                                "ped_clearance_s")))

    # actuation
    ranges: dict[tuple[str, int, int], tuple[int, int, bool]] = {}
    for row, rec in actuation_rows:
        sid = rec["signal"]
        vals = [_int(errors, ACTUATION_CSV, row, rec, f, lo=lo) for f, lo in
                (("pattern", 1), ("phase", 1), ("min_green_s", 1), ("max_green_s", 1))]
        if any(v is None for v in vals):
            continue
        a_pat, a_num, lo, hi = (int(v or 0) for v in vals)
        ranges[(sid, a_pat, a_num)] = (lo, hi, rec["skippable"].lower() in ("yes", "true", "1"))

    # patterns
    programs: dict[tuple[str, int], PeriodProgram] = {}
    for row, rec in pattern_rows:
        sid = rec["signal"]
        if sid not in table:
            if network.signals.get(network.intersections[sid].tls_id if sid in network.intersections else sid) is None:
                errors.add(PATTERNS_CSV, row, "signal", f"{rec['signal']!r} is not a signal of {network.path.name}")
            else:
                errors.add(PATTERNS_CSV, row, "signal", f"signal {rec['signal']} has no phases in {PHASES_CSV}")
            continue
        pat = _int(errors, PATTERNS_CSV, row, rec, "pattern", lo=1)
        cycle = _int(errors, PATTERNS_CSV, row, rec, "cycle_s", lo=1)
        offset = _int(errors, PATTERNS_CSV, row, rec, "offset_s")
        if pat is None or cycle is None or offset is None:
            continue
        seq: list[tuple[int, ...]] = []
        for token in (t.strip() for t in rec["sequence"].split(",") if t.strip()):
            try:
                seq.append(tuple(int(n) for n in token.split("+")))
            except ValueError:
                errors.add(PATTERNS_CSV, row, "sequence", f"{token!r}; expected phase numbers such as 2+6")
        phases: list[PhaseTiming] = []
        ok = bool(seq)
        if not seq:
            errors.add(PATTERNS_CSV, row, "sequence", "no phases; expected the phase numbers in the order they run")
        exclusive_ped = any(table[sid].get(n, None) is not None and table[sid][n].name == PED for g in seq for n in g)
        for grp in seq:
            rows_of = [table[sid].get(n) for n in grp]
            missing = [n for n, r in zip(grp, rows_of) if r is None]
            if missing:
                errors.add(PATTERNS_CSV, row, "sequence", f"phase {missing[0]} is not in {PHASES_CSV} for "
                           f"{rec['signal']}")
                ok = False
                continue
            names = {r.name for r in rows_of if r is not None}
            splits = {n: _int(errors, PATTERNS_CSV, row, rec, f"split_{n}", lo=1) for n in grp}
            if any(v is None for v in splits.values()):
                ok = False
                continue
            if len(names) != 1 or len(set(splits.values())) != 1:
                errors.add(PATTERNS_CSV, row, f"split_{grp[0]}", f"phases {'+'.join(map(str, grp))} run together "
                           "as one phase: they need one name and one split")
                ok = False
                continue
            ph = rows_of[0]
            assert ph is not None
            split = int(next(iter(splits.values())) or 0)
            green = split - ph.yellow_s - ph.all_red_s
            ped_s = 0 if (exclusive_ped and ph.name != PED) else ph.walk_s + ph.ped_clearance_s
            need = max(ph.min_green_s, ped_s, 1)
            if green < need:
                errors.add(PATTERNS_CSV, row, f"split_{grp[0]}",
                           f"{split} s leaves {green} s of green; phase {grp[0]} needs at least {need} s "
                           f"({'walk and pedestrian clearance' if ped_s >= ph.min_green_s else 'minimum green'}) "
                           f"plus {ph.yellow_s} s yellow and {ph.all_red_s} s all-red")
                ok = False
                continue
            rng = ranges.get((sid, pat, grp[0]))
            if rec["mode"] == "actuated" and rng is not None:
                phases.append(PhaseTiming(ph.name, green, ph.yellow_s, ph.all_red_s, rng[0], rng[1], rng[2]))
            else:
                phases.append(PhaseTiming(ph.name, green, ph.yellow_s, ph.all_red_s))
        if not ok:
            continue
        total = sum(p.duration_s for p in phases)
        if total != cycle:
            errors.add(PATTERNS_CSV, row, "cycle_s", f"splits sum to {total} s, the cycle is {cycle} s")
            continue
        m = _REFERENCE.match(rec["offset_reference"])
        ref_grp = tuple(int(n) for n in m.group(1).split("+")) if m else None
        if m is None or ref_grp not in seq:
            errors.add(PATTERNS_CSV, row, "offset_reference", f"{rec['offset_reference']!r}; expected 'start of N "
                       "green' or 'start of N yellow' with N a phase group of the sequence, e.g. 'start of 2+6 green'")
            continue
        k = seq.index(ref_grp)
        lead = sum(p.duration_s for p in phases[:k]) + (phases[k].green_s if m.group(2) == "yellow" else 0)
        gaps: dict[str, float | None] = {}
        for column in ("detector_gap_s", "max_gap_s"):
            gap = rec.get(column, "")
            try:
                gaps[column] = float(gap) if gap else None
            except ValueError:
                errors.add(PATTERNS_CSV, row, column, f"{gap!r}; expected seconds")
        if len(gaps) < 2:
            continue
        if (sid, pat) in programs:
            errors.add(PATTERNS_CSV, row, "pattern", f"pattern {pat} of {rec['signal']} given twice")
            continue
        rests = rec.get("rests", "").lower() in ("yes", "true", "1")
        actuated = any(p.actuated for p in phases)
        # a controller passing over a skipped phase times the district's all-red, as the plan's programs do
        passing = signal.all_red_s if any(p.skippable for p in phases) else 0
        try:
            programs[(sid, pat)] = PeriodProgram("00:00", "24:00", cycle, (offset - lead) % cycle, tuple(phases),
                                                 gaps["detector_gap_s"] if actuated else None, rests and actuated,
                                                 passing, own_gap(gaps["max_gap_s"]) if actuated else None)
        except ValueError as exc:
            errors.add(PATTERNS_CSV, row, "mode", str(exc))

    # schedule
    days: dict[str, list[tuple[int, str, int]]] = {}
    day_types = {rec["day_type"] for _, rec in schedule_rows}
    if len(day_types) > 1:
        errors.add(SCHEDULE_CSV, None, "day_type", f"day types {', '.join(sorted(day_types))}; the incumbent is one "
                   "day's plan: give the schedule of one day type")
    for row, rec in schedule_rows:
        sid = rec["signal"]
        pat = _int(errors, SCHEDULE_CSV, row, rec, "pattern", lo=1)
        if not re.fullmatch(r"\d{2}:\d{2}", rec["start"]) or not 0 <= minutes(rec["start"]) < 24 * 60:
            errors.add(SCHEDULE_CSV, row, "start", f"{rec['start']!r}; expected HH:MM from 00:00 to 23:59")
            continue
        if pat is None:
            continue
        if sid not in table:
            errors.add(SCHEDULE_CSV, row, "signal", f"{rec['signal']!r} has no phases in {PHASES_CSV}")
            continue
        if (sid, pat) not in programs:
            errors.add(SCHEDULE_CSV, row, "pattern", f"pattern {pat} of {rec['signal']} is not in {PATTERNS_CSV}")
            continue
        days.setdefault(sid, []).append((row, rec["start"], pat))
    out: list[IntersectionPlan] = []
    for sid in sorted(table):
        entries = sorted(days.get(sid, []), key=lambda e: minutes(e[1]))
        if not entries:
            errors.add(SCHEDULE_CSV, None, "signal", f"signal {sid} has no schedule row (expected one from 00:00)")
            continue
        if entries[0][1] != "00:00":
            errors.add(SCHEDULE_CSV, entries[0][0], "start", f"{sid}'s day starts at {entries[0][1]}: the time from "
                       "00:00 has no pattern (add a row at 00:00)")
        periods = []
        for (row, start, pat), nxt in zip(entries, [*entries[1:], None]):
            if nxt is not None and nxt[1] == start:
                errors.add(SCHEDULE_CSV, nxt[0], "start", f"{sid} at {start}: two patterns overlap "
                           f"(row {row} also starts then)")
                continue
            periods.append(replace(programs[(sid, pat)], start=start, end=nxt[1] if nxt else "24:00"))
        out.append(IntersectionPlan(sid, tuple(periods)))
    errors.raise_any()
    return Plan(district=district, target_date=target_date, name=name, inputs=inputs or {},
                policy={"source": f"timing sheets {folder.name}"}, intersections=tuple(out))
