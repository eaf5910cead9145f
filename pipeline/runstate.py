"""Whether a run finished: `state.json` in the run folder says `running`, `interrupted` or `complete`.

The nightly flow writes `running` (with its process id and the stage it is in) before its first
output, and `complete` after its last; a handled signal or error writes `interrupted`. A run
killed outright (SIGKILL, power loss) cannot write anything, so a `running` state whose process
is gone on this host reads as `interrupted`. The report and `approve` read the state; only a
`complete` run can be approved.

Before a rerun writes into the same folder, the outputs an earlier run left behind are moved to
`previous/` so that a half-finished rerun never sits beside an older run's verdict and report.
"""

from __future__ import annotations

import datetime as dt
import os
import shutil
import socket
from pathlib import Path
from typing import Any, Literal

from pipeline import runfolder as rf

STATE = "state.json"
PREVIOUS = "previous"
RunState = Literal["running", "interrupted", "complete"]
# What the flow itself writes from the plan stage on. The cached stages' files (findings,
# forecast, demand) stay: a cached task hands back their paths without writing them again.
LATER_OUTPUTS = (rf.PLAN, rf.PLAN_SUMO, rf.TIMING_SHEETS, rf.INCUMBENT, rf.ROLLOUTS, rf.DECISIONS, "candidates",
                 rf.VALIDATION, rf.VERDICT, rf.SUMMARY, rf.REPORT, "report.json", "monitor.json")


def write_state(run: Path, state: RunState, stage: str | None = None, detail: str | None = None) -> Path:
    """Record the run's state atomically, with the process that owns it."""
    return rf.write_json(Path(run) / STATE, {
        "state": state, "stage": stage, "detail": detail, "pid": os.getpid(), "host": socket.gethostname(),
        "time": dt.datetime.now(dt.UTC).isoformat(timespec="seconds")})


def read_state(run: Path) -> dict[str, Any] | None:
    """The run's state record, `running` turned `interrupted` when its process is gone; None if absent."""
    path = Path(run) / STATE
    if not path.is_file():
        return None
    try:
        rec = rf.read_json(path)
    except (OSError, ValueError):
        return {"state": "interrupted", "stage": None, "detail": f"{STATE} is not readable"}
    if not isinstance(rec, dict):
        return {"state": "interrupted", "stage": None, "detail": f"{STATE} is not a record"}
    if rec.get("state") == "running" and rec.get("host") == socket.gethostname() \
            and not _alive(rec.get("pid")):
        rec = {**rec, "state": "interrupted", "detail": f"process {rec.get('pid')} ended without finishing"}
    return rec


def _alive(pid: Any) -> bool:
    if not isinstance(pid, int) or pid <= 0:
        return False
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:
        return True
    try:   # a zombie (killed, not yet reaped by its parent) is not running
        return Path(f"/proc/{pid}/stat").read_text().split(")")[-1].split()[0] != "Z"
    except OSError:
        return True


def set_aside_previous(run: Path) -> list[str]:
    """Move the plan-stage and later outputs of an earlier run here to `previous/`; return their names."""
    run = Path(run)
    found = [n for n in LATER_OUTPUTS if (run / n).exists()]
    if not found:
        return []
    dest = run / PREVIOUS
    if dest.exists():
        shutil.rmtree(dest)
    dest.mkdir()
    for name in found:
        (run / name).replace(dest / name)
    return found
