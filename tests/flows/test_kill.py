"""Killing a nightly run: SIGKILL of its main process or of its whole process group leaves no
process of the run alive within 10 s and the folder says `interrupted`; a rerun resumes from the
cached stages, and SIGTERM to its group ends its main process within 10 s with the run marked
interrupted in one clean line."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest
from conftest import quick_district

from pipeline import runfolder as rf
from pipeline.runstate import read_state

pytestmark = pytest.mark.slow
BIN = Path(sys.executable).parent


def _start(district: Path, out: Path, env: dict) -> subprocess.Popen:
    return subprocess.Popen([str(BIN / "signalplan"), "nightly", "--district", str(district), "--out", str(out)],
                            stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, env=env)


def _wait_for_stage(out: Path, stage: str, proc: subprocess.Popen, timeout_s: float = 1200) -> Path:
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline:
        assert proc.poll() is None, proc.stderr.read().decode()
        for state in out.glob("sample/*/*/state.json"):
            rec = read_state(state.parent)
            if rec and rec.get("stage") == stage:
                return state.parent
        time.sleep(0.5)
    raise AssertionError(f"stage {stage} not reached in {timeout_s} s")


def _group_gone_within(pgid: int, seconds: float) -> bool:
    deadline = time.monotonic() + seconds
    while time.monotonic() < deadline:
        try:
            os.killpg(pgid, 0)
        except ProcessLookupError:
            return True
        time.sleep(0.2)
    return False


@pytest.mark.parametrize("stage, whole_group", [("demand", False), ("forecast", True)])
def test_kill_leaves_no_process_and_an_interrupted_run(tmp_path: Path, stage: str, whole_group: bool) -> None:
    district = quick_district(tmp_path / "district", ignore=("actual",))
    out = tmp_path / "runs"
    env = {**os.environ, "PREFECT_HOME": str(tmp_path / "prefect"), "PYTHONPATH": str(Path.cwd())}
    proc = _start(district, out, env)
    run = _wait_for_stage(out, stage, proc)
    time.sleep(3)                       # workers and their Prefect servers are up
    if whole_group:
        os.killpg(proc.pid, signal.SIGKILL)
    else:
        os.kill(proc.pid, signal.SIGKILL)
    proc.wait()
    assert _group_gone_within(proc.pid, 10), "processes of the killed run still alive after 10 s"
    state = read_state(run)
    assert state["state"] == "interrupted" and state["stage"] == stage
    from reports.render import render_report
    html = render_report(run).read_text()
    assert f"Run interrupted in stage {stage}" in html
    if whole_group:
        return
    # The rerun lands in the same folder and reuses the finished stages: the forecast is not rewritten.
    forecast_mtime = (run / rf.FORECAST).stat().st_mtime_ns
    proc = _start(district, out, env)
    _wait_for_stage(out, "plan", proc)
    assert (run / rf.FORECAST).stat().st_mtime_ns == forecast_mtime
    # A scheduler's stop: SIGTERM to the whole group, the ephemeral Prefect server included. The main
    # process ends within 10 s (not after the engine's retries to report to that server), and says why.
    time.sleep(5)                       # screening runs are in flight
    t0 = time.monotonic()
    os.killpg(proc.pid, signal.SIGTERM)
    assert proc.wait(timeout=10) == 128 + signal.SIGTERM
    ended_s = time.monotonic() - t0
    assert _group_gone_within(proc.pid, 10), "processes of the terminated run still alive after 10 s"
    state = read_state(run)
    assert state["state"] == "interrupted" and state["stage"] == "plan"
    assert state["detail"].startswith("SIGTERM: stopped by a signal in stage plan"), state["detail"]
    err = proc.stderr.read().decode()
    assert "Traceback" not in err and "SIGTERM: stopped by a signal in stage plan" in err, err[-2000:]
    print(f"main process ended {ended_s:.1f} s after SIGTERM to its group")
