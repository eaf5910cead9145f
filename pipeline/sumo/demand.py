"""Demand for SUMO from counts, with SUMO's own tools.

Movement counts (or a forecast quantile) become turn counts, `<edgeRelation from to count>` per
interval; detector counts become edge counts and turning ratios (`pipeline.sumo.edge_counts`);
`routeSampler.py` picks routes from a candidate set so that every interval's counts are met.
Candidates come from `randomTrips.py --fringe-factor max --validate`: trips that enter and leave
at the district's edge, routed by duarouter.
"""

from __future__ import annotations

import datetime as dt
import tempfile
import xml.etree.ElementTree as ET
from collections.abc import Iterable, Sequence
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import cast

import pandas as pd

from pipeline.daytime import LocalDay
from pipeline.detectors import DetectorMap
from pipeline.network import Network
from pipeline.runfolder import sha256_file
from pipeline.sumo import run_tool

CANDIDATE_TRIPS_PER_HOUR = 20000
RANDOM_ROUTING_FACTOR = 4.0
GEH_OK = 5.0                # the usual acceptance threshold for modelled against counted flows
CHUNK_S = 7200              # seconds of counts per routeSampler call (see sample_routes)


def candidate_routes(network: Network, cache_dir: Path, seed: int = 42) -> Path:
    """Routes that routeSampler may choose from; built once per network and cached by its hash."""
    # absolute: randomTrips runs inside the temporary folder, so a relative path would point nowhere
    # v2: every turn of every signal has a candidate (a small network's random trips miss some)
    out = Path(cache_dir).resolve() / f"candidates-v2-{sha256_file(network.path)[:12]}.rou.xml"
    if out.is_file():
        return out
    out.parent.mkdir(parents=True, exist_ok=True)
    with tempfile.TemporaryDirectory(dir=out.parent) as tmp_dir:  # concurrent builders never collide
        tmp = Path(tmp_dir)
        run_tool("randomTrips.py", [
            "-n", str(Path(network.path).resolve()), "-r", str(tmp / "routes.rou.xml"), "-o", str(tmp / "trips.xml"),
            "--fringe-factor", "max", "--validate", "--min-distance", "300", "-b", "0", "-e", "3600",
            "-p", f"{3600 / CANDIDATE_TRIPS_PER_HOUR:.3f}", "--seed", str(seed), "--remove-loops",
            # disturbed edge weights give detours and double turns, not only each pair's shortest path
            "--random-routing-factor", str(RANDOM_ROUTING_FACTOR),
        ], cwd=tmp)
        turns = [(lk.from_edge, lk.to_edge) for sig in network.signals.values() for lk in sig.links
                 if not lk.crossing_m]
        _keep_unique_routes(tmp / "routes.rou.xml", tmp / "unique.rou.xml", turns)
        (tmp / "unique.rou.xml").replace(out)
    return out


def _keep_unique_routes(src: Path, out: Path, turns: Sequence[tuple[str, str]] = ()) -> None:
    """One candidate per distinct edge sequence (routeSampler only needs the set of routes), and
    a route of its two edges for each signal turn that no random trip makes: on a network of a few
    hundred metres (cologne1's junction) trips of 300 m or more made 8 routes for 16 turns, and the
    sampled day fell 84 % short of the counts."""
    seen: dict[str, None] = {}
    for _, el in ET.iterparse(src):
        if el.tag == "route" and el.get("edges"):
            seen.setdefault(cast(str, el.get("edges")), None)
        el.clear()
    made = {pair for edges in seen for pair in zip(edges.split(), edges.split()[1:])}
    for a, b in dict.fromkeys(turns):
        if (a, b) not in made:
            seen.setdefault(f"{a} {b}", None)
    root = ET.Element("routes")
    for k, edges in enumerate(seen):
        ET.SubElement(root, "route", id=f"c{k}", edges=edges)
    ET.indent(root)
    out.write_text(ET.tostring(root, encoding="unicode") + "\n")


def write_turn_counts(counts: pd.DataFrame, network: Network, day: dt.date, timezone: str,
                      out: Path, value: str = "count", scale: float = 1.0) -> Path:
    """Turn counts of one local day as routeSampler's edgeRelation intervals (seconds from midnight:
    a clock-change day's 23 or 25 hours, every interval once)."""
    edges = {(r["intersection_id"], r["approach"], r["movement"]): (r["from_edge"], r["to_edge"])
             for r in network.movement_table}
    local = LocalDay(day, timezone)
    df = counts.copy()
    df["begin"] = ((df["interval_start"] - local.midnight).dt.total_seconds()).astype(int)
    df = df[(df["begin"] >= 0) & (df["begin"] < local.length_s)]
    root = ET.Element("data")
    for begin, grp in df.groupby("begin", sort=True):
        iv = ET.SubElement(root, "interval", id=f"i{begin}", begin=str(begin),
                           end=str(begin + int(grp["interval_s"].iloc[0])))
        for r in grp.itertuples(index=False):
            key = (r.intersection_id, r.approach, r.movement)
            n = int(round(float(getattr(r, value)) * scale))
            if key in edges and n > 0:
                ET.SubElement(iv, "edgeRelation", attrib={"from": edges[key][0], "to": edges[key][1],
                                                          "count": str(n)})
    ET.indent(root)
    out.write_text(ET.tostring(root, encoding="unicode") + "\n")
    return out


def sample_routes(turn_counts: Path | None, candidates: Path, out: Path, seed: int, optimize: bool = True,
                  mismatch: Path | None = None, edge_counts: Path | None = None,
                  turn_ratios: Path | None = None) -> Path:
    """Routes with departure times whose counts match `turn_counts` and/or `edge_counts` (with
    `turn_ratios` dividing each edge's vehicles between its turns), by routeSampler.py; with
    `mismatch`, routeSampler also writes what it could not match, per interval and count.

    `optimize` runs routeSampler's linear program after sampling (never with `turn_ratios`: the
    program drops the edge counts then: 677 of 692 counted vehicles unserved on a test network):
    forecast movements are forecast one by one, so their counts are not flow-consistent between neighbouring signals,
    and sampling alone (which never overshoots a count) left 5.3 % of the sample district's
    forecast movements unserved; the program halves that for about 8 % more time.

    routeSampler solves each interval on its own but reads the whole count file again for every
    interval, so a day goes through it in CHUNK_S pieces (168 CPU-s for the sample district's day
    in one file, about 33 in two-hour files) and the pieces are joined in time order.
    """
    out = Path(out)
    with tempfile.TemporaryDirectory(dir=out.parent, prefix=".sampling-") as tmp_dir:
        tmp = Path(tmp_dir)
        pieces = {flag: _split_intervals(Path(path), tmp, name) for flag, path, name in
                  (("-t", turn_counts, "turns"), ("-d", edge_counts, "edges")) if path is not None}
        routes, deficits = [], []
        for k in sorted({key for by_key in pieces.values() for key in by_key}):
            args = ["-r", str(candidates), "-o", str(tmp / f"routes-{k}.rou.xml"), "--seed", str(seed),
                    "--write-flows", "number", "--attributes", 'departLane="best" departSpeed="max"']
            for flag, by_key in pieces.items():
                if k in by_key:
                    args += [flag, str(by_key[k])]
            if turn_ratios is not None:   # the day's ratios cut to the piece's hours (see _clip_intervals)
                span = _span(by_key[k] for by_key in pieces.values() if k in by_key)
                args += ["-T", str(_clip_intervals(Path(turn_ratios), *span, tmp / f"ratios-{k}.xml"))]
            if optimize:
                args += ["--optimize", "full"]
            if mismatch is not None:
                args += ["--mismatch-output", str(tmp / f"mismatch-{k}.xml"), "--geh-ok", str(GEH_OK)]
                deficits.append(tmp / f"mismatch-{k}.xml")
            run_tool("routeSampler.py", args)
            routes.append(tmp / f"routes-{k}.rou.xml")
        _join(routes, out)
        if mismatch is not None:
            _join(deficits, Path(mismatch))
    return out



def _split_intervals(counts: Path, work: Path, name: str) -> dict[int, Path]:
    """The count file's intervals in files of CHUNK_S each (by interval begin), keyed by piece."""
    root = ET.parse(counts).getroot()
    chunks: dict[int, ET.Element] = {}
    for iv in root.findall("interval"):
        key = int(float(iv.get("begin", 0)) // CHUNK_S)
        chunks.setdefault(key, ET.Element(root.tag)).append(iv)
    if not chunks:   # nothing counted: routeSampler still writes an empty route file
        chunks[0] = root
    paths = {}
    for key in sorted(chunks):
        paths[key] = work / f"{name}-{key}.xml"
        ET.ElementTree(chunks[key]).write(paths[key], encoding="unicode")
    return paths


def _span(parts: Iterable[Path]) -> tuple[float, float]:
    """The first begin and last end of the intervals in some count files."""
    ivs = [iv for part in parts for iv in ET.parse(part).getroot().findall("interval")]
    return (min((float(iv.get("begin", 0)) for iv in ivs), default=0.0),
            max((float(iv.get("end", 0)) for iv in ivs), default=0.0))


def _clip_intervals(data: Path, begin: float, end: float, out: Path) -> Path:
    """`data`'s intervals cut to [begin, end), those outside left out. routeSampler solves every
    interval any input names: with the whole day's ratios beside two hours of counts it solved all
    96 quarter-hours of the day in each piece (ingolstadt21: 33 CPU-s a piece, 13 when cut, the same
    routes)."""
    root = ET.parse(data).getroot()
    for iv in list(root.findall("interval")):
        b, e = max(float(iv.get("begin", 0)), begin), min(float(iv.get("end", 0)), end)
        if b >= e:
            root.remove(iv)
        else:
            iv.set("begin", _seconds(b))
            iv.set("end", _seconds(e))
    ET.ElementTree(root).write(out, encoding="unicode")
    return out


def _seconds(t: float) -> str:
    return str(int(t)) if float(t).is_integer() else repr(t)


def _join(parts: list[Path], out: Path) -> None:
    """One file holding the children of every part's root, in order (route ids carry their interval)."""
    root: ET.Element | None = None
    for part in parts:
        r = ET.parse(part).getroot()
        if root is None:
            root = ET.Element(r.tag)
        root.extend(list(r))
    assert root is not None, "no routeSampler output to join"
    ET.indent(root)
    tmp = out.with_name(out.name + ".tmp")
    tmp.write_text('<?xml version="1.0" encoding="UTF-8"?>\n' + ET.tostring(root, encoding="unicode") + "\n")
    tmp.replace(out)


@dataclass(frozen=True)
class DemandFit:
    """How closely sampled routes reproduce the counts they were sampled for (turn or edge counts)."""

    counted: int               # vehicles in the counts (a vehicle is counted at each signal or edge)
    short: int                 # counted vehicles no sampled route carries (routeSampler's positive deficit)
    extra: int                 # sampled vehicles beyond the counts (its negative deficit)
    counts: int                # counts (one turn or edge, one interval) with a positive count
    geh_ok: int                # of them, within GEH_OK on hourly flows
    geh_max: float
    # |sampled - given| turning ratio, weighted by the vehicles each ratio divides; None without ratios
    ratio_mismatch: float | None = None

    @property
    def geh_ok_share(self) -> float:
        return self.geh_ok / self.counts if self.counts else 1.0

    def to_dict(self) -> dict:
        return {**asdict(self), "geh_ok_share": self.geh_ok_share, "geh_threshold": GEH_OK}


def demand_fit(mismatch: Path) -> DemandFit:
    """Summarise routeSampler's mismatch output: every `edgeRelation` or `edge` with its measured
    count, remaining deficit and GEH (turning ratios have no count and are left out)."""
    counted = short = extra = n = ok = 0
    worst = 0.0
    gap = divided = 0.0    # a night interval's two vehicles cannot meet a 0.1 ratio: weight by vehicles
    for _, el in ET.iterparse(mismatch):
        if el.tag == "edgeRelation" and el.get("measuredProbability") is not None:
            vehicles = float(el.get("totalAssignedFromCount", 0))
            gap += vehicles * abs(float(el.get("deficit", 0.0)))
            divided += vehicles
        if el.tag in ("edgeRelation", "edge") and el.get("measuredCount") is not None:
            measured, deficit = int(float(cast(str, el.get("measuredCount")))), int(float(el.get("deficit", 0)))
            geh = float(el.get("GEH", 0.0))
            counted += measured
            short, extra = short + max(deficit, 0), extra + max(-deficit, 0)
            if measured > 0:
                n += 1
                ok += geh < GEH_OK
                worst = max(worst, geh)
        el.clear()
    return DemandFit(counted, short, extra, n, ok, worst, gap / divided if divided else None)


def routes_from_counts(counts: pd.DataFrame, network: Network, counting: tuple[DetectorMap, pd.DataFrame] | None,
                       day: dt.date, timezone: str, candidates: Path, out: Path, seed: int, value: str = "count",
                       mismatch: Path | None = None) -> Path:
    """Routes for one local day from counts of either kind (or a forecast quantile `value`): turn
    counts from movement counts; edge counts and turning ratios from detector counts, with
    `counting` the district's detector map and turn shares. Inputs are written beside `out`."""
    from pipeline.sumo.edge_counts import (
        without_dead_end_turnarounds,
        write_edge_counts,
        write_exact_turn_counts,
        write_turn_ratios,
    )
    stem = out.name.split(".")[0]
    if counting is None:
        turns = write_turn_counts(counts, network, day, timezone, out.with_name(f"{stem}.turns.xml"), value=value)
        return sample_routes(turns, candidates, out, seed, mismatch=mismatch)
    dmap, shares = counting
    edges = write_edge_counts(counts, dmap, day, timezone, out.with_name(f"{stem}.edges.xml"), value)
    ratios = write_turn_ratios(counts, shares, dmap, out.with_name(f"{stem}.ratios.xml"), value)
    exact = write_exact_turn_counts(counts, dmap, day, timezone, out.with_name(f"{stem}.turns.xml"), value)
    return sample_routes(exact, without_dead_end_turnarounds(candidates, network.path), out, seed, optimize=False,
                         mismatch=mismatch, edge_counts=edges, turn_ratios=ratios)
