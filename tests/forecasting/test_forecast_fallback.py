"""Series too broken to learn from: excluded from the model, forecast from the best fallback,
and the run stopped only when they carry too much of the district's volume."""

from __future__ import annotations

import datetime as dt

import numpy as np
import pandas as pd
import pytest

from forecasting.baselines import weekday_mean
from forecasting.fallback import forecast_with_fallbacks
from forecasting.quality import check_and_repair
from pipeline.district import load_district
from pipeline.errors import UserError
from pipeline.history import read_counts

TARGET = dt.date(2026, 10, 14)   # a Wednesday of the sample history, after the National Day week


@pytest.fixture(scope="module")
def sample(sample_network):
    district = load_district()
    counts = read_counts(district.history_dir, sample_network, TARGET - dt.timedelta(days=21),
                         TARGET - dt.timedelta(days=1))
    actual = read_counts(district.history_dir, sample_network, TARGET, TARGET)
    return district, counts, actual


def _of(frame: pd.DataFrame, iid: str, approach: str | None = None, movement: str | None = None) -> np.ndarray:
    m = frame["intersection_id"] == iid
    if approach:
        m &= frame["approach"] == approach
    if movement:
        m &= frame["movement"] == movement
    return m.to_numpy()


def _unusable(findings):
    return {(f["intersection_id"], f["approach"], f["movement"]): f for f in findings
            if f["check"] == "unusable_series"}


def test_one_dead_detector_is_served_by_its_neighbours(sample, sample_network):
    district, counts, actual = sample
    c = counts.copy()
    c.loc[_of(c, "B0", "W", "T"), "count"] = 0           # dead the whole window
    history, findings = check_and_repair(c, district, sample_network)
    [(key, f)] = _unusable(findings).items()
    assert key == ("B0", "W", "T") and f["fallback"] == "neighbours" and f["volume_share"] < 0.05
    assert not _of(history, "B0", "W", "T").any()          # nothing of it reaches the model
    fc = forecast_with_fallbacks(history, findings, TARGET, district, sample_network, weekday_mean)
    assert fc.attrs["fallbacks"] == {"B0 W T": "neighbours"}
    est = fc[_of(fc, "B0", "W", "T")]["p50"].sum()
    true = actual[_of(actual, "B0", "W", "T")]["count"].sum()
    assert len(fc) == 120 * 96 and 0.6 * true < est < 1.4 * true   # flow conservation from A0


def test_detector_missing_the_last_ten_days_uses_its_own_profile(sample, sample_network):
    district, counts, actual = sample
    local = pd.DatetimeIndex(counts["interval_start"]).tz_convert(district.timezone).date
    c = counts[~(_of(counts, "C1", "N", "L") & (local >= TARGET - dt.timedelta(days=10)))]
    history, findings = check_and_repair(c, district, sample_network)
    f = _unusable(findings)[("C1", "N", "L")]
    assert f["fallback"] == "own_profile" and len(_unusable(findings)) == 1
    fc = forecast_with_fallbacks(history, findings, TARGET, district, sample_network, weekday_mean)
    got = fc[_of(fc, "C1", "N", "L")]
    true = actual[_of(actual, "C1", "N", "L")]["count"].sum()
    assert abs(got["p50"].sum() - true) < 0.2 * true and (got["p10"] <= got["p90"]).all()


def test_three_of_ten_intersections_dead(sample, sample_network):
    district, counts, actual = sample
    c = counts.copy()
    dead = ["A1", "C0", "E1"]
    c.loc[c["intersection_id"].isin(dead).to_numpy(), "count"] = 0
    with pytest.raises(UserError, match=r"unusable series carry \d+% .*over the limit of 20%.*A1 "):
        check_and_repair(c, district, sample_network)
    history, findings = check_and_repair(c, district, sample_network, max_unusable_share=0.5)
    bad = _unusable(findings)
    assert {k[0] for k in bad} == set(dead) and len(bad) == 36
    served = {f["fallback"] for f in bad.values()}
    assert served <= {"neighbours", "design"} and "design" in served
    assert 0.2 < sum(f["volume_share"] for f in bad.values()) < 0.5
    fc = forecast_with_fallbacks(history, findings, TARGET, district, sample_network, weekday_mean)
    assert len(fc) == 120 * 96
    for iid in dead:   # each dead signal's total is within a factor of two of what it carried
        est, true = fc[_of(fc, iid)]["p50"].sum(), actual[_of(actual, iid)]["count"].sum()
        assert 0.5 * true < est < 2.0 * true, (iid, est, true)


def test_backtest_lists_excluded_series_and_what_its_metrics_cover(tmp_path, capsys):
    import json

    from flows.cli import main
    rng = np.random.default_rng(4)
    ts = pd.date_range("2024-05-06", periods=32 * 24, freq="60min")
    h = ts.hour.to_numpy()
    shape = 5 + 60 * np.exp(-0.5 * (h - 8) ** 2) + 50 * np.exp(-0.5 * (h - 17) ** 2)
    rows = []
    for s in "abcdef":
        part = pd.DataFrame({"sensor": s, "time": ts, "volume": rng.poisson(shape)})
        if s == "a":        # the detector: two days of data in the month
            part = part[part["time"].dt.date.isin([dt.date(2024, 5, 9), dt.date(2024, 5, 10)])]
        if s == "b":        # missing its last 10 days
            part = part[part["time"] < pd.Timestamp("2024-05-28")]
        rows.append(part)
    pd.concat(rows).to_csv(tmp_path / "c.csv", index=False)
    assert main(["backtest", "--counts", str(tmp_path / "c.csv"), "--key", "sensor", "--time", "time",
                 "--value", "volume", "--days", "1", "--json", "--max-unusable-share", "0.4"]) == 0
    r = json.loads(capsys.readouterr().out)
    assert r["excluded"]["a"]["fallback"] == "none" and r["excluded"]["b"]["fallback"] == "own_profile"
    assert r["metrics_cover"]["series"] == 4 and r["series"] == 6
    assert r["models"]["model"]["rows"] == 4 * 24          # the headline covers the usable series only
    assert r["last_day"] == "2024-06-06" and r["fallback"] is None   # b has no counts that day to score


def test_a_detector_silent_for_the_whole_window_is_excluded_not_lost(sample, sample_network):
    from pipeline.history import series_keys
    district, counts, actual = sample
    c = counts[~_of(counts, "B1", "W", "T")]                 # not one row in the window
    expected = series_keys(district.history_dir)
    assert len(expected) == 120
    history, findings = check_and_repair(c, district, sample_network, expected=expected)
    f = _unusable(findings)[("B1", "W", "T")]
    assert f["fallback"] == "neighbours" and f["bad_share"] == 1.0
    fc = forecast_with_fallbacks(history, findings, TARGET, district, sample_network, weekday_mean)
    assert len(fc) == 120 * 96 and fc[_of(fc, "B1", "W", "T")]["p50"].sum() > 0
