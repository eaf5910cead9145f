"""Count exports as signal systems write them: every day 96 intervals, clock-change days too
(the skipped spring hour padded, the repeated autumn hour once), and wide tables with one row
per detector and day; bad input is one line naming the file, row or column."""

from __future__ import annotations

import datetime as dt

import numpy as np
import pandas as pd
import pytest

from flows.cli import main
from forecasting.cube import PlainLocale
from forecasting.quality import check_and_repair
from forecasting.tables import counts_from_table, read_table
from forecasting.wide import counts_from_wide, read_wide
from pipeline.errors import UserError
from pipeline.history import read_counts, write_counts

# (zone, spring-forward day, its skipped hour, fall-back day, its repeated hour)
DST = [("Australia/Melbourne", dt.date(2024, 10, 6), 2, dt.date(2024, 4, 7), 2),
       ("America/New_York", dt.date(2024, 3, 10), 2, dt.date(2024, 11, 3), 1)]


def _scats(first: dt.date, days: int, sensors=("a", "b"), skipped: tuple[dt.date, int] | None = None,
           padding: int = 0) -> pd.DataFrame:
    """A long export with 96 wall-clock intervals every day; the skipped hour holds `padding`."""
    rows, rng = [], np.random.default_rng(5)
    for s in sensors:
        for d in range(days):
            day = first + dt.timedelta(days=d)
            t = pd.date_range(pd.Timestamp(day), periods=96, freq="15min")
            h = np.asarray(t.hour + t.minute / 60)
            vol = rng.poisson(10 + 60 * np.exp(-0.5 * (h - 8) ** 2) + 50 * np.exp(-0.5 * (h - 17) ** 2))
            if skipped is not None and day == skipped[0]:
                vol = np.where(t.hour == skipped[1], padding, vol)
            rows.append(pd.DataFrame({"sensor": s, "time": t.strftime("%Y-%m-%d %H:%M"), "volume": vol}))
    return pd.concat(rows, ignore_index=True)


def _local_day(counts: pd.DataFrame, zone: str) -> np.ndarray:
    return pd.DatetimeIndex(counts["interval_start"]).tz_convert(zone).date


@pytest.mark.parametrize("zone,spring,hour,fall,repeated", DST)
def test_spring_forward_padding_of_zeros_is_dropped_and_named(zone, spring, hour, fall, repeated):
    raw = _scats(spring - dt.timedelta(days=3), 6, skipped=(spring, hour))
    counts = counts_from_table(raw, ["sensor"], "time", "volume", "export.csv", timezone=zone)
    [note] = [n for n in counts.attrs["notes"] if "do not exist" in n]
    assert note.startswith(f"export.csv: column 'time': 8 row(s) at 0{hour}:00-0{hour}:45 on {spring}")
    assert "hold 0 vehicles" in note and "dropped" in note and "row 296" in note   # 3 days of 96, then 02:00
    per_day = pd.Series(_local_day(counts, zone)).value_counts()
    assert per_day[spring] == 2 * 92 and per_day[spring - dt.timedelta(days=1)] == 2 * 96
    assert counts["count"].sum() == raw["volume"].sum()          # only zeros were dropped


@pytest.mark.parametrize("zone,spring,hour,fall,repeated", DST)
def test_spring_forward_counts_follow_nonexistent_times(zone, spring, hour, fall, repeated):
    raw = _scats(spring - dt.timedelta(days=3), 6, skipped=(spring, hour), padding=7)
    dropped = counts_from_table(raw, ["sensor"], "time", "volume", "e.csv", timezone=zone)
    [note] = [n for n in dropped.attrs["notes"] if "do not exist" in n]
    assert "hold 56 vehicles" in note and 'nonexistent_times = "drop"' in note
    assert dropped["count"].sum() == raw["volume"].sum() - 56
    shifted = counts_from_table(raw, ["sensor"], "time", "volume", "e.csv", timezone=zone, nonexistent="shift")
    assert shifted["count"].sum() == raw["volume"].sum()
    # read at the offset before the change: 02:15 standard time is 03:15 on the new clock
    local = pd.DatetimeIndex(shifted["interval_start"]).tz_convert(zone)
    at = shifted[(local.date == spring) & (local.hour == hour + 1) & (local.minute == 15)
                 & (shifted["intersection_id"] == "a").to_numpy()]
    own = raw.loc[(raw["sensor"] == "a") & (raw["time"] == f"{spring} 0{hour + 1}:15"), "volume"].iloc[0]
    assert sorted(at["count"]) == sorted([7, int(own)])
    history, findings = check_and_repair(shifted, PlainLocale(zone))     # the checks keep one per interval
    assert any(f["check"] == "duplicate_interval" and f["day"] == str(spring) for f in findings)
    with pytest.raises(UserError, match=rf"e.csv: column 'time': row 296 is {spring} 0{hour}:00:00, a local time "
                                        rf"that does not exist in {zone}.*8 such row\(s\) hold 56 vehicles"):
        counts_from_table(raw, ["sensor"], "time", "volume", "e.csv", timezone=zone, nonexistent="refuse")


@pytest.mark.parametrize("zone,spring,hour,fall,repeated", DST)
def test_fall_back_hour_counted_once_is_a_named_gap_imputed(tmp_path, zone, spring, hour, fall, repeated):
    raw = _scats(fall - dt.timedelta(days=8), 10)
    counts = counts_from_table(raw, ["sensor"], "time", "volume", "e.csv", timezone=zone)
    assert [n for n in counts.attrs["notes"] if "repeated hour" in n] == [
        f"e.csv: series {s}: the repeated hour of {fall} (the clocks fall back) comes once, read as its first "
        f"copy; the other copy, 4 intervals from 0{repeated}:00, is a gap, imputed from the counted copy"
        for s in "ab"]
    # as the nightly sees it: the history store keeps UTC intervals, the second copy absent
    write_counts(counts, tmp_path / "h", zone)
    history, findings = check_and_repair(read_counts(tmp_path / "h"), PlainLocale(zone))
    gaps = [f for f in findings if f["check"] == "gap" and f["day"] == str(fall)]
    assert [(f["intersection_id"], f["rows"]) for f in gaps] == [("a", 4), ("b", 4)]
    assert "counted once" in gaps[0]["detail"]
    on_day = history[_local_day(history, zone) == fall]
    assert len(on_day) == 2 * 100
    imputed = on_day[on_day["quality"] == "imputed"]
    assert len(imputed) == 8
    # the absent copy reads the counted one: the same clock time, one hour later in UTC
    a = on_day[on_day["intersection_id"] == "a"].set_index("interval_start")["count"]
    for t in imputed.loc[imputed["intersection_id"] == "a", "interval_start"]:
        assert a[t] == a[t - pd.Timedelta(hours=1)]


def test_nonexistent_times_is_a_typed_data_setting():
    from pydantic import ValidationError

    from pipeline.district import DataSettings
    assert DataSettings().nonexistent_times == "drop"
    assert DataSettings(nonexistent_times="shift").nonexistent_times == "shift"
    with pytest.raises(ValidationError):
        DataSettings(nonexistent_times="skip")


def _wide(long: pd.DataFrame, names=lambda k: f"V{k:02d}") -> pd.DataFrame:
    """The long export as one row per sensor and day, one column per quarter hour."""
    w = long.assign(date=long["time"].str[:10], slot=long.groupby(["sensor", long["time"].str[:10]]).cumcount())
    out = w.pivot(index=["sensor", "date"], columns="slot", values="volume").reset_index()
    out.columns = ["detector", "date", *[names(k) for k in range(96)]]
    return out


@pytest.mark.parametrize("zone,spring,hour,fall,repeated", DST)
def test_wide_export_reads_as_its_long_table(tmp_path, zone, spring, hour, fall, repeated):
    long = _scats(spring - dt.timedelta(days=3), 6, skipped=(spring, hour))
    wide = _wide(long)
    wide.loc[5, "V40"] = np.nan                                    # a lost record
    long.loc[5 * 96 + 40, "volume"] = np.nan
    wide.to_csv(tmp_path / "w.csv", index=False)
    from_wide = read_wide(tmp_path / "w.csv", timezone=zone)      # columns and key detected
    from_long = counts_from_table(long.rename(columns={"sensor": "detector"}), ["detector"], "time", "volume",
                                  "l.csv", timezone=zone)
    pd.testing.assert_frame_equal(from_wide, from_long)
    [note] = [n for n in from_wide.attrs["notes"] if "do not exist" in n]
    assert note.startswith(f"{tmp_path / 'w.csv'}: 8 row(s)") and "row 3 column 'V08'" in note


def test_wide_export_with_clock_columns_named_as_a_range(tmp_path):
    long = _scats(dt.date(2024, 5, 6), 3)
    wide = _wide(long, names=lambda k: f"{k // 4:02d}:{k % 4 * 15:02d}").rename(columns={"date": "Day"})
    wide.insert(2, "region", "north")                              # a column that is neither
    counts = counts_from_wide(wide, ["detector"], "Day", ["00:00..23:45"], "w.csv")
    assert len(counts) == len(long) and counts["count"].sum() == long["volume"].sum()
    with pytest.raises(UserError, match=r"w.csv: which column names the detector\? name it with --key "
                                        r"\(columns besides the date and the intervals: detector, region\)"):
        counts_from_wide(wide, None, "Day", None, "w.csv")


@pytest.mark.parametrize("change,expect", [
    (lambda w: w.drop(columns="V95"),
     r"w.csv: 95 interval column\(s\) V00..V94, not a whole day; expected one column per interval"),
    (lambda w: w.rename(columns={"V10": "V96"}),
     r"w.csv: 96 interval column\(s\) V00..V96 are not numbered in order from 0 or 1"),
    (lambda w: pd.concat([w, w.iloc[[2]]], ignore_index=True),
     r"w.csv: row 6 repeats row 2 \(detector 'a', date 2024-05-08\); expected one row per detector and day"),
    (lambda w: w.assign(V07=w["V07"].astype(object).where(w.index != 4, "n/a")),
     r"w.csv: row 4 column 'V07' is 'n/a'; expected a count \(or a blank cell for a lost record\)"),
    (lambda w: w.assign(date=w["date"].where(w.index != 3, "2024-05-09 07:00")),
     r"w.csv: column 'date': row 3 is '2024-05-09 07:00'; expected a date"),
    (lambda w: w.rename(columns={"date": "when"}),
     r"w.csv: no date column found; name it with --date \(columns besides the intervals: detector, when\)"),
])
def test_bad_wide_export_is_one_line(change, expect):
    wide = _wide(_scats(dt.date(2024, 5, 6), 3))
    with pytest.raises(UserError, match=expect):
        counts_from_wide(change(wide), name="w.csv")


def test_backtest_reads_a_wide_export_and_errors_are_one_line(tmp_path, capsys):
    long = _scats(dt.date(2024, 9, 20), 21, skipped=(dt.date(2024, 10, 6), 2))
    _wide(long).to_csv(tmp_path / "w.csv", index=False)
    assert main(["backtest", "--counts", str(tmp_path / "w.csv"), "--wide", "--key", "detector",
                 "--timezone", "Australia/Melbourne", "--days", "2", "--history-days", "14", "--json"]) == 0
    err = capsys.readouterr().err
    assert "2024-10-06, local times that do not exist in Australia/Melbourne" in err and "hold 0 vehicles" in err
    _wide(long).drop(columns="V95").to_csv(tmp_path / "short.csv", index=False)
    for argv, expect in ((["--counts", str(tmp_path / "short.csv"), "--wide"], "short.csv: 95 interval column(s)"),
                         (["--counts", str(tmp_path / "w.csv"), "--wide", "--time", "x"], "--time and --value"),
                         (["--counts", str(tmp_path / "w.csv"), "--date", "date"], "add --wide"),
                         (["--wide"], "--wide describe a --counts table")):
        assert main(["backtest", *argv]) == 2
        err = capsys.readouterr().err.strip()
        assert expect in err and len(err.splitlines()) == 1 and "Traceback" not in err, err


def test_read_table_names_nonexistent_times_with_counts_under_refuse(tmp_path, capsys):
    raw = _scats(dt.date(2024, 3, 5), 8, skipped=(dt.date(2024, 3, 10), 2), padding=3)
    raw.to_csv(tmp_path / "c.csv", index=False)
    assert read_table(tmp_path / "c.csv", ["sensor"], "time", "volume", timezone="America/New_York")["count"].sum() \
        == raw["volume"].sum() - 24
    assert main(["backtest", "--counts", str(tmp_path / "c.csv"), "--key", "sensor", "--time", "time", "--value",
                 "volume", "--timezone", "America/New_York", "--nonexistent-times", "refuse"]) == 2
    err = capsys.readouterr().err.strip()
    assert "c.csv: column 'time': row 488 is 2024-03-10 02:00:00, a local time that does not exist" in err
    assert "hold 24 vehicles" in err and len(err.splitlines()) == 1


def _lossy(tmp_path) -> str:
    """Three sensors: one losing a third of its records; one dead (zeros) every third day and,
    every day, without its 03:00 hour (a scanner that sees too few vehicles at night to report)."""
    raw = _scats(dt.date(2024, 5, 1), 24, sensors=("a", "b", "c"))
    rng = np.random.default_rng(9)
    slot = raw.groupby(["sensor", raw["time"].str[:10]]).cumcount()
    c = raw["sensor"] == "c"
    raw.loc[c & (pd.to_datetime(raw["time"]).dt.day % 3 == 0), "volume"] = 0
    lost = ((raw["sensor"] == "b") & (rng.random(len(raw)) < 0.33)) | (c & slot.between(12, 15))
    raw["volume"] = raw["volume"].astype(float).where(~lost)
    raw.to_csv(tmp_path / "lossy.csv", index=False)
    return str(tmp_path / "lossy.csv")


@pytest.mark.filterwarnings("error")
def test_no_library_warning_reaches_the_terminal_what_matters_is_a_finding(tmp_path, capsys):
    path = _lossy(tmp_path)
    assert main(["backtest", "--counts", path, "--key", "sensor", "--time", "time", "--value", "volume",
                 "--days", "2", "--history-days", "14", "--max-unusable-share", "0.9"]) == 0
    captured = capsys.readouterr()
    assert "Warning" not in captured.err and "Warning" not in captured.out
    counts = read_table(path, ["sensor"], "time", "volume")
    window = counts[_local_day(counts, "UTC") < dt.date(2024, 5, 24)]
    _, findings = check_and_repair(window, PlainLocale(), max_unusable_share=0.9)
    [c] = [f for f in findings if f["check"] == "unusable_series"]
    assert c["intersection_id"] == "c" and "4 of its 96 slots never counted on those days" in c["action"]


def test_lost_records_are_not_broken_the_model_forecasts_the_series(tmp_path):
    from forecasting.fallback import forecast_with_fallbacks
    from forecasting.model import forecast_day
    counts = read_table(_lossy(tmp_path), ["sensor"], "time", "volume")
    window = counts[_local_day(counts, "UTC") < dt.date(2024, 5, 24)]
    history, findings = check_and_repair(window, PlainLocale(), max_unusable_share=0.5)   # c: a third
    assert {f["intersection_id"] for f in findings if f["check"] == "unusable_series"} == {"c"}   # c is dead
    [b_lost] = [f for f in findings if f["check"] == "lost_records"]
    assert b_lost["intersection_id"] == "b" and 0.3 < b_lost["lost_share"] < 0.36
    assert "kept in the model" in b_lost["action"]
    fc = forecast_with_fallbacks(history, findings, dt.date(2024, 5, 24), PlainLocale(), None, forecast_day)
    assert fc.attrs["fallbacks"] == {"c - -": "own_profile"}
    b = fc[fc["intersection_id"] == "b"]
    assert len(b) == 96 and b["p50"].sum() > 0 and (b["p10"] <= b["p90"]).all()
