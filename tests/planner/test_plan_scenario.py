"""`signalplan plan --config` runs the scenario the `.sumocfg` describes: its additional files (the
street's programs, vehicle types, bus stops) in every run, its routes as given. Real SUMO."""

from __future__ import annotations

import json
import xml.etree.ElementTree as ET
from pathlib import Path

import pytest
import sumolib

from flows.cli import main
from pipeline.network import load_network
from pipeline.sumo import run_binary

CITY_GREENS = (15, 55)   # the street's programs: clearly not the net's 42/42, and with 2 s all-red


@pytest.fixture(scope="module")
def scenario(tmp_path_factory) -> Path:
    """A 2x2 grid whose `.sumocfg` loads its own programs, a bus type and a bus stop the bus serves."""
    d = tmp_path_factory.mktemp("scenario")
    net = d / "grid.net.xml"
    run_binary("netgenerate", ["--grid", "--grid.number", "2", "--grid.length", "200", "--grid.attach-length",
                               "150", "--default-junction-type", "traffic_light", "--no-turnarounds", "true",
                               "-o", str(net)])
    programs = []
    for tls in sumolib.net.readNet(str(net), withPrograms=True).getTrafficLights():
        green, yellow, cross, cross_yellow = (ph.state for ph in next(iter(tls.getPrograms().values())).getPhases())
        red = "r" * len(green)
        steps = [(CITY_GREENS[0], green), (3, yellow), (2, red), (CITY_GREENS[1], cross), (3, cross_yellow), (2, red)]
        programs.append(f'<tlLogic id="{tls.getID()}" type="static" programID="city" offset="7">'
                        + "".join(f'<phase duration="{t}" state="{st}"/>' for t, st in steps) + "</tlLogic>")
    (d / "grid_tls.add.xml").write_text(f"<additional>{''.join(programs)}</additional>\n")
    (d / "grid_vtypes.add.xml").write_text('<additional><vType id="city_bus" vClass="bus" length="12"/></additional>\n')
    (d / "grid_stops.add.xml").write_text(
        '<additional><busStop id="stop_A0A1" lane="A0A1_0" startPos="80" endPos="100"/></additional>\n')
    flows = [("we", "left0A0 A0B0 B0right0"), ("ew", "right1B1 B1A1 A1left1"),
             ("sn", "bottom0A0 A0A1 A1top0"), ("ns", "top1B1 B1B0 B0bottom1"),
             ("turn", "left1A1 A1B1 B1B0 B0bottom1")]
    (d / "grid.rou.xml").write_text(
        "<routes>" + "".join(f'<flow id="{k}" begin="0" end="600" vehsPerHour="420" departLane="best">'
                             f'<route edges="{e}"/></flow>' for k, e in flows)
        + '<flow id="bus" type="city_bus" begin="0" end="600" period="120"><route edges="bottom0A0 A0A1 A1top0"/>'
          '<stop busStop="stop_A0A1" duration="15"/></flow></routes>\n')
    cfg = d / "grid.sumocfg"
    cfg.write_text('<configuration><input><net-file value="grid.net.xml"/><route-files value="grid.rou.xml"/>'
                   '<additional-files value="grid_vtypes.add.xml,grid_stops.add.xml,grid_tls.add.xml"/></input>'
                   '<time><begin value="0"/><end value="1500"/></time></configuration>\n')
    return cfg


def sumo_c(cfg: Path, seed: int, tripinfo: Path, *extra: str) -> dict:
    """A plain `sumo -c` run of the scenario: the figures the product reports, from its tripinfo."""
    run_binary("sumo", ["-c", str(cfg), "--seed", str(seed), "--tripinfo-output", str(tripinfo),
                        "--tripinfo-output.write-unfinished", "--no-step-log", *extra])
    trips = list(ET.parse(tripinfo).getroot().iter("tripinfo"))
    return {"vehicles_loaded": len(trips),
            "vehicles_arrived": sum(float(t.get("arrival", -1)) >= 0 for t in trips),
            "mean_delay_s": round(sum(float(t.get("timeLoss", 0)) for t in trips) / len(trips), 2)}


def test_the_incumbent_is_the_program_the_scenario_runs(scenario):
    net = load_network(scenario.parent / "grid.net.xml")
    own = load_network(net.path, [scenario.parent / "grid_tls.add.xml"])
    for sid, sig in own.signals.items():
        assert [(g.green_s, g.yellow_s, g.all_red_s) for g in sig.groups] == [(CITY_GREENS[0], 3, 2),
                                                                              (CITY_GREENS[1], 3, 2)]
        assert [(g.green_s, g.all_red_s) for g in net.signals[sid].groups] == [(42, 0), (42, 0)]


@pytest.mark.slow
def test_plan_config_measures_the_incumbent_as_sumo_c_does(scenario, tmp_path, capfd):
    settings = tmp_path / "district.toml"
    settings.write_text("[planning]\nseeds = [1, 2]\n")
    out = tmp_path / "out"
    assert main(["plan", "--config", str(scenario), "--settings", str(settings), "--out", str(out),
                 "--budget", "2"]) == 0
    printed = capfd.readouterr()
    assert "is not known" not in printed.out + printed.err   # the bus stop and the bus type are loaded
    assert "incumbent: program 'city' of the scenario's additional files at 4 signal(s)" in printed.out
    assert "duarouter" not in printed.out   # the routes are run as given
    assert not (out / "routed.rou.xml").exists()
    rows = [r for r in json.loads((out / "validation.json").read_text())["network"] if r["variant"] == "incumbent"]
    assert sorted(r["seed"] for r in rows) == [1, 2]
    for r in rows:
        plain = sumo_c(scenario, r["seed"], tmp_path / f"tripinfo-{r['seed']}.xml")
        assert {k: r[k] for k in plain} == plain
        assert plain["vehicles_loaded"] > 0
    # the figures are the scenario's programs', not the net's own (which the same run gives otherwise)
    net_own = sumo_c(scenario, 1, tmp_path / "tripinfo-net.xml", "-a",
                     ",".join(str(scenario.parent / f) for f in ("grid_vtypes.add.xml", "grid_stops.add.xml")))
    assert net_own["mean_delay_s"] != next(r["mean_delay_s"] for r in rows if r["seed"] == 1)
    # the plan's programs, loaded after the scenario's, are the ones its runs measured
    summary = json.loads((out / "summary.json").read_text())
    # and the conflict monitor holds them to the scenario's change intervals (3 + 2 s), not the net's
    assert not [r for r in summary["reasons"] + summary["notes"] if "conflict monitor" in r]
    if summary["chosen"] != "incumbent":
        chosen = next(r for r in json.loads((out / "validation.json").read_text())["network"]
                      if r["variant"] == summary["chosen"] and r["seed"] == 1)
        files = [scenario.parent / f for f in ("grid_vtypes.add.xml", "grid_stops.add.xml", "grid_tls.add.xml")]
        plain = sumo_c(scenario, 1, tmp_path / "tripinfo-plan.xml", "-a",
                       ",".join(str(f) for f in [*files, out / "plan.add.xml"]))
        assert {k: chosen[k] for k in plain} == plain


def _variant(scenario: Path, dst: Path, tls: str) -> Path:
    """The scenario in `dst` with another signal-program file."""
    for f in scenario.parent.iterdir():
        (dst / f.name).write_bytes(f.read_bytes())
    (dst / "grid_tls.add.xml").write_text(tls)
    return dst / scenario.name


def test_a_scenario_switching_programs_by_time_of_day_is_one_line(scenario, tmp_path, capsys):
    text = (scenario.parent / "grid_tls.add.xml").read_text().replace(
        "</additional>", '<WAUT id="day" refTime="0" startProg="city"><wautSwitch time="0" to="city"/></WAUT>'
                         '<wautJunction wautID="day" junctionID="A0"/></additional>')
    cfg = _variant(scenario, tmp_path, text)
    code = main(["plan", "--config", str(cfg), "--out", str(tmp_path / "o")])
    err = capsys.readouterr().err
    assert code == 2 and "grid_tls.add.xml: WAUT 'day' switches signal programs" in err and "Traceback" not in err
    assert len(err.strip().splitlines()) == 1 and not (tmp_path / "o").exists()


def test_a_scenario_program_sumo_rejects_is_one_line(scenario, tmp_path, capsys):
    text = (scenario.parent / "grid_tls.add.xml").read_text().replace('state="', 'state="G', 1)
    cfg = _variant(scenario, tmp_path, text)
    code = main(["plan", "--config", str(cfg), "--out", str(tmp_path / "o")])
    err = capsys.readouterr().err
    assert code == 2 and "SUMO rejects the network and grid_vtypes.add.xml" in err and "Traceback" not in err
    assert len(err.strip().splitlines()) == 1 and not (tmp_path / "o").exists()


def test_keeping_the_current_plan_exports_the_scenario_programs(scenario, tmp_path):
    import datetime as dt

    from flows.commands.plan import _district
    from pipeline.sumo.programs import plan_to_additional
    from planner.judge.keep_or_change import incumbent_plan
    network = load_network(scenario.parent / "grid.net.xml", [scenario.parent / "grid_tls.add.xml"])
    plan = incumbent_plan(network, _district(network, None, tmp_path), dt.date(2000, 1, 1), [("00:00", "24:00")])
    assert plan.notes == ("the programs grid_tls.add.xml load, unchanged",)
    written = ET.parse(plan_to_additional(plan, network, tmp_path / "keep.add.xml", timezone="UTC")).getroot()
    for tl in written.iter("tlLogic"):
        greens = [int(float(ph.get("duration"))) for ph in tl.iter("phase") if "G" in ph.get("state")]
        assert greens == list(CITY_GREENS)
