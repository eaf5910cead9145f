"""The nightly on a real junction that is no plain four-leg cross: TAPAS Cologne's joined cluster with
its U-turn link, as `district init` builds it from detector counts its own routes produce at loops on
every signalised lane. Every signal is planned (none kept for its shape) by the search on its own
phases, the conflict monitor passes the exported programs, the verdict is the one judge's, and the
report says that the policy drove no rollout there and why."""

from __future__ import annotations

import os
import re
from pathlib import Path

import pytest

from flows.cli import main
from pipeline import runfolder as rf
from pipeline.network import load_network
from pipeline.plan import Plan
from pipeline.runstate import read_state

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

    assert main(["nightly", "--district", str(district), "--out", str(tmp_path / "runs"), "--json"]) == 0
    [run] = (tmp_path / "runs").glob("*/*/*")
    assert read_state(run)["state"] == "complete"
    plan = Plan.read(run / rf.PLAN)
    assert [ip.intersection_id for ip in plan.intersections] == [tls]
    phases = {ph.name for ip in plan.intersections for p in ip.periods for ph in p.phases}
    assert phases <= {g.name for g in network.signals[tls].groups}, phases   # the street's own phases
    assert rf.read_json(run / rf.MONITOR)["faults"] == []
    verdict = rf.read_json(run / rf.VERDICT)
    assert verdict["verdict"] in ("recommended", "not recommended") and verdict["monitor"] == []
    rows = rf.read_json(run / rf.VALIDATION)["network"]
    assert {r["variant"] for r in rows} == {"incumbent", "candidate", "webster"}
    inputs = rf.read_json(run / rf.INPUTS)
    assert "drove no rollout" in inputs["policy"]["note"], inputs["policy"]
    assert rf.read_json(run / rf.ROLLOUTS) == []
    screening = rf.read_json(run / rf.SCREENING)
    assert screening["network"], "the search's design-hour trials are the screening"
    html = (run / rf.REPORT).read_text()
    assert "drove no rollout" in html and tls in html
    choice = html[html.index('<section id="choice">'):].split("</section>")[0]
    assert "Every signal searched on its own phases" in choice and "from 00:00" in choice, choice
