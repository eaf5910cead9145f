"""Emergency vehicles picked from a demand, and their AETT/AEWT read from tripinfo."""

from __future__ import annotations

import xml.etree.ElementTree as ET
from pathlib import Path

import pytest

from pipeline.errors import UserError
from pipeline.sumo.emergency import EMERGENCY_TYPE, emergency_metrics, with_emergency_vehicles


def _demand(path: Path, n: int = 60, gap_s: int = 10) -> Path:
    vehicles = "".join(f'<vehicle id="v{k}" depart="{k * gap_s}"><route edges="a b"/></vehicle>' for k in range(n))
    path.write_text(f'<routes><vType id="car"/>{vehicles}<flow id="f" begin="0" end="600" number="9" '
                    f'from="a" to="b"/></routes>')
    return path


def test_one_vehicle_in_every_window_becomes_an_emergency_vehicle(tmp_path):
    src = _demand(tmp_path / "demand.rou.xml")
    before = src.read_text()
    ids = with_emergency_vehicles(src, tmp_path / "ev.rou.xml", 100, seed=3)
    assert src.read_text() == before                              # the user's file is left alone
    root = ET.parse(tmp_path / "ev.rou.xml").getroot()
    assert root[0].tag == "vType" and root[0].get("vClass") == "emergency"   # defined before its use
    ev = [v for v in root.iter("vehicle") if v.get("type") == EMERGENCY_TYPE]
    assert [v.get("id") for v in ev] == ids and len(ids) == 6
    assert sorted(int(float(v.get("depart", 0)) // 100) for v in ev) == list(range(6))   # one a window
    flows = sum(int(f.get("number", 0)) for f in root.iter("flow"))
    assert len(root.findall("vehicle")) + flows == 69                                # the same demand
    assert with_emergency_vehicles(src, tmp_path / "again.rou.xml", 100, seed=3) == ids
    assert with_emergency_vehicles(src, tmp_path / "other.rou.xml", 100, seed=4) != ids


def test_the_span_bounds_the_pick(tmp_path):
    ids = with_emergency_vehicles(_demand(tmp_path / "d.rou.xml"), tmp_path / "ev.rou.xml", 100, 1, (200, 400))
    assert len(ids) == 2 and all(200 <= int(i[1:]) * 10 < 400 for i in ids)


def test_a_flow_gives_up_one_vehicle_in_departure_order(tmp_path):
    """routeSampler's demand is flows: the picked vehicle leaves its flow, which keeps the rest."""
    flows = tmp_path / "flows.rou.xml"
    flows.write_text('<routes><flow id="f" begin="0" end="300" number="3" departLane="best">'
                     '<route edges="a b"/></flow><vehicle id="late" depart="250"><route edges="a b"/></vehicle>'
                     '<flow id="g" begin="400" end="500" number="1"><route edges="b c"/></flow></routes>')
    ids = with_emergency_vehicles(flows, tmp_path / "ev.rou.xml", 1000, seed=1, span_s=(0, 240))
    root = ET.parse(tmp_path / "ev.rou.xml").getroot()
    (ev,) = [v for v in root.iter("vehicle") if v.get("type") == EMERGENCY_TYPE]
    assert ids == [ev.get("id")] and ev.get("departLane") == "best" and ev.find("route") is not None
    assert float(ev.get("depart", -1)) in (0.0, 100.0, 200.0)       # one of the flow's own departures
    assert root.find("flow[@id='f']").get("number") == "2"          # the flow keeps the other two
    order = [e.get("id") for e in root if e.tag != "vType"]
    assert order.index(ev.get("id")) < order.index("late")          # loaded before a later vehicle
    one = tmp_path / "one.rou.xml"
    one.write_text('<routes><flow id="g" begin="400" end="500" number="1"><route edges="b c"/></flow></routes>')
    with_emergency_vehicles(one, tmp_path / "ev1.rou.xml", 1000, seed=1)
    assert ET.parse(tmp_path / "ev1.rou.xml").getroot().find("flow") is None   # its only vehicle taken


def test_bad_requests_are_one_line(tmp_path):
    flows = tmp_path / "flows.rou.xml"
    flows.write_text('<routes><flow id="f" begin="0" end="600" vehsPerHour="90" from="a" to="b"/></routes>')
    with pytest.raises(UserError, match="no vehicle, trip or flow with a number of vehicles"):
        with_emergency_vehicles(flows, tmp_path / "ev.rou.xml", 60, 1)
    with pytest.raises(UserError, match="expected a positive number"):
        with_emergency_vehicles(_demand(tmp_path / "d.rou.xml"), tmp_path / "ev.rou.xml", 0, 1)
    (tmp_path / "broken.rou.xml").write_text("<routes>")
    with pytest.raises(UserError, match="not a readable SUMO route file"):
        with_emergency_vehicles(tmp_path / "broken.rou.xml", tmp_path / "ev.rou.xml", 60, 1)


def test_metrics_cover_the_emergency_vehicles_only_and_count_the_unfinished():
    trips = [{"vType": EMERGENCY_TYPE, "duration": "100", "waitingTime": "20", "arrival": "300"},
             {"vType": EMERGENCY_TYPE, "duration": "60", "waitingTime": "0", "arrival": "-1"},
             {"vType": "car", "duration": "900", "waitingTime": "500", "arrival": "950"}]
    m = emergency_metrics(trips)
    assert m is not None and (m.vehicles, m.unfinished) == (2, 1)
    assert (m.mean_travel_time_s, m.mean_waiting_s) == (80.0, 10.0)
    assert emergency_metrics(trips[2:]) is None
