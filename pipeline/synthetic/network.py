"""Grid districts built with SUMO's own netgenerate/netconvert, with unequal block lengths.

netgenerate only makes equal spacing, so the grid is generated once, exported as plain XML,
its nodes moved to the wanted coordinates (turn-lane split points kept a fixed distance
before their junction), and rebuilt with netconvert. Fringe nodes lose their signals.
"""

from __future__ import annotations

import math
import tempfile
import xml.etree.ElementTree as ET
from collections.abc import Sequence
from pathlib import Path
from typing import cast

from pipeline.sumo import run_binary

ATTACH_M = 400.0
TURN_LANE_M = 80.0


def _letters(i: int) -> str:
    """netgenerate's alphanumeric column id: A..Z, then AA, AB, ..."""
    s = ""
    i += 1
    while i:
        i, r = divmod(i - 1, 26)
        s = chr(65 + r) + s
    return s


def build_grid_network(column_gaps_m: Sequence[float], row_gaps_m: Sequence[float], out_file: Path,
                       speed_mps: float = 13.89) -> Path:
    """Write a signalised grid network: len(column_gaps_m)+1 columns, len(row_gaps_m)+1 rows.

    Rows are the east-west arterials, columns the north-south cross streets. Every approach has
    two through lanes (the right one shared with right turns) and one dedicated left-turn lane.
    """
    nx, ny = len(column_gaps_m) + 1, len(row_gaps_m) + 1
    xs = [ATTACH_M + sum(column_gaps_m[:i]) for i in range(nx)]
    ys = [ATTACH_M + sum(row_gaps_m[:j]) for j in range(ny)]
    with tempfile.TemporaryDirectory() as tmp:
        t = Path(tmp)
        uniform = 700.0
        run_binary("netgenerate", [
            "--grid", "--grid.x-number", str(nx), "--grid.y-number", str(ny),
            "--grid.x-length", str(uniform), "--grid.y-length", str(uniform),
            "--grid.attach-length", str(ATTACH_M), "--default-junction-type", "traffic_light",
            "-L", "2", "--turn-lanes", "1", "--turn-lanes.length", str(TURN_LANE_M),
            "--no-turnarounds", "true", "--tls.layout", "opposites",
            "--default.speed", str(speed_mps), "--no-warnings", "-o", str(t / "grid.net.xml"),
        ])
        run_binary("netconvert", ["-s", str(t / "grid.net.xml"), "--plain-output-prefix", str(t / "plain")])

        nodes = ET.parse(t / "plain.nod.xml")
        edges = ET.parse(t / "plain.edg.xml")
        pos: dict[str, tuple[float, float]] = {}
        node_el = {cast(str, n.get("id")): n for n in nodes.getroot().iter("node")}   # netgenerate names every node
        for i in range(nx):
            for j in range(ny):
                pos[f"{_letters(i)}{j}"] = (xs[i], ys[j])
        # fringe nodes: netgenerate names them left/right/bottom/top + index
        for j in range(ny):
            pos[f"left{j}"] = (xs[0] - ATTACH_M, ys[j])
            pos[f"right{j}"] = (xs[-1] + ATTACH_M, ys[j])
        for i in range(nx):
            pos[f"bottom{i}"] = (xs[i], ys[0] - ATTACH_M)
            pos[f"top{i}"] = (xs[i], ys[-1] + ATTACH_M)
        # split nodes: TURN_LANE_M before the junction their short edge ends at
        frm = {e.get("to"): cast(str, e.get("from")) for e in edges.getroot().iter("edge")}
        nxt = {e.get("from"): cast(str, e.get("to")) for e in edges.getroot().iter("edge")
               if e.get("from") in node_el and node_el[cast(str, e.get("from"))].get("type") == "priority"}
        for nid in node_el:
            if nid in pos:
                continue
            up, down = frm[nid], nxt[nid]
            (ux, uy), (vx, vy) = pos[up], pos[down]
            d = math.hypot(ux - vx, uy - vy)
            pos[nid] = (vx + (ux - vx) * TURN_LANE_M / d, vy + (uy - vy) * TURN_LANE_M / d)
        for nid, n in node_el.items():
            n.set("x", f"{pos[nid][0]:.2f}")
            n.set("y", f"{pos[nid][1]:.2f}")
            if nid.rstrip("0123456789") in ("left", "right", "top", "bottom"):
                n.set("type", "priority")
                n.attrib.pop("tl", None)
        for e in edges.getroot().iter("edge"):
            e.attrib.pop("shape", None)
        loc = nodes.getroot().find("location")
        if loc is not None:
            nodes.getroot().remove(loc)
        nodes.write(t / "moved.nod.xml")
        edges.write(t / "moved.edg.xml")
        out_file.parent.mkdir(parents=True, exist_ok=True)
        run_binary("netconvert", [
            "-n", str(t / "moved.nod.xml"), "-e", str(t / "moved.edg.xml"),
            "-x", str(t / "plain.con.xml"), "--no-turnarounds", "true",
            "--tls.layout", "opposites", "--no-warnings", "-o", str(out_file),
        ])
    return out_file
