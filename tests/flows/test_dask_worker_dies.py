"""A Dask worker killed in the middle of a region's simulation: the cluster starts another and the
run still returns every region's figures, the killed one's run again from its start."""

from __future__ import annotations

import os
import signal
import threading
import time
from pathlib import Path

import psutil
import pytest

from pipeline.district import SAMPLE_DISTRICT as SAMPLE

pytestmark = pytest.mark.slow


def _busy_worker(started: float, runner: threading.Thread, out: dict, runs: Path,
                 timeout_s: float = 240.0) -> psutil.Process:
    """A child process of this one (a Dask worker) that is simulating: it holds a file of the run's
    region folder open (routeSampler's and SUMO's outputs). CPU time alone told too late on a fast
    machine: a region's hour took 2 s, less than a worker's start."""
    me = psutil.Process()
    while time.monotonic() - started < timeout_s:
        if not runner.is_alive():
            raise AssertionError(f"the run ended before a worker was killed: {out.get('error', out.get('result'))!r}")
        for child in me.children(recursive=True):
            try:
                if "spawn_main" in " ".join(child.cmdline()) and any(
                        f.path.startswith(str(runs / "regional")) for f in child.open_files()):
                    return child
            except psutil.NoSuchProcess:
                continue
        time.sleep(0.05)
    raise AssertionError("no Dask worker started simulating")


def test_a_worker_killed_mid_simulation_is_replaced_and_the_run_completes(prefect_harness, tmp_path):
    from flows.regional import regional_simulation, regions_of
    from flows.runners import make_task_runner

    regions = regions_of(str(SAMPLE), max_signals=5)
    flow = regional_simulation.with_options(task_runner=make_task_runner("dask", workers=2))
    out: dict = {}

    def run() -> None:
        try:
            out["result"] = flow(district_dir=str(SAMPLE), day="2026-10-18", begin="05:00", end="11:00",
                                 max_signals=5, out=str(tmp_path / "runs"))
        except BaseException as exc:   # the assertion below names it
            out["error"] = exc

    t0 = time.monotonic()
    runner = threading.Thread(target=run)
    runner.start()
    victim = _busy_worker(t0, runner, out, tmp_path / "runs")
    victim_pid = victim.pid
    os.kill(victim_pid, signal.SIGKILL)
    runner.join(timeout=600)
    assert not runner.is_alive(), "the run did not finish after its worker died"
    assert "error" not in out, f"the run failed when a worker died: {out.get('error')!r}"
    res = out["result"]
    assert res["regions"] == 2 and res["signals"] == 10
    assert victim_pid not in res["pids"]           # the killed worker returned nothing; another ran its region
    assert {a["intersection_id"] for a in res["approaches"]} == {i for r in regions for i in r.intersection_ids}
    assert res["network"]["vehicles_loaded"] > 0
