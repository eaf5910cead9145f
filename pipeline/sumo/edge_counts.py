"""routeSampler's inputs from detector counts: edge counts per interval and the day's turning ratios.

Detector counts (or their forecast) summed per edge become SUMO edgeData intervals
(`<edge id entered>`, `--edgedata-files`) for every edge whose lanes are all counted; the turn
shares (a survey's ratios, else the lanes' split) weighted by the day's volumes become one
`edgeRelation probability` interval for the whole day (`--turn-ratio-files`): routeSampler
applies a ratio interval to every count interval, so ratios cannot vary by the quarter hour.
On an edge counted in part, a turn whose every lane is counted by a turn-lane detector (a left
pocket's, say) is a turn count (`edgeRelation count`, `--turn-files`) beside the edge counts.
Candidate routes that turn back at a dead end of the network are left out of edge-count
sampling: there one vehicle meets the counts of two approaches (on the Hangzhou 1x1 network 130
of 1,169 vehicles of 07:00-09:00 did, loading it 9 % below the same day's movement-count demand).
"""

from __future__ import annotations

import datetime as dt
import xml.etree.ElementTree as ET
from collections.abc import Callable, Mapping
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd
import sumolib

from pipeline.daytime import LocalDay
from pipeline.detectors import DetectorMap


def _local_begin(series: pd.DataFrame, day: dt.date, timezone: str) -> pd.Series:
    return ((series["interval_start"] - LocalDay(day, timezone).midnight).dt.total_seconds()).astype(int)


def _complete_totals(series: pd.DataFrame, group_of: Mapping[str, Any], size: Mapping[Any, int], day: dt.date,
                     timezone: str, value: str) -> pd.Series:
    """Per (begin, interval_s, group): the sum of the group's detectors over one local day, only in
    the intervals where every one of its `size` detectors has a count. A group missing one (no
    forecast, not even a fallback's) would be undercounted, so it says nothing there."""
    df = series.assign(begin=_local_begin(series, day, timezone), group=series["intersection_id"].map(group_of))
    df = df[(df["begin"] >= 0) & (df["begin"] < LocalDay(day, timezone).length_s) & df["group"].notna()]
    grouped = df.groupby(["begin", "interval_s", "group"], sort=True)
    totals = grouped[value].sum()
    needed = np.array([size[g] for g in totals.index.get_level_values("group")], dtype=int)
    return totals[grouped["intersection_id"].nunique().to_numpy() == needed]


def _write_intervals(totals: pd.Series, element: Callable[[Any, int], tuple[str, dict[str, str]]],
                     out: Path) -> Path:
    """routeSampler's count intervals (seconds from midnight), one `element(group, count)` per total."""
    root = ET.Element("data")
    iv = None
    for (begin, interval_s, group), n in totals.items():
        if iv is None or iv.get("begin") != str(begin):
            iv = ET.SubElement(root, "interval", id=f"i{begin}", begin=str(begin), end=str(begin + interval_s))
        tag, attrib = element(group, int(round(float(n))))
        ET.SubElement(iv, tag, attrib=attrib)
    ET.indent(root)
    out.write_text(ET.tostring(root, encoding="unicode") + "\n")
    return out


def write_edge_counts(series: pd.DataFrame, dmap: DetectorMap, day: dt.date, timezone: str, out: Path,
                      value: str = "count") -> Path:
    """Detector counts of one local day as edgeData intervals (seconds from midnight), one `edge`
    per fully counted edge with the sum of its detectors, where all of them have a count (else the
    edge is left to the turning ratios and the other edges' counts there)."""
    edge_of = {d.id: d.edge for d in dmap.detectors.values() if d.edge in dmap.full_edges}
    size = {e: len(dmap.on_edge(e)) for e in dmap.full_edges}
    totals = _complete_totals(series, edge_of, size, day, timezone, value)
    return _write_intervals(totals, lambda edge, n: ("edge", {"id": str(edge), "entered": str(n)}), out)


def write_exact_turn_counts(series: pd.DataFrame, dmap: DetectorMap, day: dt.date, timezone: str, out: Path,
                            value: str = "count") -> Path | None:
    """Counts of the turns that turn-lane detectors count exactly on partly counted edges, as
    routeSampler edgeRelation intervals; None when the map has no such turn."""
    if not dmap.turn_counted:
        return None
    turn_of = {det: turn for turn, dets in dmap.turn_counted.items() for det in dets}
    size = {turn: len(dets) for turn, dets in dmap.turn_counted.items()}
    totals = _complete_totals(series, turn_of, size, day, timezone, value)
    return _write_intervals(totals, lambda turn, n: ("edgeRelation", {"from": turn[0], "to": turn[1],
                                                                      "count": str(n)}), out)


def write_turn_ratios(series: pd.DataFrame, shares: pd.DataFrame, dmap: DetectorMap, out: Path,
                      value: str = "count") -> Path:
    """The day's share of each fully counted edge's vehicles that turn to each next edge."""
    day_total = series.groupby("intersection_id")[value].sum().rename("volume")
    turns = shares.merge(day_total, left_on="detector_id", right_index=True)
    turns = turns[turns["from_edge"].isin(dmap.full_edges)]
    flow = (turns["volume"] * turns["share"]).groupby([turns["from_edge"], turns["to_edge"]]).sum()
    root = ET.Element("data")
    iv = ET.SubElement(root, "interval", id="day", begin="0", end="86400")
    for (from_edge, to_edge), v in flow.items():
        total = float(flow.loc[from_edge].sum())
        if total > 0:
            ET.SubElement(iv, "edgeRelation", attrib={"from": str(from_edge), "to": str(to_edge),
                                                      "probability": f"{v / total:.4f}"})
    ET.indent(root)
    out.write_text(ET.tostring(root, encoding="unicode") + "\n")
    return out


def without_dead_end_turnarounds(candidates: Path, net_file: Path) -> Path:
    """The candidate routes less those that turn back at a dead end (a node whose only neighbour is
    the one they came from); written once beside the candidates."""
    out = candidates.with_name(candidates.name.replace(".rou.xml", ".no-turnarounds.rou.xml"))
    if out.is_file():
        return out
    net = sumolib.net.readNet(str(net_file))
    dead_ends = {n.getID() for n in net.getNodes()
                 if len({e.getFromNode().getID() for e in n.getIncoming()}
                        | {e.getToNode().getID() for e in n.getOutgoing()}) == 1}
    root = ET.Element("routes")
    for route in ET.parse(candidates).getroot().iter("route"):
        edges = [net.getEdge(e) for e in route.get("edges", "").split() if net.hasEdge(e)]
        if not any(a.getToNode().getID() in dead_ends and b.getToNode() == a.getFromNode()
                   for a, b in zip(edges, edges[1:])):
            ET.SubElement(root, "route", id=route.get("id", ""), edges=route.get("edges", ""))
    ET.indent(root)
    tmp = out.with_suffix(".tmp")
    tmp.write_text(ET.tostring(root, encoding="unicode") + "\n")
    tmp.replace(out)        # concurrent demand tasks never read half a file
    return out
