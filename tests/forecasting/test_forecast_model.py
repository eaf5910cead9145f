"""The global model: day-ahead honesty of features, ordered quantiles, the Forecast contract."""

from __future__ import annotations

import datetime as dt

import numpy as np
import pandas as pd
import pytest

from forecasting.baselines import BASELINES
from forecasting.cube import PlainLocale
from forecasting.model import History, forecast_day, pick_level
from forecasting.synthetic_counts import local_days, movement_keys, synthetic_counts
from pipeline.schema import FORECAST, KEYS

LOC = PlainLocale("Asia/Shanghai", "CN")
FIRST = dt.date(2024, 3, 4)


@pytest.fixture(scope="module")
def counts() -> pd.DataFrame:
    return synthetic_counts(movement_keys(2), FIRST, 16, LOC.timezone, seed=3)


def test_features_for_a_day_never_read_that_day(counts):
    target = FIRST + dt.timedelta(days=12)
    before = History.build(counts, target + dt.timedelta(days=1), LOC).features(12)
    perturbed = counts.copy()
    on_target = (local_days(perturbed, LOC.timezone) == target).to_numpy()
    perturbed.loc[on_target, "count"] = perturbed.loc[on_target, "count"] * 10 + 99
    after = History.build(perturbed, target + dt.timedelta(days=1), LOC).features(12)
    pd.testing.assert_frame_equal(before, after)
    # and the next day's features do see it: the check above is not vacuous
    nxt_before = History.build(counts, target + dt.timedelta(days=1), LOC).features(13)
    nxt_after = History.build(perturbed, target + dt.timedelta(days=1), LOC).features(13)
    assert not np.allclose(nxt_before["lag_1d"], nxt_after["lag_1d"])


def test_forecast_ignores_history_on_or_after_the_target(counts):
    target = FIRST + dt.timedelta(days=14)
    honest = counts[(local_days(counts, LOC.timezone) < target).to_numpy()]
    a = forecast_day(counts, target, LOC)          # the full table includes the target day
    b = forecast_day(honest, target, LOC)
    pd.testing.assert_frame_equal(a, b)


def test_forecast_contract_and_ordered_quantiles(counts):
    target = FIRST + dt.timedelta(days=16)
    fc = forecast_day(counts, target, LOC)
    assert list(fc.columns) == FORECAST.names
    assert len(fc) == 2 * 12 * 96 and not fc[KEYS + ["interval_start"]].duplicated().any()
    local = pd.DatetimeIndex(fc["interval_start"]).tz_convert(LOC.timezone)
    assert set(local.date) == {target}
    assert (fc["p10"] <= fc["p50"]).all() and (fc["p50"] <= fc["p90"]).all() and (fc["p10"] >= 0).all()
    # Training time is recorded for the report; its speed is measured in benchmarks/forecast_accuracy.py.
    assert fc.attrs["train_s"] > 0


def test_model_beats_seasonal_naive_on_a_held_out_day(counts):
    target = FIRST + dt.timedelta(days=15)
    days = local_days(counts, LOC.timezone).to_numpy()
    actual = counts[days == target].set_index(KEYS + ["interval_start"])["count"]
    hist = counts[days < target]

    def wape(fc):
        p = fc.set_index(KEYS + ["interval_start"])["p50"].reindex(actual.index)
        return float(np.abs(p - actual).sum() / actual.sum())
    assert wape(forecast_day(hist, target, LOC)) < wape(BASELINES["seasonal_naive"](hist, target, LOC))


def test_clock_change_day_has_its_true_intervals():
    loc = PlainLocale("Europe/Berlin", "DE")
    c = synthetic_counts(movement_keys(1).head(3), dt.date(2024, 3, 18), 12, loc.timezone)
    fc = forecast_day(c, dt.date(2024, 3, 31), loc)     # spring forward: 23 hours
    assert len(fc) == 3 * 92


def _with_day_factors(counts: pd.DataFrame, factors: np.ndarray) -> pd.DataFrame:
    """The counts with each local day scaled by its factor: a district running busy or slow."""
    out = counts.copy()
    day = (local_days(out, LOC.timezone) - FIRST).map(lambda d: d.days).to_numpy()
    out["count"] = np.round(out["count"] * factors[day]).astype(np.int32)
    return out


def test_level_carries_yesterday_where_deviations_last():
    """Busy and slow spells of five days: yesterday's deviation says something about today, and
    the level picked on the training days follows it."""
    rng = np.random.default_rng(5)
    factors = np.repeat(rng.choice([0.75, 1.3], 8), 5)
    base = synthetic_counts(movement_keys(1), FIRST, 40, LOC.timezone, seed=4)
    base["count"] = rng.poisson(60, len(base))     # flat days: no drift of their own to persist
    hist = History.build(_with_day_factors(base, factors), FIRST + dt.timedelta(days=40), LOC)
    x, y, _ = hist.training_rows()
    how = pick_level(x, y)
    assert how.persistence > 0


def test_midweek_median_pools_tuesday_to_thursday():
    """A Wednesday's midweek profile reads the past Tuesdays, Wednesdays and Thursdays, never a Monday."""
    base = synthetic_counts(movement_keys(1).head(1), FIRST, 21, LOC.timezone, seed=2)   # FIRST is a Monday
    days = local_days(base, LOC.timezone)
    mondays = (days.map(lambda d: d.weekday()) == 0).to_numpy()
    wednesday = FIRST + dt.timedelta(days=23)
    ctx_before = History.build(base, wednesday, LOC).features(23)["daytype_midweek_median"]
    louder = base.copy()
    louder.loc[mondays, "count"] += 500
    assert np.allclose(History.build(louder, wednesday, LOC).features(23)["daytype_midweek_median"], ctx_before)
    thursdays = (days.map(lambda d: d.weekday()) == 3).to_numpy()
    louder.loc[thursdays, "count"] += 500
    after = History.build(louder, wednesday, LOC).features(23)["daytype_midweek_median"]
    assert (after > ctx_before).mean() > 0.5
