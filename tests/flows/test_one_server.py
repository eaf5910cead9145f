"""Pool workers report to the flow's own ephemeral Prefect server instead of starting one each."""

from __future__ import annotations

import json
import os
import subprocess
import sys
import textwrap
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]
pytestmark = pytest.mark.slow

SCRIPT = textwrap.dedent("""
    import json, os
    from flows.runtime import quiet_prefect
    quiet_prefect()
    from prefect import flow, task
    from prefect.settings import get_current_settings
    from prefect.task_runners import ProcessPoolTaskRunner
    from flows.runners import one_api_server

    @task
    def where() -> dict:
        return {"pid": os.getpid(), "api": get_current_settings().api.url}

    @flow(task_runner=ProcessPoolTaskRunner(max_workers=2))
    def probe() -> dict:
        from prefect.server.api.server import SubprocessASGIServer
        with one_api_server():
            seen = [f.result() for f in [where.submit() for _ in range(2)]]
        return {"server": SubprocessASGIServer().api_url, "seen": seen}

    if __name__ == "__main__":
        print(json.dumps(probe()))
""")


def test_pool_workers_use_the_flows_ephemeral_server(tmp_path):
    script = tmp_path / "probe.py"
    script.write_text(SCRIPT)
    env = {k: v for k, v in os.environ.items() if not k.startswith("PREFECT_API")}
    env.update(PREFECT_HOME=str(tmp_path / "prefect"), PYTHONPATH=str(REPO),
               PREFECT_SERVER_EPHEMERAL_STARTUP_TIMEOUT_SECONDS="300")
    proc = subprocess.run([sys.executable, str(script)], env=env, capture_output=True, text=True, timeout=600)
    assert proc.returncode == 0, proc.stderr[-2000:]
    out = json.loads(proc.stdout.strip().splitlines()[-1])
    assert out["server"].startswith("http://127.0.0.1:")
    assert all(s["pid"] != os.getpid() for s in out["seen"])
    assert {s["api"] for s in out["seen"]} == {out["server"]}, "a worker would have started a server of its own"
