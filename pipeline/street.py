"""The street's signal programs through the day, as the planner and the checks read them.

An incumbent file holds one program per signal, or several patterns that a WAUT switches by time
of day (timing sheets with several patterns). Each signal has one model (`pipeline.signals`): the
phase groups of its fullest pattern, the one with the most greens, on which every plan of it is
written. A period is searched against the pattern the street runs longest in it, where that
pattern's phases are among the model's (a pattern that leaves the walk out is); a pattern with
phases the model lacks is named, and the period compared with the fullest one instead. The
validation runs the street's own switching in every case.
"""

from __future__ import annotations

import hashlib
from dataclasses import dataclass, field
from pathlib import Path
from typing import cast

import sumolib

from pipeline.daytime import WALL_DAY_S
from pipeline.errors import UserError
from pipeline.network import Network, load_network
from pipeline.plan import minutes
from pipeline.signals import additional_root, phase_groups, program_of, with_loaded, with_programs
from pipeline.sumo.programs import switch_time_s


@dataclass(frozen=True)
class Pattern:
    """One program a signal runs from `start_s` (wall-clock seconds after local midnight)."""

    program_id: str
    start_s: int
    program: sumolib.net.TLSProgram

    def groups(self) -> frozenset[tuple]:
        """Its phase groups as what a plan writes of them: name, green states, change interval."""
        phases = [(ph.state, round(float(ph.duration))) for ph in self.program.getPhases()]
        return frozenset((g.name, g.green_state, g.change) for g in phase_groups(phases)[0])


def patterns(additional: Path) -> dict[str, list[Pattern]]:
    """Per signal, the patterns its WAUT switches it to in time order; a signal no WAUT switches runs
    the last program the file loads for it, all day."""
    root = additional_root(additional)
    programs: dict[tuple[str, str], sumolib.net.TLSProgram] = {}
    last: dict[str, str] = {}
    for tl in root.iter("tlLogic"):
        tls, pid = cast(str, tl.get("id")), tl.get("programID", "")
        programs[(tls, pid)], last[tls] = program_of(tl, additional), pid
    wauts = {w.get("id"): w for w in root.iter("WAUT")}
    out = {tls: [Pattern(pid, 0, programs[(tls, pid)])] for tls, pid in last.items()}
    for junction in root.iter("wautJunction"):
        tls, waut = cast(str, junction.get("junctionID")), wauts.get(junction.get("wautID"))
        if waut is None:
            raise UserError(f"{additional}: wautJunction {tls!r} names WAUT {junction.get('wautID')!r}, "
                            "which the file does not hold")
        switches = {0: cast(str, waut.get("startProg"))}
        for sw in waut.iter("wautSwitch"):
            switches[switch_time_s(sw, additional)] = cast(str, sw.get("to"))
        missing = sorted({p for p in switches.values() if (tls, p) not in programs})
        if missing:
            raise UserError(f"{additional}: WAUT {waut.get('id')!r} switches {tls} to {', '.join(missing)}, "
                            f"which the file holds no tlLogic of for {tls}")
        out[tls] = [Pattern(p, t, programs[(tls, p)]) for t, p in sorted(switches.items())]
    return out


def longest_in(runs: list[Pattern], begin_s: int, end_s: int) -> Pattern:
    """The pattern that runs the most seconds of [begin_s, end_s) (the earlier one on a tie)."""
    def seconds(k: int) -> int:
        until = runs[k + 1].start_s if k + 1 < len(runs) else WALL_DAY_S
        return max(0, min(until, end_s) - max(runs[k].start_s, begin_s))
    return runs[max(range(len(runs)), key=lambda k: (seconds(k), -k))]


@dataclass
class Street:
    """The network as the street runs it: `network` carries each signal's model (its fullest
    pattern); `in_period` the patterns a period is searched against."""

    network: Network
    runs: dict[str, list[Pattern]] = field(default_factory=dict)   # signal -> its patterns (WAUT only)
    work: Path | None = None
    notes: list[str] = field(default_factory=list)
    _by_choice: dict[tuple, Network] = field(default_factory=dict)

    @property
    def switches(self) -> bool:
        return any(len(r) > 1 for r in self.runs.values())

    def in_period(self, start: str, end: str) -> Network:
        """The network whose programs are those the street runs longest in the period "HH:MM"-"HH:MM"."""
        if not self.switches:
            return self.network
        b, e = minutes(start) * 60, minutes(end) * 60
        chosen = {s: self._comparable(s, longest_in(r, b, e)) for s, r in self.runs.items()}
        key = tuple(sorted((s, p.program_id) for s, p in chosen.items()))
        if key not in self._by_choice:
            digest = hashlib.sha256(repr(key).encode()).hexdigest()[:12]
            path = with_loaded(self.network.path, {s: p.program for s, p in chosen.items()},
                               cast(Path, self.work) / f"pattern-{digest}.net.xml")
            self._by_choice[key] = load_network(path)
        return self._by_choice[key]

    def _comparable(self, signal_id: str, pattern: Pattern) -> Pattern:
        """The pattern itself where its phases are among the model's, else the model's own."""
        model = fullest(self.runs[signal_id])
        return pattern if pattern.groups() <= model.groups() else model


def fullest(runs: list[Pattern]) -> Pattern:
    """The pattern with the most phase groups (the earliest on a tie): the signal's model."""
    return max(runs, key=lambda p: (len(p.groups()), -p.start_s))


def street_network(net_path: Path, incumbent: Path | None, work: Path) -> Network:
    """The network a district's plans are made and checked on (`street`'s model of each signal)."""
    return street(net_path, incumbent, work).network


def street(net_path: Path, incumbent: Path | None, work: Path) -> Street:
    """The street of a district: the `incumbent` file's programs in place of the network's own,
    written under `work`, so that the search, the policies, Webster, the conflict monitor and the
    approval gate read the programs the validation compares with. One program per signal: the
    network loads the incumbent file too. A WAUT: each signal on its fullest pattern, the file not
    loaded (its switching would override a trial's programs), the patterns by period."""
    net_path = Path(net_path)
    if incumbent is None:
        return Street(load_network(net_path))
    runs = patterns(incumbent)
    if not any(len(r) > 1 for r in runs.values()):
        return Street(load_network(with_programs(net_path, [incumbent], work / net_path.name), (incumbent,)))
    model = {s: fullest(r) for s, r in runs.items()}
    network = load_network(with_loaded(net_path, {s: p.program for s, p in model.items()}, work / net_path.name))
    notes = []
    for s, r in sorted(runs.items()):
        other = [p.program_id for p in r if not p.groups() <= model[s].groups()]
        if other:
            notes.append(f"{s}: pattern(s) {', '.join(other)} run phases its pattern {model[s].program_id} has "
                         f"not; periods where the street runs them are searched against {model[s].program_id} "
                         "(the validation runs the street's own switching)")
    return Street(network, runs, work, notes)
