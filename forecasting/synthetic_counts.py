"""Plausible movement counts in the Counts contract, for tests and demonstrations.

Two commuter peaks on working days, a late single hump at weekends, a per-movement volume,
upstream-coupled arterial flows and Poisson noise: enough structure to check that the model
learns what a traffic engineer would expect, never a stand-in for measured data.
"""

from __future__ import annotations

import datetime as dt

import numpy as np
import pandas as pd

from forecasting.cube import day_intervals, local_day_and_slot
from pipeline.schema import KEYS

_SCALE = {"T": 1.0, "L": 0.35, "R": 0.25}


def movement_keys(n_intersections: int = 10) -> pd.DataFrame:
    """Keys of a grid district: intersections I0.., approaches N/E/S/W, movements L/T/R."""
    rows = [(f"I{i}", a, m) for i in range(n_intersections) for a in "NESW" for m in "LTR"]
    return pd.DataFrame(rows, columns=KEYS)


def synthetic_counts(keys: pd.DataFrame, first_day: dt.date, n_days: int, timezone: str = "UTC",
                     interval_s: int = 900, seed: int = 0) -> pd.DataFrame:
    """A Counts frame for every key and interval of `n_days` local days from `first_day`."""
    rng = np.random.default_rng(seed)
    starts = pd.DatetimeIndex(np.concatenate([
        day_intervals(first_day + dt.timedelta(days=d), timezone, interval_s) for d in range(n_days)]))
    local = starts.tz_convert(timezone)
    hour = np.asarray(local.hour) + np.asarray(local.minute) / 60
    workday = np.asarray(local.day_of_week < 5)
    commute = 1.0 * np.exp(-0.5 * ((hour - 8) / 1.0) ** 2) + 0.9 * np.exp(-0.5 * ((hour - 17.5) / 1.3) ** 2)
    daytime = 0.35 * np.exp(-0.5 * ((hour - 13) / 3.5) ** 2) + 0.04
    weekend = 0.55 * np.exp(-0.5 * ((hour - 14) / 3.0) ** 2) + 0.04
    shape = np.where(workday, commute + daytime, weekend)
    day_index = np.asarray((local.normalize().tz_localize(None) - pd.Timestamp(first_day)).days)
    level = 1.0 + 0.1 * np.sin(day_index / 5.0)                    # slow drift across weeks
    arterial = keys["approach"].isin(["E", "W"]).to_numpy()
    base = rng.uniform(20, 80, len(keys)) * keys["movement"].map(_SCALE).to_numpy()
    base = base * np.where(arterial, 1.8, 1.0) * interval_s / 900
    lam = base[:, None] * (shape * level)[None, :]
    counts = rng.poisson(lam)
    n = len(starts)
    return pd.DataFrame({
        **{k: np.repeat(keys[k].to_numpy(), n) for k in KEYS},
        "interval_start": np.tile(starts.tz_convert("UTC").as_unit("s"), len(keys)),
        "interval_s": np.int32(interval_s),
        "count": counts.reshape(-1).astype(np.int32),
        "quality": "ok",
    })


def local_days(counts: pd.DataFrame, timezone: str) -> pd.Series:
    """The local calendar day of each row."""
    return local_day_and_slot(counts["interval_start"], timezone, int(counts["interval_s"].iloc[0]))[0]
