"""Closed-loop rollouts of the bundled district with the rule policies, on real SUMO."""

from __future__ import annotations

import re
from pathlib import Path

import pytest
from conftest import SAMPLE, random_routes

from pipeline.network import PHASES
from planner.control.rollout import GREEN_S, decisions_sha256, run_rollout
from planner.policies.fixed_time import FixedTimePolicy
from planner.policies.max_pressure import MaxPressurePolicy

NET = SAMPLE / "network.net.xml"


@pytest.fixture(scope="module")
def network(sample_network):
    return sample_network


@pytest.fixture(scope="module")
def routes(tmp_path_factory) -> Path:
    return random_routes(tmp_path_factory.mktemp("demand"), end_s=900, period_s=1.0, seed=7)


def test_max_pressure_rollout_logs_every_decision(network, routes):
    r = run_rollout(network, routes, 0, 600, MaxPressurePolicy(), seed=1, period="test")
    assert r.fallbacks == 0
    assert r.metrics.network.vehicles_loaded > 100
    assert r.att_s == r.metrics.network.mean_travel_time_s > 0
    first = [d for d in r.decisions if d["time_s"] == 0]
    assert sorted(d["intersection_id"] for d in first) == sorted(network.intersections)
    d = r.decisions[-1]
    assert {"period", "time_s", "intersection_id", "phase", "fallback", "reasoning", "prompt_sha256",
            "observation"} <= set(d)
    assert d["period"] == "test" and d["phase"] in PHASES
    assert d["policy"] == r.policy_identity == {"policy": "max-pressure", "backend": "max-pressure",
                                                "model": None}


def test_timing_greens_and_transitions_fill_the_horizon(network, routes):
    """Each green is 15 s; each phase change costs 3 s yellow + 2 s all-red; nothing else."""
    r = run_rollout(network, routes, 0, 600, FixedTimePolicy(), seed=1)
    for iid, greens in r.green_s.items():
        mine = [d for d in r.decisions if d["intersection_id"] == iid]
        changes = sum(1 for a, b in zip(mine, mine[1:]) if a["phase"] != b["phase"])
        times = [d["time_s"] for d in mine]
        assert times[1] - times[0] == GREEN_S  # the first green needs no clearance
        assert all(b - a == GREEN_S + 5 for a, b in zip(times[1:], times[2:]))  # fixed time always changes
        assert sum(greens.values()) + 5 * changes == pytest.approx(600, abs=GREEN_S + 5)
        assert min(greens.values()) > 0


def test_same_seed_same_decisions(network, routes):
    a = run_rollout(network, routes, 0, 300, MaxPressurePolicy(), seed=3)
    b = run_rollout(network, routes, 0, 300, MaxPressurePolicy(), seed=3)
    assert decisions_sha256(a) == decisions_sha256(b)
    assert a.att_s == b.att_s


def test_evaluate_command_compares_policies(routes, capsys):
    import json

    from flows.cli import main
    assert main(["evaluate", "--net", str(NET), "--routes", str(routes), "--policy", "fixed-time,max-pressure",
                 "--end", "300", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert [r["policy"] for r in out["results"]] == ["fixed-time", "max-pressure"]
    assert all(r["att_s"] > 0 and r["fallbacks"] == 0 for r in out["results"])


def test_evaluate_command_measures_emergency_vehicles(routes, capsys, tmp_path):
    """One vehicle a minute is an emergency vehicle: each policy's AETT and AEWT are theirs alone,
    and a signal is told of one on its approaches, which the incident rules serve and max-pressure
    does not read."""
    import json

    from flows.cli import main
    log = tmp_path / "decisions.jsonl"
    assert main(["evaluate", "--net", str(NET), "--routes", str(routes), "--policy", "fixed-time,max-pressure,rules",
                 "--end", "300", "--emergency-every", "60", "--decisions", str(log), "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert len(out["emergency_vehicles"]) == 5
    fixed, mp, rules = out["results"]
    for r in out["results"]:
        ev = r["emergency"]
        assert ev["vehicles"] == 5 and 0 <= ev["mean_waiting_s"] < ev["mean_travel_time_s"]
        assert ev["mean_travel_time_s"] != r["att_s"]                 # five vehicles, not the whole demand
    assert rules["emergency"]["mean_waiting_s"] < mp["emergency"]["mean_waiting_s"] < \
        fixed["emergency"]["mean_waiting_s"]
    told = [d for d in map(json.loads, log.read_text().splitlines())
            if d["observation"]["incident"].startswith("An emergency vehicle is approaching on the ")]
    assert told and {d["policy"]["policy"] for d in told} == {"fixed-time", "max-pressure", "rules"}
    served = [d for d in told if d["policy"]["policy"] == "rules"]
    assert served and all("emergency vehicle on the" in d["reasoning"] for d in served)
    assert main(["evaluate", "--net", str(NET), "--routes", str(routes), "--begin", "5000", "--end", "5300",
                 "--emergency-every", "60"]) == 2
    assert "no vehicle, trip or flow with a number of vehicles departing from 5000 to 5300 s" in \
        capsys.readouterr().err
    # a detector reaching 50 m up the approach: every notice the rules read is that near
    assert main(["evaluate", "--net", str(NET), "--routes", str(routes), "--policy", "rules", "--end", "300",
                 "--emergency-every", "60", "--notice-within", "50", "--decisions", str(log), "--json"]) == 0
    assert json.loads(capsys.readouterr().out)["notice_within_m"] == 50
    near = [d for d in map(json.loads, log.read_text().splitlines()) if d["observation"]["incident"]]
    assert near and len(near) < len(served)
    assert all(int(re.search(r"(\d+) m from", d["observation"]["incident"]).group(1)) <= 50 for d in near)
    assert main(["evaluate", "--net", str(NET), "--routes", str(routes), "--notice-within", "50"]) == 2
    assert "--notice-within 50: needs --emergency-every" in capsys.readouterr().err


@pytest.mark.slow
def test_evaluate_command_drives_with_the_lookahead_teacher(routes, capsys):
    import json

    from flows.cli import main
    assert main(["evaluate", "--net", str(NET), "--routes", str(routes), "--policy", "max-pressure,lookahead",
                 "--end", "300", "--json"]) == 0
    mp, teacher = json.loads(capsys.readouterr().out)["results"]
    assert teacher["policy"] == "lookahead" and teacher["identity"]["backend"] == "sumo-lookahead"
    assert teacher["decisions"] > 0 and teacher["att_s"] > 0
    # the teacher is only worth learning from where it controls better than the policy it is to beat
    assert teacher["delay_s"] < mp["delay_s"], (mp["delay_s"], teacher["delay_s"])


def test_evaluate_command_clear_errors(routes, capsys, tmp_path):
    from flows.cli import main
    assert main(["evaluate", "--net", str(NET), "--routes", str(routes), "--policy", "llm",
                 "--backend", "transformers", "--model", str(tmp_path / "missing")]) == 2
    assert "model not found" in capsys.readouterr().err
    assert main(["evaluate", "--net", str(NET), "--routes", str(routes), "--policy", "llm", "--backend", "openai",
                 "--server", "http://127.0.0.1:9/v1", "--timeout", "2"]) == 2
    assert "no OpenAI-compatible LLM server answers" in capsys.readouterr().err
    assert main(["evaluate", "--net", str(tmp_path / "none.net.xml"), "--routes", str(routes)]) == 2
