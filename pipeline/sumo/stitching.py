"""District routes from routes sampled region by region.

A large district's demand is sampled per region (`pipeline.regions`): routeSampler fits each
region's counts on the region's own network, so a vehicle that crosses from one region into the
next appears twice, as a trip of each that ends (or starts) on the road between them. To simulate
the district as one network, each such pair becomes one vehicle: on every road into a signal of
another region, the trips leaving one region and those entering the next are matched in order of
the time each reaches the road's last edge (free-flow estimate), within `MATCH_S` of each other,
and joined. Every trip keeps its edges, so every region's sampled turn counts stay as they were;
a trip left unmatched (the two sides' forecasts differ) ends or starts on the road, as it was sampled.
"""

from __future__ import annotations

import xml.etree.ElementTree as ET
from collections.abc import Sequence
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Any, cast

from pipeline.sumo.user_demand import departures

MATCH_S = 900.0   # one counting interval: a later or earlier partner is another interval's vehicle
_FLOW_ONLY = ("id", "begin", "end", "number", "route", "vehsPerHour", "perHour", "period", "probability")


@dataclass
class Trip:
    """One sampled vehicle of one region: its departure, edges and the attributes it departs with."""

    id: str
    depart: float
    edges: list[str]
    attrs: dict[str, str]


@dataclass(frozen=True)
class Stitching:
    """What joining the regions' trips did: how many crossed a boundary as one vehicle, how many
    were left ending or starting on a road between regions."""

    regions: int
    region_trips: int
    joined: int                # boundary crossings made one vehicle
    vehicles: int              # in the district's route file
    unmatched_exits: int       # trips that end on a road into another region, no partner there
    unmatched_entries: int     # trips that start on such a road, no partner there

    def to_dict(self) -> dict[str, int]:
        return asdict(self)


class Roads:
    """The district network's roads as chains of edges ending at a signal: where a trip that ends
    (or starts) on an edge would next meet a signal, and the edges between."""

    def __init__(self, network_path: Path):
        import sumolib
        self.net = sumolib.net.readNet(str(network_path))
        self._chains: dict[str, list[str] | None] = {}

    def chain(self, edge_id: str) -> list[str] | None:
        """The edges from `edge_id` to the last edge before a signal, along a road with no other way
        on; None where the road meets a junction without a signal first or leaves the network."""
        if edge_id not in self._chains:
            edges: list[str] = []
            edge = self.net.getEdge(edge_id) if self.net.hasEdge(edge_id) else None
            while edge is not None and len(edges) < 50:
                edges.append(edge.getID())
                node = edge.getToNode()
                if node.getType().startswith("traffic_light"):
                    break
                outs = node.getOutgoing()
                # a dead end's only way on is the road back: that is the network's edge, not a road on
                edge = (outs[0] if len(outs) == 1 and len(node.getIncoming()) == 1
                        and node.getType() != "dead_end" and outs[0].getToNode() != edge.getFromNode() else None)
            else:
                edges = []
            self._chains[edge_id] = edges or None
        return self._chains[edge_id]

    def from_signal(self, edge_id: str) -> bool:
        """Whether the road `edge_id` lies on comes out of a signal (not in from the network's edge)."""
        edge = self.net.getEdge(edge_id) if self.net.hasEdge(edge_id) else None
        for _ in range(50):
            if edge is None:
                return False
            node = edge.getFromNode()
            if node.getType().startswith("traffic_light"):
                return True
            ins = node.getIncoming()
            edge = (ins[0] if len(ins) == 1 and len(node.getOutgoing()) == 1
                    and node.getType() != "dead_end" and ins[0].getFromNode() != edge.getToNode() else None)
        return False

    def free_flow_s(self, edges: Sequence[str]) -> float:
        return sum(self.net.getEdge(e).getLength() / max(self.net.getEdge(e).getSpeed(), 0.1) for e in edges)


def read_trips(routes: Path, region: str) -> list[Trip]:
    """routeSampler's output of one region as single vehicles (each flow spread as SUMO spaces it)."""
    trips = []
    for _, el in ET.iterparse(routes):
        if el.tag in ("vehicle", "flow"):
            inner = el.find("route")
            if inner is None or not inner.get("edges"):
                raise ValueError(f"{routes}: {el.tag} {el.get('id')!r} has no route of its own")
            edges = cast(str, inner.get("edges")).split()
            attrs = {k: v for k, v in el.attrib.items() if k not in (*_FLOW_ONLY, "depart")}
            for k, dep in enumerate(departures(el)):
                trips.append(Trip(f"{region}.{el.get('id')}.{k}", dep, edges, attrs))
            el.clear()
    return trips


def _join(first: list[str], then: list[str], roads: Roads) -> list[str] | None:
    """One trip's edges followed by the next region's trip, over the road between them."""
    x, y = first[-1], then[0]
    along_x = roads.chain(x) or []
    if y in along_x:                      # the next trip starts on the road at or after this one's end
        return first[:-1] + along_x[:along_x.index(y)] + then
    along_y = roads.chain(y) or []
    if x in along_y:                      # it starts before this one's end: drive on from there
        k = along_y.index(x)
        return first + then[k + 1:] if then[k:k + 1] == [x] else None
    return None


def stitch(region_routes: dict[str, Path], network_path: Path, out: Path) -> Stitching:
    """The district's route file at `out` from each region's routeSampler output (region -> file)."""
    roads = Roads(network_path)
    trips = {name: read_trips(path, name) for name, path in region_routes.items()}
    every = [t for ts in trips.values() for t in ts]
    # on each road into a signal, the trips that end on it and those that start on it, by region
    exits: dict[str, list[tuple[float, Trip]]] = {}
    entries: dict[str, list[tuple[float, Trip]]] = {}
    for t in every:
        end = roads.chain(t.edges[-1])
        if end is not None and len(t.edges) > 1:
            exits.setdefault(end[-1], []).append((t.depart + roads.free_flow_s(t.edges[:-1] + end[:-1]), t))
        start = roads.chain(t.edges[0])
        if start is not None and len(t.edges) > 1 and roads.from_signal(t.edges[0]):
            entries.setdefault(start[-1], []).append((t.depart + roads.free_flow_s(start[:-1]), t))
    region_of = {t.id: name for name, ts in trips.items() for t in ts}
    after: dict[str, Trip] = {}
    before: set[str] = set()
    for road, leaving in exits.items():
        arriving = entries.get(road, [])
        for a, b in _match(sorted(leaving, key=_at), sorted(arriving, key=_at)):
            if region_of[a.id] != region_of[b.id] and a.id not in after and b.id not in before:
                after[a.id] = b
                before.add(b.id)
    vehicles, joined = [], 0
    for t in sorted(every, key=lambda t: (t.depart, t.id)):
        if t.id in before:
            continue
        edges, seen, cur = t.edges, {t.id}, t
        while cur.id in after and after[cur.id].id not in seen:
            nxt = after[cur.id]
            longer = _join(edges, nxt.edges, roads)
            if longer is None:
                break
            edges, cur = longer, nxt
            seen.add(nxt.id)
            joined += 1
        vehicles.append(Trip(t.id, t.depart, edges, t.attrs))
    _write(vehicles, out)
    return Stitching(len(region_routes), len(every), joined, len(vehicles),
                     sum(len(v) for v in exits.values()) - len(after),
                     sum(len(v) for v in entries.values()) - len(before))


def _at(item: tuple[float, Any]) -> float:
    return item[0]


def _match(leaving: list[tuple[float, Trip]], arriving: list[tuple[float, Trip]]) -> list[tuple[Trip, Trip]]:
    """Pairs in time order, each within MATCH_S: the earlier of two unpaired heads is passed over."""
    pairs, i, j = [], 0, 0
    while i < len(leaving) and j < len(arriving):
        (ta, a), (tb, b) = leaving[i], arriving[j]
        if abs(ta - tb) <= MATCH_S and a.id != b.id:
            pairs.append((a, b))
            i, j = i + 1, j + 1
        elif ta <= tb:
            i += 1
        else:
            j += 1
    return pairs


def _write(vehicles: list[Trip], out: Path) -> None:
    root = ET.Element("routes")
    for v in vehicles:
        el = ET.SubElement(root, "vehicle", {"id": v.id, "depart": f"{v.depart:.2f}", **v.attrs})
        ET.SubElement(el, "route", edges=" ".join(v.edges))
    ET.indent(root)
    tmp = out.with_name(out.name + ".tmp")
    tmp.write_text('<?xml version="1.0" encoding="UTF-8"?>\n' + ET.tostring(root, encoding="unicode") + "\n")
    tmp.replace(out)
