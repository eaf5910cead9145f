"""Demand sampled region by region and joined into district routes (pipeline.sumo.stitching), for
real: routeSampler on each half of the sample district, SUMO driving the joined day."""

from __future__ import annotations

import datetime as dt
from collections import Counter
from pathlib import Path

import pandas as pd
import pytest
import sumolib

from pipeline.district import SAMPLE_DISTRICT, load_district
from pipeline.history import read_counts
from pipeline.network import load_network
from pipeline.regions import demand_regions, region_demand
from pipeline.sumo.demand import candidate_routes, day_counts, sample_routes
from pipeline.sumo.stitching import read_trips, stitch

DAY = dt.date(2026, 10, 18)


@pytest.fixture(scope="module")
def regional(tmp_path_factory):
    """The sample's 07:00-08:00 counts sampled in two regions of five signals, and joined."""
    work = tmp_path_factory.mktemp("regions")
    district = load_district(SAMPLE_DISTRICT)
    network = load_network(district.network_file)
    counts = read_counts(district.history_dir, None, DAY, DAY)
    since = (counts["interval_start"] - pd.Timestamp(dt.datetime.combine(DAY, dt.time(0)), tz=district.timezone))
    counts = counts[(since.dt.total_seconds() >= 7 * 3600) & (since.dt.total_seconds() < 8 * 3600)]
    own = {}
    for region, sub in demand_regions(network, 5, work / "cache"):
        assert region is not None
        rows, counting = region_demand(network, region, counts, None)
        assert set(rows["intersection_id"]) == set(region.intersection_ids)
        inputs = day_counts(rows, sub, counting, DAY, district.timezone, work, region.name)
        own[region.name] = sample_routes(inputs.turn_counts, candidate_routes(sub, work / "cache"),
                                         work / f"{region.name}.rou.xml", seed=1)
    joined = stitch(own, district.network_file, work / "district.rou.xml")
    return network, own, joined, work / "district.rou.xml"


def test_a_district_no_larger_than_a_region_is_sampled_whole(tmp_path):
    network = load_network(SAMPLE_DISTRICT / "network.net.xml")
    assert demand_regions(network, 10, tmp_path) == [(None, network)]


def test_trips_crossing_between_regions_become_one_vehicle_on_a_connected_route(regional):
    network, own, joined, routes = regional
    assert joined.regions == 2
    trips = read_trips(routes, "district")
    assert len(trips) == joined.vehicles == joined.region_trips - joined.joined
    assert joined.joined > 0.5 * (joined.joined + joined.unmatched_exits)   # most crossings find a partner
    net = sumolib.net.readNet(str(network.path))
    for t in trips:
        for a, b in zip(t.edges, t.edges[1:]):
            assert net.getEdge(b) in net.getEdge(a).getOutgoing(), (t.id, a, b)
    # a joined vehicle passes signals of both regions
    region_of = {e: name for name, path in own.items() for tr in read_trips(path, name) for e in tr.edges[1:-1]}
    assert any(len({region_of.get(e) for e in t.edges} - {None}) == 2 for t in trips)
    assert [t.depart for t in trips] == sorted(t.depart for t in trips)


def test_joining_keeps_every_regions_sampled_turn_counts(regional):
    network, own, _, routes = regional
    turns = {(lk.from_edge, lk.to_edge) for sig in network.signals.values() for lk in sig.links}

    def turn_counts(paths: list[Path]) -> Counter:
        out: Counter = Counter()
        for path in paths:
            for t in read_trips(path, "x"):
                out.update(pair for pair in zip(t.edges, t.edges[1:]) if pair in turns)
        return out

    assert turn_counts([routes]) == turn_counts(list(own.values()))


def test_sumo_drives_the_joined_routes_of_every_vehicle(regional):
    from pipeline.sumo.simulation import run_fixed_time
    network, _, joined, routes = regional
    district = load_district(SAMPLE_DISTRICT)
    res = run_fixed_time(network, routes, [district.incumbent_file], 7 * 3600, 8 * 3600, seed=1)
    row = res.to_rows()[0]
    assert row["vehicles_loaded"] == joined.vehicles
    assert row["teleports"] <= 0.01 * joined.vehicles
