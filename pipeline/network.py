"""The district's road network as the planner sees it, read from a SUMO `.net.xml` with sumolib.

An *intersection* is a signalised junction with four legs. Each incoming leg is an *approach*
named by where traffic comes from (N, E, S, W), found from geometry; each link of the signal is a
*movement* L, T or R of one approach. The four phases of the product (NTST, NLSL, ETWT, ELWL)
are defined here once, as the set of links each one gives a protected green.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, field
from functools import cached_property, lru_cache
from pathlib import Path

import sumolib

from pipeline.approaches import approach_of, approach_of_reverse, chain_back, direction_from
from pipeline.conflicts import SignalConflicts, link_conflicts
from pipeline.errors import UserError
from pipeline.signals import Signal, read_signals

APPROACHES = ("N", "E", "S", "W")
MOVEMENTS = ("L", "T", "R")
PHASES = ("NTST", "NLSL", "ETWT", "ELWL")
PHASE_MOVEMENTS: dict[str, tuple[tuple[str, ...], str]] = {
    "NTST": (("N", "S"), "T"),
    "NLSL": (("N", "S"), "L"),
    "ETWT": (("E", "W"), "T"),
    "ELWL": (("E", "W"), "L"),
}
_DIR_TO_MOVEMENT = {"s": "T", "l": "L", "L": "L", "r": "R", "R": "R"}


@dataclass(frozen=True)
class Link:
    """One signal link: a lane-to-lane connection controlled by one character of the state."""

    index: int
    approach: str
    movement: str
    from_lane: str
    to_lane: str


@dataclass
class Intersection:
    """A signalised four-leg junction: its approaches, movements and the links of each phase."""

    id: str
    tls_id: str
    x: float
    y: float
    approach_edges: dict[str, str]  # approach -> incoming edge id at the stop line
    links: list[Link]
    exit_edges: dict[tuple[str, str], str] = field(default_factory=dict)  # (approach, movement) -> edge
    approach_chains: dict[str, list[str]] = field(default_factory=dict)  # approach -> edges back to the last junction
    crossing_m: dict[str, float] = field(default_factory=dict)  # approach -> crosswalk length over that leg
    yields: frozenset[tuple[int, int]] = frozenset()  # (i, j): link i gives way to its foe j (pipeline.conflicts)
    approach_travel_s: dict[str, float] = field(default_factory=dict)  # approach -> free-flow time along its chain

    @property
    def n_links(self) -> int:
        return len(self.links)

    def movement_lanes(self, approach: str, movement: str) -> list[str]:
        """Incoming lanes that serve one movement (the paper aggregates them into one input)."""
        return sorted({lk.from_lane for lk in self.links if lk.approach == approach and lk.movement == movement})

    def green_state(self, phase: str) -> str:
        """Signal state for a phase's green: protected G for its movements, right turns on
        green where their approach has its through green, else right-turn-on-red ('s').

        Where the junction's geometry makes two of the phase's movements foes (opposing lefts
        whose paths cross), the one SUMO's right of way makes give way is a permissive `g`, as
        netconvert's own programs have it: two foes at `G` would both drive without yielding.
        """
        approaches, movement = PHASE_MOVEMENTS[phase]
        chars = []
        for lk in self.links:
            if lk.movement == "R":
                chars.append("g" if (movement == "T" and lk.approach in approaches) else "s")
            elif lk.approach in approaches and lk.movement == movement:
                chars.append("G")
            else:
                chars.append("r")
        protected = {i for i, c in enumerate(chars) if c == "G"}
        for i, j in self.yields:
            # of two links that yield to each other, the later one gives way, so one stays protected
            if i in protected and j in protected and ((j, i) not in self.yields or i > j):
                chars[i] = "g"
        return "".join(chars)

    def yellow_state(self, phase: str) -> str:
        return "".join("y" if c in "Gg" else c for c in self.green_state(phase))

    def red_state(self) -> str:
        return "".join("s" if lk.movement == "R" else "r" for lk in self.links)


@dataclass
class Network:
    """All signalised intersections of a SUMO network, with their neighbours."""

    path: Path
    intersections: dict[str, Intersection]
    skipped: dict[str, str]  # tls id -> why the product cannot plan it
    # a scenario's own additional files (vehicle types, stops, detectors, the street's programs):
    # every run loads them, and the programs they load are the incumbent's
    additional: tuple[Path, ...] = ()

    @cached_property
    def signals(self) -> dict[str, Signal]:
        """Every signal of the network, of any shape, on its incumbent's phase groups (`pipeline.signals`)."""
        return read_signals(self.path, self.additional)

    @cached_property
    def movement_table(self) -> list[dict]:
        """Every (intersection, approach, movement) with its from/to edges: the Counts keys."""
        rows = []
        for inter in self.intersections.values():
            for (app, mov), to_edge in sorted(inter.exit_edges.items()):
                rows.append({"intersection_id": inter.id, "approach": app, "movement": mov,
                             "from_edge": inter.approach_edges[app], "to_edge": to_edge})
        return rows

    def neighbours(self, intersection_id: str, within_m: float = 2000.0) -> list[str]:
        """Intersections directly linked by a road to this one, no farther than `within_m`."""
        return [o for o in self._adjacency.get(intersection_id, [])
                if self.distance_m(intersection_id, o) <= within_m]

    def distance_m(self, a: str, b: str) -> float:
        ia, ib = self.intersections[a], self.intersections[b]
        return math.hypot(ia.x - ib.x, ia.y - ib.y)

    @cached_property
    def _adjacency(self) -> dict[str, list[str]]:
        net = sumolib.net.readNet(str(self.path))
        ids = set(self.intersections)
        adj: dict[str, set[str]] = {i: set() for i in ids}
        for i in ids:
            node = net.getNode(i)
            for edge in node.getOutgoing():
                seen, nxt = 0, edge
                while nxt is not None and seen < 5:  # follow turn-lane split nodes
                    to = nxt.getToNode().getID()
                    if to in ids:
                        if to != i:  # a dead-end fringe loops back to where it started
                            adj[i].add(to)
                        break
                    outs = nxt.getToNode().getOutgoing()
                    nxt = outs[0] if len(outs) == 1 else None
                    seen += 1
        return {k: sorted(v) for k, v in adj.items()}

    def upstream(self, intersection_id: str, approach: str) -> str | None:
        """The signalised intersection that feeds an approach, if any."""
        inter = self.intersections[intersection_id]
        for other in self.neighbours(intersection_id):
            o = self.intersections[other]
            if direction_from(inter.x, inter.y, o.x, o.y) == approach:
                return other
        return None


def load_network(path: Path, additional: Sequence[Path] = ()) -> Network:
    """Read a SUMO network, with the scenario's `additional` files every run of it loads; a
    network with no signalised junction is a user error."""
    path = Path(path).resolve()
    if not path.is_file():
        raise UserError(f"{path}: network file not found")
    try:
        net = sumolib.net.readNet(str(path), withPrograms=True)
    except Exception as exc:  # sumolib raises bare SAX errors on broken XML
        raise UserError(f"{path}: not a readable SUMO network ({exc})") from exc
    intersections: dict[str, Intersection] = {}
    skipped: dict[str, str] = {}
    for tls in net.getTrafficLights():
        inter, why = _intersection_from_tls(net, tls)
        if inter is None:
            skipped[tls.getID()] = why
        else:
            intersections[inter.id] = inter
    if not intersections and not skipped:
        raise UserError(f"{path}: the network has no traffic signals; expected at least one "
                        "junction of type traffic_light")
    return Network(path=path, intersections=intersections, skipped=skipped,
                   additional=tuple(Path(a).resolve() for a in additional))


def network_conflicts(network_file: str) -> dict[str, SignalConflicts]:
    """Every traffic light's link foes and yields, from the network's junction requests."""
    from pipeline.runfolder import sha256_file
    return _conflicts(network_file, sha256_file(Path(network_file)))


@lru_cache(maxsize=8)
def _conflicts(network_file: str, sha256: str) -> dict[str, SignalConflicts]:
    """Read once per network content: an edited file at the same path is read again."""
    net = sumolib.net.readNet(network_file, withFoes=True, withPrograms=False)
    network = load_network(Path(network_file))
    labels = {inter.tls_id: {lk.index: f"{lk.approach} {lk.movement}" for lk in inter.links}
              for inter in network.intersections.values()}
    out: dict[str, SignalConflicts] = {}
    for tls in net.getTrafficLights():
        n, foes, yields = link_conflicts(tls)
        names = labels.get(tls.getID(), {})
        out[tls.getID()] = SignalConflicts(tls.getID(), n, foes, yields, tuple(names.get(i, "") for i in range(n)))
    return out


def _intersection_from_tls(net, tls) -> tuple[Intersection | None, str]:
    conns = tls.getConnections()  # [inLane, outLane, linkIndex]
    nodes = {c[0].getEdge().getToNode() for c in conns}
    if len(nodes) != 1:
        return None, f"signal controls {len(nodes)} junctions; one expected"
    node = nodes.pop()
    links: list[Link] = []
    approach_edges: dict[str, str] = {}
    exit_edges: dict[tuple[str, str], str] = {}
    for in_lane, out_lane, idx in sorted(conns, key=lambda c: c[2]):
        in_edge, out_edge = in_lane.getEdge(), out_lane.getEdge()
        app = approach_of(in_edge)
        if approach_edges.setdefault(app, in_edge.getID()) != in_edge.getID():
            return None, f"two incoming roads from the {app}"
        direction = None
        for c in in_lane.getOutgoing():
            if c.getToLane() == out_lane:
                direction = c.getDirection()
        mov = _DIR_TO_MOVEMENT.get(direction or "")
        if mov is None:
            return None, f"link {idx} has turn direction {direction!r}; expected left, through or right"
        exit_edges[(app, mov)] = out_edge.getID()
        links.append(Link(idx, app, mov, in_lane.getID(), out_lane.getID()))
    if len(approach_edges) != 4:
        return None, f"{len(approach_edges)}-leg junction; the planner handles four-leg junctions"
    for app in APPROACHES:
        for mov in ("L", "T"):
            if (app, mov) not in exit_edges:
                return None, f"approach {app} has no {'left' if mov == 'L' else 'through'} movement"
    x, y = node.getCoord()
    chains = {app: chain_back(net.getEdge(e)) for app, e in approach_edges.items()}
    crossing = {app: _leg_width(net.getEdge(e), node) for app, e in approach_edges.items()}
    travel = {app: round(sum(net.getEdge(e).getLength() / net.getEdge(e).getSpeed() for e in chain), 1)
              for app, chain in chains.items()}
    _, _, yields = link_conflicts(tls)
    return Intersection(id=node.getID(), tls_id=tls.getID(), x=x, y=y, approach_edges=approach_edges,
                        links=links, exit_edges=exit_edges, approach_chains=chains,
                        crossing_m=crossing, yields=yields, approach_travel_s=travel), ""


def _leg_width(in_edge, node) -> float:
    """Kerb-to-kerb width of one leg (its incoming and outgoing lanes): what a pedestrian crosses."""
    width = sum(lane.getWidth() for lane in in_edge.getLanes())
    back = in_edge.getFromNode()
    for out in node.getOutgoing():
        if out.getToNode() == back or approach_of_reverse(out) == approach_of(in_edge):
            width += sum(lane.getWidth() for lane in out.getLanes())
            break
    return round(width, 1)
