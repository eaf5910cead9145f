"""Where a road meets a signal: the compass side it arrives from and the edges a queue on it fills.

Both readings of a network (the four-leg `pipeline.network` and the any-signal `pipeline.signals`)
name approaches with these, so an approach is the same road in every part of the product.
"""

from __future__ import annotations

import sumolib


def direction_from(x: float, y: float, ox: float, oy: float) -> str:
    """Compass side (N/E/S/W) on which point (ox, oy) lies, seen from (x, y)."""
    dx, dy = ox - x, oy - y
    if abs(dx) >= abs(dy):
        return "E" if dx > 0 else "W"
    return "N" if dy > 0 else "S"


def approach_of(edge: sumolib.net.edge.Edge) -> str:
    """Side an incoming edge arrives from, from the heading of its last shape segment."""
    shape = edge.getShape()
    (x0, y0), (x1, y1) = shape[-2], shape[-1]
    return direction_from(x1, y1, x0, y0)


def approach_of_reverse(out_edge) -> str:
    """Side an outgoing edge leaves towards, from the heading of its first shape segment."""
    (x0, y0), (x1, y1) = out_edge.getShape()[0], out_edge.getShape()[1]
    return direction_from(x0, y0, x1, y1)


def chain_back(edge) -> list[str]:
    """The approach edge and the edges before it up to the previous junction: where a queue can grow.

    A turn-lane pocket splits a road into two edges at a plain node; queues spill back past it.
    """
    chain = [edge.getID()]
    start = edge.getToNode()
    node = edge.getFromNode()
    while len(node.getIncoming()) == 1 and len(node.getOutgoing()) == 1 and len(chain) < 10:
        edge = node.getIncoming()[0]
        if edge.getFromNode() == start:
            break  # a dead-end fringe: the only way in is out of this same junction
        chain.append(edge.getID())
        node = edge.getFromNode()
    return chain
