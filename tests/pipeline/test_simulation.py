"""A short real SUMO window on the bundled network: demand from counts, metrics that add up."""

from __future__ import annotations

import datetime as dt
import xml.etree.ElementTree as ET
from pathlib import Path

import pandas as pd
import pytest
from conftest import SAMPLE

from pipeline.los import level_of_service
from pipeline.network import PHASES, load_network
from pipeline.sumo.demand import candidate_routes, demand_fit, sample_routes, write_turn_counts
from pipeline.sumo.simulation import run_fixed_time

DAY = dt.date(2026, 10, 19)
TZ = "Asia/Shanghai"


def _counts(network, per_interval: dict[str, int], hours=(7,)) -> pd.DataFrame:
    mid = pd.Timestamp(DAY.isoformat(), tz=TZ)
    rows = []
    for r in network.movement_table:
        for h in hours:
            for q in range(4):
                rows.append({"intersection_id": r["intersection_id"], "approach": r["approach"],
                             "movement": r["movement"], "interval_s": 900, "count": per_interval[r["movement"]],
                             "interval_start": mid + pd.Timedelta(hours=h, minutes=15 * q)})
    return pd.DataFrame(rows)


@pytest.fixture(scope="module")
def network():
    return load_network(SAMPLE / "network.net.xml")


def test_network_model_of_the_sample_district(network):
    assert len(network.intersections) == 10 and not network.skipped
    b0 = network.intersections["B0"]
    assert set(b0.approach_edges) == {"N", "E", "S", "W"}
    assert len(b0.movement_lanes("W", "L")) == 1 and len(b0.movement_lanes("W", "T")) == 2
    for phase in PHASES:
        assert b0.green_state(phase).count("G") in (2, 4)
    assert network.upstream("B0", "W") == "A0" and network.upstream("B0", "S") is None
    gaps = sorted({round(network.distance_m(a, b)) for a in network.intersections
                   for b in network.neighbours(a)})
    assert min(gaps) >= 600 and max(gaps) <= 800 and len(gaps) > 2


@pytest.mark.slow
def test_routes_from_counts_meet_the_counts_and_simulate(network, tmp_path):
    counts = _counts(network, {"T": 30, "L": 6, "R": 6})
    turns = write_turn_counts(counts, network, DAY, TZ, tmp_path / "turns.xml")
    cands = candidate_routes(network, tmp_path / "cache")
    routes = sample_routes(turns, cands, tmp_path / "routes.rou.xml", seed=3, mismatch=tmp_path / "mismatch.xml")
    fit = demand_fit(tmp_path / "mismatch.xml")
    counted = sum(int(e.get("count")) for e in ET.parse(turns).iter("edgeRelation"))
    assert fit.counted == counted and fit.counts == sum(1 for _ in ET.parse(turns).iter("edgeRelation"))
    assert fit.geh_ok_share > 0.95 and fit.short < 0.01 * counted
    res = run_fixed_time(network, routes, [SAMPLE / "incumbent.add.xml"], 7 * 3600, 8 * 3600 + 600, seed=3)
    m = res.network
    assert m.vehicles_loaded > 1000
    assert m.vehicles_arrived + m.unfinished == m.vehicles_loaded
    assert 0 < m.mean_delay_s < m.mean_travel_time_s
    assert m.queue_max_veh >= m.queue_mean_veh > 0
    assert len(res.approaches) == 40
    assert all(a.los == level_of_service(a.control_delay_s) for a in res.approaches)
    # more demand, more delay: the metric responds to what it measures
    heavy = write_turn_counts(_counts(network, {"T": 60, "L": 14, "R": 10}), network, DAY, TZ,
                              tmp_path / "turns2.xml")
    routes2 = sample_routes(heavy, cands, tmp_path / "routes2.rou.xml", seed=3)
    res2 = run_fixed_time(network, routes2, [SAMPLE / "incumbent.add.xml"], 7 * 3600, 8 * 3600 + 600, seed=3)
    assert res2.network.mean_delay_s > m.mean_delay_s


def test_level_of_service_bands():
    assert [level_of_service(x) for x in (5, 15, 30, 50, 70, 120)] == list("ABCDEF")


def test_candidate_routes_build_from_a_relative_cache_folder(network, tmp_path, monkeypatch):
    """`make nightly` on a fresh machine builds the candidates under the relative `runs/.cache`."""
    monkeypatch.chdir(tmp_path)
    out = candidate_routes(network, Path("runs") / ".cache")
    assert out.is_absolute() and out.is_file()
    assert out.read_text().count("<route ") > 100


@pytest.mark.slow
def test_a_day_sampled_in_pieces_keeps_every_interval_in_time_order(network, tmp_path):
    """routeSampler gets the day in CHUNK_S pieces; the joined routes and deficits cover every interval once."""
    from pipeline.sumo.demand import CHUNK_S
    hours = (1, 3, 6)   # three different pieces
    assert len({h * 3600 // CHUNK_S for h in hours}) == 3
    turns = write_turn_counts(_counts(network, {"T": 8, "L": 2, "R": 2}, hours=hours), network, DAY, TZ,
                              tmp_path / "turns.xml")
    routes = sample_routes(turns, candidate_routes(network, tmp_path / "cache"), tmp_path / "routes.rou.xml",
                           seed=5, mismatch=tmp_path / "mismatch.xml")
    flows = ET.parse(routes).getroot().findall("flow")
    begins = [float(f.get("begin")) for f in flows]
    assert begins == sorted(begins) and len({f.get("id") for f in flows}) == len(flows)
    assert {int(b) // 3600 for b in begins} == set(hours)
    intervals = [int(float(iv.get("begin"))) for iv in ET.parse(tmp_path / "mismatch.xml").getroot().iter("interval")]
    assert intervals == sorted(int(iv.get("begin")) for iv in ET.parse(turns).getroot().iter("interval"))
    fit = demand_fit(tmp_path / "mismatch.xml")
    assert fit.counted == sum(int(e.get("count")) for e in ET.parse(turns).iter("edgeRelation"))
    assert fit.short < 0.05 * fit.counted and fit.geh_ok_share > 0.9
    assert not list(tmp_path.glob(".sampling-*")), "the pieces are cleaned up"
