"""Spatial and recent-level transforms: what they read, and that none reads the target day."""

from __future__ import annotations

import datetime as dt

import numpy as np
import pandas as pd
import pytest

from forecasting.cube import PlainLocale
from forecasting.features import Calendar, DayContext, _profile_smooth
from forecasting.model import History, pick_level
from forecasting.synthetic_counts import local_days, movement_keys, synthetic_counts

LOC = PlainLocale("UTC", "")
FIRST = dt.date(2024, 3, 4)          # a Monday
TARGET_POS = 28                       # a Monday, four weeks in
SPATIAL = ["district_yesterday_vs_usual", "district_lastweek_vs_usual", "district_lag_1d_vs_usual",
           "group_lag_1d_vs_usual", "district_profile", "district_vs_profile", "recent_vs_profile",
           "weekday_last3"]


@pytest.fixture(scope="module")
def counts() -> pd.DataFrame:
    return synthetic_counts(movement_keys(2), FIRST, 30, LOC.timezone, seed=8)


def _features(counts: pd.DataFrame, pos: int = TARGET_POS) -> pd.DataFrame:
    return History.build(counts, FIRST + dt.timedelta(days=29), LOC).features(pos)


def _scaled(counts: pd.DataFrame, day: dt.date, factor: float, where: np.ndarray | None = None) -> pd.DataFrame:
    out = counts.copy()
    on = (local_days(out, LOC.timezone) == day).to_numpy()
    if where is not None:
        on = on & where
    out.loc[on, "count"] = np.round(out.loc[on, "count"] * factor).astype(np.int32)
    return out


def test_spatial_features_never_read_the_target_day_or_after(counts):
    target = FIRST + dt.timedelta(days=TARGET_POS)
    before = _features(counts)[SPATIAL]
    louder = _scaled(_scaled(counts, target, 3.0), target + dt.timedelta(days=1), 3.0)
    pd.testing.assert_frame_equal(before, _features(louder)[SPATIAL])
    # the same change on the day before does move them: the check above is not vacuous
    moved = _features(_scaled(counts, target - dt.timedelta(days=1), 3.0))
    for name in ("district_yesterday_vs_usual", "district_lag_1d_vs_usual", "group_lag_1d_vs_usual",
                 "recent_vs_profile"):
        assert not np.allclose(before[name], moved[name], equal_nan=True), name


def test_district_ratio_is_the_district_busy_or_slow_factor(counts):
    target = FIRST + dt.timedelta(days=TARGET_POS)
    base = _features(counts)["district_yesterday_vs_usual"].iloc[0]
    busy = _features(_scaled(counts, target - dt.timedelta(days=1), 1.3))["district_yesterday_vs_usual"]
    assert busy.nunique() == 1                                        # one value for the whole day
    assert busy.iloc[0] == pytest.approx(1.3 * base, rel=0.01)
    # one intersection busy moves the district's factor less than its own intersection's
    first = (counts["intersection_id"] == "I0").to_numpy()
    x = _features(_scaled(counts, target - dt.timedelta(days=1), 1.3, first))
    i0 = (x["intersection_id"] == "I0").to_numpy()
    assert 1.05 * base < x["district_yesterday_vs_usual"].iloc[0] < 1.25 * base
    assert np.nanmedian(x.loc[i0, "group_lag_1d_vs_usual"]) > np.nanmedian(x.loc[~i0, "group_lag_1d_vs_usual"]) + 0.2


def test_last_week_ratio_reads_the_same_weekday_a_week_back(counts):
    target = FIRST + dt.timedelta(days=TARGET_POS)
    base = _features(counts)["district_lastweek_vs_usual"].iloc[0]
    assert _features(_scaled(counts, target - dt.timedelta(days=1), 1.5))["district_lastweek_vs_usual"].iloc[0] \
        == pytest.approx(base)
    assert _features(_scaled(counts, target - dt.timedelta(days=7), 1.5))["district_lastweek_vs_usual"].iloc[0] \
        == pytest.approx(1.5 * base, rel=0.02)


def test_district_profile_is_the_own_level_on_the_pooled_shape():
    """Series of one shape and different volumes: the pooled profile keeps each one's volume."""
    keys = movement_keys(1).head(4)
    c = synthetic_counts(keys, FIRST, 30, LOC.timezone, seed=1)
    x = _features(c)
    s = x.groupby("movement", observed=True)
    own, pooled = s["daytype_weekday_mean"].sum(), s["district_profile"].sum()
    assert np.allclose(pooled / own, 1.0, atol=0.05)      # volumes 10 times apart: a lost share is far off
    assert np.isfinite(x["district_profile"]).all()


def test_last_three_weekdays_forget_the_fourth(counts):
    target = FIRST + dt.timedelta(days=TARGET_POS)
    base = _features(counts)["weekday_last3"]
    old = _scaled(counts, target - dt.timedelta(days=28), 5.0)        # the fourth Monday back
    pd.testing.assert_series_equal(base, _features(old)["weekday_last3"])
    recent = _scaled(counts, target - dt.timedelta(days=7), 5.0)
    assert (_features(recent)["weekday_last3"] > base).mean() > 0.5


def test_detectors_of_one_stream_get_the_district_pooled_level():
    """Six detectors each counting a share of one stream: the pooled shape is the better level
    on the training days, and the level picked follows it."""
    rng = np.random.default_rng(3)
    stream = synthetic_counts(movement_keys(1).head(1), FIRST, 30, LOC.timezone, seed=5)
    frames = []
    for k, p in enumerate(rng.uniform(0.3, 0.9, 6)):
        frames.append(stream.assign(intersection_id=f"D{k}", approach="-", movement="-",
                                    count=rng.binomial(stream["count"].to_numpy() * 4, p).astype(np.int32)))
    many = pd.concat(frames, ignore_index=True)
    hist = History.build(many, FIRST + dt.timedelta(days=30), LOC)
    x, y, _ = hist.training_rows()
    assert pick_level(x, y).base.startswith("district_")
    own = x["daytype_weekday_mean"].to_numpy(float)
    pooled = x["district_profile"].to_numpy(float)
    known = ~np.isnan(own) & ~np.isnan(pooled)
    assert np.abs(pooled - y)[known].sum() < 0.99 * np.abs(own - y)[known].sum()


def _context(slots: int) -> DayContext:
    return DayContext(np.zeros((1, 1, slots)), [FIRST], FIRST + dt.timedelta(days=1),
                      Calendar(frozenset(), frozenset()), np.zeros(1, int), np.full(1, -1), 1)


@pytest.mark.parametrize(("slots", "spread"), [(96, [0.25, 0.5, 0.25]), (288, [1 / 7] * 7), (24, [1.0])])
def test_profile_smoothing_follows_the_resolution(slots, spread):
    """A 15-minute profile gives a quarter of each slot to either neighbour, 5-minute data is
    averaged over 15 minutes either side, and an hour (which holds a peak itself) is left as it is."""
    plane = np.zeros((1, slots))
    plane[0, 12] = 1.0
    out = _profile_smooth(_context(slots), plane)[0]
    half = len(spread) // 2
    assert np.allclose(out[12 - half:13 + half], spread)
    assert out.sum() == pytest.approx(1.0) and np.count_nonzero(out) == len(spread)




NEAR = ["near_yesterday_vs_usual", "near_lastweek_vs_usual", "near_lag_1d_vs_usual", "near_recent_vs_profile"]
CHAIN = (("d0", "d1"), ("d2", "d1"), ("d9", "d0"))     # d0 - d1 - d2; d3 alone; d9 is not in the table


def _detectors() -> pd.DataFrame:
    """Four detectors, one series each, as a table without movements reads them."""
    keys = pd.DataFrame({"intersection_id": ["d0", "d1", "d2", "d3"], "approach": "N", "movement": "T"})
    return synthetic_counts(keys, FIRST, 30, LOC.timezone, seed=4).assign(approach="-", movement="-")


def _near(counts: pd.DataFrame, pos: int = TARGET_POS, chain=CHAIN) -> pd.DataFrame:
    loc = PlainLocale("UTC", "", chain)
    x = History.build(counts, FIRST + dt.timedelta(days=29), loc).features(pos)
    return x.groupby("intersection_id", observed=True)[NEAR].median()


def test_neighbour_features_read_the_neighbours_day_before_not_the_series_own():
    c = _detectors()
    target = FIRST + dt.timedelta(days=TARGET_POS)
    base = _near(c)
    assert base.loc["d3"].isna().all()                          # no neighbour: unknown, not 1
    assert base.loc[["d0", "d1", "d2"]].notna().all().all()
    d1 = (c["intersection_id"] == "d1").to_numpy()
    busy = _near(_scaled(c, target - dt.timedelta(days=1), 1.4, d1))
    # d1 ran 40 % over its usual yesterday: its neighbours d0 and d2 see it, d1 itself does not
    for s in ("d0", "d2"):
        assert busy.loc[s, "near_yesterday_vs_usual"] == pytest.approx(1.4 * base.loc[s, "near_yesterday_vs_usual"],
                                                                       rel=0.03)
        assert busy.loc[s, "near_lag_1d_vs_usual"] > 1.25 * base.loc[s, "near_lag_1d_vs_usual"]
        assert busy.loc[s, "near_recent_vs_profile"] > 1.01 * base.loc[s, "near_recent_vs_profile"]
        assert busy.loc[s, "near_lastweek_vs_usual"] == pytest.approx(base.loc[s, "near_lastweek_vs_usual"])
    pd.testing.assert_series_equal(busy.loc["d1"], base.loc["d1"])
    # the same day a week back is last week's factor
    week = _near(_scaled(c, target - dt.timedelta(days=7), 1.4, d1))
    assert week.loc["d0", "near_lastweek_vs_usual"] == pytest.approx(1.4 * base.loc["d0", "near_lastweek_vs_usual"],
                                                                     rel=0.03)
    # the target day and after are never read
    later = _scaled(_scaled(c, target, 3.0), target + dt.timedelta(days=1), 3.0)
    pd.testing.assert_frame_equal(base, _near(later))
    # without an adjacency list every series is alone
    assert _near(c, chain=()).isna().all().all()


@pytest.mark.filterwarnings("error")
def test_quarter_smoothing_of_a_lost_stretch_is_unknown_without_a_warning():
    from forecasting.features import quarter_neighbours
    plane = np.array([[1.0, np.nan, np.nan, np.nan, 4.0]])
    out = quarter_neighbours(plane)
    assert np.isnan(out[0, 2]) and out[0, 1] == pytest.approx(1.0) and out[0, 3] == pytest.approx(4.0)
