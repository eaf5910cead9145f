"""Any long count table (CSV or parquet: key columns, a timestamp, a value) as a Counts frame.

This is how the forecaster is benchmarked on data that comes without a district: the key
columns join into one series id (intersection_id; approach and movement are '-'), naive
timestamps are read as wall-clock time, and the interval is inferred and must be regular.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd

from pipeline.errors import UserError
from pipeline.schema import KEYS

NO_KEY = "-"


def read_table(path: Path | str, keys: list[str] | None = None, time_col: str | None = None,
               value_col: str | None = None) -> pd.DataFrame:
    """Read a CSV/parquet long table and return it in the Counts columns (quality 'ok')."""
    path = Path(path)
    if not path.is_file():
        raise UserError(f"{path}: file not found")
    try:
        raw = (pd.read_parquet(path) if path.suffix.lower() in (".parquet", ".pq")
               else pd.read_csv(path, encoding="utf-8-sig"))   # utf-8-sig: exports that start with a BOM
    except Exception as exc:
        raise UserError(f"{path}: not a readable CSV or parquet table ({exc})") from None
    raw.columns = [str(c).strip() for c in raw.columns]
    return counts_from_table(raw, keys, time_col, value_col, str(path))


def counts_from_table(raw: pd.DataFrame, keys: list[str] | None = None, time_col: str | None = None,
                      value_col: str | None = None, name: str = "table") -> pd.DataFrame:
    """Map a long table's columns onto the Counts contract; errors name the column and fix."""
    cols = list(raw.columns)
    if keys is None:
        keys = KEYS if all(k in cols for k in KEYS) else []
    time_col = time_col or ("interval_start" if "interval_start" in cols else None)
    if time_col is None or time_col not in cols:
        what = f"no timestamp column {time_col!r}" if time_col else "no timestamp column"
        raise UserError(f"{name}: {what}; name it with --time (columns: {', '.join(cols)})")
    value_col = value_col or ("count" if "count" in cols else None)
    if value_col is None or value_col not in cols:
        what = f"no value column {value_col!r}" if value_col else "no value column"
        raise UserError(f"{name}: {what}; name it with --value (columns: {', '.join(cols)})")
    absent = [k for k in keys if k not in cols]
    if absent:
        raise UserError(f"{name}: no key column(s) {absent} (columns: {', '.join(cols)})")
    ts = parse_timestamps(raw[time_col], f"{name}: column {time_col!r}")
    value = pd.to_numeric(raw[value_col], errors="coerce")
    if value.isna().mean() > 0.5:
        raise UserError(f"{name}: column {value_col!r} is mostly not numbers; expected counts")
    series = (raw[keys].astype(str).agg("/".join, axis=1) if keys else pd.Series("all", index=raw.index))
    out = pd.DataFrame({"intersection_id": series.to_numpy(), "approach": NO_KEY, "movement": NO_KEY,
                        "interval_start": ts.to_numpy(), "count": value.to_numpy()})
    if keys == KEYS:
        out["approach"], out["movement"] = raw["approach"].astype(str), raw["movement"].astype(str)
    out = out.dropna(subset=["interval_start"])
    interval_s = infer_interval(out, name)
    out["interval_s"] = np.int32(interval_s)
    out["quality"] = np.where(out["count"].isna(), "missing", "ok")
    out["count"] = out["count"].fillna(0)
    out["interval_start"] = pd.DatetimeIndex(out["interval_start"]).as_unit("s")
    return _full_days(out.sort_values([*KEYS, "interval_start"], ignore_index=True), interval_s)


def parse_timestamps(col: pd.Series, where: str) -> pd.Series:
    """Timestamps as UTC; naive ones are wall-clock. Day-first dates are tried when month-first fails."""
    if pd.api.types.is_datetime64_any_dtype(col):
        ts = col
    else:
        ts = None
        for dayfirst in (False, True):
            try:
                ts = pd.to_datetime(col, dayfirst=dayfirst)
                break
            except (ValueError, TypeError):
                continue
        if ts is None:
            ts = pd.to_datetime(col, errors="coerce", format="mixed")
            if ts.isna().mean() > 0.05:
                raise UserError(f"{where} is not timestamps (e.g. {col.iloc[0]!r}); expected date and time")
    ts = pd.Series(ts, index=col.index)
    if ts.dt.tz is None:
        return ts.dt.tz_localize("UTC")   # wall-clock time: local time of day is what matters
    return ts.dt.tz_convert("UTC")


def infer_interval(counts: pd.DataFrame, name: str) -> int:
    """The table's regular interval in seconds; steps must be whole multiples of it (gaps allowed)."""
    steps = []
    for _, g in counts.groupby("intersection_id", sort=False):
        t = np.unique(pd.DatetimeIndex(g["interval_start"]).as_unit("s").asi8)
        steps.append(np.diff(t))
    steps = np.concatenate(steps) if steps else np.array([], dtype=np.int64)
    if steps.size == 0:
        raise UserError(f"{name}: fewer than two timestamps per series; cannot infer the interval")
    values, freq = np.unique(steps, return_counts=True)
    interval = int(values[np.argmax(freq)])
    if interval <= 0 or 86400 % interval:
        raise UserError(f"{name}: irregular interval: the usual step between timestamps is {interval} s, "
                        "which does not divide a day; expected a regular interval such as 5 min, 15 min "
                        "or 1 hour")
    off_grid = (steps % interval != 0).mean()
    secs = pd.DatetimeIndex(counts["interval_start"]).as_unit("s").asi8
    misaligned = (secs % interval != 0).mean()
    if off_grid > 0.01 or misaligned > 0.01:
        odd = values[values % interval != 0][:3].tolist()
        raise UserError(f"{name}: irregular interval: timestamps step by {interval} s but also by "
                        f"{odd or 'off-grid offsets'} s ({max(off_grid, misaligned):.0%} of steps); "
                        "expected one regular interval")
    return interval


def _full_days(counts: pd.DataFrame, interval_s: int) -> pd.DataFrame:
    """Drop a partial first or last day (an export cut mid-day is not a day of traffic)."""
    day = counts["interval_start"].dt.floor("D")
    per_day = day.value_counts().sort_index()
    n_series = counts["intersection_id"].nunique()
    full = per_day >= 0.5 * n_series * 86400 // interval_s
    keep = per_day.index[full.cummax() & full[::-1].cummax()[::-1]]
    return counts[day.isin(keep)].reset_index(drop=True)
