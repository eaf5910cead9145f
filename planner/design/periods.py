"""Time-of-day periods: the day's intervals grouped into contiguous runs of similar demand.

An optimal segmentation (dynamic programming over the movement-volume vectors, least squared
distance to each period's mean) with a minimum period length. Engineer-set boundaries in the
district config take precedence over the computed ones.
"""

from __future__ import annotations

import numpy as np
import pandas as pd

MIN_PERIOD_INTERVALS = 4   # one hour of 15-minute intervals
DEFAULT_PERIODS = 6


def _hhmm(interval: int, interval_s: int = 900) -> str:
    m = interval * interval_s // 60
    return f"{m // 60:02d}:{m % 60:02d}"


def volume_matrix(forecast: pd.DataFrame, value: str = "p50") -> np.ndarray:
    """Intervals x movements matrix of forecast volumes, in interval order."""
    wide = forecast.pivot_table(index="interval_start", columns=["intersection_id", "approach", "movement"],
                                values=value, aggfunc="sum").sort_index()
    return wide.to_numpy(dtype=float)


def segment(volumes: np.ndarray, n_periods: int = DEFAULT_PERIODS,
            min_len: int = MIN_PERIOD_INTERVALS) -> list[tuple[int, int]]:
    """Split rows 0..n into `n_periods` contiguous [start, end) runs minimising within-run spread."""
    n = len(volumes)
    n_periods = max(1, min(n_periods, n // min_len))
    csum = np.vstack([np.zeros(volumes.shape[1]), np.cumsum(volumes, axis=0)])
    csq = np.concatenate([[0.0], np.cumsum((volumes ** 2).sum(axis=1))])

    def cost(a: int, b: int) -> float:
        s = csum[b] - csum[a]
        return float(csq[b] - csq[a] - (s @ s) / (b - a))

    inf = float("inf")
    best = np.full((n_periods + 1, n + 1), inf)
    back = np.zeros((n_periods + 1, n + 1), dtype=int)
    best[0, 0] = 0.0
    for k in range(1, n_periods + 1):
        for b in range(k * min_len, n + 1):
            for a in range((k - 1) * min_len, b - min_len + 1):
                c = best[k - 1, a] + cost(a, b)
                if c < best[k, b]:
                    best[k, b], back[k, b] = c, a
    bounds, b = [], n
    for k in range(n_periods, 0, -1):
        a = back[k, b]
        bounds.append((int(a), int(b)))
        b = a
    return bounds[::-1]


def periods_from_forecast(forecast: pd.DataFrame, boundaries: tuple[str, ...] = (),
                          n_periods: int = DEFAULT_PERIODS, timezone: str | None = None) -> list[tuple[str, str]]:
    """The day's periods as ("HH:MM", "HH:MM") pairs; engineer boundaries win when given.

    With the district's `timezone` a boundary is the local clock time of its interval, so a
    clock-change day (92 or 100 quarter hours) still has periods of 00:00..24:00 local time; a
    cut inside the repeated hour of a fall-back day, which no clock can name, is dropped.
    """
    if boundaries:
        cuts = sorted({"00:00", *boundaries, "24:00"})
        return list(zip(cuts[:-1], cuts[1:]))
    vol = volume_matrix(forecast)
    bounds = segment(vol, n_periods)
    if timezone is None:
        return [(_hhmm(a), _hhmm(b)) for a, b in bounds]
    starts = pd.DatetimeIndex(sorted(forecast["interval_start"].unique()))
    local = starts.tz_convert(timezone) if starts.tz is not None else starts.tz_localize("UTC").tz_convert(timezone)
    labels = [f"{t.hour:02d}:{t.minute:02d}" for t in local] + ["24:00"]
    cuts = ["00:00"]
    for _, b in bounds:
        if labels[b] > cuts[-1]:
            cuts.append(labels[b])
    if cuts[-1] != "24:00":
        cuts[-1] = "24:00"
    return list(zip(cuts[:-1], cuts[1:]))
