"""An incident's HH:MM is a clock time on the day it is simulated on: on 23- and 25-hour days the
simulation time after midnight differs from the clock face, and the record shows the operator's clock."""

from __future__ import annotations

import json

import pytest

from flows.incident import _clock, current_state, decide, prepare
from planner.incident.examples import DEFAULT_EVAL_OBSERVATION
from planner.incident.rules import IncidentRulePolicy

NEW_YORK = "America/New_York"


def _district_in(zone: str, district_copy):
    toml = district_copy / "district.toml"
    toml.write_text(toml.read_text().replace('timezone = "Asia/Shanghai"', f'timezone = "{zone}"'))
    return district_copy


def _nightly_on(runs, day: str) -> None:
    """A nightly run folder for `day` with P50 routes: the incident is simulated on that day."""
    demand = runs / "sample" / day / "run1" / "demand"
    demand.mkdir(parents=True)
    (demand / "routes-p50-s1.rou.xml").write_text("<routes/>\n")


@pytest.mark.parametrize("day, at, snapshot_time, elapsed_s", [
    ("2026-03-08", "08:15", None, 7 * 3600 + 15 * 60),       # spring forward: 02:00 -> 03:00
    ("2026-11-01", "08:15", None, 9 * 3600 + 15 * 60),       # fall back: 01:00-02:00 twice
    ("2026-11-01", "08:15", "01:30", 3600 + 30 * 60),        # the repeated hour: its first time
    ("2026-06-10", "08:15", None, 8 * 3600 + 15 * 60),       # an ordinary day
])
def test_incident_time_is_the_local_clock_of_the_simulated_day(day, at, snapshot_time, elapsed_s,
                                                              district_copy, tmp_path):
    district = _district_in(NEW_YORK, district_copy)
    runs = tmp_path / "runs"
    _nightly_on(runs, day)
    snap = tmp_path / "snap.json"
    snap.write_text(json.dumps({**({"time": snapshot_time} if snapshot_time else {}),
                                "intersections": {"C1": DEFAULT_EVAL_OBSERVATION}}))
    req = prepare(str(district), str(runs), "C1", "Crash blocking the northbound lane", at, str(snap), None, None)
    obs, state, at_s, routes, _ = current_state(req)
    assert at_s == elapsed_s and state["day"] == day and routes.endswith("routes-p50-s1.rou.xml")
    assert _clock(req)(at_s) == (snapshot_time or at)
    # the neighbours are told the hold's start on the same clock, not the elapsed time read as one
    sent = decide(req, obs, IncidentRulePolicy()).action.messages_out
    assert sent and all(m["text"].endswith(f"from {snapshot_time or at}.") for m in sent)
