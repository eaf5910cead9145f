"""The count history as a dense array [series, local day, time-of-day slot], and back.

Every forecasting step (checks, features, baselines) works on this array: "same slot one day
before" is then an index shift, and a day that has no rows is visibly NaN instead of absent.
Slots follow the district's local clock, so a day with a clock change has 92 or 100 quarter
hours in UTC but always the same slots; the repeated hour of a fall-back day is averaged.
"""

from __future__ import annotations

import datetime as dt
from dataclasses import dataclass
from typing import Protocol
from zoneinfo import ZoneInfo

import numpy as np
import pandas as pd

from pipeline.errors import UserError
from pipeline.schema import KEYS


class Locale(Protocol):
    """What forecasting needs from a district: its clock and its public-holiday calendar."""

    timezone: str
    country: str


@dataclass(frozen=True)
class PlainLocale:
    """A locale for tables that come without a district (generic count tables); `neighbours`
    are pairs of series ids whose roads connect (an export's adjacency list), for the model's
    neighbour features where there is no road network to read them from."""

    timezone: str = "UTC"
    country: str = ""
    neighbours: tuple[tuple[str, str], ...] = ()


@dataclass
class Cube:
    """Counts of S series over D consecutive local days in T slots; NaN where nothing is known."""

    keys: pd.DataFrame          # S rows, the KEYS columns, in array order
    days: list[dt.date]         # D consecutive local days
    interval_s: int
    timezone: str
    values: np.ndarray          # float [S, D, T]
    imputed: np.ndarray         # bool  [S, D, T]: value was repaired, not measured

    @property
    def slots(self) -> int:
        return self.values.shape[2]

    def weekdays(self) -> np.ndarray:
        return np.array([d.weekday() for d in self.days])

    def window(self, first: int, stop: int) -> Cube:
        """The days [first, stop) of this cube (views, not copies)."""
        return Cube(self.keys, self.days[first:stop], self.interval_s, self.timezone,
                    self.values[:, first:stop], self.imputed[:, first:stop])


def check_timezone(name: str, where: str) -> str:
    """An IANA zone name, or a UserError naming where it came from."""
    from zoneinfo import ZoneInfoNotFoundError
    try:
        ZoneInfo(name)
    except (ZoneInfoNotFoundError, ValueError, TypeError):
        raise UserError(f"{where} {name!r} is not an IANA time zone name; expected e.g. "
                        "'Australia/Melbourne' or 'America/New_York'") from None
    return name


def slots_per_day(interval_s: int) -> int:
    if interval_s <= 0 or 86400 % interval_s:
        raise UserError(f"interval of {interval_s} s does not divide a day; expected e.g. 300, 900 or 3600")
    return 86400 // interval_s


def local_day_and_slot(ts: pd.Series, timezone: str, interval_s: int) -> tuple[pd.Series, np.ndarray]:
    """Local calendar day and time-of-day slot of UTC timestamps."""
    local = pd.DatetimeIndex(ts).tz_convert(ZoneInfo(timezone))
    secs = local.hour * 3600 + local.minute * 60 + local.second
    return pd.Series(local.date, index=ts.index), np.asarray(secs // interval_s, dtype=np.int64)


def day_intervals(day: dt.date, timezone: str, interval_s: int) -> pd.DatetimeIndex:
    """UTC starts of every interval of one local day (92/96/100 quarter hours around clock changes)."""
    tz = ZoneInfo(timezone)
    start = pd.Timestamp(dt.datetime.combine(day, dt.time(0)), tz=tz)
    end = pd.Timestamp(dt.datetime.combine(day + dt.timedelta(days=1), dt.time(0)), tz=tz)
    return pd.date_range(start.tz_convert("UTC"), end.tz_convert("UTC"), freq=f"{interval_s}s",
                         inclusive="left")


def to_cube(counts: pd.DataFrame, timezone: str, keys: pd.DataFrame | None = None,
            days: list[dt.date] | None = None) -> Cube:
    """Lay a Counts frame out as a Cube; rows with quality 'missing' become NaN."""
    if counts.empty:
        raise UserError("no count rows to forecast from")
    interval_s = int(counts["interval_s"].iloc[0])
    T = slots_per_day(interval_s)
    if keys is None:
        keys = counts[KEYS].drop_duplicates().sort_values(KEYS).reset_index(drop=True)
    day, slot = local_day_and_slot(counts["interval_start"], timezone, interval_s)
    if days is None:
        first, last = min(day), max(day)
        days = [first + dt.timedelta(days=i) for i in range((last - first).days + 1)]
    key_index = pd.MultiIndex.from_frame(keys[KEYS])
    s = key_index.get_indexer(pd.MultiIndex.from_frame(counts[KEYS]))
    day_pos = {d: i for i, d in enumerate(days)}
    d = day.map(day_pos).to_numpy(dtype=float)
    value = counts["count"].to_numpy(dtype=float)
    quality = counts["quality"].to_numpy() if "quality" in counts else np.full(len(counts), "ok")
    value = np.where(quality == "missing", np.nan, value)
    keep = (s >= 0) & ~np.isnan(d) & ~np.isnan(value)
    s, d, t, v = s[keep], d[keep].astype(np.int64), slot[keep], value[keep]
    imp = (quality[keep] == "imputed")
    S, D = len(keys), len(days)
    flat = (s * D + d) * T + t
    # mean of rows that land in one cell: the repeated hour of a fall-back day, or duplicates
    total = np.bincount(flat, weights=v, minlength=S * D * T)
    n = np.bincount(flat, minlength=S * D * T)
    n_imp = np.bincount(flat, weights=imp.astype(float), minlength=S * D * T)
    with np.errstate(invalid="ignore", divide="ignore"):
        values = np.where(n > 0, total / np.maximum(n, 1), np.nan)
    return Cube(keys.reset_index(drop=True), list(days), interval_s, timezone,
                values.reshape(S, D, T), (n_imp > 0).reshape(S, D, T))


def from_cube(cube: Cube, value_columns: dict[str, np.ndarray] | None = None,
              day_index: int | None = None) -> pd.DataFrame:
    """Long frame with one row per key and UTC interval of the cube's days (or one day of them).

    `value_columns` maps column names to arrays [S, D, T] (or [S, T] for one day); each UTC
    interval reads the slot of its local time, so clock-change days get their true intervals.
    """
    value_columns = value_columns or {"count": cube.values}
    day_idx = range(len(cube.days)) if day_index is None else [day_index]
    frames = []
    for di in day_idx:
        starts = day_intervals(cube.days[di], cube.timezone, cube.interval_s)
        _, slot = local_day_and_slot(pd.Series(starts), cube.timezone, cube.interval_s)
        S, n = len(cube.keys), len(starts)
        part = {k: np.repeat(cube.keys[k].to_numpy(), n) for k in KEYS}
        part["interval_start"] = np.tile(starts, S)
        part["interval_s"] = np.full(S * n, cube.interval_s, dtype=np.int32)
        for name, arr in value_columns.items():
            plane = arr if arr.ndim == 2 else arr[:, di]
            part[name] = plane[:, slot].reshape(-1)
        frames.append(pd.DataFrame(part))
    out = pd.concat(frames, ignore_index=True)
    out["interval_start"] = pd.DatetimeIndex(out["interval_start"]).tz_convert("UTC").as_unit("s")
    return out
