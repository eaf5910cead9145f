"""Which links of a signal conflict, from the network itself: each junction's `<request>` rows.

`foes`: some connection of one link crosses or merges with one of the other. `yields`: every such
crossing of link i gives way to link j in SUMO's right-of-way (a left turn to the opposing
through, say). The planner uses it to make a yielding link permissive (`g`) where a phase greens
two foes; the conflict monitor uses it to tell a permissive green from a conflict.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path

import sumolib


@dataclass(frozen=True)
class SignalConflicts:
    """The conflict data of one traffic light, by its link (state) index."""

    tls_id: str
    n_links: int
    foes: frozenset[tuple[int, int]]      # (i, j), i < j: some connection of i crosses one of j
    yields: frozenset[tuple[int, int]]    # (i, j): every connection of i gives way to its foes of j
    labels: tuple[str, ...]               # "N T", "E L"...: how an engineer names the link

    def label(self, i: int) -> str:
        return f"link {i}" + (f" ({self.labels[i]})" if i < len(self.labels) and self.labels[i] else "")


def link_conflicts(tls) -> tuple[int, frozenset[tuple[int, int]], frozenset[tuple[int, int]]]:
    """(number of links, foes, yields) of one sumolib traffic light read with right-of-way data."""
    conns: dict[int, list] = {}
    for in_lane, out_lane, idx in tls.getConnections():
        for c in in_lane.getOutgoing():
            if c.getToLane() == out_lane:
                conns.setdefault(idx, []).append(c)
    foes, yields = set(), set()
    for i, ci in conns.items():
        for j, cj in conns.items():
            if i == j:
                continue
            pairs = [(a, b) for a in ci for b in cj if _are_foes(a, b)]
            if not pairs:
                continue
            foes.add((min(i, j), max(i, j)))
            if all(a.getJunction().forbids(b, a) for a, b in pairs):
                yields.add((i, j))
    return max(conns, default=-1) + 1, frozenset(foes), frozenset(yields)


def network_conflicts(network_file: str) -> dict[str, SignalConflicts]:
    """Every traffic light's link foes and yields, from the network's junction requests."""
    from pipeline.runfolder import sha256_file
    return _conflicts(network_file, sha256_file(Path(network_file)))


@lru_cache(maxsize=8)
def _conflicts(network_file: str, sha256: str) -> dict[str, SignalConflicts]:
    """Read once per network content: an edited file at the same path is read again."""
    from pipeline.network import load_network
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


def _are_foes(a, b) -> bool:
    node = a.getJunction()
    if b.getJunction() is not node:
        return False
    ia, ib = a.getJunctionIndex(), b.getJunctionIndex()
    return ia >= 0 and ib >= 0 and ia in node._foes and node.areFoes(ia, ib)
