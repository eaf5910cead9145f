"""`signalplan serve` for real: a loopback Prefect server, the served deployments, a run triggered by the CLI.

The test starts `prefect server start` on a free 127.0.0.1 port with its own PREFECT_HOME, serves
a short copy of the sample district, triggers the nightly with `prefect deployment run`, waits
for the run to pause for approval, reads its artifacts back from the server's REST API, and
approves it from the command line, which resumes the run so that the flow records the decision.
"""

from __future__ import annotations

import json
import os
import re
import signal
import socket
import subprocess
import sys
import time
from pathlib import Path

import httpx
import pytest
from complete_run import assert_complete_run
from conftest import quick_district

pytestmark = pytest.mark.slow

BIN = Path(sys.executable).parent
def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def offline_env(home: Path, api_url: str | None = None) -> dict[str, str]:
    env = {k: v for k, v in os.environ.items() if not k.startswith("PREFECT_")}
    env.update(PREFECT_HOME=str(home), PREFECT_SERVER_ANALYTICS_ENABLED="false", DO_NOT_TRACK="1",
               PREFECT_SERVER_EPHEMERAL_STARTUP_TIMEOUT_SECONDS="120")
    if api_url:
        env["PREFECT_API_URL"] = api_url
    return env


def stop(proc: subprocess.Popen, timeout_s: float = 30) -> None:
    """SIGTERM to the process group the test started (server or serve and their children), then kill."""
    if proc.poll() is not None:
        return
    os.killpg(proc.pid, signal.SIGTERM)
    try:
        proc.wait(timeout_s)
    except subprocess.TimeoutExpired:
        os.killpg(proc.pid, signal.SIGKILL)
        proc.wait(10)


@pytest.fixture
def loopback_server(tmp_path):
    """A Prefect server on 127.0.0.1 with a fresh database; yields its API URL and PREFECT_HOME."""
    home = tmp_path / "prefect-home"
    port = free_port()
    api = f"http://127.0.0.1:{port}/api"
    log = open(tmp_path / "server.log", "w")
    proc = subprocess.Popen([str(BIN / "prefect"), "server", "start", "--host", "127.0.0.1", "--port", str(port),
                             "--analytics-off"], env=offline_env(home), stdout=log, stderr=subprocess.STDOUT,
                            start_new_session=True)
    try:
        deadline = time.monotonic() + 180
        while True:
            try:
                if httpx.get(f"{api}/health", timeout=5).status_code == 200:
                    break
            except httpx.HTTPError:
                pass
            assert proc.poll() is None, (tmp_path / "server.log").read_text()[-3000:]
            assert time.monotonic() < deadline, "Prefect server did not start in 180 s"
            time.sleep(1)
        yield api, home
    finally:
        stop(proc)
        log.close()


def wait_for(predicate, timeout_s: float, what: str, every_s: float = 2.0):
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline:
        value = predicate()
        if value:
            return value
        time.sleep(every_s)
    raise AssertionError(f"timed out after {timeout_s:.0f} s waiting for {what}")


def test_served_nightly_runs_when_triggered_from_the_cli(loopback_server, tmp_path):
    api, home = loopback_server
    district = quick_district(tmp_path / "district", boundaries=("00:00",))   # one period: serving is checked
    env = offline_env(home, api)
    serve_log = open(tmp_path / "serve.log", "w")
    served = subprocess.Popen([str(BIN / "signalplan"), "serve", "--district", str(district),
                               "--out", str(tmp_path / "runs"), "--workers", "2"],
                              env=env, stdout=serve_log, stderr=subprocess.STDOUT, start_new_session=True)
    try:
        def deployment():
            assert served.poll() is None, (tmp_path / "serve.log").read_text()[-3000:]
            r = httpx.get(f"{api}/deployments/name/nightly-plan/sample", timeout=10)
            return r.json() if r.status_code == 200 else None
        dep = wait_for(deployment, 120, "the served nightly deployment")
        schedules = dep["schedules"]
        assert len(schedules) == 1
        assert schedules[0]["schedule"]["cron"] == "30 1 * * *"
        assert schedules[0]["schedule"]["timezone"] == "Asia/Shanghai"
        try:
            import flows.incident  # noqa: F401
            # serve registers its deployments one after another: the incident one may lag the nightly one
            wait_for(lambda: httpx.get(f"{api}/deployments/name/incident/sample", timeout=10).status_code == 200,
                     60, "the served incident deployment")
        except ImportError:
            assert "incident flow not served" in (tmp_path / "serve.log").read_text()

        out = subprocess.run([str(BIN / "prefect"), "deployment", "run", "nightly-plan/sample",
                              "-p", 'target_date="2026-10-19"'], env=env, capture_output=True, text=True,
                             timeout=120)
        assert out.returncode == 0, out.stdout + out.stderr
        flow_run_id = re.search(r"UUID:\s*([0-9a-f-]{36})", out.stdout).group(1)

        def settled(types):
            def check():
                state = httpx.get(f"{api}/flow_runs/{flow_run_id}", timeout=10).json()["state"]
                return state if state["type"] in (*types, "FAILED", "CRASHED", "CANCELLED") else None
            return check
        # a deployment's nightly pauses for the engineer's decision once its report is out
        state = wait_for(settled(("PAUSED", "COMPLETED")), 1500, "the triggered nightly run", every_s=5)
        assert state["type"] == "PAUSED", (tmp_path / "serve.log").read_text()[-4000:]

        arts = httpx.post(f"{api}/artifacts/filter", timeout=10,
                          json={"artifacts": {"flow_run_id": {"any_": [flow_run_id]}}}).json()
        by_key = {a["key"]: a for a in arts}
        assert set(by_key) == {"sample-report", "sample-metrics", "sample-verdict"}
        # Prefect stores a link artifact as markdown: [text](file:///.../report.html)
        assert "report.html" in by_key["sample-report"]["data"]
        assert by_key["sample-metrics"]["type"] == "table"
        table = str(by_key["sample-metrics"]["data"])
        assert "mean delay" in table and "incumbent" in table and "candidate" in table
        assert "ecommended" in by_key["sample-verdict"]["data"]
        runs = list((tmp_path / "runs" / "sample" / "2026-10-19").iterdir())
        assert len(runs) == 1 and (runs[0] / "report.html").is_file()
        assert_complete_run(runs[0], {"00:00-24:00"})     # the served run writes what a CLI run writes

        # the command line resumes the paused run with the decision, and the flow records it
        out = subprocess.run([str(BIN / "signalplan"), "approve", str(runs[0]), "--reviewer", "R. Engineer"],
                             env=env, capture_output=True, text=True, timeout=120)
        assert out.returncode == 0 and f"resumed flow run {flow_run_id}" in out.stdout, out.stdout + out.stderr
        state = wait_for(settled(("COMPLETED",)), 300, "the resumed nightly run", every_s=3)
        assert state["type"] == "COMPLETED", (tmp_path / "serve.log").read_text()[-4000:]
        log = [json.loads(line) for line in (tmp_path / "runs" / "sample" / "approvals.jsonl").read_text().splitlines()]
        assert [(r["decision"], r["reviewer"], r.get("via")) for r in log] == [("approved", "R. Engineer", "prefect")]
        assert (tmp_path / "runs" / "sample" / "active").is_dir()
    finally:
        stop(served)
        serve_log.close()
