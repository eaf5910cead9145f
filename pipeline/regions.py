"""Regions: connected groups of intersections that simulate independently.

A large district is cut into regions of at most `max_signals` signals by recursive bisection of
the intersection coordinates (along the longer side, at the median), then each part is split
into its connected components, so a region is always one connected road graph. A region's SUMO
network keeps, for each of its signals, every road in and out up to the next junction; roads
between two regions belong to both. Its demand comes from the counts of its own signals:
routeSampler fits routes that enter at the cut roads, so the boundary inflow is what the counts
of the boundary approaches say, and the simulation cost per signal stays flat as districts grow.
"""

from __future__ import annotations

import datetime as dt
import hashlib
import tempfile
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import pandas as pd

from pipeline.detectors import DetectorMap
from pipeline.network import Network, load_network
from pipeline.runfolder import sha256_file
from pipeline.sumo import run_binary

DEFAULT_MAX_SIGNALS = 25


@dataclass(frozen=True)
class Region:
    """A connected group of signals, named by its position in the split."""

    name: str
    intersection_ids: tuple[str, ...]

    @property
    def key(self) -> str:
        """Stable short hash of the membership: names cached region files."""
        return hashlib.sha256(",".join(self.intersection_ids).encode()).hexdigest()[:10]


def _components(network: Network, ids: list[str]) -> list[list[str]]:
    """Connected components of the road graph restricted to `ids`, each sorted."""
    inside, seen, out = set(ids), set(), []
    for start in sorted(ids):
        if start in seen:
            continue
        comp, todo = [], [start]
        seen.add(start)
        while todo:
            i = todo.pop()
            comp.append(i)
            for j in network.neighbours(i):
                if j in inside and j not in seen:
                    seen.add(j)
                    todo.append(j)
        out.append(sorted(comp))
    return out


def _bisect(network: Network, ids: list[str], max_signals: int) -> list[list[str]]:
    if len(ids) <= max_signals:
        return [ids]
    xs = [network.intersections[i].x for i in ids]
    ys = [network.intersections[i].y for i in ids]
    axis = 0 if max(xs) - min(xs) >= max(ys) - min(ys) else 1
    order = sorted(ids, key=lambda i: ((network.intersections[i].x, network.intersections[i].y)[axis], i))
    half = len(order) // 2
    return _bisect(network, order[:half], max_signals) + _bisect(network, order[half:], max_signals)


def split_regions(network: Network, max_signals: int = DEFAULT_MAX_SIGNALS) -> list[Region]:
    """Connected regions of at most `max_signals` signals covering every intersection once."""
    if max_signals < 1:
        raise ValueError(f"max_signals={max_signals}; expected at least 1")
    parts = []
    for comp in _components(network, sorted(network.intersections)):
        for part in _bisect(network, comp, max_signals):
            parts += _components(network, part)
    parts.sort(key=lambda p: (min(network.intersections[i].y for i in p),
                              min(network.intersections[i].x for i in p)))
    return [Region(f"r{k:02d}", tuple(p)) for k, p in enumerate(parts)]


def region_edges(network: Network, region: Region) -> list[str]:
    """Every edge of the region's roads: into each signal from the last junction, and out to the next."""
    import sumolib
    net = sumolib.net.readNet(str(network.path))
    inside = set(region.intersection_ids)
    edges: set[str] = set()
    for iid in region.intersection_ids:
        inter = network.intersections[iid]
        for chain in inter.approach_chains.values():
            edges.update(chain)
        for edge in net.getNode(iid).getOutgoing():
            road: list[Any] = []   # sumolib edges
            nxt = edge
            while nxt is not None and len(road) < 10:
                road.append(nxt)
                node = nxt.getToNode()
                outs = node.getOutgoing()
                # a turn-lane split node passes the road on; a junction or the fringe ends it
                nxt = outs[0] if len(outs) == 1 and len(node.getIncoming()) == 1 else None
            end = road[-1].getToNode().getID()
            if end in network.intersections and end not in inside and len(road) > 1:
                # stop short of the neighbour's junction: its node would otherwise join this
                # road to the road back, and that approach would measure both directions
                road = road[:-1]
            edges.update(e.getID() for e in road)
    return sorted(edges)


def cut_region_network(network: Network, region: Region, cache_dir: Path) -> Path:
    """The region's own SUMO network (netconvert --keep-edges), built once per network and region."""
    out = Path(cache_dir) / f"region-{sha256_file(network.path)[:12]}-{region.key}.net.xml"
    if out.is_file():
        return out
    out.parent.mkdir(parents=True, exist_ok=True)
    with tempfile.TemporaryDirectory(dir=out.parent) as tmp_dir:   # concurrent builders never collide
        keep, tmp = Path(tmp_dir) / "edges.txt", Path(tmp_dir) / "region.net.xml"
        keep.write_text("\n".join(region_edges(network, region)) + "\n")
        run_binary("netconvert", ["-s", str(network.path), "--keep-edges.input-file", str(keep),
                                  "--no-warnings", "-o", str(tmp)])
        tmp.replace(out)  # concurrent builders of the same region write the same file
    return out


def region_network(network: Network, region: Region, cache_dir: Path) -> Network:
    """The region's network as the planner sees it; it must hold exactly the region's signals."""
    sub = load_network(cut_region_network(network, region, cache_dir))
    if set(sub.intersections) != set(region.intersection_ids):
        missing = sorted(set(region.intersection_ids) - set(sub.intersections))
        raise RuntimeError(f"region {region.name}: cut network lost signals {missing} ({sub.skipped})")
    return sub


def region_detectors(dmap: DetectorMap, shares: pd.DataFrame, edges: set[str]) -> tuple[DetectorMap, pd.DataFrame]:
    """The detectors on a region's roads, and their turns that stay on them (a turn out of the cut
    network has nowhere to go there)."""
    keep = {i: d for i, d in dmap.detectors.items() if d.edge in edges}
    turns = {t: ds for t, ds in dmap.turn_counted.items() if t[1] in edges and set(ds) <= set(keep)}
    region_map = DetectorMap(dmap.path, keep, tuple(e for e in dmap.full_edges if e in edges), dmap.notes, turns)
    return region_map, shares[shares["detector_id"].isin(keep) & shares["to_edge"].isin(edges)]


def region_counts(counts: pd.DataFrame, region: Region) -> pd.DataFrame:
    """The counts (or forecast) rows of the region's own signals: its demand, boundary included."""
    return counts[counts["intersection_id"].astype(str).isin(region.intersection_ids)]


def demand_regions(network: Network, max_signals: int, cache_dir: Path) -> list[tuple[Region | None, Network]]:
    """Where a district's demand is sampled: each region of at most `max_signals` signals on its own
    network, or (None, the whole network) for a district no larger, or one with a signal the
    regions are not cut on (they are cut between four-leg crossings, whose counts they split)."""
    if len(network.signals) <= max_signals or set(network.signals) != set(network.intersections):
        return [(None, network)]
    return [(r, region_network(network, r, cache_dir)) for r in split_regions(network, max_signals)]


def region_demand(network: Network, region: Region, counts: pd.DataFrame,
                  counting: tuple[DetectorMap, pd.DataFrame] | None
                  ) -> tuple[pd.DataFrame, tuple[DetectorMap, pd.DataFrame] | None]:
    """The counts a region's demand is sampled from: its own signals' movements, or in a detector
    district the detectors on its roads with their map and turn shares."""
    if counting is None:
        return region_counts(counts, region), None
    dmap, shares = region_detectors(*counting, set(region_edges(network, region)))
    return counts[counts["intersection_id"].astype(str).isin(dmap.detectors)], (dmap, shares)


def merge_network_rows(rows: list[dict]) -> dict:
    """District figures from per-region network rows: totals summed, means weighted by vehicles.

    A vehicle that crosses a region boundary is counted in both regions, as a trip of each.
    """
    totals = ("vehicles_loaded", "vehicles_arrived", "unfinished", "teleports", "throughput_veh")
    means = ("mean_delay_s", "mean_travel_time_s", "mean_waiting_s", "mean_stops", "queue_mean_veh")
    out: dict = {k: sum(r.get(k, 0) for r in rows) for k in totals}
    n = max(out["vehicles_loaded"], 1)
    for k in means:
        out[k] = round(sum(r.get(k, 0.0) * r.get("vehicles_loaded", 0) for r in rows) / n, 3)
    out["queue_max_veh"] = max((r.get("queue_max_veh", 0.0) for r in rows), default=0.0)
    return out



def simulate_region(network_file: Path, region: Region, counts: pd.DataFrame, day: dt.date, timezone: str,
                    programs_file: Path, begin_s: int, end_s: int, seed: int, work_dir: Path,
                    cache_dir: Path, counting: tuple[DetectorMap, pd.DataFrame] | None = None
                    ) -> tuple[dict, list[dict]]:
    """One region's fixed-time run on the counts of its signals over [begin_s, end_s) of a local day.

    Builds (or reuses) the region's network and route candidates, fits routes to the region's
    turn counts with routeSampler (or, with `counting`, a detector district's map and turn shares,
    to the counts of the detectors on the region's roads) and simulates the plan in
    `programs_file` restricted to it. Returns the network row and the approach rows, tagged with
    the region.
    """
    from pipeline.plan import Plan
    from pipeline.sumo.demand import candidate_routes, routes_from_counts, sample_routes, write_turn_counts
    from pipeline.sumo.programs import plan_from_additional, plan_to_additional
    from pipeline.sumo.simulation import run_fixed_time

    work = Path(work_dir) / region.name
    work.mkdir(parents=True, exist_ok=True)
    cache = Path(cache_dir)   # region networks and route candidates: built once per network
    network = load_network(Path(network_file))
    sub = region_network(network, region, cache)
    midnight = pd.Timestamp(dt.datetime.combine(day, dt.time(0)), tz=timezone)
    t = (counts["interval_start"] - midnight).dt.total_seconds()
    window = counts[(t >= begin_s) & (t < end_s)]
    out = work / f"routes-s{seed}.rou.xml"
    own, own_counting = region_demand(network, region, window, counting)
    if own_counting is None:
        turns = write_turn_counts(own, sub, day, timezone, work / "turns.xml")
        routes = sample_routes(turns, candidate_routes(sub, cache), out, seed)
    else:
        routes = routes_from_counts(own, sub, own_counting, day, timezone, candidate_routes(sub, cache), out, seed)
    plan: Plan = plan_from_additional(Path(programs_file), sub, district=region.name, target_date=day.isoformat(),
                                      name="programs")
    programs = plan_to_additional(plan, sub, work / "programs.add.xml", timezone=timezone)
    res = run_fixed_time(sub, routes, [programs], begin_s, end_s, seed)
    return res.to_rows(region=region.name, signals=len(region.intersection_ids))
