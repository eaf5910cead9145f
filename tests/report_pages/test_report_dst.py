"""The report reads a decision's simulation time as the local clock on a clock-change day."""

from __future__ import annotations

from pathlib import Path

import pytest

from reports.reasoning import reasoning_section
from reports.runview import RunView


@pytest.mark.parametrize("day, clock", [("2026-11-01", "07:00:05"),    # fall back: 8 h after midnight
                                        ("2026-03-08", "09:00:05"),    # spring forward: 8 h after midnight
                                        ("2026-06-15", "08:00:05")])
def test_decision_time_is_local_clock(day, clock):
    view = RunView(run_dir=Path("."), inputs={"target_date": day}, timezone="America/New_York",
                   decisions=[{"period": "07:00-09:00", "intersection_id": "B0", "phase": "ETWT",
                               "time_s": 8 * 3600 + 5, "reasoning": "", "observation": {}}])
    assert reasoning_section(view)["examples"][0]["time"] == clock
