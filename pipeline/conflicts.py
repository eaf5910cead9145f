"""Which links of a signal conflict, from the network itself: each junction's `<request>` rows.

`foes`: some connection of one link crosses or merges with one of the other. `yields`: every such
crossing of link i gives way to link j in SUMO's right-of-way (a left turn to the opposing
through, say). The planner uses it to make a yielding link permissive (`g`) where a phase greens
two foes; the conflict monitor uses it to tell a permissive green from a conflict.
"""

from __future__ import annotations

from dataclasses import dataclass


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
    # (junction, its request index) per connection, read once: sumolib finds an index by scanning
    # every lane of the junction, which made reading a 16-signal grid's conflicts take seconds
    conns: dict[int, list[tuple[object, int]]] = {}
    for in_lane, out_lane, idx in tls.getConnections():
        for c in in_lane.getOutgoing():
            if c.getToLane() == out_lane:
                conns.setdefault(idx, []).append((c.getJunction(), c.getJunctionIndex()))
    foes, yields = set(), set()
    for i, ci in conns.items():
        for j, cj in conns.items():
            if i == j:
                continue
            pairs = [(a, b) for a in ci for b in cj if _are_foes(a, b)]
            if not pairs:
                continue
            foes.add((min(i, j), max(i, j)))
            if all(_forbids(b, a) for a, b in pairs):
                yields.add((i, j))
    return max(conns, default=-1) + 1, frozenset(foes), frozenset(yields)


def _are_foes(a: tuple, b: tuple) -> bool:
    """Two connections, each as (junction, request index), cross or merge (sumolib's `areFoes`)."""
    (node, ia), (other, ib) = a, b
    if other is not node or ia < 0 or ib < 0 or ia not in node._foes:
        return False
    row = node._foes[ia]
    return row[len(row) - ib - 1] == "1"


def _forbids(prohibitor: tuple, prohibited: tuple) -> bool:
    """`prohibitor` has right of way over `prohibited` at their junction (sumolib's `forbids`)."""
    (node, i), (_, j) = prohibitor, prohibited
    if i < 0 or j < 0:
        return False
    return node._prohibits[j][-(i + 1)] == "1"
