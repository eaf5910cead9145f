"""Corridors found from the network itself, and green-wave offsets along them, for any network.

A *corridor link* joins two signals when a road leaves one and, straight on through any
unsignalised junctions, arrives at the other within `MAX_LINK_M`. Its weight is the design
hour's vehicles that drive it, in both directions. Corridors are chains of signals built from
the heaviest links first (each signal in one chain, at most two links per signal, no loops), so
they follow the heaviest through movements wherever the network's geometry takes them: no grid
or compass direction is assumed.

On a corridor every signal runs one common cycle (the longest its signals need) and each
signal's offset is chosen, on a 1 s grid, against the one before it: the share of each
direction's platoon that leaves on green and arrives on green, weighted by the direction's
flow. A chain is a path, so choosing pair by pair is the exact optimum of the summed share.
Whether the common cycle pays is measured in SUMO by the search, beside `tlsCoordinator.py`.
"""

from __future__ import annotations

import xml.etree.ElementTree as ET
from collections import Counter
from dataclasses import dataclass, replace
from functools import lru_cache
from pathlib import Path

import numpy as np
import sumolib

from pipeline.plan import PeriodProgram
from pipeline.signals import Signal
from planner.design.offsets import START_UP_S

MAX_LINK_M = 1500.0      # farther apart, a platoon has dispersed before it arrives


@dataclass(frozen=True)
class CorridorLink:
    """The road from one signal to the next: the edge leaving the first, the edge entering the second."""

    upstream: str
    downstream: str
    leaves: str             # the edge the upstream signal sends the platoon onto
    enters: str             # the edge on which it reaches the downstream signal
    edges: tuple[str, ...]  # every edge from `leaves` to `enters`
    travel_s: float         # at the speed limit
    vehicles: int = 0       # design-hour vehicles that drive the whole link


Pair = tuple[CorridorLink | None, CorridorLink | None]


@dataclass(frozen=True)
class Corridor:
    """A chain of signals, in order, and per adjacent pair the road each way (None where it is one-way)."""

    signals: tuple[str, ...]
    pairs: tuple[Pair, ...]    # (signals[k] -> signals[k + 1], signals[k + 1] -> signals[k])


@lru_cache(maxsize=4)
def _net(path: str) -> sumolib.net.Net:
    return sumolib.net.readNet(path)


def corridor_links(net_path: Path, signals: dict[str, Signal]) -> list[CorridorLink]:
    """Every road from one signal straight on to another, found by walking back from each approach."""
    net = _net(str(net_path))
    owner = {node: s for s, sig in signals.items() for node in sig.nodes}
    out = []
    for s, sig in signals.items():
        for enters in sig.incoming:
            edge = net.getEdge(enters)
            path, length = [edge], edge.getLength()
            while length <= MAX_LINK_M:
                node = edge.getFromNode()
                if node.getID() in owner:
                    up = owner[node.getID()]
                    if up != s:
                        out.append(CorridorLink(up, s, path[-1].getID(), enters,
                                                tuple(e.getID() for e in reversed(path)),
                                                sum(e.getLength() / max(e.getSpeed(), 0.1) for e in path)))
                    break
                straight = ([inc for inc in node.getIncoming() for conn in inc.getConnections(edge)
                             if conn.getDirection() == "s"] if len(node.getIncoming()) > 1
                            else list(node.getIncoming()))
                if len(set(straight)) != 1 or straight[0] in path or straight[0].getFromNode() == edge.getToNode():
                    break   # no single road straight on, or only the way back out of a dead end
                edge = straight[0]
                path.append(edge)
                length += edge.getLength()
    return out


def count_vehicles(links: list[CorridorLink], vehicles: Path) -> list[CorridorLink]:
    """The links with the number of design-hour vehicles whose route drives each one end to end."""
    counts: Counter[tuple[str, ...]] = Counter()
    for _, el in ET.iterparse(vehicles):
        if el.tag == "route" and el.get("edges"):
            route = (el.get("edges") or "").split()
            counts.update(lk.edges for lk in links if _drives(route, lk.edges))
        if el.tag == "vehicle":
            el.clear()
    return [replace(lk, vehicles=counts[lk.edges]) for lk in links]


def _drives(route: list[str], edges: tuple[str, ...]) -> bool:
    try:
        k = route.index(edges[0])
    except ValueError:
        return False
    return tuple(route[k:k + len(edges)]) == edges


def find_corridors(links: list[CorridorLink], signals: dict[str, Signal], min_vehicles: int = 1) -> list[Corridor]:
    """Chains of signals along the heaviest links: greedily by two-way volume, one chain per signal.

    A chain goes on through a signal only where its two links there meet straight on (a through
    link joins them, in either direction): a corridor follows a road, it does not turn a corner.
    """
    by_pair: dict[frozenset[str], list[CorridorLink]] = {}
    for lk in links:
        by_pair.setdefault(frozenset((lk.upstream, lk.downstream)), []).append(lk)
    weight = {p: sum(lk.vehicles for lk in ls) for p, ls in by_pair.items()}
    degree: Counter[str] = Counter()
    root: dict[str, str] = {}

    def find(x: str) -> str:
        while root.get(x, x) != x:
            x = root[x]
        return x

    chosen: dict[str, set[str]] = {}
    for pair in sorted(weight, key=lambda p: (-weight[p], sorted(p))):
        a, b = sorted(pair)
        if weight[pair] < min_vehicles or degree[a] >= 2 or degree[b] >= 2 or find(a) == find(b):
            continue
        if any(not _straight_on(by_pair, signals[x], y, z) for x, z in ((a, b), (b, a)) for y in chosen.get(x, ())):
            continue
        root[find(a)] = find(b)
        degree[a] += 1
        degree[b] += 1
        chosen.setdefault(a, set()).add(b)
        chosen.setdefault(b, set()).add(a)
    corridors, seen = [], set()
    for head in sorted(s for s in chosen if len(chosen[s]) == 1):
        if head in seen:
            continue
        chain = [head]
        while True:
            nxt = [n for n in chosen[chain[-1]] if n not in chain]
            if not nxt:
                break
            chain.append(nxt[0])
        seen.update(chain)
        pairs = tuple((_heaviest(by_pair[frozenset((a, b))], a), _heaviest(by_pair[frozenset((a, b))], b))
                      for a, b in zip(chain, chain[1:]))
        corridors.append(Corridor(tuple(chain), pairs))
    return corridors


def _straight_on(by_pair: dict[frozenset[str], list[CorridorLink]], sig: Signal, y: str, z: str) -> bool:
    """Whether a through link of `sig` joins the road from neighbour `y` to the road to `z` (or back)."""
    def roads(a: str, b: str) -> tuple[set[str], set[str]]:   # edges into sig from a, out of sig towards b
        into = {lk.enters for lk in by_pair[frozenset((a, sig.id))] if lk.upstream == a}
        out = {lk.leaves for lk in by_pair[frozenset((b, sig.id))] if lk.downstream == b}
        return into, out
    for a, b in ((y, z), (z, y)):
        into, out = roads(a, b)
        if any(lk.direction == "s" and lk.from_edge in into and lk.to_edge in out for lk in sig.links):
            return True
    return False


def _heaviest(links: list[CorridorLink], upstream: str) -> CorridorLink | None:
    own = [lk for lk in links if lk.upstream == upstream]
    return max(own, key=lambda lk: (lk.vehicles, -lk.travel_s)) if own else None


def green_mask(sig: Signal, prog: PeriodProgram, served) -> np.ndarray:
    """Seconds of the program's cycle in which any link that `served(link)` picks shows green."""
    index = [lk.index for lk in sig.links if served(lk)]
    mask = np.zeros(prog.cycle_s, dtype=bool)
    t = 0
    for ph in prog.phases:
        state = sig.group(ph.name).green_state
        if any(i < len(state) and state[i] in "Gg" for i in index):
            mask[t:t + ph.green_s] = True
        t += ph.duration_s
    return mask


def _out_mask(sig: Signal, prog: PeriodProgram, link: CorridorLink) -> np.ndarray:
    """When the upstream signal sends traffic onto the link: its straight links onto it, else any."""
    onto = [lk for lk in sig.links if lk.to_edge == link.leaves]
    straight = [lk for lk in onto if lk.direction == "s"] or onto
    return green_mask(sig, prog, lambda lk: lk in straight)


def _in_mask(sig: Signal, prog: PeriodProgram, link: CorridorLink) -> np.ndarray:
    """When the downstream signal lets the arriving platoon on: its straight links off the link, else any."""
    off = [lk for lk in sig.links if lk.from_edge == link.enters]
    straight = [lk for lk in off if lk.direction == "s"] or off
    return green_mask(sig, prog, lambda lk: lk in straight)


def _lag(link: CorridorLink) -> int:
    return int(round(link.travel_s + START_UP_S))


def _on_green(arrive: np.ndarray, green: np.ndarray, shift_arrivals: bool) -> np.ndarray:
    """Per shift d of one signal's program: the share of a platoon's arrivals that meet green."""
    n = max(int(arrive.sum()), 1)
    rolled = (lambda d: (np.roll(arrive, d) & green)) if shift_arrivals else (lambda d: (arrive & np.roll(green, d)))
    return np.array([rolled(d).sum() for d in range(len(arrive))], dtype=float) / n


def green_wave(corridor: Corridor, signals: dict[str, Signal], programs: dict[str, PeriodProgram]
               ) -> dict[str, int]:
    """Offsets along one corridor whose programs share a cycle; its first signal keeps its offset."""
    first = corridor.signals[0]
    cycle = programs[first].cycle_s
    if any(programs[s].cycle_s != cycle for s in corridor.signals):
        raise ValueError("a green wave needs one common cycle along the corridor")
    offsets = {first: programs[first].offset_s % cycle}
    for (a, b), (ab, ba) in zip(zip(corridor.signals, corridor.signals[1:]), corridor.pairs):
        sa, sb, pa, pb = signals[a], signals[b], programs[a], programs[b]
        v_ab, v_ba = (ab.vehicles if ab else 0), (ba.vehicles if ba else 0)
        w_ab = v_ab / (v_ab + v_ba) if v_ab + v_ba else (0.5 if ab and ba else 1.0)
        # in absolute time: SUMO runs a program at (t - offset) into its cycle
        scores = np.zeros(cycle)
        if ab is not None:   # a's platoon arrives at b; b's program is the one shifted
            arrive = np.roll(_out_mask(sa, pa, ab), offsets[a] + _lag(ab))
            scores += w_ab * _on_green(arrive, _in_mask(sb, pb, ab), shift_arrivals=False)
        if ba is not None:   # b's platoon, shifted with b's program, arrives at a
            arrive = np.roll(_out_mask(sb, pb, ba), _lag(ba))
            scores += (1 - w_ab) * _on_green(arrive, np.roll(_in_mask(sa, pa, ba), offsets[a]), shift_arrivals=True)
        offsets[b] = int(np.argmax(scores))   # the first best: ties keep the smaller offset
    return offsets


def common_cycles(corridors: list[Corridor], cycles: dict[str, int]) -> dict[str, int]:
    """Each corridor's signals on the longest cycle any of them needs; other signals as they are."""
    out = dict(cycles)
    for c in corridors:
        members = [s for s in c.signals if s in cycles]
        if members:
            longest = max(cycles[s] for s in members)
            out.update({s: longest for s in members})
    return out


def coordinate(corridors: list[Corridor], signals: dict[str, Signal], programs: dict[str, PeriodProgram]
               ) -> dict[str, PeriodProgram]:
    """The programs with green-wave offsets on every corridor whose signals all share a cycle."""
    out = dict(programs)
    for c in corridors:
        if all(s in programs for s in c.signals) and len({programs[s].cycle_s for s in c.signals}) == 1:
            for s, off in green_wave(c, signals, programs).items():
                out[s] = replace(programs[s], offset_s=off % programs[s].cycle_s)
    return out
