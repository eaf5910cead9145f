"""A wide count export (one row per detector and day, one column per interval) as a Counts frame.

Most signal systems export this shape. It is reshaped into the long table and read by
`forecasting.tables.counts_from_table`, so time zones, clock changes, gaps and off-grid checks
are those of the long reader; what only a wide table can get wrong (interval columns that are
not a whole day, a detector-day row twice, a cell that is not a count) is checked here.
"""

from __future__ import annotations

import re
from pathlib import Path

import numpy as np
import pandas as pd

from forecasting.tables import counts_from_table, read_raw
from pipeline.errors import UserError

_CLOCK = re.compile(r"^(\d{1,2}):(\d{2})(?::(\d{2}))?$")
_NUMBERED = re.compile(r"^(.*?)(\d+)$")
_DATE_NAMES = ("date", "day", "dt_date", "count_date", "date_time", "datetime")
MIN_INTERVALS = 24      # fewer numbered columns than an hourly day are not interval columns


def read_wide(path: Path | str, keys: list[str] | None = None, date_col: str | None = None,
              interval_cols: list[str] | None = None, timezone: str = "UTC", off_grid: str = "refuse",
              nonexistent: str = "drop") -> pd.DataFrame:
    """Read a CSV/parquet wide export and return it in the Counts columns, as `read_table` does."""
    path = Path(path)
    return counts_from_wide(read_raw(path), keys, date_col, interval_cols, str(path), timezone,
                            off_grid, nonexistent)


def counts_from_wide(raw: pd.DataFrame, keys: list[str] | None = None, date_col: str | None = None,
                     interval_cols: list[str] | None = None, name: str = "table", timezone: str = "UTC",
                     off_grid: str = "refuse", nonexistent: str = "drop") -> pd.DataFrame:
    """Reshape a wide table into the long one and read that; errors name the row or column."""
    cols = list(raw.columns)
    intervals = _interval_columns(cols, interval_cols, name)
    step = 86400 // len(intervals)
    date_col = _date_column(raw, intervals, date_col, name)
    keys = _keys(cols, keys, date_col, intervals, name)
    raw = raw.reset_index(drop=True)
    day = _dates(raw[date_col], f"{name}: column {date_col!r}")
    _no_repeats(raw, keys, day, date_col, name)
    values = raw[intervals].apply(pd.to_numeric, errors="coerce")
    _numbers(raw[intervals], values, name)
    n = len(intervals)
    # naive wall-clock starts: the long reader localizes them, clock-change days included
    starts = (np.repeat(day.to_numpy(dtype="datetime64[s]"), n)
              + np.tile(np.arange(n, dtype=np.int64) * step, len(raw)).astype("timedelta64[s]"))
    long = pd.DataFrame({k: np.repeat(raw[k].to_numpy(), n) for k in keys})
    long["interval_start"] = starts
    long["count"] = values.to_numpy(dtype=float).reshape(-1)
    labels = pd.Series([f"row {r} column {c!r}" for r in range(len(raw)) for c in intervals])
    return counts_from_table(long, keys, "interval_start", "count", name, timezone, off_grid, nonexistent,
                             labels=labels)


def _interval_columns(cols: list[str], named: list[str] | None, name: str) -> list[str]:
    """The interval columns in time order: named (a list, or FIRST..LAST), else detected."""
    if named:
        if len(named) == 1 and ".." in named[0]:
            a, b = named[0].split("..", 1)
            for c in (a, b):
                if c not in cols:
                    raise UserError(f"{name}: no interval column {c!r} (columns: {', '.join(cols)})")
            i, j = cols.index(a), cols.index(b)
            named = cols[i:j + 1] if i <= j else []
        absent = [c for c in named if c not in cols]
        if absent:
            raise UserError(f"{name}: no interval column(s) {absent} (columns: {', '.join(cols)})")
        chosen = list(named)
    else:
        chosen = _detect(cols)
        if not chosen:
            raise UserError(f"{name}: no interval columns found: expected columns named by clock time "
                            "(00:00, 00:15, ...) or numbered (V00..V95); name them with --intervals "
                            f"FIRST..LAST (columns: {', '.join(cols[:12])}{', ...' if len(cols) > 12 else ''})")
    _whole_day(chosen, name)
    return chosen


def _detect(cols: list[str]) -> list[str]:
    """Columns named by clock time, else the largest run of one prefix with a number."""
    clock = [c for c in cols if _CLOCK.match(c)]
    if len(clock) >= MIN_INTERVALS:
        return sorted(clock, key=_clock_s)
    groups: dict[str, list[str]] = {}
    for c in cols:
        m = _NUMBERED.match(c)
        if m:
            groups.setdefault(m.group(1), []).append(c)
    best = max(groups.values(), key=len, default=[])
    return sorted(best, key=_number) if len(best) >= MIN_INTERVALS else []


def _number(c: str) -> int:
    m = _NUMBERED.match(c)
    assert m is not None
    return int(m.group(2))


def _clock_s(c: str) -> int:
    m = _CLOCK.match(c)
    assert m is not None
    return int(m.group(1)) * 3600 + int(m.group(2)) * 60 + int(m.group(3) or 0)


def _whole_day(cols: list[str], name: str) -> None:
    """Interval columns must split a day into equal intervals from midnight, each once."""
    n = len(cols)
    shown = f"{n} interval column(s) {cols[0]}..{cols[-1]}" if n else "no interval columns"
    if n == 0 or 86400 % n:
        raise UserError(f"{name}: {shown}, not a whole day; expected one column per interval of the "
                        "day, e.g. 96 of 15 min, 288 of 5 min or 24 of 1 hour")
    step = 86400 // n
    if all(_CLOCK.match(c) for c in cols):
        got = [_clock_s(c) for c in cols]
        want = list(range(0, 86400, step))
        if got != want:
            k = next(i for i, (g, w) in enumerate(zip(got, want)) if g != w)
            raise UserError(f"{name}: interval column {cols[k]!r} is not the start of interval {k + 1} "
                            f"of {n}; expected {n} columns from 00:00 every {step // 60} min, in order")
        return
    if all(_NUMBERED.match(c) for c in cols):
        numbers = [_number(c) for c in cols]
        first = numbers[0]
        if first not in (0, 1) or numbers != list(range(first, first + n)):
            raise UserError(f"{name}: {shown} are not numbered in order from 0 or 1; expected one column "
                            f"per interval of the day, {n} of {step // 60} min, each once")


def _date_column(raw: pd.DataFrame, intervals: list[str], named: str | None, name: str) -> str:
    cols = list(raw.columns)
    if named:
        if named not in cols:
            raise UserError(f"{name}: no date column {named!r}; name it with --date (columns: "
                            f"{', '.join(cols[:12])}{', ...' if len(cols) > 12 else ''})")
        return named
    rest = [c for c in cols if c not in intervals]
    by_name = [c for c in rest if c.lower() in _DATE_NAMES]
    if len(by_name) == 1:
        return by_name[0]
    raise UserError(f"{name}: no date column found; name it with --date (columns besides the intervals: "
                    f"{', '.join(rest)})")


def _keys(cols: list[str], keys: list[str] | None, date_col: str, intervals: list[str], name: str) -> list[str]:
    """The detector columns: named, else the one column left besides the date and the intervals."""
    rest = [c for c in cols if c != date_col and c not in intervals]
    if keys is not None:
        absent = [k for k in keys if k not in cols]
        if absent:
            raise UserError(f"{name}: no key column(s) {absent} (columns: {', '.join(rest)})")
        return keys
    if len(rest) <= 1:
        return rest
    raise UserError(f"{name}: which column names the detector? name it with --key (columns besides "
                    f"the date and the intervals: {', '.join(rest)})")


def _dates(col: pd.Series, where: str) -> pd.Series:
    """Calendar dates (naive midnights) of the date column; a row that is not a date is named."""
    text = col.astype(str).str.strip()
    day = None
    for dayfirst in (False, True):
        try:
            day = pd.to_datetime(text, dayfirst=dayfirst)
            break
        except (ValueError, TypeError):
            continue
    if day is None:
        day = pd.to_datetime(text, errors="coerce", format="mixed")
    bad = day.isna().to_numpy() | (day != day.dt.normalize()).to_numpy()
    if bad.any():
        r = int(np.flatnonzero(bad)[0])
        raise UserError(f"{where}: row {r} is {col.iat[r]!r}; expected a date (one row per detector and day)")
    return pd.Series(day.dt.tz_localize(None) if day.dt.tz is not None else day, index=col.index)


def _no_repeats(raw: pd.DataFrame, keys: list[str], day: pd.Series, date_col: str, name: str) -> None:
    """A detector-day row twice is refused: which copy holds the day's counts is not ours to guess."""
    frame = raw[keys].astype(str).assign(_day=day.to_numpy())
    dup = frame.duplicated(keep=False).to_numpy()
    if not dup.any():
        return
    rows = np.flatnonzero(dup)
    second = int(rows[frame.iloc[rows].duplicated().to_numpy()][0])
    first = int(rows[(frame.iloc[rows] == frame.iloc[second]).all(axis=1).to_numpy()][0])
    who = " ".join(f"{k} {raw[k].iat[second]!r}" for k in keys) or "the table"
    raise UserError(f"{name}: row {second} repeats row {first} ({who}, {date_col} {raw[date_col].iat[second]}); "
                    "expected one row per detector and day")


def _numbers(cells: pd.DataFrame, values: pd.DataFrame, name: str) -> None:
    """A cell that is neither blank nor a number is named: blanks are lost records, text is not."""
    blank = cells.isna() | cells.astype(str).apply(lambda c: c.str.strip()).isin(["", "nan", "NaN", "None"])
    bad = values.isna().to_numpy() & ~blank.to_numpy()
    if bad.any():
        r, c = (int(x[0]) for x in np.nonzero(bad))
        raise UserError(f"{name}: row {r} column {cells.columns[c]!r} is {cells.iat[r, c]!r}; expected a count "
                        "(or a blank cell for a lost record)")
