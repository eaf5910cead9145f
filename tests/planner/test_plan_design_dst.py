"""Design hours, design flows, demand and spans of clock-change days cover the right forecast rows."""

from __future__ import annotations

import datetime as dt
import json
import xml.etree.ElementTree as ET
from dataclasses import replace

import numpy as np
import pandas as pd
import pytest
from conftest import SAMPLE

from forecasting.cube import day_intervals
from pipeline.daytime import LocalDay
from pipeline.district import load_district
from pipeline.network import load_network
from pipeline.sumo.demand import write_turn_counts
from planner.design.distill import design_hour, distill_plan
from planner.design.synthesis import design_flows

H = 3600
NEW_YORK, MELBOURNE = "America/New_York", "Australia/Melbourne"
DAYS = [(NEW_YORK, dt.date(2026, 3, 8)), (NEW_YORK, dt.date(2026, 11, 1)),
        (MELBOURNE, dt.date(2026, 10, 4)), (MELBOURNE, dt.date(2026, 4, 5))]


@pytest.fixture(scope="module")
def network():
    return load_network(SAMPLE / "network.net.xml")


def _forecast(network, zone: str, day: dt.date, peak_local_h: float) -> pd.DataFrame:
    """A forecast of every movement and interval of the local day, peaking in the local hour
    starting at `peak_local_h` (the busiest hour is unambiguous)."""
    starts = day_intervals(day, zone, 900)
    local = starts.tz_convert(zone)
    h = np.asarray(local.hour + local.minute / 60)
    vol = np.where((h >= peak_local_h) & (h < peak_local_h + 1), 40.0, 5.0)
    rows = [pd.DataFrame({"intersection_id": r["intersection_id"], "approach": r["approach"],
                          "movement": r["movement"], "interval_start": starts, "interval_s": 900,
                          "p10": vol, "p50": vol, "p90": vol})
            for r in network.movement_table]
    return pd.concat(rows, ignore_index=True)


@pytest.mark.parametrize("zone, day", DAYS)
def test_design_hour_is_the_local_peak_hour(network, zone, day):
    fc = _forecast(network, zone, day, 7.5)
    local = LocalDay(day, zone)
    b, e = design_hour(fc, "07:00", "09:00", local)
    assert (b, e) == (local.seconds("07:30"), local.seconds("08:30"))
    rows = fc[((fc["interval_start"] - local.midnight).dt.total_seconds() >= b)
              & ((fc["interval_start"] - local.midnight).dt.total_seconds() < e)]
    hours = pd.DatetimeIndex(rows["interval_start"]).tz_convert(zone)
    assert sorted({f"{t.hour:02d}:{t.minute:02d}" for t in hours}) == ["07:30", "07:45", "08:00", "08:15"]


def test_design_flows_of_a_period_after_the_skipped_hour(network):
    """On New York's spring-forward day, 07:00-09:00 local is 6 h-8 h elapsed: the peak at local
    07:30 is inside it (a 24-hour reading, 7 h-9 h, would take 08:00-10:00 local and miss half)."""
    day = LocalDay(dt.date(2026, 3, 8), NEW_YORK)
    fc = _forecast(network, NEW_YORK, day.date, 7.5)
    iid = sorted(network.intersections)[0]
    flows = design_flows(fc, iid, *day.span_s("07:00", "09:00"), day.midnight)
    assert set(flows.vph.values()) == {160.0}   # 4 x 40 vehicles in the busiest hour, per movement
    late = design_flows(fc, iid, 7 * H, 9 * H, day.midnight)
    assert max(late.vph.values()) < 160.0


def test_distilled_plan_sizes_each_period_on_its_local_hours(network):
    district = replace(load_district(SAMPLE), timezone=NEW_YORK)
    day = dt.date(2026, 3, 8)
    fc = _forecast(network, NEW_YORK, day, 7.5)
    periods = [("00:00", "07:00"), ("07:00", "09:00"), ("09:00", "24:00")]
    plan = distill_plan(network, district, fc, day, periods, {}, inputs={}, policy={})
    cycles = [p.cycle_s for p in plan.intersections[0].periods]
    assert cycles[1] > cycles[0] and cycles[1] > cycles[2]   # the peak is in 07:00-09:00, and only there
    assert [(p.start, p.end) for p in plan.intersections[0].periods] == periods


@pytest.mark.parametrize("zone, day", DAYS)
def test_turn_counts_keep_every_interval_of_the_local_day(network, tmp_path, zone, day):
    fc = _forecast(network, zone, day, 7.5)
    turns = write_turn_counts(fc, network, day, zone, tmp_path / "turns.xml", value="p50")
    begins = [int(iv.get("begin")) for iv in ET.parse(turns).iter("interval")]
    length = LocalDay(day, zone).length_s
    assert begins == list(range(0, length, 900))   # 92 or 100 intervals, the last hour of a 25 h day too


def test_validation_span_of_a_fall_back_day_ends_at_25_hours():
    district = replace(load_district(SAMPLE), timezone=NEW_YORK)
    assert district.planning.validation_span == ("00:00", "24:00")
    assert district.local_day(dt.date(2026, 11, 1)).span_s(*district.planning.validation_span) == (0, 90_000)
    assert district.local_day(dt.date(2026, 3, 8)).span_s(*district.planning.validation_span) == (0, 82_800)


@pytest.mark.slow
def test_plan_command_on_a_spring_forward_day_switches_at_local_seven(network, tmp_path, capsys):
    """`signalplan plan --counts` on New York's 23-hour day: the demand's 07:00 cut is a local
    07:00 period boundary, and the SUMO file switches there, 6 h after midnight."""
    from flows.cli import main
    day = dt.date(2026, 3, 8)
    starts = day_intervals(day, NEW_YORK, 900)
    local = starts.tz_convert(NEW_YORK)
    keep = (local.hour >= 6) & (local.hour < 8)
    rows = [pd.DataFrame({"intersection_id": r["intersection_id"], "approach": r["approach"],
                          "movement": r["movement"], "interval_start": starts[keep], "interval_s": 900,
                          "count": np.where(local[keep].hour < 7, 2, 9)})
            for r in network.movement_table]
    counts = tmp_path / "counts.parquet"
    pd.concat(rows, ignore_index=True).to_parquet(counts)
    settings = tmp_path / "district.toml"
    settings.write_text(f'[district]\ntimezone = "{NEW_YORK}"\n[planning]\nseeds = [1]\n')
    out = tmp_path / "out"
    assert main(["plan", "--net", str(network.path), "--counts", str(counts), "--settings", str(settings),
                 "--budget", "0", "--out", str(out), "--json"]) == 0
    from pipeline.plan import Plan
    plan = Plan.read(out / "plan.json")
    assert plan.target_date == "2026-03-08"
    # counts go through the one search on the signals' own phases, as routes do
    trials = json.loads((out / "screening.json").read_text())["trials"]
    assert {t["trial"] for t in trials} >= {"incumbent", "webster"}
    assert [(p.start, p.end) for p in plan.intersections[0].periods] == [("00:00", "07:00"), ("07:00", "24:00")]
    root = ET.parse(out / "plan.add.xml").getroot()
    switches = {s.get("to"): int(s.get("time")) for s in root.iter("wautSwitch")}
    assert switches and {t for p, t in switches.items() if p.endswith("@07:00")} == {6 * H}
    assert {t for p, t in switches.items() if p.endswith("@00:00")} == {0}


def test_span_periods_cut_at_local_clock_times_of_a_fall_back_day(network):
    """Demand steps at 1 h, 2 h and 3 h after midnight on New York's 25-hour day: local 01:00
    (EDT), 01:00 again (EST, a cut no clock time names: dropped) and 02:00."""
    from flows.commands.plan import span_periods
    day = dt.date(2026, 11, 1)
    starts = day_intervals(day, NEW_YORK, 900)[:16]
    level = np.repeat([5.0, 20.0, 60.0, 10.0], 4)
    rows = [pd.DataFrame({"intersection_id": r["intersection_id"], "approach": r["approach"],
                          "movement": r["movement"], "interval_start": starts, "interval_s": 900,
                          "p50": level, "count": level})
            for r in network.movement_table[:4]]
    demand = pd.concat(rows, ignore_index=True)
    assert span_periods(demand, day, NEW_YORK, 0, 4 * H) == [("00:00", "01:00"), ("01:00", "02:00"),
                                                              ("02:00", "24:00")]
