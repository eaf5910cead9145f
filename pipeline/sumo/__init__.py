"""SUMO adapter: the only place that starts SUMO binaries, tools or libsumo.

`import sumo` must come before `libsumo`: it points SUMO_HOME at the wheel that carries
`tools/` and `bin/`, which routeSampler and the other tool scripts need.
"""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import sumo as _sumo_pkg

SUMO_HOME = Path(_sumo_pkg.SUMO_HOME)
os.environ["SUMO_HOME"] = str(SUMO_HOME)
TOOLS = SUMO_HOME / "tools"
if str(TOOLS) not in sys.path:
    sys.path.append(str(TOOLS))


def binary(name: str) -> str:
    """Path of a SUMO binary (`sumo`, `netconvert`, ...) inside the installed wheel."""
    return str(SUMO_HOME / "bin" / name)


def run_tool(script: str, args: list[str], cwd: Path | None = None) -> subprocess.CompletedProcess:
    """Run one of SUMO's tool scripts (e.g. `routeSampler.py`) and raise with its stderr on failure."""
    cmd = [sys.executable, str(TOOLS / script), *args]
    env = {**os.environ, "SUMO_HOME": str(SUMO_HOME)}
    proc = subprocess.run(cmd, cwd=cwd, env=env, capture_output=True, text=True)
    if proc.returncode != 0:
        raise RuntimeError(f"{script} failed ({proc.returncode}): {proc.stderr.strip()[-2000:]}")
    return proc


def run_binary(name: str, args: list[str], cwd: Path | None = None) -> subprocess.CompletedProcess:
    """Run a SUMO binary and raise with its stderr on failure."""
    proc = subprocess.run([binary(name), *args], cwd=cwd, capture_output=True, text=True)
    if proc.returncode != 0:
        raise RuntimeError(f"{name} failed ({proc.returncode}): {proc.stderr.strip()[-2000:]}")
    return proc
