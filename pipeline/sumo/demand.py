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


@dataclass(frozen=True)
class DayCounts:
    """A day's routeSampler inputs: turn counts, and/or edge counts with turning ratios dividing
    each edge's vehicles between its turns."""

    turn_counts: Path | None = None
    edge_counts: Path | None = None
    turn_ratios: Path | None = None


@dataclass(frozen=True)
class Piece:
    """One CHUNK_S piece of a day's counts: routeSampler's input files for its hours alone."""

    key: int
    turn_counts: Path | None = None
    edge_counts: Path | None = None
    turn_ratios: Path | None = None


def day_pieces(day: DayCounts, work: Path) -> list[Piece]:
    """The day's counts in CHUNK_S pieces written to `work`, in time order, the turning ratios cut
    to each piece's hours (`_clip_intervals`).

    routeSampler solves each interval on its own but reads the whole count file again for every
    interval, so a day goes through it in pieces (168 CPU-s for the sample district's day in one
    file, about 33 in two-hour files); each piece is sampled on its own (`sample_piece`), so the
    pieces of a day can run side by side, and joined in time order (`join_routes`)."""
    work.mkdir(parents=True, exist_ok=True)
    split = {name: _split_intervals(path, work, name) for name, path in
             (("turns", day.turn_counts), ("edges", day.edge_counts)) if path is not None}
    out = []
    for k in sorted({key for by_key in split.values() for key in by_key}):
        turns, edges = split.get("turns", {}).get(k), split.get("edges", {}).get(k)
        ratios = None
        if day.turn_ratios is not None:
            span = _span(p for p in (turns, edges) if p is not None)
            ratios = _clip_intervals(day.turn_ratios, *span, work / f"ratios-{k}.xml")
        out.append(Piece(k, turns, edges, ratios))
    return out


def sample_piece(piece: Piece, candidates: Path, out: Path, seed: int, optimize: bool = True,
                 mismatch: Path | None = None) -> Path:
    """routeSampler on one piece of a day: routes with departure times at `out` that match its
    counts, and with `mismatch`, what it could not match, per interval and count.

    `optimize` runs routeSampler's linear program after sampling (never with turning ratios: the
    program drops the edge counts then: 677 of 692 counted vehicles unserved on a test network):
    forecast movements are forecast one by one, so their counts are not flow-consistent between
    neighbouring signals, and sampling alone (which never overshoots a count) left 5.3 % of the
    sample district's forecast movements unserved; the program halves that for about 8 % more time."""
    args = ["-r", str(candidates), "-o", str(out), "--seed", str(seed),
            "--write-flows", "number", "--attributes", 'departLane="best" departSpeed="max"']
    for flag, path in (("-t", piece.turn_counts), ("-d", piece.edge_counts), ("-T", piece.turn_ratios)):
        if path is not None:
            args += [flag, str(path)]
    if optimize and piece.turn_ratios is None:
        args += ["--optimize", "full"]
    if mismatch is not None:
        args += ["--mismatch-output", str(mismatch), "--geh-ok", str(GEH_OK)]
    run_tool("routeSampler.py", args)
    return out


def sample_routes(turn_counts: Path | None, candidates: Path, out: Path, seed: int, optimize: bool = True,
                  mismatch: Path | None = None, edge_counts: Path | None = None,
                  turn_ratios: Path | None = None) -> Path:
    """Routes for a day whose counts match `turn_counts` and/or `edge_counts` (with `turn_ratios`),
    its pieces sampled one after the other (`day_pieces`, `sample_piece`); with `mismatch`, what
    routeSampler could not match."""
    out = Path(out)
    with tempfile.TemporaryDirectory(dir=out.parent, prefix=".sampling-") as tmp_dir:
        tmp = Path(tmp_dir)
        pieces = day_pieces(DayCounts(turn_counts, edge_counts, turn_ratios), tmp)
        routes = [sample_piece(p, candidates, tmp / f"routes-{p.key}.rou.xml", seed, optimize,
                               tmp / f"mismatch-{p.key}.xml" if mismatch is not None else None) for p in pieces]
        join_routes(routes, out)
        if mismatch is not None:
            join_routes([tmp / f"mismatch-{p.key}.xml" for p in pieces], Path(mismatch))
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


def join_routes(parts: Sequence[Path], out: Path) -> None:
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


def day_counts(counts: pd.DataFrame, network: Network, counting: tuple[DetectorMap, pd.DataFrame] | None,
               day: dt.date, timezone: str, folder: Path, stem: str, value: str = "count") -> DayCounts:
    """routeSampler's inputs for one local day from counts of either kind (or a forecast quantile
    `value`), written in `folder` as `stem`.turns.xml and so on: turn counts from movement counts;
    edge counts and turning ratios from detector counts, with `counting` the district's detector map
    and turn shares."""
    from pipeline.sumo.edge_counts import write_edge_counts, write_exact_turn_counts, write_turn_ratios
    folder = Path(folder)
    if counting is None:
        return DayCounts(write_turn_counts(counts, network, day, timezone, folder / f"{stem}.turns.xml", value=value))
    dmap, shares = counting
    return DayCounts(write_exact_turn_counts(counts, dmap, day, timezone, folder / f"{stem}.turns.xml", value),
                     write_edge_counts(counts, dmap, day, timezone, folder / f"{stem}.edges.xml", value),
                     write_turn_ratios(counts, shares, dmap, folder / f"{stem}.ratios.xml", value))


def sampling_candidates(day: DayCounts, candidates: Path, network: Network) -> Path:
    """The candidates routeSampler picks from for these counts: with turning ratios, those without a
    U-turn at a dead end (`pipeline.sumo.edge_counts.without_dead_end_turnarounds`)."""
    from pipeline.sumo.edge_counts import without_dead_end_turnarounds
    return candidates if day.turn_ratios is None else without_dead_end_turnarounds(candidates, network.path)


def routes_from_counts(counts: pd.DataFrame, network: Network, counting: tuple[DetectorMap, pd.DataFrame] | None,
                       day: dt.date, timezone: str, candidates: Path, out: Path, seed: int, value: str = "count",
                       mismatch: Path | None = None) -> Path:
    """Routes for one local day from counts of either kind (`day_counts`, written beside `out`)."""
    inputs = day_counts(counts, network, counting, day, timezone, out.parent, out.name.split(".")[0], value)
    return sample_routes(inputs.turn_counts, sampling_candidates(inputs, candidates, network), out, seed,
                         mismatch=mismatch, edge_counts=inputs.edge_counts, turn_ratios=inputs.turn_ratios)
