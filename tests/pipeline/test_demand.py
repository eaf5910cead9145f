"""The seeded demand model: volumes, day types, tidal flow, conservation and injected faults."""

from __future__ import annotations

import datetime as dt
import json
from pathlib import Path

import pandas as pd
import pytest

from pipeline.history import partition_dates, read_counts
from pipeline.network import load_network
from pipeline.synthetic.demand import peak_load_per_signal, write_history

SAMPLE = Path(__file__).resolve().parents[2] / "districts" / "sample"
TZ = "Asia/Shanghai"
# Mon 2026-09-21 .. Sun 10-04: Mid-Autumn (Fri 09-25), a weekend, and National Day 10-01..04
START, DAYS = dt.date(2026, 9, 21), 14


@pytest.fixture(scope="module")
def network():
    return load_network(SAMPLE / "network.net.xml")


@pytest.fixture(scope="module")
def generated(tmp_path_factory, network):
    out = tmp_path_factory.mktemp("district")
    gen = write_history(network, out, START, DAYS, seed=11, timezone=TZ, country="CN", actual_days=1)
    return gen, _local(read_counts(gen.history_dir, network)), _local(read_counts(gen.actual_dir, network))


def _local(df: pd.DataFrame) -> pd.DataFrame:
    local = df["interval_start"].dt.tz_convert(TZ)
    return df.assign(date=local.dt.date, hour=local.dt.hour)


def _entering(df: pd.DataFrame, network) -> pd.Series:
    """Vehicles a local day on approaches with no upstream signal: what enters the district."""
    boundary = {(i, a) for i in network.intersections for a in "NESW" if network.upstream(i, a) is None}
    mask = [(i, a) in boundary for i, a in zip(df["intersection_id"], df["approach"])]
    return df[mask].groupby("date")["count"].sum()


def test_day_types_follow_the_cn_calendar(generated):
    gen, _, _ = generated
    assert gen.day_types[dt.date(2026, 9, 25)] == "holiday"        # Mid-Autumn
    assert all(gen.day_types[dt.date(2026, 10, d)] == "holiday" for d in (1, 2, 3, 4))
    assert gen.day_types[dt.date(2026, 9, 26)] == "weekend"
    assert gen.day_types[dt.date(2026, 9, 22)] == "weekday"


def test_weekday_total_weekend_and_holiday_lower(generated, network):
    gen, hist, actual = generated
    entering = pd.concat([_entering(hist, network), _entering(actual, network)])
    by_type = {t: [v for d, v in entering.items() if gen.day_types[d] == t] for t in ("weekday", "weekend", "holiday")}
    assert all(45_000 <= v <= 65_000 for v in by_type["weekday"]), by_type["weekday"]
    weekday = sum(by_type["weekday"]) / len(by_type["weekday"])
    assert max(by_type["weekend"]) < 0.9 * weekday
    assert max(by_type["holiday"]) < 0.8 * weekday


def test_peak_signal_throughput_in_the_high_teens(generated):
    gen, hist, _ = generated
    weekdays = [d for d, t in gen.day_types.items() if t == "weekday" and d < START + dt.timedelta(days=DAYS)]
    per_signal = hist[hist["date"].isin(weekdays)].groupby(["date", "intersection_id"])["count"].sum()
    assert 15_000 <= per_signal.groupby("date").max().median() <= 25_000


def test_holiday_is_flatter(generated):
    gen, hist, _ = generated
    def peak_share(day: dt.date) -> float:
        hourly = hist[hist["date"] == day].groupby("hour")["count"].sum()
        return hourly.max() / hourly.sum()
    assert peak_share(dt.date(2026, 10, 2)) < peak_share(dt.date(2026, 9, 29))


def test_arterials_are_tidal(generated, network):
    _, hist, _ = generated
    weekday = hist[hist["date"] == dt.date(2026, 9, 22)]
    def flow(approach: str, hours: range) -> int:
        sel = (weekday["approach"] == approach) & weekday["hour"].isin(hours)
        return int(weekday.loc[sel, "count"].sum())
    am, pm = range(7, 9), range(17, 19)
    assert flow("W", am) > 1.2 * flow("E", am)      # eastbound heavier in the AM peak
    assert flow("E", pm) > 1.2 * flow("W", pm)      # westbound in the PM


def test_downstream_approach_receives_the_upstream_movements(generated, network):
    gen, hist, actual = generated
    # days with no fault, summed: per-count noise averages out, structure errors do not
    clean = pd.concat([hist[~hist["date"].isin({f.local_date for f in gen.faults})], actual])
    assert clean["date"].nunique() >= 8
    daily = clean.groupby(["intersection_id", "approach", "movement"])["count"].sum()
    table = network.movement_table
    checked = 0
    for r in table:
        if network.upstream(r["intersection_id"], r["approach"]) is None or r["movement"] != "T":
            continue
        # movements whose exit edge is this approach's incoming road, read from the SUMO edges
        road = r["from_edge"].split(".")[0]
        feeding = [(f["intersection_id"], f["approach"], f["movement"]) for f in table if f["to_edge"] == road]
        assert len(feeding) == 3, (r, feeding)
        arriving = sum(daily[(r["intersection_id"], r["approach"], m)] for m in "LTR")
        sent = sum(daily[k] for k in feeding)
        assert abs(arriving - sent) <= 0.03 * sent, (r["intersection_id"], r["approach"], arriving, sent)
        checked += 1
    assert checked == 26  # 8 arterial links each way + 5 cross-street links each way


def test_rows_are_whole_local_days_in_utc(generated, network):
    gen, hist, actual = generated
    assert partition_dates(gen.history_dir) == [START + dt.timedelta(days=d) for d in range(DAYS)]
    assert partition_dates(gen.actual_dir) == [START + dt.timedelta(days=DAYS)]
    assert str(actual["interval_start"].dt.tz) == "UTC"
    assert (hist["quality"] == "ok").all() and (hist["interval_s"] == 900).all()
    assert len(actual) == len(network.movement_table) * 96


def test_same_seed_same_counts(tmp_path, network, generated):
    gen, hist, _ = generated
    again = write_history(network, tmp_path, START, 2, seed=11, timezone=TZ, country="CN", actual_days=0)
    first_two = hist[hist["date"] < START + dt.timedelta(days=2)]
    faulted = {(f.intersection_id, f.approach, f.movement) for f in gen.faults}
    key = ["intersection_id", "approach", "movement", "interval_start"]
    a = _local(read_counts(again.history_dir, network)).sort_values(key).reset_index(drop=True)
    b = first_two.sort_values(key).reset_index(drop=True)

    def clean(df):
        return df[[k not in faulted for k in zip(df.intersection_id, df.approach, df.movement)]]

    assert clean(a)["count"].tolist() == clean(b)["count"].tolist()


def test_sample_faults_are_in_the_committed_history(network):
    doc = json.loads((SAMPLE / "faults.json").read_text())
    assert {f["kind"] for f in doc["faults"]} == {"dropout", "stuck"}
    hist = read_counts(SAMPLE / "history", network)
    assert partition_dates(SAMPLE / "history")[0] == dt.date(2026, 9, 7)
    assert partition_dates(SAMPLE / "history")[-1] == dt.date(2026, 10, 18)
    assert partition_dates(SAMPLE / "actual") == [dt.date(2026, 10, 19)]
    for f in doc["faults"]:
        start, end = pd.Timestamp(f["start"]), pd.Timestamp(f["end"])
        det = hist[(hist["intersection_id"] == f["intersection_id"]) & (hist["approach"] == f["approach"])
                   & (hist["movement"] == f["movement"])]
        inside = det[(det["interval_start"] >= start) & (det["interval_start"] < end)]
        if f["kind"] == "dropout":
            assert inside.empty
            day = det[det["interval_start"].dt.tz_convert(TZ).dt.date == dt.date.fromisoformat(f["local_date"])]
            assert len(day) == 96 - f["intervals"]
        else:
            assert len(inside) == f["intervals"] and set(inside["count"]) == {f["value"]}
    actual = read_counts(SAMPLE / "actual", network)
    assert len(actual) == len(network.movement_table) * 96  # no faults in the held-out day


def test_a_load_per_signal_scales_every_entry_by_one_factor(tmp_path, network, generated):
    """A grid built to carry a given peak load per signal does, with the same day shapes and ratios."""
    natural = peak_load_per_signal(network, START, DAYS + 1, seed=11, timezone=TZ, country="CN")
    half = write_history(network, tmp_path, START, DAYS, seed=11, timezone=TZ, country="CN", actual_days=1,
                         load_per_signal_vph=natural / 2)
    _, _, actual = generated
    scaled = _local(read_counts(half.actual_dir, network))
    assert scaled["count"].sum() == pytest.approx(actual["count"].sum() / 2, rel=0.03)
    by_hour = scaled.groupby("hour")["count"].sum() / actual.groupby("hour")["count"].sum()
    assert by_hour[7:20].between(0.4, 0.6).all(), by_hour
    # the busiest quarter-hour of the day the engineer asked for, in vehicles an hour per signal
    peak = scaled.groupby("interval_start")["count"].sum().max() * 4 / len(network.intersections)
    assert peak <= natural / 2 * 1.05
