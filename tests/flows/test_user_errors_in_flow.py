"""A user's mistake found inside the running flow: one line, no traceback in the terminal or the
run's log, never retried by Prefect, and the run folder says the run was interrupted."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pyarrow.compute as pc
import pyarrow.parquet as pq
import pytest

from pipeline import runfolder as rf
from pipeline.errors import UserError
from pipeline.runstate import read_state

pytestmark = pytest.mark.slow
BIN = Path(sys.executable).parent


def _kill_one_detector(district: Path) -> None:
    """B1's north approach frozen at 9 vehicles per interval every day: a stuck detector, and a
    district that accepts only 1% of its volume on unusable detectors, so the load must stop."""
    cfg = district / "district.toml"
    cfg.write_text(cfg.read_text() + "\n[data]\nmax_unusable_volume_share = 0.01\n")
    for part in sorted((district / "history").glob("date=*/part-0.parquet")):
        t = pq.ParquetFile(part).read()
        dead = pc.and_(pc.equal(t["intersection_id"], "B1"), pc.equal(t["approach"], "N"))
        counts = pc.if_else(dead, 9, t["count"]).cast(t.schema.field("count").type)
        pq.write_table(t.set_column(t.schema.get_field_index("count"), "count", counts), part)


def test_load_stage_error_is_one_line(district_copy: Path, tmp_path: Path) -> None:
    _kill_one_detector(district_copy)
    env = {**os.environ, "PREFECT_HOME": str(tmp_path / "prefect"), "PYTHONPATH": str(Path.cwd())}
    proc = subprocess.run([str(BIN / "signalplan"), "nightly", "--district", str(district_copy),
                           "--out", str(tmp_path / "runs")], capture_output=True, text=True, env=env, timeout=300)
    assert proc.returncode == 2, proc.stderr
    assert proc.stderr.count("\n") == 1 and "Traceback" not in proc.stderr, proc.stderr
    assert "unusable series carry" in proc.stderr and "B1 N" in proc.stderr
    [run] = (tmp_path / "runs" / "sample").glob("*/*")
    log = (run / rf.LOG).read_text()
    assert "Traceback" not in log and "unusable series carry" in log
    state = read_state(run)
    assert state["state"] == "interrupted" and state["stage"] == "load" and "UserError" in state["detail"]


def test_user_errors_are_not_retried(prefect_harness) -> None:
    from prefect import flow, task

    from flows.runtime import retry_unless_user_error
    attempts = {"user": 0, "crash": 0}

    @task(retries=2, retry_delay_seconds=0, retry_condition_fn=retry_unless_user_error)
    def fails(kind: str) -> None:
        attempts[kind] += 1
        raise UserError("bad input") if kind == "user" else RuntimeError("SUMO crashed")

    @flow
    def run(kind: str) -> None:
        fails(kind)

    with pytest.raises(UserError):
        run("user")
    with pytest.raises(RuntimeError):
        run("crash")
    assert attempts == {"user": 1, "crash": 3}
