"""Backtest on real and crafted tables, and the command line's one-line errors."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from flows.cli import main
from forecasting.backtest import backtest
from forecasting.baselines import BASELINES
from forecasting.tables import read_table
from pipeline.errors import UserError

REAL = Path(__file__).resolve().parents[3] / "shared" / "data" / "real"
PEMS = REAL / "pems_detector_5min_test.csv"


def _crafted_csv(path: Path, days: int = 12, step_min: int = 60) -> Path:
    """Two sensors, hourly, with a weekday commute profile and a weekend hump."""
    rng = np.random.default_rng(5)
    ts = pd.date_range("2024-05-06", periods=days * 24 * 60 // step_min, freq=f"{step_min}min")
    h = ts.hour.to_numpy()
    shape = np.where(ts.day_of_week < 5, 1 + 2 * np.exp(-0.5 * (h - 8) ** 2) + 2 * np.exp(-0.5 * (h - 17) ** 2),
                     1 + np.exp(-0.5 * ((h - 14) / 3) ** 2)) * (h > 5)
    rows = [pd.DataFrame({"sensor": s, "time": ts, "volume": rng.poisson(40 * k * shape + 2)})
            for s, k in (("a", 1.0), ("b", 2.5))]
    pd.concat(rows).to_csv(path, index=False)
    return path


def test_backtest_on_a_crafted_table(tmp_path):
    counts = read_table(_crafted_csv(tmp_path / "c.csv"), ["sensor"], "time", "volume")
    assert counts["interval_s"].iloc[0] == 3600 and counts["intersection_id"].nunique() == 2
    r = backtest(counts, days=2)
    assert set(r["models"]) == {"model", "seasonal_naive", "weekday_mean", "yesterday"}
    m = r["models"]["model"]
    assert 0 <= m["wape"] < 0.5 and 0 <= m["coverage_p10_p90"] <= 1 and m["rows"] == 2 * 2 * 24
    assert set(r["ratios"]["model"]) == {"vs_seasonal_naive", "vs_weekday_mean", "vs_yesterday"}


def test_a_faulty_count_on_a_scored_day_is_not_scored_against(tmp_path, capsys):
    counts = read_table(_crafted_csv(tmp_path / "c.csv"), ["sensor"], "time", "volume")
    last = counts["interval_start"].dt.date == counts["interval_start"].dt.date.max()
    clean = backtest(counts, days=1, forecasters={"seasonal_naive": BASELINES["seasonal_naive"]})
    assert clean["unscored"]["rows"] == 0 and clean["unscored"]["checks"] == []
    # sensor b freezes at 30 from 08:00 to 14:00 (6 hours), then reads 0 to midnight (10 hours)
    b, hour = counts["intersection_id"] == "b", counts["interval_start"].dt.hour
    faulty = counts.copy()
    faulty.loc[last & b & hour.between(8, 13), "count"] = 30
    faulty.loc[last & b & (hour >= 14), "count"] = 0
    r = backtest(faulty, days=1, forecasters={"seasonal_naive": BASELINES["seasonal_naive"]})
    assert r["unscored"]["rows"] == 16 and r["unscored"]["checks"] == ["dead_detector", "stuck_detector"]
    # the 32 intervals left are scored exactly as before: the faults neither count nor move the score
    assert r["models"]["seasonal_naive"]["rows"] == clean["models"]["seasonal_naive"]["rows"] - 16
    naive = {"seasonal_naive": BASELINES["seasonal_naive"]}
    kept = backtest(counts[~(last & b & (hour >= 8))], days=1, forecasters=naive)
    assert r["models"]["seasonal_naive"]["wape"] == pytest.approx(kept["models"]["seasonal_naive"]["wape"])
    faulty.rename(columns={"intersection_id": "sensor", "interval_start": "time", "count": "volume"})[
        ["sensor", "time", "volume"]].to_csv(tmp_path / "f.csv", index=False)
    assert main(["backtest", "--counts", str(tmp_path / "f.csv"), "--key", "sensor", "--time", "time",
                 "--value", "volume", "--days", "1"]) == 0
    assert ("not scored, flagged faulty by the data checks: 16 interval(s) (dead detector, stuck detector)"
            in capsys.readouterr().out)


@pytest.mark.skipif(not PEMS.is_file(), reason="real data folder absent")
def test_backtest_on_a_slice_of_real_pems_data(tmp_path):
    raw = pd.read_csv(PEMS, encoding="utf-8-sig").iloc[: 288 * 10]     # ten days of 5-min counts
    raw.to_csv(tmp_path / "pems.csv", index=False)                    # written without the BOM
    counts = read_table(tmp_path / "pems.csv", [], "5 Minutes", "Lane 1 Flow (Veh/5 Minutes)")
    assert counts["interval_s"].iloc[0] == 300
    first = pd.Timestamp(counts["interval_start"].min())
    assert first.month == 3 and first.day == 4                         # day-first dates read right
    r = backtest(counts, days=1)
    assert r["models"]["model"]["wape"] < r["models"]["yesterday"]["wape"] + 0.2


def test_cli_json_output(tmp_path, capsys):
    path = _crafted_csv(tmp_path / "c.csv", days=10)
    rc = main(["backtest", "--counts", str(path), "--key", "sensor", "--time", "time",
               "--value", "volume", "--days", "1", "--json"])
    assert rc == 0
    out = json.loads(capsys.readouterr().out)
    assert out["models"]["model"]["wape"] >= 0 and "vs_seasonal_naive" in out["ratios"]["model"]


def test_cli_no_timestamp_column(tmp_path, capsys):
    path = tmp_path / "t.csv"
    pd.DataFrame({"sensor": ["a", "a"], "volume": [1, 2]}).to_csv(path, index=False)
    assert main(["backtest", "--counts", str(path), "--key", "sensor", "--value", "volume"]) == 2
    err = capsys.readouterr().err.strip()
    assert "no timestamp column" in err and "--time" in err and len(err.splitlines()) == 1


def test_cli_irregular_interval(tmp_path, capsys):
    path = tmp_path / "t.csv"
    t0 = pd.Timestamp("2024-01-01")
    steps = np.cumsum(np.random.default_rng(0).choice([300, 420], 500))
    pd.DataFrame({"time": t0 + pd.to_timedelta(steps, unit="s"), "volume": 5}).to_csv(path, index=False)
    assert main(["backtest", "--counts", str(path), "--time", "time", "--value", "volume"]) == 2
    err = capsys.readouterr().err.strip()
    assert "irregular interval" in err and len(err.splitlines()) == 1


def test_cli_missing_value_column(tmp_path, capsys):
    path = tmp_path / "t.csv"
    pd.DataFrame({"time": ["2024-01-01 00:00"], "flow": [1]}).to_csv(path, index=False)
    assert main(["backtest", "--counts", str(path), "--time", "time", "--value", "volume"]) == 2
    assert "no value column 'volume'" in capsys.readouterr().err


def test_too_short_table_is_a_user_error(tmp_path):
    counts = read_table(_crafted_csv(tmp_path / "c.csv", days=3), ["sensor"], "time", "volume")
    with pytest.raises(UserError, match="needs at least"):
        backtest(counts, days=7)


def _lossy_segments(path: Path, days: int = 24) -> Path:
    """Five road segments at 15 minutes that lose records as Bluetooth scanners do: 20 to 37 % of
    the slots scattered, one segment a whole day and a six-hour block besides."""
    rng = np.random.default_rng(11)
    ts = pd.date_range("2024-05-06", periods=days * 96, freq="15min")
    h = (ts.hour + ts.minute / 60).to_numpy()
    shape = np.where(ts.day_of_week < 5, 0.3 + 2 * np.exp(-0.5 * (h - 8) ** 2) + 1.6 * np.exp(-0.5 * (h - 17) ** 2),
                     0.3 + np.exp(-0.5 * ((h - 14) / 3) ** 2)) * (h > 5)
    rows = []
    for k, lost in enumerate((0.2, 0.26, 0.3, 0.33, 0.37)):
        volume = rng.poisson(12 * (1 + k / 2) * shape + 1).astype(float)
        gone = rng.random(len(ts)) < lost
        if k == 4:
            gone |= (ts.normalize() == ts[0].normalize() + pd.Timedelta(days=5)) | (
                (ts.normalize() == ts[0].normalize() + pd.Timedelta(days=9)) & (ts.hour >= 6) & (ts.hour < 12))
        rows.append(pd.DataFrame({"segment": f"s{k}", "ts": ts[~gone], "count": volume[~gone]}))
    pd.concat(rows).to_csv(path, index=False)
    return path


def test_an_export_that_lost_a_third_of_its_records_runs_under_the_default_limit(tmp_path, capsys):
    """Lost is not broken: every segment has two weeks of well-counted days, so every one is
    forecast by the model (none excluded, none by a fallback) under the default volume limit,
    with the segments' neighbours read from an adjacency list."""
    path = _lossy_segments(tmp_path / "segments.csv")
    pd.DataFrame({"from_detector": ["s0", "s1", "s2", "s3", "s4"],
                  "to_detector": ["s1", "s2", "s3", "s4", "x9"]}).to_csv(tmp_path / "adj.csv", index=False)
    rc = main(["backtest", "--counts", str(path), "--key", "segment", "--time", "ts", "--value", "count",
               "--adjacency", str(tmp_path / "adj.csv"), "--days", "2", "--history-days", "21", "--json"])
    out = capsys.readouterr()
    assert rc == 0, out.err
    r = json.loads(out.out)
    assert r["excluded"] == {} and r["fallback"] is None
    assert r["series"] == 5 and r["metrics_cover"]["series"] == 5
    m = r["models"]["model"]
    assert m["wape"] < r["models"]["seasonal_naive"]["wape"] and m["rows"] > 0.6 * 5 * 2 * 96


def test_cli_adjacency_errors_are_one_line(tmp_path, capsys):
    path = _crafted_csv(tmp_path / "c.csv", days=10)
    base = ["backtest", "--counts", str(path), "--key", "sensor", "--time", "time", "--value", "volume",
            "--days", "1", "--adjacency"]
    pd.DataFrame({"a": ["a"], "b": ["b"]}).to_csv(tmp_path / "cols.csv", index=False)
    pd.DataFrame({"from": ["x"], "to": ["y"]}).to_csv(tmp_path / "none.csv", index=False)
    for name, expect in (("cols.csv", "no neighbour columns; expected 'from_detector' and 'to_detector'"),
                         ("none.csv", "none of its 1 pair(s) joins two series of the counts"),
                         ("absent.csv", "file not found")):
        assert main([*base, str(tmp_path / name)]) == 2
        err = capsys.readouterr().err.strip()
        assert expect in err and name in err and len(err.splitlines()) == 1, err
    assert main(["backtest", "--adjacency", str(tmp_path / "none.csv"), "--days", "1"]) == 2
    err = capsys.readouterr().err.strip()
    assert "--adjacency" in err and len(err.splitlines()) == 1
