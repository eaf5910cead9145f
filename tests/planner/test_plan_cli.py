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


@pytest.mark.slow
def test_plan_command_plans_every_signal_on_its_own_phases(grid3, tmp_path, capsys):
    net, routes = grid3
    out = tmp_path / "out"
    cfg = tmp_path / "grid3.sumocfg"   # a scenario as users have it: net, routes and span named by a .sumocfg
    cfg.write_text(f'<configuration><input><net-file value="{net}"/><route-files value="{routes}"/>'
                   '</input><time><begin value="600"/></time></configuration>')
    assert main(["plan", "--config", str(cfg), "--out", str(out), "--budget", "3", "--json"]) == 0
    summary = json.loads(capsys.readouterr().out.strip().splitlines()[-1])
    network = load_network(net)
    assert "A1" in network.skipped   # a three-leg junction: planned too, on its incumbent's phases
    plan = Plan.read(out / "plan.json")
    assert plan.plan_id == summary["plan_id"] and plan.name == summary["chosen"]
    assert {ip.intersection_id for ip in plan.intersections} == set(network.signals)
    from pipeline.district import SignalSettings
    from planner.design.retiming import violations as limits
    if plan.name != "incumbent":
        for ip in plan.intersections:
            for prog in ip.periods:
                assert limits(prog, network.signals[ip.intersection_id], SignalSettings()) == []
    assert set(additional_to_periods(out / "plan.add.xml", network)) == set(network.signals)
    rows = json.loads((out / "validation.json").read_text())["network"]
    delay = {}
    for r in rows:
        delay.setdefault(r["variant"], []).append(r["mean_delay_s"])
    assert {"incumbent", "webster", "webster+tlsCoordinator", "candidate"} <= set(delay)
    # the scenario begins at 600 s, so the trips before it are not the demand (SUMO drops them too)
    import xml.etree.ElementTree as ET
    in_span = sum(float(v.get("depart")) >= 600 for v in ET.parse(routes).getroot().iter("vehicle"))
    assert 0 < in_span < sum(1 for _ in ET.parse(routes).getroot().iter("vehicle"))
    assert {r["vehicles_loaded"] for r in rows if r["variant"] == "incumbent"} == {in_span}
    # offsets per corridor found from the network are screened beside tlsCoordinator's
    screened = {t["trial"] for t in json.loads((out / "screening.json").read_text())["trials"]}
    assert {"webster+tlsCoordinator", "corridors"} <= screened
    for v in delay:   # a variant's teleports and unfinished vehicles are in the notes, none hidden
        stuck = sum(r["teleports"] + r["unfinished"] for r in rows if r["variant"] == v)
        assert (stuck > 0) == any(n.startswith(f"{v}: ") and "teleported" in n for n in summary["notes"])
    mean = {v: sum(x) / len(x) for v, x in delay.items()}
    # never worse than the street or the tools on the same demand and seeds (within the queue guard)
    assert summary["verdict"] in ("recommended", "keep the current plan") and summary["reasons"]
    if summary["verdict"] == "recommended":   # the nightly's judge: its conflict monitor passed the export
        assert mean[summary["chosen"]] <= mean["incumbent"] and summary["monitor"] == []
    else:
        assert summary["chosen"] == "incumbent"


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
    code = main(["plan", "--net", str(grid3[0]), "--routes", str(tmp_path / "nope.rou.xml"),
                 "--out", str(tmp_path / "o")])
    assert code == 2 and "not found" in capsys.readouterr().err
    assert not (tmp_path / "o").exists()   # refused input leaves no output folder behind


def test_plan_command_rejects_routes_naming_a_missing_edge(grid3, tmp_path, capsys):
    bad = tmp_path / "bad.rou.xml"
    bad.write_text('<routes><vehicle id="v1" depart="0"><route edges="A0A1 nowhere"/></vehicle></routes>')
    code = main(["plan", "--net", str(grid3[0]), "--routes", str(bad), "--out", str(tmp_path / "o")])
    err = capsys.readouterr().err
    assert code == 2 and "vehicle v1" in err and "'nowhere'" in err and "Traceback" not in err
    assert len(err.strip().splitlines()) == 1


def test_plan_command_rejects_a_sumocfg_naming_a_missing_file(grid3, tmp_path, capsys):
    cfg = tmp_path / "x.sumocfg"
    cfg.write_text(f'<configuration><input><net-file value="{grid3[0]}"/>'
                   '<route-files value="missing.rou.xml"/></input></configuration>')
    code = main(["plan", "--config", str(cfg), "--out", str(tmp_path / "o")])
    err = capsys.readouterr().err
    assert code == 2 and "missing.rou.xml" in err and "does not exist" in err and "Traceback" not in err


def test_plan_command_rejects_a_program_sumo_rejects(grid3, tmp_path, capsys):
    text = grid3[0].read_text()
    start = text.index('<phase duration="')
    state_at = text.index('state="', start) + len('state="')
    broken = tmp_path / "broken.net.xml"
    broken.write_text(text[:state_at] + "G" + text[state_at:])   # one state character too many
    code = main(["plan", "--net", str(broken), "--routes", str(grid3[1]), "--out", str(tmp_path / "o")])
    err = capsys.readouterr().err
    assert code == 2 and "SUMO rejects the network" in err and "Traceback" not in err
    assert len(err.strip().splitlines()) == 1


def test_plan_command_refuses_the_retired_four_phase_planner(grid3, tmp_path, capsys):
    """`--four-phase` names why it is gone and what plans instead, and writes nothing."""
    out = tmp_path / "o"
    code = main(["plan", "--net", str(grid3[0]), "--routes", str(grid3[1]), "--four-phase", "--out", str(out)])
    err = capsys.readouterr().err
    assert code == 2 and "four-phase planner was retired" in err and "without --four-phase" in err
    assert len(err.strip().splitlines()) == 1 and not out.exists()
