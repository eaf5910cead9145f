"""The conflict monitor: what a controller's malfunction management unit checks, run on the exact
bytes of an exported SUMO programs file before anything trusts it.

Conflicts come from the network itself: each junction's `<request>` rows in the `.net.xml`
(`foes`: the two links' paths cross or merge; `response`: this link gives way to that one),
mapped to the signal's link indices through the connections. Two foes green at once are a
conflict unless one of them is a permissive green (`g`) that SUMO's response makes yield to the
other, as a permissive left opposite a protected through does. A protected `G` never yields in
SUMO, so two foes both at `G` are always a conflict. `s` (stop, then turn on red) shows red to
the driver and is treated as red, as a real monitor treats a right turn on red.

Per program: every link's green lasts the minimum green, ends in yellow of the configured time
and then red; a foe's next green starts no sooner than the all-red after that yellow; the cycle
is inside the district's limits and the offset inside the cycle; per period the phase rules of
`planner.judge.constraints` (minimum greens with pedestrian clearance, the pedestrian phase windows)
hold; and SUMO itself loads the file.
"""

from __future__ import annotations

import io
import tempfile
import xml.etree.ElementTree as ET
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import cast

from pipeline.conflicts import SignalConflicts
from pipeline.district import SignalSettings
from pipeline.errors import UserError
from pipeline.network import Network, load_network, network_conflicts
from pipeline.plan import minutes

GREEN = "Gg"
YELLOW = "y"


@dataclass(frozen=True)
class Step:
    """One phase of a program: how long its state holds (an actuated green: from `min_s` to `max_s`)."""

    duration_s: float
    state: str
    name: str
    min_s: float | None = None
    max_s: float | None = None

    @property
    def shortest_s(self) -> float:
        return self.duration_s if self.min_s is None else self.min_s

    @property
    def longest_s(self) -> float:
        return self.duration_s if self.max_s is None else self.max_s


def concurrent_conflicts(state: str, sig: SignalConflicts) -> list[tuple[int, int]]:
    """Foe pairs green together where neither is a permissive green that yields to the other."""
    bad = []
    for i, j in sorted(sig.foes):
        si, sj = state[i], state[j]
        if si not in GREEN or sj not in GREEN:
            continue
        if (si == "g" and (i, j) in sig.yields) or (sj == "g" and (j, i) in sig.yields):
            continue
        bad.append((i, j))
    return bad


def check_program(tls_id: str, program_id: str, offset_s: float, steps: list[Step],
                  sig: SignalConflicts, signal: SignalSettings, street: Clearances | None = None) -> list[str]:
    """Every monitor fault of one program, each a sentence naming the light, program and phase.

    A change that passes over skippable greens (a phase named `A>B:...`) is not part of the cycle:
    the cycle, its longest and the clearances are read on the main sequence, and each passing change
    on its own yellow. Where the street's own program (`street`) runs a shorter green, yellow or
    all-red between two links than the district sets, the plan may run as short as the street does:
    a plan on the incumbent's own phases keeps the street's change intervals. Likewise foes the street
    gives green together (SUMO's right of way settles them there), a link it keeps green all cycle,
    and a cycle as short or as long as the street's are the street's own, not the plan's faults."""
    where = f"{tls_id} program {program_id}"
    if not steps:
        return [f"{where}: no phases"]
    out = []
    passing = [st for st in steps if ">" in st.name]
    main = [st for st in steps if ">" not in st.name]
    for k, st in enumerate(steps):
        if len(st.state) != sig.n_links:
            return [f"{where} phase {k} {st.name!r}: state has {len(st.state)} signals, the junction has "
                    f"{sig.n_links} links"]
        if st.duration_s <= 0:
            out.append(f"{where} phase {k} {st.name!r}: duration {st.duration_s:g} s")
        for i, j in concurrent_conflicts(st.state, sig):
            if street is not None and (i, j) in street.together:
                continue   # the street's own program gives them green together: SUMO's right of way as it runs
            out.append(f"{where} phase {k} {st.name!r}: {sig.label(i)} and {sig.label(j)} conflict and are "
                       f"green together ({st.state[i]}/{st.state[j]})")
    cycle = sum(st.duration_s for st in main)
    own = street.cycle_s if street is not None and street.cycle_s else None
    low, high = (min(signal.min_cycle_s, own), max(signal.max_cycle_s, own)) if own else \
        (signal.min_cycle_s, signal.max_cycle_s)
    if not low <= cycle <= high:
        out.append(f"{where}: cycle {cycle:g} s outside the district's {signal.min_cycle_s}-"
                   f"{signal.max_cycle_s} s")
    longest = sum(st.longest_s for st in main)
    # an actuated cycle with every green at its maximum, as long as the street's at most
    if longest > max(cycle, signal.max_cycle_s, street.longest_s if street is not None else 0.0):
        out.append(f"{where}: every green at its maximum makes a {longest:g} s cycle, above the district's "
                   f"{signal.max_cycle_s} s")
    if not 0 <= offset_s < cycle:
        out.append(f"{where}: offset {offset_s:g} s outside the cycle (0 to {cycle:g} s)")
    for st in passing:
        short = [i for i, c in enumerate(st.state) if c == YELLOW]
        need = min((signal.yellow_s, *(street.yellow_s.get(i, signal.yellow_s) for i in short))) if street else \
            signal.yellow_s
        if short and st.duration_s < need:
            out.append(f"{where} phase {st.name!r}: a change over skipped greens of {st.duration_s:g} s of yellow, "
                       f"the district sets {need:g} s")
    return out + _passing_faults(where, steps, sig, signal, street) + _clearance_faults(where, main, sig, signal,
                                                                                         street)


def _passing_faults(where: str, steps: list[Step], sig: SignalConflicts, signal: SignalSettings,
                    street: Clearances | None) -> list[str]:
    """Each change that passes over skipped greens (`A>B:y`, `A>B:r`), read from green `A` to green
    `B`: a link it ends turns yellow, not straight red, unless the street ends it with no yellow
    too; none turns from yellow back to green unless the street does that; and a foe of a link it
    ends turns green in `B` only after the all-red (the street's own for that pair, where shorter)."""
    greens = {st.name: st for st in steps if ":" not in st.name and ">" not in st.name}
    changes: dict[str, list[Step]] = {}
    for st in steps:
        if ">" in st.name:
            changes.setdefault(st.name.partition(":")[0], []).append(st)
    own = street or Clearances()
    out = []
    for name, change in changes.items():
        src, dst = (greens.get(n) for n in name.split(">", 1))
        if src is None or dst is None:
            out.append(f"{where} phase {name!r}: passes between greens the program does not have")
            continue
        last = change[-1].state
        for i, (a, b) in enumerate(zip(src.state, dst.state)):
            if a not in GREEN or b in GREEN:
                continue
            seen = [st.state[i] for st in change]
            if not seen or seen[0] not in GREEN + YELLOW:
                if min(signal.yellow_s, own.yellow_s.get(i, signal.yellow_s)) > 0:   # atlanta_1x5's street has none
                    out.append(f"{where} phase {name!r}: {sig.label(i)} goes from green to red without yellow")
                continue
            red = sum(st.duration_s for st in change if st.state[i] not in GREEN + YELLOW)
            for j, (c, d) in enumerate(zip(last, dst.state)):
                need = min(signal.all_red_s, own.all_red_s.get((i, j), signal.all_red_s))
                if d in GREEN and c not in GREEN and (min(i, j), max(i, j)) in sig.foes and red < need:
                    out.append(f"{where} phase {name!r}: {sig.label(j)} turns green {red:g} s after its foe "
                               f"{sig.label(i)} turned red, below the all-red of {need:g} s")
        for i, (c, d) in enumerate(zip(last, dst.state)):
            if c == YELLOW and d in GREEN and i not in own.back_to_green:
                out.append(f"{where} phase {name!r}: {sig.label(i)} goes from yellow back to green without red")
    return out


@dataclass
class Clearances:
    """What one program gives each link: its shortest green and yellow, and per foe pair (a, b) the
    shortest wait from a's red to b's green, with the phase index where each was measured."""

    green_s: dict[int, float] = field(default_factory=dict)
    yellow_s: dict[int, float] = field(default_factory=dict)
    all_red_s: dict[tuple[int, int], float] = field(default_factory=dict)
    green_at: dict[int, int] = field(default_factory=dict)
    yellow_at: dict[int, int] = field(default_factory=dict)
    all_red_at: dict[tuple[int, int], int] = field(default_factory=dict)
    back_to_green: dict[int, int] = field(default_factory=dict)   # link -> phase where yellow turns green
    always_green: list[int] = field(default_factory=list)        # links green all cycle that have foes
    together: frozenset[tuple[int, int]] = frozenset()          # foe pairs some phase gives green together
    cycle_s: float = 0.0
    longest_s: float = 0.0                                       # the cycle with every green at its maximum


def clearances(steps: list[Step], sig: SignalConflicts) -> Clearances:
    """Walk one cycle per link from its first green onset: each green run, its yellow, then red."""
    out = Clearances()
    starts = [0.0]
    for st in steps:
        starts.append(starts[-1] + st.duration_s)
    cycle, n = starts[-1], len(steps)
    out.cycle_s = cycle
    out.longest_s = sum(st.longest_s for st in steps)
    out.together = frozenset(pair for st in steps if len(st.state) == sig.n_links
                             for pair in concurrent_conflicts(st.state, sig))
    green_starts: dict[int, list[float]] = {}
    yellow_ends: dict[int, list[tuple[float, int]]] = {}

    def least(table: dict, at: dict, key, value: float, k: int) -> None:
        if key not in table or value < table[key]:
            table[key], at[key] = value, k

    for i in range(sig.n_links):
        chars = [st.state[i] for st in steps]
        if not any(c in GREEN for c in chars):
            continue
        if all(c in GREEN for c in chars):
            if any(i in pair for pair in sig.foes):
                out.always_green.append(i)
            continue
        first = next(k for k in range(n) if chars[k] in GREEN and chars[k - 1] not in GREEN)
        k = first
        while True:
            green_starts.setdefault(i, []).append(starts[k % n])
            g = 0.0   # the shortest this green can run: an actuated one may end at its minimum
            while chars[k % n] in GREEN:
                g += steps[k % n].shortest_s
                k += 1
            least(out.green_s, out.green_at, i, g, (k - 1) % n)
            y = 0.0
            while chars[k % n] == YELLOW:
                y += steps[k % n].duration_s
                k += 1
            least(out.yellow_s, out.yellow_at, i, y, k % n)
            if chars[k % n] in GREEN:
                out.back_to_green.setdefault(i, k % n)
            yellow_ends.setdefault(i, []).append((starts[k % n] + (cycle if k >= n else 0), k % n))
            while chars[k % n] not in GREEN:
                k += 1
            if k % n == first or k - first >= n:
                break
    for i, j in sorted(sig.foes):
        for a, b in ((i, j), (j, i)):
            for t_end, k in yellow_ends.get(a, []):
                gap = min(((s - t_end) % cycle for s in green_starts.get(b, [])), default=cycle)
                least(out.all_red_s, out.all_red_at, (a, b), gap, k)
    return out


def _clearance_faults(where: str, steps: list[Step], sig: SignalConflicts, signal: SignalSettings,
                      street: Clearances | None = None) -> list[str]:
    """Per link: minimum green, then yellow of the set time, then red; foes wait out the all-red
    (each as short as the street's own program runs it, where that is shorter)."""
    got = clearances(steps, sig)
    own = street or Clearances()
    out = [f"{where}: {sig.label(i)} is green all cycle and has foes" for i in got.always_green
           if i not in own.always_green]
    for i, g in sorted(got.green_s.items()):
        need = min(signal.min_green_s, own.green_s.get(i, signal.min_green_s))
        if g < need:
            k = got.green_at[i]
            out.append(f"{where} phase {k} {steps[k].name!r}: {sig.label(i)} green {g:g} s, below the minimum "
                       f"{need:g} s")
    for i, y in sorted(got.yellow_s.items()):
        need = min(signal.yellow_s, own.yellow_s.get(i, signal.yellow_s))
        if y < need:
            k = got.yellow_at[i]
            out.append(f"{where} phase {k} {steps[k].name!r}: {sig.label(i)} green ends with {y:g} s of yellow, "
                       f"the district sets {need:g} s")
    for i, k in sorted(got.back_to_green.items()):
        if i in own.back_to_green:   # the street's own program does it too (cologne3's 360082 after its last yellow)
            continue
        out.append(f"{where} phase {k} {steps[k].name!r}: {sig.label(i)} goes from yellow back to green without red")
    for (a, b), gap in sorted(got.all_red_s.items()):
        need = min(signal.all_red_s, own.all_red_s.get((a, b), signal.all_red_s))
        if gap < need:
            k = got.all_red_at[(a, b)]
            out.append(f"{where} phase {k} {steps[k].name!r}: {sig.label(b)} turns green {gap:g} s after its foe "
                       f"{sig.label(a)} turned red, below the all-red of {need:g} s")
    return out


def street_clearances(network_file: Path, conflicts: dict[str, SignalConflicts]) -> dict[str, Clearances]:
    """The clearances of the programs the network itself runs, per light (the street's, for a
    district whose incumbent is the network's own programs)."""
    out: dict[str, Clearances] = {}
    for tl in ET.parse(network_file).getroot().iter("tlLogic"):
        sig = conflicts.get(tl.get("id", ""))
        if sig is None or tl.get("id", "") in out:
            continue
        steps = [st for st in _steps(tl) if ">" not in st.name]
        if steps and all(len(st.state) == sig.n_links for st in steps):
            out[tl.get("id", "")] = clearances(steps, sig)
    return out


def _steps(tl: ET.Element) -> list[Step]:
    actuated = tl.get("type") == "actuated"

    def bound(ph: ET.Element, key: str) -> float | None:
        value = ph.get(key)
        return float(value) if actuated and value is not None else None
    return [Step(float(ph.get("duration", "0")), ph.get("state", ""), ph.get("name") or "", bound(ph, "minDur"),
                 bound(ph, "maxDur")) for ph in tl.iter("phase")]


def check_bytes(data: bytes, network_file: Path, signal: SignalSettings, *, network: Network | None = None,
                load_in_sumo: bool = True) -> list[str]:
    """Every fault of an exported programs file (as bytes), empty when the monitor passes it."""
    try:
        root = ET.fromstring(data)
    except ET.ParseError as exc:
        return [f"not readable XML ({exc})"]
    conflicts = network_conflicts(str(Path(network_file).resolve()))
    street = street_clearances(Path(network_file), conflicts)
    network = network or load_network(Path(network_file))
    out: list[str] = []
    periods: dict[str, list[tuple[str, str]]] = {}
    for tl in root.iter("tlLogic"):
        tls_id, program_id = tl.get("id", ""), tl.get("programID", "")
        sig = conflicts.get(tls_id)
        if sig is None:
            out.append(f"program {program_id!r} names {tls_id!r}, not a traffic light of {Path(network_file).name}")
            continue
        try:
            offset = float(tl.get("offset", "0"))
            steps = _steps(tl)
        except ValueError as exc:
            out.append(f"{tls_id} program {program_id}: unreadable number ({exc})")
            continue
        out += check_program(tls_id, program_id, offset, steps, sig, signal, street.get(tls_id))
        span = cast(str, next((p.get("value") for p in tl.iter("param") if p.get("key") == "period"), "00:00-24:00"))
        periods.setdefault(tls_id, []).append(cast("tuple[str, str]", tuple(span.split("-", 1))))
    for tls_id, spans in sorted(periods.items()):
        out += _coverage_faults(tls_id, spans)
    if not periods:
        out.append("no signal programs")
    out += _phase_rule_faults(data, network, signal)
    if load_in_sumo and not out:
        out += sumo_load_faults(data, network_file)
    return out


def _coverage_faults(tls_id: str, spans: Sequence[tuple[str, ...]]) -> list[str]:
    """The periods of one light must tile the day, so a program runs at every moment."""
    try:
        ordered = sorted((minutes(s), minutes(e)) for s, e in spans)
    except ValueError:
        return [f"{tls_id}: period labels {spans} are not HH:MM-HH:MM"]
    t = 0
    for s, e in ordered:
        if s != t or e <= s:
            return [f"{tls_id}: periods do not cover the day without gap or overlap "
                    f"({', '.join('-'.join(p) for p in spans)})"]
        t = e
    return [] if t == 24 * 60 else [f"{tls_id}: periods end at {t // 60:02d}:{t % 60:02d}, not 24:00"]


def _phase_rule_faults(data: bytes, network: Network, signal: SignalSettings) -> list[str]:
    """The planner's phase rules (minimum greens with pedestrian clearance) on the file's programs."""
    from pipeline.sumo.programs import additional_to_periods
    from planner.judge.constraints import program_violations
    try:
        periods = additional_to_periods(io.BytesIO(data), network)
    except (UserError, ValueError, IndexError) as exc:
        return [f"programs do not read as the plan's phases ({exc})"]
    return program_violations(dict(sorted(periods.items())), network, signal)


def sumo_load_faults(data: bytes, network_file: Path) -> list[str]:
    """SUMO's own verdict: the network with these programs loads and steps once."""
    import subprocess

    from pipeline.sumo import binary
    with tempfile.TemporaryDirectory(prefix="monitor-") as tmp:
        add = Path(tmp) / "programs.add.xml"
        add.write_bytes(data)
        proc = subprocess.run([binary("sumo"), "-n", str(network_file), "-a", str(add), "--begin", "0",
                               "--end", "1", "--no-step-log", "true", "--duration-log.disable", "true"],
                              capture_output=True, text=True)
    if proc.returncode == 0:
        return []
    err = next((ln for ln in proc.stderr.splitlines() if ln.startswith("Error")), proc.stderr.strip()[-300:])
    return [f"SUMO does not load it: {err}"]


def check_file(path: Path, network_file: Path, signal: SignalSettings, **kw) -> list[str]:
    """`check_bytes` on a file's content."""
    return check_bytes(Path(path).read_bytes(), network_file, signal, **kw)
