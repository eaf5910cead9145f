"""Baseline forecasts with the model's interface, to judge whether the model earns its keep.

Each is one declared feature of the target day read as the forecast, so a baseline sees exactly
the days the model sees. Where its day is missing (a short history) it falls back to the
same-weekday mean, then to the mean of the last 7 days. A point forecast: P10 = P50 = P90.
"""

from __future__ import annotations

import datetime as dt

import numpy as np
import pandas as pd

from forecasting.model import History, forecast_frame

FALLBACK = ("weekday_mean", "slot_mean_7d")


def _from_feature(name: str):
    def forecast(history: pd.DataFrame, target_date: dt.date, district=None, network=None) -> pd.DataFrame:
        hist = History.build(history, target_date, district, network)
        x = hist.features(len(hist.cube.days))
        point = x[name].to_numpy()
        for other in FALLBACK:
            point = np.where(np.isnan(point), x[other].to_numpy(), point)
        point = np.nan_to_num(point).reshape(len(hist.cube.keys), hist.cube.slots)
        return forecast_frame(hist, {"p10": point, "p50": point, "p90": point})
    return forecast


seasonal_naive = _from_feature("lag_7d")
seasonal_naive.__doc__ = "Same weekday last week, same slot: the product's reference baseline."
weekday_mean = _from_feature("weekday_mean")
weekday_mean.__doc__ = "Mean of the same weekday and slot over the history window."
yesterday = _from_feature("lag_1d")
yesterday.__doc__ = "The day before, same slot."

BASELINES = {"seasonal_naive": seasonal_naive, "weekday_mean": weekday_mean, "yesterday": yesterday}
