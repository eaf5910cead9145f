"""The nightly flow for real: Prefect (test harness), LightGBM, routeSampler, libsumo, the report.

A copy of the sample district validates one morning hour at P50 only, so the whole chain runs in
a few minutes; every stage is the production code path.
"""

from __future__ import annotations

import json

import pyarrow.parquet as pq
import pytest

from pipeline import runfolder as rf
from pipeline.plan import Plan
from pipeline.schema import FORECAST

pytestmark = pytest.mark.slow


@pytest.fixture
def short_district(district_copy):
    cfg = district_copy / "district.toml"
    text = cfg.read_text().replace("[planning]\n", '[planning]\nvalidation_span = ["07:00", "08:30"]\n'
                                   'demand_levels = ["p50"]\nperiod_boundaries = ["07:00", "09:00"]\n')
    text = text.replace("refine_budget_runs = 18", "refine_budget_runs = 0")
    cfg.write_text(text)
    return district_copy


def test_nightly_flow_writes_a_complete_run_folder(prefect_harness, short_district, tmp_path):
    from flows.nightly import nightly, preflight
    target = preflight(str(short_district), None)
    assert target.isoformat() == "2026-10-19"
    summary = nightly(district_dir=str(short_district), target_date=target.isoformat(),
                      out=str(tmp_path / "runs"), echo=False)
    run = tmp_path / "runs" / "sample" / "2026-10-19" / summary["run_id"]
    for name in (rf.INPUTS, rf.FINDINGS, rf.FORECAST, rf.PLAN, rf.PLAN_SUMO, rf.INCUMBENT,
                 rf.ROLLOUTS, rf.DECISIONS, rf.VALIDATION, rf.VERDICT, rf.SUMMARY, rf.REPORT):
        assert (run / name).is_file(), name
    forecast = pq.read_table(run / rf.FORECAST)
    assert forecast.schema.names == FORECAST.names
    forecast = forecast.cast(FORECAST)  # parquet keeps timestamps in ms; the contract's values cast back
    assert forecast.num_rows == 10 * 12 * 96
    plan = Plan.read(run / rf.PLAN)
    assert plan.plan_id == summary["plan_id"] and len(plan.intersections) == 10
    assert all(p.periods[0].start == "00:00" and p.periods[-1].end == "24:00" for p in plan.intersections)
    validation = rf.read_json(run / rf.VALIDATION)
    variants = {r["variant"] for r in validation["network"]}
    assert variants == {"incumbent", "candidate", "webster+offsets"}
    screening = rf.read_json(run / "candidates" / "screening.json")
    assert set(screening["per_period"]) == {"00:00-07:00", "07:00-09:00", "09:00-24:00"}
    assert "periods:" in " ".join(plan.notes)
    for row in validation["network"]:
        assert row["vehicles_loaded"] > 0 and row["mean_delay_s"] > 0
    verdict = rf.read_json(run / rf.VERDICT)
    assert verdict["verdict"] in ("recommended", "not recommended")
    assert verdict["verdict"] == "recommended" or verdict["reasons"]
    decisions = [json.loads(line) for line in (run / rf.DECISIONS).read_text().splitlines()]
    assert decisions and all(d["phase"] in ("NTST", "NLSL", "ETWT", "ELWL") for d in decisions)
    assert set(summary["stage_seconds"]) == {"load", "forecast", "demand", "plan", "validate", "report"}
    # The planner's real plan passes the conflict monitor, is sealed into what validation wrote,
    # and the gate approves it (or refuses it only for its verdict, never for its programs).
    from pipeline.runstate import read_state
    from reports import approval
    assert rf.read_json(run / rf.MONITOR)["faults"] == [] and verdict["monitor"] == []
    seal = rf.plan_seal(run, plan.plan_id)
    assert {k: validation[k] for k in seal} == seal == {k: verdict[k] for k in seal}
    assert read_state(run)["state"] == "complete"
    rec = approval.approve(run, "tester", "nightly test", override=verdict["verdict"] != "recommended")
    assert rec["sumo_sha256"] == seal["sumo_sha256"]
