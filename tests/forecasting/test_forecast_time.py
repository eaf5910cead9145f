"""Naive timestamps are local wall-clock time; clock-change days keep every interval once;
off-grid counts are refused or snapped; bad time input is one line naming file, row or field."""

from __future__ import annotations

import datetime as dt

import numpy as np
import pandas as pd
import pytest

from flows.cli import main
from forecasting.baselines import weekday_mean
from forecasting.cube import PlainLocale, day_intervals, local_day_and_slot
from forecasting.quality import check_and_repair
from forecasting.synthetic_counts import movement_keys, synthetic_counts
from forecasting.tables import counts_from_table
from pipeline.errors import UserError
from pipeline.history import read_counts, write_counts

# (zone, spring-forward day, fall-back day)
DST = [("Australia/Melbourne", dt.date(2024, 10, 6), dt.date(2024, 4, 7)),
       ("America/New_York", dt.date(2024, 3, 10), dt.date(2024, 11, 3))]


def _naive_export(zone: str, first: dt.date, days: int, sensors=("a", "b")) -> pd.DataFrame:
    """What a controller exports: local wall-clock times, the repeated hour twice, the skipped
    hour absent, a commute profile in local time."""
    rows, rng = [], np.random.default_rng(3)
    for s, k in zip(sensors, (1.0, 2.0, 1.5, 0.7)):
        starts = pd.DatetimeIndex(np.concatenate([day_intervals(first + dt.timedelta(days=d), zone, 900)
                                                  for d in range(days)])).tz_convert(zone)
        h = np.asarray(starts.hour + starts.minute / 60)
        vol = rng.poisson(k * (10 + 60 * np.exp(-0.5 * (h - 8) ** 2) + 50 * np.exp(-0.5 * (h - 17) ** 2)))
        rows.append(pd.DataFrame({"sensor": s, "time": starts.tz_localize(None).strftime("%Y-%m-%d %H:%M"),
                                  "volume": vol}))
    return pd.concat(rows, ignore_index=True)


@pytest.mark.parametrize("zone,spring,fall", DST)
def test_naive_wall_clock_across_both_clock_changes(zone, spring, fall):
    for day, n in ((spring, 92), (fall, 100)):
        raw = _naive_export(zone, day - dt.timedelta(days=9), 12)
        counts = counts_from_table(raw, ["sensor"], "time", "volume", "export.csv", timezone=zone)
        local = pd.DatetimeIndex(counts["interval_start"]).tz_convert(zone)
        on_day = counts[(local.date == day) & (counts["intersection_id"] == "a").to_numpy()]
        assert len(on_day) == n and not on_day["interval_start"].duplicated().any()
        # the morning peak stays at 08:00 local: nothing shifted by the zone's offset
        peak = local[(counts["intersection_id"] == "a").to_numpy()]
        vols = counts.loc[(counts["intersection_id"] == "a").to_numpy(), "count"].to_numpy()
        morning = (peak.hour < 12) & (peak.date == day - dt.timedelta(days=1))
        top = peak[morning][np.argmax(vols[morning])]
        assert 7.5 <= top.hour + top.minute / 60 <= 8.5
        loc = PlainLocale(zone)
        history, findings = check_and_repair(counts, loc)
        assert any(f["check"] == "clock_change" and f["day"] == str(day) for f in findings)
        local_h = local_day_and_slot(history["interval_start"], zone, 900)[0]
        assert (local_h == day).sum() == 2 * n
        fc = weekday_mean(history[(local_h < day).to_numpy()], day, loc)
        assert len(fc) == 2 * n and not fc[["intersection_id", "interval_start"]].duplicated().any()
        assert set(pd.DatetimeIndex(fc["interval_start"]).tz_convert(zone).date) == {day}


@pytest.mark.parametrize("zone,spring,fall", DST)
def test_history_partitions_keep_every_interval_of_a_clock_change_day(tmp_path, zone, spring, fall):
    keys = movement_keys(1).head(2)
    for day, n in ((spring, 92), (fall, 100)):
        c = synthetic_counts(keys, day - dt.timedelta(days=1), 3, zone)
        write_counts(c, tmp_path / day.isoformat(), zone)
        back = read_counts(tmp_path / day.isoformat(), start=day, end=day)
        assert len(back) == 2 * n and not back.duplicated(["intersection_id", "approach", "movement",
                                                           "interval_start"]).any()


def test_backtest_prints_the_days_it_scored_and_skips_a_day_without_data(tmp_path, capsys):
    raw = _naive_export("Australia/Melbourne", dt.date(2024, 9, 30), 14)
    raw = raw[~raw["time"].str.startswith("2024-10-11")]          # a lost day, inside the scored span
    raw.to_csv(tmp_path / "c.csv", index=False)
    assert main(["backtest", "--counts", str(tmp_path / "c.csv"), "--key", "sensor", "--time", "time",
                 "--value", "volume", "--timezone", "Australia/Melbourne", "--days", "3"]) == 0
    out = capsys.readouterr().out
    assert "first scored 2024-10-10, last scored 2024-10-13" in out   # the data's last day, not the day after
    assert "not scored, no counts: 2024-10-11" in out


def test_unknown_timezone_is_one_line(tmp_path, capsys):
    _naive_export("UTC", dt.date(2024, 5, 6), 4).to_csv(tmp_path / "c.csv", index=False)
    assert main(["backtest", "--counts", str(tmp_path / "c.csv"), "--key", "sensor", "--time", "time",
                 "--value", "volume", "--timezone", "Melbourne"]) == 2
    err = capsys.readouterr().err.strip()
    assert "--timezone 'Melbourne' is not an IANA time zone name" in err and len(err.splitlines()) == 1


def test_mixed_naive_and_aware_timestamps_name_a_row_of_each(tmp_path, capsys):
    raw = _naive_export("UTC", dt.date(2024, 5, 6), 4)
    raw.loc[7, "time"] = raw.loc[7, "time"] + "+10:00"
    raw.to_csv(tmp_path / "c.csv", index=False)
    assert main(["backtest", "--counts", str(tmp_path / "c.csv"), "--key", "sensor", "--time", "time",
                 "--value", "volume"]) == 2
    err = capsys.readouterr().err.strip()
    assert "c.csv: column 'time': row 0 is" in err and "row 7 is" in err and "+10:00" in err
    assert len(err.splitlines()) == 1


def test_aware_timestamps_are_converted(tmp_path):
    raw = _naive_export("Australia/Melbourne", dt.date(2024, 5, 6), 3)
    aware = pd.to_datetime(raw["time"]).dt.tz_localize("Australia/Melbourne")
    raw["time"] = aware.map(lambda t: t.isoformat())
    counts = counts_from_table(raw, ["sensor"], "time", "volume", "t.csv", timezone="Australia/Melbourne")
    assert (counts["interval_start"] == aware.dt.tz_convert("UTC").sort_values().iloc[0]).any()
    first = pd.Timestamp(counts["interval_start"].min()).tz_convert("Australia/Melbourne")
    assert (first.hour, first.minute) == (0, 0)


def test_five_minute_grid_with_an_hour_gap_goes_on_and_says_so(tmp_path, capsys):
    ts = pd.date_range("2024-05-06", periods=10 * 288, freq="5min")
    h = ts.hour + ts.minute / 60
    raw = pd.DataFrame({"time": ts, "volume": np.random.default_rng(1).poisson(5 + 20 * np.exp(-0.5 * (h - 8) ** 2))})
    raw = raw[~((ts >= "2024-05-14 10:00") & (ts < "2024-05-14 11:00"))]
    raw.to_csv(tmp_path / "g.csv", index=False)
    assert main(["backtest", "--counts", str(tmp_path / "g.csv"), "--time", "time", "--value", "volume",
                 "--days", "1", "--json"]) == 0
    err = capsys.readouterr().err.strip().splitlines()
    assert err == ["%s: series all: no counts from 2024-05-14 10:00 to 11:00 local (12 intervals of 5 min); "
                   "imputed from the same weekday and slot" % (tmp_path / "g.csv")]


def _with_off_grid(loc: PlainLocale) -> tuple[pd.DataFrame, pd.Timestamp, int, int]:
    c = synthetic_counts(movement_keys(1).head(1), dt.date(2024, 5, 6), 3, loc.timezone)
    at = c["interval_start"].iloc[40]
    c.loc[41, "count"] = c.loc[40, "count"] + 30
    c.loc[41, "interval_start"] = at + pd.Timedelta(minutes=7)          # 7 min off the grid
    on, off = int(c.loc[40, "count"]), int(c.loc[41, "count"])
    c = pd.concat([c.iloc[:41], c.iloc[42:], c.iloc[41:42]], ignore_index=True)
    return c, at, on, off


def test_off_grid_count_is_refused_by_default():
    loc = PlainLocale("Australia/Melbourne")
    c, *_ = _with_off_grid(loc)
    with pytest.raises(UserError, match=r"off the 15-minute grid.*off_grid = \"snap\""):
        check_and_repair(c, loc)


def test_off_grid_count_is_snapped_with_a_finding_never_averaged():
    from pipeline.district import DataSettings

    class Snap(PlainLocale):
        data = DataSettings(off_grid="snap")
    loc = Snap("Australia/Melbourne")
    c, at, on, off = _with_off_grid(loc)
    out, findings = check_and_repair(c, loc)
    [f] = [f for f in findings if f["check"] == "off_grid"]
    assert f["rows"] == 1 and "dropped" in f["action"]
    assert out.loc[out["interval_start"] == at, "count"].tolist() == [on]   # never their mean
    # 8 minutes past, nearer the free :15 interval, it moves there instead
    c2 = c.copy()
    c2.loc[c2["interval_start"] == at + pd.Timedelta(minutes=7), "interval_start"] = at + pd.Timedelta(minutes=8)
    out2, findings2 = check_and_repair(c2, loc)
    assert out2.loc[out2["interval_start"] == at + pd.Timedelta(minutes=15), "count"].tolist() == [off]
    assert [f["action"] for f in findings2 if f["check"] == "off_grid"] == ["snapped to the nearest interval"]


def test_off_grid_row_of_a_table_is_named(tmp_path, capsys):
    raw = _naive_export("UTC", dt.date(2024, 5, 6), 4)
    raw.loc[5, "time"] = raw.loc[5, "time"][:-2] + "22"
    raw.to_csv(tmp_path / "c.csv", index=False)
    assert main(["backtest", "--counts", str(tmp_path / "c.csv"), "--key", "sensor", "--time", "time",
                 "--value", "volume", "--days", "1"]) == 2
    err = capsys.readouterr().err.strip()
    assert "c.csv: column 'time': row 5 is 2024-05-06 01:22:00 local" in err and "--off-grid snap" in err


def test_off_grid_partition_row_is_named(tmp_path):
    c = synthetic_counts(movement_keys(1).head(1), dt.date(2024, 5, 6), 1, "UTC")
    c.loc[3, "interval_start"] += pd.Timedelta(minutes=7)
    write_counts(c, tmp_path / "h", "UTC")
    with pytest.raises(UserError, match=r"part-0.parquet: row 3: field 'interval_start' is .*00:52.*off the "
                                        r"15-minute grid"):
        read_counts(tmp_path / "h")
    assert len(read_counts(tmp_path / "h", off_grid="snap")) == 96


@pytest.mark.parametrize("zone,spring,fall", DST)
def test_plan_periods_are_local_clock_time_on_clock_change_days(zone, spring, fall):
    from planner.design.periods import periods_from_forecast
    for day, n in ((spring, 92), (fall, 100)):
        c = synthetic_counts(movement_keys(1).head(3), day - dt.timedelta(days=14), 14, zone)
        loc = PlainLocale(zone)
        fc = weekday_mean(c, day, loc)
        assert fc["interval_start"].nunique() == n
        periods = periods_from_forecast(fc, timezone=zone)
        cuts = [a for a, _ in periods] + [periods[-1][1]]
        assert cuts[0] == "00:00" and cuts[-1] == "24:00" and cuts == sorted(set(cuts))
        # counted by interval, a cut after the change is an hour off the clock (and a fall-back
        # day would end at 25:00); read on the local clock it is where the clocks say
        by_index = [a for a, _ in periods_from_forecast(fc)][1:]
        hour = 1 if n == 92 else -1
        moved = [f"{(int(a[:2]) * 60 + int(a[3:]) + 60 * hour) // 60:02d}:{a[3:]}" for a in by_index if a >= "04:00"]
        assert moved and set(moved) <= set(cuts)
        assert periods_from_forecast(fc)[-1][1] == ("23:00" if n == 92 else "25:00")
