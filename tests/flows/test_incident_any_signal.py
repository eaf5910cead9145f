"""`signalplan incident` at a T-junction: a district built with `district init` from detector counts, the
state simulated in SUMO, the rules mapping the text onto the signal's own three phases, the SUMO check
of the action (with the incident's scenario) and the record, end to end through the command."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from conftest import t_junction

from flows.cli import main
from pipeline.network import load_network
from pipeline.sumo import run_tool
from planner.control.phases import phase_list

pytestmark = pytest.mark.slow


@pytest.fixture(scope="module")
def tee_district(tmp_path_factory, scenario_district) -> Path:
    d = tmp_path_factory.mktemp("tee")
    net = t_junction(d)
    routes = d / "t.rou.xml"
    run_tool("randomTrips.py", ["-n", str(net), "-r", str(routes), "-o", str(d / "t.trips.xml"), "-b", "0",
                                "-e", "3600", "-p", "3", "--fringe-factor", "max", "--validate", "--seed", "5"])
    district = d / "district"
    scenario_district.build(scenario_district.Scenario(net, (routes,), 0, 3600), district, d, days=8,
                            dead_detector=False)
    return district


def _incident(capsys, district: Path, out: Path, text: str) -> dict:
    rc = main(["incident", "--district", str(district), "--intersection", "C", "--text", text, "--at", "08:15",
               "--out", str(out), "--backend", "rules", "--json"])
    cap = capsys.readouterr()
    assert rc == 0, cap.err
    return json.loads(cap.out)


def test_a_queue_at_a_t_junction_is_served_on_its_own_phase_and_checked_in_sumo(tee_district, tmp_path, capsys):
    pl = phase_list(load_network(tee_district / "network.net.xml"), "C")
    stem = next(p for p in pl.phases if p.sides == ("S",))
    rec = _incident(capsys, tee_district, tmp_path / "runs", "The northbound queue stretches back two blocks.")
    assert rec["state"]["source"].startswith("SUMO under the incumbent plan")
    assert rec["rule"]["category"] == "congestion" and rec["rule"]["phase"] == stem.name
    assert rec["action"]["phase"] == stem.name and rec["action"]["hold_s"] >= 15
    assert rec["action"]["phase_label"] == stem.label == "S left and right"
    assert set(rec["action"]["observation"]["phases"]) == set(pl.names)
    assert rec["affected_approaches"] == ["S"] and rec["neighbours"] == []
    rows = {r["scope"]: r for r in rec["check"]["rows"]}
    assert {"C:E", "C:S", "C:W", "intersection", "network"} == set(rows)
    assert rows["C:S"]["affected"] and rows["C:S"]["served_by_action"] and not rows["C:E"]["served_by_action"]
    assert rows["network"]["plan"]["delay_veh_s"] > 0 and rows["network"]["action"]["delay_veh_s"] > 0
    # holding the stem's green discharges its queue: less delay there than under the plan
    assert rows["C:S"]["action"]["delay_veh_s"] <= rows["C:S"]["plan"]["delay_veh_s"]
    folder = Path(rec["record_dir"])
    assert (folder / "decision.json").is_file() and stem.label in (folder / "card.html").read_text()


def test_a_main_road_closed_both_ways_serves_the_stem_with_every_lane_closed(tee_district, tmp_path, capsys):
    pl = phase_list(load_network(tee_district / "network.net.xml"), "C")
    rec = _incident(capsys, tee_district, tmp_path / "runs", "The east-west road is closed in both directions.")
    assert rec["rule"]["category"] == "road closed" and pl.phase(rec["action"]["phase"]).sides == ("S",)
    scenario = rec["check"]["scenario"]
    assert scenario["all_lanes"] and sorted(scenario["closed_on"]) == ["E", "W"]
    assert sorted(scenario["closed_lanes"]) == ["EC_0", "EC_1", "WC_0", "WC_1"]
