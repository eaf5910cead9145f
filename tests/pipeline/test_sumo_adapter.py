"""SUMO reaches the product through `pipeline/sumo` alone: one place loads libsumo and starts it."""

from __future__ import annotations

import re
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]
PACKAGES = ("pipeline", "forecasting", "planner", "reports", "approval", "flows")


def _sources() -> dict[Path, str]:
    return {p: p.read_text() for pkg in PACKAGES for p in (REPO / pkg).rglob("*.py")}


def test_only_the_adapter_imports_libsumo_and_only_the_simulation_starts_it():
    """A module that imports libsumo itself must order its imports after SUMO_HOME is set; one that
    starts it bypasses the fresh-process rule every fixed-time run follows (pipeline/sumo/fresh.py)."""
    imports = {p.relative_to(REPO).as_posix() for p, text in _sources().items()
               if re.search(r"^\s*import libsumo\b", text, re.M)}
    starts = {p.relative_to(REPO).as_posix() for p, text in _sources().items()
              if re.search(r"\blibsumo\.(start|load)\(", text)}
    assert imports == {"pipeline/sumo/live.py"}
    assert starts == {"pipeline/sumo/simulation.py"}
