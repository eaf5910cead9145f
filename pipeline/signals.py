"""Every signal of a SUMO network as its incumbent program runs it: any shape, any phase sequence.

A *signal* is one `tlLogic` (a junction or a joined cluster of junctions) with every link it
controls: U-turns, shared lanes and pedestrian crossings included. Its incumbent program is read
as *phase groups*: one green phase (a phase with no yellow) followed by the change interval that
ends it (its yellow and red-only phases). Plans on the incumbent's own phases keep each group's
states and its change interval and change only green durations, cycle and offset. An incumbent of
SUMO's `actuated` type keeps its greens' ranges (`minDur`/`maxDur`) and its detectors' position.
A scenario's additional files may load programs of their own (a `.sumocfg`'s `*_tls.add.xml`): the
incumbent is then the program SUMO runs there, the last one loaded for each signal.
"""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import cast

import sumolib

from pipeline.approaches import approach_of, chain_back
from pipeline.conflicts import link_conflicts
from pipeline.errors import UserError

# SUMO's turn directions as movements; a partial turn (`L`, `R`) is its turn, a U-turn (`t`) its own
_MOVEMENT_OF = {"s": "T", "l": "L", "L": "L", "r": "R", "R": "R", "t": "U"}
PED_PHASE = "PED"   # the exclusive pedestrian interval: every vehicle link red while pedestrians cross
# A red-for-every-vehicle phase this long is no clearance (those run 1-6 s; hangzhou's all-red
# phases are 5 s): it is a walk for pedestrians whose crosswalks the network may not model (the
# sample district's 22 s "PED"), and a plan may leave it out where the district does not need it.
PED_INTERVAL_MIN_S = 10


@dataclass(frozen=True)
class SignalLink:
    """One controlled link: a lane-to-lane connection (or a pedestrian crossing) of the signal."""

    index: int
    from_edge: str
    to_edge: str
    from_lane: str
    to_lane: str
    direction: str             # SUMO's turn direction: s, l, r, t, L, R (or "" for a crossing)
    crossing_m: float = 0.0    # length of the crosswalk when the link is a pedestrian crossing

    @property
    def movement(self) -> str:
        """T, L, R or U (a U-turn) for a vehicle link; "" for a pedestrian crossing."""
        return _MOVEMENT_OF.get(self.direction, "T" if self.direction else "")


@dataclass(frozen=True)
class PhaseGroup:
    """One green phase of the incumbent and the change interval that follows it."""

    name: str                             # "P0", "P1", ... in the incumbent's order
    green_state: str
    green_s: int
    change: tuple[tuple[str, int], ...]   # (state, seconds) of the yellow and red-only phases after it
    green_range_s: tuple[int, int] | None = None   # an actuated incumbent's minDur and maxDur

    @property
    def is_walk(self) -> bool:
        """The exclusive pedestrian interval: it serves no vehicle, and stays as long as the street runs it."""
        return self.name == PED_PHASE

    @property
    def yellow_s(self) -> int:
        return sum(d for s, d in self.change if "y" in s.lower())

    @property
    def all_red_s(self) -> int:
        return sum(d for s, d in self.change if "y" not in s.lower())


@dataclass
class Signal:
    """A signal with its links, incoming roads and incumbent phase groups."""

    id: str
    nodes: tuple[str, ...]
    x: float
    y: float
    links: list[SignalLink]
    groups: tuple[PhaseGroup, ...]
    offset_s: int
    incoming: dict[str, list[str]] = field(default_factory=dict)  # incoming edge -> edges back to the last junction
    detector_gap_s: float | None = None   # an actuated incumbent's `detector-gap`, where it sets one
    max_gap_s: float | None = None        # and its `max-gap`, the gap that ends its greens
    one_lane_edges: frozenset[str] = frozenset()   # incoming edges with a single lane for motor vehicles
    approaches: dict[str, str] = field(default_factory=dict)   # incoming edge -> side it arrives from (N/E/S/W)
    travel_s: dict[str, float] = field(default_factory=dict)   # incoming edge -> free-flow time along its chain
    foes: frozenset[tuple[int, int]] = frozenset()   # (i, j), i < j: links whose paths cross (pipeline.conflicts)

    @property
    def n_links(self) -> int:
        return len(self.links)

    @property
    def cycle_s(self) -> int:
        return sum(g.green_s + g.yellow_s + g.all_red_s for g in self.groups)

    def group(self, name: str) -> PhaseGroup:
        for g in self.groups:
            if g.name == name:
                return g
        raise KeyError(f"{self.id}: no phase {name!r}; the incumbent has "
                       + ", ".join(g.name for g in self.groups))

    def crossing_time_m(self, group: PhaseGroup) -> float:
        """Longest crosswalk the group gives a green: what its pedestrian minimum must clear."""
        return max((lk.crossing_m for lk in self.links
                    if lk.crossing_m and lk.index < len(group.green_state)
                    and group.green_state[lk.index] in "Gg"), default=0.0)

    def untimable(self) -> str | None:
        """Why no plan can retime the incumbent's program, if none can (the signal then keeps it)."""
        if not any(is_green(g.green_state) for g in self.groups):
            return "its program never shows a green"
        if all(all(c in "Gg" for c in g.green_state) for g in self.groups):
            return "every link stays green in every phase: there is nothing to time"
        idle = [g.name for g in self.groups if g.green_s <= 0]
        if idle:
            return f"phase {idle[0]} runs 0 s; expected every green phase to run at least 1 s"
        return None

    def conflicts(self, net: sumolib.net.Net) -> list[str]:
        """Through movements from different roads that the incumbent gives priority green together
        although their paths cross: a program no plan should be built on. (Permissive turns given
        `G`, and streams merging into one lane, are left to SUMO's right-of-way, as the street runs them.)"""
        out = []
        by_index = {lk.index: lk for lk in self.links}
        conns = _connections(net, self.id)
        for g in self.groups:
            major = [i for i, c in enumerate(g.green_state)
                     if c == "G" and i in conns and by_index[i].direction == "s"]
            for pos, a in enumerate(major):
                for b in major[pos + 1:]:
                    ca, cb = conns[a], conns[b]
                    node = ca.getFrom().getToNode()
                    if (node is not cb.getFrom().getToNode() or ca.getFrom() == cb.getFrom()
                            or ca.getToLane() == cb.getToLane()):
                        continue
                    ia, ib = node.getLinkIndex(ca), node.getLinkIndex(cb)
                    if ia >= 0 and ib >= 0 and node.areFoes(ia, ib):
                        out.append(f"phase {g.name} gives through links {a} ({ca.getFrom().getID()}) and {b} "
                                   f"({cb.getFrom().getID()}) green across each other")
        return out


def _connections(net: sumolib.net.Net, tls_id: str) -> dict[int, sumolib.net.connection.Connection]:
    """Link index -> the sumolib connection it controls (vehicle links only)."""
    out = {}
    for in_lane, out_lane, idx in net.getTLSSecure(tls_id).getConnections():
        for c in in_lane.getOutgoing():
            if c.getToLane() == out_lane:
                out[idx] = c
    return out


def read_signals(path: Path, additional: Sequence[Path] = ()) -> dict[str, Signal]:
    """Every traffic light of a network with its incumbent program as phase groups: the program
    SUMO runs with the `additional` files loaded after the network (`loaded_programs`)."""
    net = sumolib.net.readNet(str(path), withPrograms=True, withPedestrianConnections=True)
    loaded = loaded_programs(additional)
    return {tls.getID(): signal_of(net, tls, loaded.get(tls.getID())) for tls in net.getTrafficLights()}


def switches_by_time_of_day(additional: Path | None) -> bool:
    """Whether an additional file holds a WAUT, which switches the signals' programs by time of day
    (an incumbent built from timing sheets with several patterns)."""
    return additional is not None and next(additional_root(additional).iter("WAUT"), None) is not None


def additional_root(path: Path) -> ET.Element:
    """A SUMO additional file's root element, or one line naming the file."""
    try:
        return ET.parse(path).getroot()
    except (OSError, ET.ParseError) as exc:
        raise UserError(f"{path}: not a readable SUMO additional file ({exc})") from exc


def loaded_programs(additional: Sequence[Path]) -> dict[str, sumolib.net.TLSProgram]:
    """The signal programs that additional files load, by signal: SUMO switches a signal to each
    program it loads, so the last one loaded is the one it runs. A WAUT, which would switch them
    by time of day, is refused: a signal is planned against one program."""
    out: dict[str, sumolib.net.TLSProgram] = {}
    for path in additional:
        root = additional_root(path)
        waut = next(root.iter("WAUT"), None)
        if waut is not None:
            raise UserError(f"{path}: WAUT {waut.get('id')!r} switches signal programs by time of day; "
                            "expected one program per signal (the plan is compared with the program it runs)")
        for tl in root.iter("tlLogic"):
            out[cast(str, tl.get("id"))] = program_of(tl, path)
    return out


def program_of(tl: ET.Element, path: Path) -> sumolib.net.TLSProgram:
    """One `tlLogic` element of an additional file as sumolib's program, or one line naming the file."""
    prog = sumolib.net.TLSProgram(tl.get("programID", ""), _number(tl.get("offset", "0"), path),
                                  tl.get("type", "static"))
    for ph in tl.iter("phase"):
        prog.addPhase(ph.get("state", ""), _number(ph.get("duration", "0"), path),
                      _number(ph.get("minDur", "-1"), path), _number(ph.get("maxDur", "-1"), path),
                      [int(_number(n, path)) for n in ph.get("next", "").split()], ph.get("name", ""))
    for par in tl.iter("param"):
        prog.setParam(par.get("key"), par.get("value"))
    return prog


def with_programs(net_path: Path, additional: Sequence[Path], out: Path) -> Path:
    """The network with the programs SUMO runs when `additional` loads after it in place of its own
    (`loaded_programs`), so that whatever reads programs from a network alone (tlsCycleAdaptation.py,
    the conflict monitor's street clearances) reads those; the network itself where the files load
    none. Each keeps the network's own program id, so SUMO may still load the files after it."""
    loaded = loaded_programs(additional)
    if not loaded:
        return net_path
    return with_loaded(net_path, loaded, out)


def with_loaded(net_path: Path, loaded: Mapping[str, sumolib.net.TLSProgram], out: Path) -> Path:
    """The network written to `out` with `loaded` (signal -> program) in place of its own programs."""
    tree = ET.parse(net_path)
    root = tree.getroot()
    children: list[ET.Element] = []
    replaced: set[str] = set()
    for el in root:
        tls_id = el.get("id", "")
        if el.tag != "tlLogic" or tls_id not in loaded:
            children.append(el)
        elif tls_id not in replaced:   # in place of its first program; any other it has is left out
            replaced.add(tls_id)
            program = ET.fromstring(loaded[tls_id].toXML(tls_id))
            program.set("programID", el.get("programID", "0"))
            children.append(program)
    root[:] = children
    out.parent.mkdir(parents=True, exist_ok=True)
    tree.write(out, encoding="UTF-8", xml_declaration=True)
    return out


def _number(value: str, path: Path) -> float:
    """A number of a program in an additional file, or one line naming the file."""
    try:
        return float(value)
    except ValueError as exc:
        raise UserError(f"{path}: {value!r} where a tlLogic expects a number") from exc


def signal_of(net: sumolib.net.Net, tls, program: sumolib.net.TLSProgram | None = None) -> Signal:
    """One signal on `program` (default: the network's own first program for it)."""
    links: dict[int, SignalLink] = {}
    nodes: dict[str, tuple[float, float]] = {}
    incoming: dict[str, list[str]] = {}
    one_lane: set[str] = set()
    approaches: dict[str, str] = {}
    travel: dict[str, float] = {}
    for in_lane, out_lane, idx in tls.getConnections():
        in_edge, out_edge = in_lane.getEdge(), out_lane.getEdge()
        if "crossing" in (in_edge.getFunction(), out_edge.getFunction()):   # walking area -> crosswalk
            walk = out_lane if out_edge.getFunction() == "crossing" else in_lane
            links.setdefault(idx, SignalLink(idx, in_edge.getID(), out_edge.getID(), in_lane.getID(),
                                             out_lane.getID(), "", crossing_m=max(0.1, round(walk.getLength(), 1))))
            continue
        direction = next((c.getDirection() for c in in_lane.getOutgoing() if c.getToLane() == out_lane), "")
        links.setdefault(idx, SignalLink(idx, in_edge.getID(), out_edge.getID(), in_lane.getID(), out_lane.getID(),
                                             direction))
        node = in_edge.getToNode()
        nodes[node.getID()] = node.getCoord()
        if in_edge.getID() not in incoming:
            incoming[in_edge.getID()] = chain_back(in_edge)
            approaches[in_edge.getID()] = approach_of(in_edge)
            travel[in_edge.getID()] = round(sum(net.getEdge(e).getLength() / net.getEdge(e).getSpeed()
                                                for e in incoming[in_edge.getID()]), 1)
            if sum(1 for ln in in_edge.getLanes() if _motorized(ln)) == 1:
                one_lane.add(in_edge.getID())
    program = program or next(iter(tls.getPrograms().values()))
    phases = program.getPhases()
    # only SUMO's gap-based `actuated` type: a delay-based or NEMA controller is not what a plan exports
    actuated = getattr(program, "_type", "static") == "actuated"
    ranges = [_range(ph) if actuated else None for ph in phases]
    groups, offset = phase_groups([(ph.state, round(float(ph.duration))) for ph in phases],
                                  round(float(program._offset)) if hasattr(program, "_offset") else 0, ranges)
    params = program.getParams() if actuated and any(ranges) else {}
    xs = [c[0] for c in nodes.values()] or [0.0]
    ys = [c[1] for c in nodes.values()] or [0.0]
    return Signal(id=tls.getID(), nodes=tuple(sorted(nodes)), x=sum(xs) / len(xs), y=sum(ys) / len(ys),
                  links=[links[k] for k in sorted(links)], groups=groups, offset_s=offset, incoming=incoming,
                  detector_gap_s=_positive(params.get("detector-gap")), max_gap_s=_positive(params.get("max-gap")),
                  one_lane_edges=frozenset(one_lane), approaches=approaches,
                  travel_s=travel, foes=link_conflicts(tls)[1])


def _motorized(lane) -> bool:
    """A lane some motor vehicle may use (SUMO counts only these when it places detectors)."""
    allowed = lane.getPermissions()
    return bool(set(allowed) - {"pedestrian", "bicycle"}) if allowed is not None else True


def _range(phase) -> tuple[int, int] | None:
    """A phase's actuated range, widened to hold its duration (SUMO starts a green there), if it has one."""
    if phase.minDur is None or phase.maxDur is None:
        return None
    lo, hi, dur = float(phase.minDur), float(phase.maxDur), float(phase.duration)
    if lo < 0 or hi < 0 or lo == hi:
        return None
    return round(min(lo, dur)), round(max(hi, dur))


def _positive(value: str | None) -> float | None:
    """A `detector-gap` or `max-gap` value SUMO would use: a positive number, else its own default (None)."""
    try:
        gap = float(value) if value is not None else 0.0
    except ValueError:
        gap = 0.0
    return gap if gap > 0 else None


def is_green(state: str) -> bool:
    """A phase that serves traffic: some green and no yellow."""
    return "y" not in state.lower() and any(c in "Gg" for c in state)


def phase_groups(phases: list[tuple[str, int]], offset_s: int = 0,
                 ranges: list[tuple[int, int] | None] | None = None) -> tuple[tuple[PhaseGroup, ...], int]:
    """The incumbent's (state, seconds) phases as groups, and the offset of the first group's green;
    `ranges` (one per phase) are an actuated program's green ranges.

    A program that opens with its change interval is rotated so that a group starts the cycle; the
    offset moves with it, so the program runs exactly as before. The first phase red for every link
    and at least `PED_INTERVAL_MIN_S` long after a change interval is a group of its own, `PED`
    (the exclusive pedestrian interval), not part of the change before it.
    """
    first = next((k for k, (s, _) in enumerate(phases) if is_green(s)), None)
    if first is None:   # no phase ever green: one group that keeps the program as it is
        return (PhaseGroup("P0", phases[0][0], phases[0][1], tuple(phases[1:])),), offset_s
    lead = sum(d for _, d in phases[:first])
    spans = ranges or [None] * len(phases)
    rotated = list(zip(phases[first:] + phases[:first], spans[first:] + spans[:first]))
    groups: list[PhaseGroup] = []
    for (state, dur), span in rotated:
        if is_green(state):
            groups.append(PhaseGroup(f"P{sum(not g.is_walk for g in groups)}", state, dur, (), span))
        elif _is_walk(state, dur) and not any(g.is_walk for g in groups):
            groups.append(PhaseGroup(PED_PHASE, state, dur, ()))
        else:
            g = groups[-1]
            groups[-1] = replace(g, change=(*g.change, (state, dur)))
    # SUMO runs a program at (time - offset) into its cycle; with the change interval moved to the
    # end, the same instants need an offset `lead` larger (checked in libsumo against the original)
    return tuple(groups), offset_s + lead


def _is_walk(state: str, seconds: int) -> bool:
    return seconds >= PED_INTERVAL_MIN_S and set(state) == {"r"}


def crossing_seconds(crossing_m: float, walk_s: int, speed_mps: float) -> int:
    """Walk interval plus clearance over one crosswalk."""
    return walk_s + math.ceil(crossing_m / speed_mps) if crossing_m else 0
