"""`signalplan plan` on an arbitrary network: a netgenerate grid with one three-leg junction, real SUMO."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from flows.cli import main
from pipeline.network import load_network
from pipeline.plan import Plan
from pipeline.sumo import run_binary, run_tool
from pipeline.sumo.programs import additional_to_periods
from planner.constraints import violations


@pytest.fixture(scope="module")
def grid3(tmp_path_factory) -> tuple[Path, Path]:
    """A 3x3 grid whose west junction A1 lost its west leg, and 30 minutes of random trips."""
    d = tmp_path_factory.mktemp("grid3")
    full, net = d / "full.net.xml", d / "grid3.net.xml"
    run_binary("netgenerate", ["--grid", "--grid.number", "3", "--grid.length", "300", "--grid.attach-length",
                               "200", "--default-junction-type", "traffic_light", "-L", "2", "--turn-lanes", "1",
                               "--turn-lanes.length", "60", "--no-turnarounds", "true", "--tls.layout",
                               "opposites", "-o", str(full)])
    run_binary("netconvert", ["-s", str(full), "--remove-edges.explicit", "left1A1,A1left1", "-o", str(net)])
    routes = d / "grid3.rou.xml"
    run_tool("randomTrips.py", ["-n", str(net), "-r", str(routes), "-o", str(d / "trips.xml"), "-b", "0",
                                "-e", "1800", "-p", "1.0", "--fringe-factor", "max", "--validate", "--seed", "7",
                                "--min-distance", "300"])
    return net, routes


def test_plan_command_plans_four_leg_signals_and_keeps_the_rest(grid3, tmp_path, capsys):
    net, routes = grid3
    out = tmp_path / "out"
    assert main(["plan", "--net", str(net), "--routes", str(routes), "--out", str(out), "--budget", "3",
                 "--json"]) == 0
    summary = json.loads(capsys.readouterr().out.strip().splitlines()[-1])
    network = load_network(net)
    assert "A1" in network.skipped and len(network.intersections) == 8
    assert any(f.startswith("A1: kept its current program") for f in summary["findings"])
    plan = Plan.read(out / "plan.json")
    assert plan.plan_id == summary["plan_id"] and plan.name == summary["chosen"]
    assert {ip.intersection_id for ip in plan.intersections} == set(network.intersections)
    from pipeline.district import SignalSettings
    for ip in plan.intersections:
        for prog in ip.periods:
            assert violations(prog, network.intersections[ip.intersection_id], SignalSettings()) == []
    assert set(additional_to_periods(out / "plan.add.xml", network)) == set(network.intersections)
    assert "A1" not in (out / "plan.add.xml").read_text()
    assert summary["verdict"] in ("recommended", "not recommended")
    assert summary["verdict"] == "recommended" or summary["reasons"]
    rows = json.loads((out / "validation.json").read_text())["network"]
    assert {"incumbent", "webster", "webster+offsets"} <= {r["variant"] for r in rows}


@pytest.mark.parametrize("settings, named", [
    ("[signal]\nmin_green_s = 40\n", "min_green_s=40"),
    ('[signal]\nmax_cycle_s = 70\nmin_cycle_s = 60\npedestrian_phase_hours = ["07:00-09:00"]\n',
     "pedestrian_phase_hours"),
])
def test_plan_command_refuses_impossible_settings(grid3, tmp_path, capsys, settings, named):
    cfg = tmp_path / "district.toml"
    cfg.write_text(settings)
    net, routes = grid3
    code = main(["plan", "--net", str(net), "--routes", str(routes), "--config", str(cfg), "--out",
                 str(tmp_path / "out")])
    err = capsys.readouterr().err
    assert code == 2 and named in err and "Traceback" not in err


def test_plan_command_rejects_a_missing_route_file(grid3, tmp_path, capsys):
    code = main(["plan", "--net", str(grid3[0]), "--routes", str(tmp_path / "nope.rou.xml")])
    assert code == 2 and "not found" in capsys.readouterr().err
