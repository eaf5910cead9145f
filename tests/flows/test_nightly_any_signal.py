"""The nightly on a real junction that is no plain four-leg cross: TAPAS Cologne's joined cluster with
its U-turn link, as `district init` builds it from detector counts its own routes produce at loops on
every signalised lane, its street programs switched by time of day (a WAUT). Every signal is planned
(none kept for its shape) by the search on its own phases, each period against the street's pattern
then; the policy drives its rollouts on the signal's own phases and its greens are a start of that
search, the conflict monitor passes the exported programs, and the verdict is the one judge's."""

from __future__ import annotations

import copy
import json
import os
import re
import xml.etree.ElementTree as ET
from pathlib import Path

import pytest

from flows.cli import main
from pipeline import runfolder as rf
from pipeline.district import load_district
from pipeline.network import load_network
from pipeline.plan import Plan
from pipeline.runstate import read_state
from planner.search.incumbent_search import POLICY_GREENS

REPO = Path(__file__).resolve().parents[2]
SHARED = Path(os.environ.get("SIGNALPLAN_SHARED", REPO.parent / "shared"))
COLOGNE1 = SHARED / "data" / "networks" / "cologne1" / "cologne1.sumocfg"
# a short window and one period's design hour: the planning path, not the forecast's accuracy
QUICK = {"history_days": "7", "refine_budget_runs": "6", "demand_levels": '["p50"]', "seeds": "[1, 2]",
         "validation_span": '["06:00", "09:00"]', "period_boundaries": '["12:00"]'}

pytestmark = [pytest.mark.slow,
              pytest.mark.skipif(not COLOGNE1.is_file(), reason="shared networks absent beside the checkout")]


def _quick(cfg: Path) -> None:
    text = cfg.read_text()
    for key, value in QUICK.items():
        text, n = re.subn(rf"^{key} = .*$", f"{key} = {value}", text, count=1, flags=re.M)
        if not n:
            text = text.replace("[planning]\n", f"[planning]\n{key} = {value}\n", 1)
    cfg.write_text(text)


def test_the_nightly_plans_a_junction_with_a_u_turn_on_its_own_phases(tmp_path, capsys, scenario_district):
    scenario = scenario_district.Scenario.from_config(COLOGNE1)
    network = load_network(scenario.net)
    [tls] = network.signals
    assert tls in network.skipped and not network.intersections     # the four-leg reading cannot plan it
    district = tmp_path / "cologne1"
    scenario_district.build(scenario, district, tmp_path / "export", days=9, zone="Europe/Berlin", country="DE")
    printed = "".join(capsys.readouterr())   # notes on stderr, what a nightly still needs on stdout
    assert "not plain four-leg crosses" in printed and "keeps its current program" not in printed, printed
    _quick(district / "district.toml")
    # the street's programs as the city has them now, not the network's, switched by time of day: its
    # first green 17 s longer until noon, the network's own program after it
    incumbent = load_district(district).incumbent_file
    tree = ET.parse(incumbent)
    [own] = [tl for tl in ET.parse(scenario.net).getroot().iter("tlLogic") if tl.get("id") == tls]
    own_cycle = sum(float(ph.get("duration", "0")) for ph in own.iter("phase"))
    morning, afternoon = copy.deepcopy(own), copy.deepcopy(own)
    morning.set("programID", "incumbent@00:00")
    afternoon.set("programID", "incumbent@12:00")
    phases = list(morning.iter("phase"))
    green = next(ph for ph in phases if "G" in ph.get("state", ""))
    green.set("duration", str(float(green.get("duration", "0")) + 17))
    waut = ET.Element("WAUT", id="w", refTime="0", startProg="incumbent@00:00")
    ET.SubElement(waut, "wautSwitch", time=str(12 * 3600), to="incumbent@12:00")
    tree.getroot().extend([morning, afternoon, waut, ET.Element("wautJunction", wautID="w", junctionID=tls)])
    tree.write(incumbent)
    street_cycle = sum(float(ph.get("duration", "0")) for ph in phases)

    assert main(["nightly", "--district", str(district), "--out", str(tmp_path / "runs"), "--json"]) == 0
    [run] = (tmp_path / "runs").glob("*/*/*")
    assert read_state(run)["state"] == "complete"
    street = Plan.read(run / rf.INCUMBENT)    # the search read the incumbent file's pattern of each period
    assert [p.cycle_s for ip in street.intersections for p in ip.periods] == [street_cycle, own_cycle]
    assert len(list((run / "street").glob("pattern-*.net.xml"))) == 2   # each period searched on its own
    plan = Plan.read(run / rf.PLAN)
    assert [ip.intersection_id for ip in plan.intersections] == [tls]
    phases = {ph.name for ip in plan.intersections for p in ip.periods for ph in p.phases}
    assert phases <= {g.name for g in network.signals[tls].groups}, phases   # the street's own phases
    assert rf.read_json(run / rf.MONITOR)["faults"] == []
    verdict = rf.read_json(run / rf.VERDICT)
    assert verdict["verdict"] in ("recommended", "not recommended") and verdict["monitor"] == []
    rows = rf.read_json(run / rf.VALIDATION)["network"]
    assert {r["variant"] for r in rows} == {"incumbent", "candidate", "webster"}
    rollouts = rf.read_json(run / rf.ROLLOUTS)    # max-pressure on the cluster's own phases P0, P1, ...
    groups = {g.name for g in network.signals[tls].groups}
    assert len(rollouts) == 2 and all(set(ro["green_s"][tls]) == groups for ro in rollouts), rollouts
    assert sum(ro["n_decisions"] for ro in rollouts) > 0
    decided = {d["phase"] for d in map(json.loads, (run / rf.DECISIONS).read_text().splitlines())}
    assert decided and decided <= groups, decided
    screening = rf.read_json(run / rf.SCREENING)
    assert any(t["trial"] == POLICY_GREENS for t in screening["network"]), "the policy's greens start the search"
    html = (run / rf.REPORT).read_text()
    assert POLICY_GREENS in html and tls in html
    choice = html[html.index('<section id="choice">'):].split("</section>")[0]
    assert "Every signal searched on its own phases" in choice and "from 00:00" in choice, choice


def test_the_nightly_plans_a_t_junction_beside_a_cross_and_a_six_approach_junction(tmp_path, scenario_district,
                                                                                   random_scenario):
    """A road network nobody designed (netgenerate --rand, netconvert's guessed signals): every signal is
    planned on its own phases, three-leg and six-approach junctions included, and the report names them."""
    cfg = random_scenario.write_scenario(tmp_path / "scenario", seed=7, iterations=12)
    scenario = scenario_district.Scenario.from_config(cfg)
    network = load_network(scenario.net)
    legs = {sid: len(sig.incoming) for sid, sig in network.signals.items()}
    assert sorted(legs.values()) == [3, 4, 6], legs
    district = tmp_path / "random"
    scenario_district.build(scenario, district, tmp_path / "export", days=9)
    _quick(district / "district.toml")
    assert main(["nightly", "--district", str(district), "--out", str(tmp_path / "runs")]) == 0
    [run] = (tmp_path / "runs").glob("*/*/*")
    plan = Plan.read(run / rf.PLAN)
    assert {ip.intersection_id for ip in plan.intersections} == set(legs)      # none kept for its shape
    assert rf.read_json(run / rf.MONITOR)["faults"] == []
    kept = rf.read_json(run / rf.SCREENING)["kept"]
    html = (run / rf.REPORT).read_text()
    for sid, why in kept.items():   # a signal left on its program is named with why
        assert sid in html and why.split(":")[0] in html
    assert rf.read_json(run / rf.VERDICT)["verdict"] in ("recommended", "not recommended")
