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
`planner.constraints` (minimum greens with pedestrian clearance, the pedestrian phase windows)
hold; and SUMO itself loads the file.
"""

from __future__ import annotations

import io
import tempfile
import xml.etree.ElementTree as ET
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import cast

from pipeline.conflicts import SignalConflicts, network_conflicts
from pipeline.district import SignalSettings
from pipeline.errors import UserError
from pipeline.network import Network, load_network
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
                  sig: SignalConflicts, signal: SignalSettings) -> list[str]:
    """Every monitor fault of one program, each a sentence naming the light, program and phase."""
    where = f"{tls_id} program {program_id}"
    if not steps:
        return [f"{where}: no phases"]
    out = []
    for k, st in enumerate(steps):
        if len(st.state) != sig.n_links:
            return [f"{where} phase {k} {st.name!r}: state has {len(st.state)} signals, the junction has "
                    f"{sig.n_links} links"]
        if st.duration_s <= 0:
            out.append(f"{where} phase {k} {st.name!r}: duration {st.duration_s:g} s")
        for i, j in concurrent_conflicts(st.state, sig):
            out.append(f"{where} phase {k} {st.name!r}: {sig.label(i)} and {sig.label(j)} conflict and are "
                       f"green together ({st.state[i]}/{st.state[j]})")
    cycle = sum(st.duration_s for st in steps)
    if not signal.min_cycle_s <= cycle <= signal.max_cycle_s:
        out.append(f"{where}: cycle {cycle:g} s outside the district's {signal.min_cycle_s}-"
                   f"{signal.max_cycle_s} s")
    longest = sum(st.longest_s for st in steps)
    if longest > max(cycle, signal.max_cycle_s):   # an actuated cycle with every green at its maximum
        out.append(f"{where}: every green at its maximum makes a {longest:g} s cycle, above the district's "
                   f"{signal.max_cycle_s} s")
    if not 0 <= offset_s < cycle:
        out.append(f"{where}: offset {offset_s:g} s outside the cycle (0 to {cycle:g} s)")
    return out + _clearance_faults(where, steps, sig, signal)


def _clearance_faults(where: str, steps: list[Step], sig: SignalConflicts, signal: SignalSettings) -> list[str]:
    """Per link: minimum green, then yellow of the set time, then red; foes wait out the all-red."""
    out = []
    starts = [0.0]
    for st in steps:
        starts.append(starts[-1] + st.duration_s)
    cycle, n = starts[-1], len(steps)
    green_starts: dict[int, list[float]] = {}
    yellow_ends: dict[int, list[tuple[float, int]]] = {}
    for i in range(sig.n_links):
        chars = [st.state[i] for st in steps]
        if not any(c in GREEN for c in chars):
            continue
        if all(c in GREEN for c in chars):
            if any(i in pair for pair in sig.foes):
                out.append(f"{where}: {sig.label(i)} is green all cycle and has foes")
            continue
        first = next(k for k in range(n) if chars[k] in GREEN and chars[k - 1] not in GREEN)
        k = first
        while True:   # walk one cycle from the first green onset, one green run at a time
            green_starts.setdefault(i, []).append(starts[k % n])
            g = 0.0   # the shortest this green can run: an actuated one may end at its minimum
            while chars[k % n] in GREEN:
                g += steps[k % n].shortest_s
                k += 1
            end_name = steps[(k - 1) % n].name
            if g < signal.min_green_s:
                out.append(f"{where} phase {(k - 1) % n} {end_name!r}: {sig.label(i)} green {g:g} s, "
                           f"below the minimum {signal.min_green_s} s")
            y = 0.0
            while chars[k % n] == YELLOW:
                y += steps[k % n].duration_s
                k += 1
            if y < signal.yellow_s:
                out.append(f"{where} phase {k % n} {steps[k % n].name!r}: {sig.label(i)} green ends with "
                           f"{y:g} s of yellow, the district sets {signal.yellow_s} s")
            if chars[k % n] in GREEN:
                out.append(f"{where} phase {k % n} {steps[k % n].name!r}: {sig.label(i)} goes from "
                           "yellow back to green without red")
            yellow_ends.setdefault(i, []).append((starts[k % n] + (cycle if k >= n else 0), k % n))
            while chars[k % n] not in GREEN:
                k += 1
            if k % n == first or k - first >= n:
                break
    for i, j in sorted(sig.foes):
        for a, b in ((i, j), (j, i)):
            for t_end, k in yellow_ends.get(a, []):
                gaps = [(s - t_end) % cycle for s in green_starts.get(b, [])]
                gap = min(gaps, default=cycle)
                if gap < signal.all_red_s:
                    out.append(f"{where} phase {k} {steps[k].name!r}: {sig.label(b)} turns green "
                               f"{gap:g} s after its foe {sig.label(a)} turned red, below the all-red "
                               f"of {signal.all_red_s} s")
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
        out += check_program(tls_id, program_id, offset, steps, sig, signal)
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
    from planner.constraints import program_violations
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
