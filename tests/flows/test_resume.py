"""A nightly run killed in its plan stage and started again does not retrain or re-run the search's
finished trials: the forecast and those trials are cache hits.

The flow runs as `signalplan nightly` in a subprocess (ephemeral Prefect, its own PREFECT_HOME).
It is killed once the plan stage has stored results of its own (policy rollouts, then candidate
runs) in the result storage under the runs root; the rerun lands in the same run folder, reports
the load and forecast tasks and some candidate runs Cached, leaves forecast.parquet untouched and
completes the plan. The completed folder is then checked file by
file (the nightly's whole chain: LightGBM, routeSampler, libsumo, the report), the report it wrote
is opened in Chromium and shows the verdict, and its plan is approved: one nightly proves all of
it, at the cost of one. Its demand is sampled in two regions of five signals each and joined
(`demand_region_signals`), as a district of more than 25 signals has it.
"""

from __future__ import annotations

import os
import re
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest
from complete_run import assert_complete_run, verdict_in_chromium
from conftest import quick_district

from approval import gate
from pipeline import runfolder as rf
from pipeline.runstate import read_state

pytestmark = pytest.mark.slow

BIN = Path(sys.executable).parent


def nightly_cmd(district: Path, out: Path) -> list[str]:
    return [str(BIN / "signalplan"), "nightly", "--district", str(district), "--out", str(out),
            "--runner", "processes", "--workers", "2"]


def env_for(home: Path) -> dict[str, str]:
    env = {k: v for k, v in os.environ.items() if not k.startswith("PREFECT_")}
    env.update(PREFECT_HOME=str(home), PREFECT_SERVER_ANALYTICS_ENABLED="false", DO_NOT_TRACK="1",
               PREFECT_SERVER_EPHEMERAL_STARTUP_TIMEOUT_SECONDS="180", PREFECT_LOGGING_LEVEL="INFO")
    return env


def test_killed_run_resumes_without_retraining_and_completes_the_run_folder(tmp_path):
    district = quick_district(tmp_path / "district")
    cfg = district / "district.toml"   # its demand sampled in two regions of five signals and joined
    cfg.write_text(cfg.read_text().replace("[planning]\n", "[planning]\ndemand_region_signals = 5\n", 1))
    out, home = tmp_path / "runs", tmp_path / "prefect-home"
    results = out / ".prefect-results"

    first_log = open(tmp_path / "first.log", "w")
    first = subprocess.Popen(nightly_cmd(district, out), env=env_for(home), stdout=first_log,
                             stderr=subprocess.STDOUT, start_new_session=True)
    try:
        deadline, at_plan = time.monotonic() + 1200, None
        while True:
            forecasts = list(out.glob("sample/*/*/forecast.parquet"))
            stored = len([p for p in results.glob("*") if p.is_file()]) if results.is_dir() else 0
            states = [read_state(p.parent) or {} for p in out.glob("sample/*/*/state.json")]
            if at_plan is None and any(st.get("stage") == "plan" for st in states):
                at_plan = stored
            # past the two periods' rollouts: at least two of the search's candidate runs are stored
            if forecasts and at_plan is not None and stored >= at_plan + 4:
                break
            assert first.poll() is None, (tmp_path / "first.log").read_text()[-3000:]
            assert time.monotonic() < deadline, "the first run did not reach the plan stage's trials in 1200 s"
            time.sleep(0.5)
    finally:
        if first.poll() is None:
            os.killpg(first.pid, signal.SIGKILL)   # as a crash or a lost machine would
        first.wait(30)
        first_log.close()
    assert not list(out.glob("sample/*/*/plan.json")), "the first run got past the plan stage before the kill"
    forecast = forecasts[0]
    mtime = forecast.stat().st_mtime_ns

    second = subprocess.run(nightly_cmd(district, out), env=env_for(home), capture_output=True, text=True,
                            timeout=1500)
    log = second.stdout + second.stderr
    assert second.returncode == 0, log[-4000:]
    assert re.search(r"forecast-\w+'? - Finished in state Cached", log), log[-4000:]
    assert re.search(r"load-and-check-history-\w+'? - Finished in state Cached", log), log[-4000:]
    # the search proposes the trials it ran before the kill again, and takes them from the cache
    assert re.search(r"simulate-candidate-\w+'? - Finished in state Cached", log), log[-4000:]
    assert forecast.stat().st_mtime_ns == mtime, "the forecast was recomputed"
    run = forecast.parent
    assert [p.name for p in out.glob("sample/*/*")] == [run.name]
    summary = rf.read_json(run / rf.SUMMARY)
    assert summary["plan_id"] == rf.read_json(run / rf.PLAN)["plan_id"]
    assert run.parent.name == "2026-10-19"            # the day after the history's last day
    verdict = assert_complete_run(run, {"00:00-12:00", "12:00-24:00"})
    # the report the nightly itself wrote opens with the verdict it printed, not "still running"
    assert f"verdict: {verdict['verdict']}" in second.stdout
    assert verdict_in_chromium(run / rf.REPORT) == {"recommended": "Recommended",
                                                    "not recommended": "Not recommended"}[verdict["verdict"]]
    # the demand of each region sampled on its own network, the trips joined, and the report says so
    for fit in run.glob("demand/fit-*.json"):
        regions = rf.read_json(fit)["regions"]
        assert regions["regions"] == 2 and regions["joined"] > 0, regions
    assert "sampled in 2 regions" in (run / rf.REPORT).read_text()
    # the gate approves the real plan (or refuses it only for its verdict, never for its programs)
    assert read_state(run)["state"] == "complete"
    rec = gate.approve(run, "tester", "nightly test", override=verdict["verdict"] != "recommended")
    assert rec["sumo_sha256"] == rf.plan_seal(run, summary["plan_id"])["sumo_sha256"]
