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
