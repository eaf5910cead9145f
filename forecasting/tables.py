"""Any long count table (CSV or parquet: key columns, a timestamp, a value) as a Counts frame.

This is how the forecaster reads data that comes without a district: the key columns join into
one series id (intersection_id; approach and movement are '-'), naive timestamps are local
wall-clock time in the table's zone (the repeated hour of a fall-back day is read in file
order, first the earlier), aware ones are converted; the interval is inferred and must be
regular, and a count off its grid is refused or snapped, never merged silently.
"""

from __future__ import annotations

import re
from pathlib import Path
from zoneinfo import ZoneInfo

import numpy as np
import pandas as pd

from pipeline.errors import UserError
from pipeline.schema import KEYS, NO_KEY

_OFFSET = re.compile(r"(?:Z|[+-]\d{2}(?::?\d{2})?)$", re.IGNORECASE)
MAX_NOTES = 5           # gap lines printed per table before "and N more"


def read_table(path: Path | str, keys: list[str] | None = None, time_col: str | None = None,
               value_col: str | None = None, timezone: str = "UTC", off_grid: str = "refuse",
               nonexistent: str = "drop") -> pd.DataFrame:
    """Read a CSV/parquet long table and return it in the Counts columns (quality 'ok').

    What the reader noticed and how the run goes on (gaps, snapped counts) is in `attrs["notes"]`.
    """
    path = Path(path)
    raw = read_raw(path)
    return counts_from_table(raw, keys, time_col, value_col, str(path), timezone, off_grid, nonexistent)


def read_raw(path: Path) -> pd.DataFrame:
    """A CSV or parquet file as it is, column names stripped; an unreadable one is a UserError."""
    if not path.is_file():
        raise UserError(f"{path}: file not found")
    try:
        raw = (pd.read_parquet(path) if path.suffix.lower() in (".parquet", ".pq")
               else pd.read_csv(path, encoding="utf-8-sig"))   # utf-8-sig: exports that start with a BOM
    except Exception as exc:
        raise UserError(f"{path}: not a readable CSV or parquet table ({exc})") from None
    raw.columns = [str(c).strip() for c in raw.columns]
    return raw


def counts_from_table(raw: pd.DataFrame, keys: list[str] | None = None, time_col: str | None = None,
                      value_col: str | None = None, name: str = "table", timezone: str = "UTC",
                      off_grid: str = "refuse", nonexistent: str = "drop",
                      labels: pd.Series | None = None) -> pd.DataFrame:
    """Map a long table's columns onto the Counts contract; errors name the column and fix.

    `nonexistent` is what becomes of counts at local times the spring-forward skips: "drop",
    "shift" (read at the offset before the change) or "refuse"; zeros there are always dropped.
    `labels` names each row in messages where the table was reshaped from another one.
    """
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
    raw = raw.reset_index(drop=True)
    series = pd.Series("all", index=raw.index)
    if keys:   # column by column: a row-wise join costs minutes on a month of detector counts
        series = raw[keys[0]].astype(str)
        for k in keys[1:]:
            series = series + "/" + raw[k].astype(str)
    notes: list[str] = []
    ts = parse_timestamps(raw[time_col], name if labels is not None else f"{name}: column {time_col!r}",
                          timezone, series, nonexistent, raw[value_col], notes, labels)
    value = pd.to_numeric(raw[value_col], errors="coerce")
    if (value.isna() & raw[value_col].notna()).mean() > 0.5:   # blanks are lost records, not text
        raise UserError(f"{name}: column {value_col!r} is mostly not numbers; expected counts")
    out = pd.DataFrame({"intersection_id": series.to_numpy(), "approach": NO_KEY, "movement": NO_KEY,
                        "interval_start": ts.to_numpy(), "count": value.to_numpy()})
    if keys == KEYS:   # movement counts keep their own keys
        for k in KEYS:
            out[k] = raw[k].astype(str).to_numpy()
    out = out.dropna(subset=["interval_start"])
    interval_s = infer_interval(out, name)
    out = _off_grid(out, interval_s, timezone, off_grid, f"{name}: column {time_col!r}", notes)
    out["interval_s"] = np.int32(interval_s)
    out["quality"] = np.where(out["count"].isna(), "missing", "ok")
    out["count"] = out["count"].fillna(0)
    out["interval_start"] = pd.DatetimeIndex(out["interval_start"]).as_unit("s")
    out = _full_days(out.sort_values([*KEYS, "interval_start"], ignore_index=True), interval_s, timezone)
    notes += _gaps(out, interval_s, timezone, name)
    out.attrs["notes"] = notes
    return out


def parse_timestamps(col: pd.Series, where: str, timezone: str = "UTC",
                     series: pd.Series | None = None, nonexistent: str = "refuse",
                     value: pd.Series | None = None, notes: list[str] | None = None,
                     labels: pd.Series | None = None) -> pd.Series:
    """Timestamps as UTC. Naive ones are wall-clock time in `timezone`: a time the spring-forward
    skips is dropped (NaT), shifted or refused as `_skipped_times` says, the repeated fall-back
    hour is read in order per series (earlier first). A column mixing naive and aware values is
    refused, naming a row of each."""
    if pd.api.types.is_datetime64_any_dtype(col):
        ts = pd.Series(col, index=col.index)
    else:
        text = col.astype(str).str.strip()
        aware = text.str.contains(_OFFSET) & text.str.contains(r"\d[T ]\d|\d:\d", regex=True)
        if aware.any() and not aware.all():
            a, n = int(np.flatnonzero(aware)[0]), int(np.flatnonzero(~aware)[0])
            raise UserError(f"{where}: row {n} is {text.iat[n]!r}, naive, but row {a} is {text.iat[a]!r}, "
                            "with a UTC offset; expected one kind in the whole column")
        ts = None
        for dayfirst in (False, True):
            try:
                ts = pd.to_datetime(text, dayfirst=dayfirst, utc=bool(aware.any()))
                break
            except (ValueError, TypeError):
                continue
        if ts is None:
            ts = pd.to_datetime(text, errors="coerce", format="mixed", utc=bool(aware.any()))
            if ts.isna().mean() > 0.05:
                raise UserError(f"{where} is not timestamps (e.g. {col.iloc[0]!r}); expected date and time")
        ts = pd.Series(ts, index=col.index)
    if ts.dt.tz is not None:
        return ts.dt.tz_convert("UTC")
    return _localize(ts, timezone, where, series, nonexistent, value, notes, labels)


def _localize(ts: pd.Series, timezone: str, where: str, series: pd.Series | None,
              nonexistent: str = "refuse", value: pd.Series | None = None,
              notes: list[str] | None = None, labels: pd.Series | None = None) -> pd.Series:
    """Naive wall-clock times in `timezone` as UTC, across both clock changes of the year."""
    tz = ZoneInfo(timezone)
    group = series if series is not None else pd.Series(0, index=ts.index)
    # a repeated local time is the earlier (summer-time) one the first time a series has it
    first = group.groupby([group, ts]).cumcount().to_numpy() == 0
    local = pd.DatetimeIndex(ts).tz_localize(tz, ambiguous=first, nonexistent="NaT")
    skipped = local.isna() & ts.notna().to_numpy()
    utc = pd.Series(local.tz_convert("UTC"), index=ts.index)
    if skipped.any():
        utc = _skipped_times(ts, utc, skipped, timezone, where, nonexistent, value, notes, labels)
    return utc


def _skipped_times(ts: pd.Series, utc: pd.Series, skipped: np.ndarray, timezone: str, where: str,
                   policy: str, value: pd.Series | None, notes: list[str] | None,
                   labels: pd.Series | None = None) -> pd.Series:
    """Rows at local times the spring-forward skips. Exports that write every interval of every
    day pad that hour, usually with zeros: zeros (or blanks) are dropped with a note; counts are
    dropped, read at the UTC offset in force before the change ("shift"), or refused."""
    held = (pd.to_numeric(value, errors="coerce").fillna(0).to_numpy()[skipped] if value is not None
            else np.zeros(int(skipped.sum())))
    rows = np.flatnonzero(skipped)
    total = float(held.sum())
    day_of = ts.iloc[rows].dt.date.to_numpy()
    name = (lambda r: f"row {r}") if labels is None else (lambda r: str(labels.iat[r]))
    if total and policy == "refuse":
        r = int(rows[np.flatnonzero(held)[0]])
        raise UserError(f"{where}: {name(r)} is {ts.iat[r]}, a local time that does not exist in {timezone} "
                        f"(the clocks skip it in spring), and {rows.size} such row(s) hold {total:g} "
                        "vehicles; expected local wall-clock times, timestamps with a UTC offset, or "
                        "[data] nonexistent_times = \"drop\" or \"shift\" (--nonexistent-times)")
    shift = bool(total) and policy == "shift"
    if shift:   # fold=0 on a time in the gap takes the offset before the change (PEP 495)
        tz = ZoneInfo(timezone)
        utc = utc.copy()
        utc.iloc[rows] = [pd.Timestamp(t.to_pydatetime().replace(tzinfo=tz, fold=0)).tz_convert("UTC")
                          for t in ts.iloc[rows]]
    for day in sorted(set(day_of)):
        on = day_of == day
        r, t = rows[on], ts.iloc[rows[on]]
        listed = ", ".join(name(x) for x in r[:4]) + (f" and {r.size - 4} more" if r.size > 4 else "")
        what = (f"{where}: {r.size} row(s) at {t.min():%H:%M}-{t.max():%H:%M} on {day}, local times that "
                f"do not exist in {timezone} (the clocks skip them in spring; {listed}), hold "
                f"{float(held[on].sum()):g} vehicles")
        if not total:
            how = "dropped: the export pads the skipped hour"
        elif shift:
            how = ("read at the UTC offset before the change, so 02:15 is 03:15 where the clocks jump "
                   "an hour ([data] nonexistent_times = \"shift\"); where that is an interval the table "
                   "already has, the data checks keep the mean of the two")
        else:
            how = ("dropped ([data] nonexistent_times = \"drop\"; \"shift\" reads them at the offset "
                   "before the change, \"refuse\" stops)")
        if notes is not None:
            notes.append(f"{what}; {how}")
    return utc


def infer_interval(counts: pd.DataFrame, name: str) -> int:
    """The table's regular interval in seconds: the usual step between one series' timestamps."""
    step_parts: list[np.ndarray] = []
    for _, g in counts.groupby(KEYS, sort=False):
        t = np.unique(pd.DatetimeIndex(g["interval_start"]).as_unit("s").asi8)
        step_parts.append(np.diff(t))
    steps = np.concatenate(step_parts) if step_parts else np.array([], dtype=np.int64)
    if steps.size == 0:
        raise UserError(f"{name}: fewer than two timestamps per series; cannot infer the interval")
    values, freq = np.unique(steps, return_counts=True)
    interval = int(values[np.argmax(freq)])
    if interval <= 0 or 86400 % interval:
        raise UserError(f"{name}: irregular interval: the usual step between timestamps is {interval} s, "
                        "which does not divide a day; expected a regular interval such as 5 min, 15 min "
                        "or 1 hour")
    return interval


def _off_grid(out: pd.DataFrame, interval_s: int, timezone: str, policy: str, where: str,
              notes: list[str]) -> pd.DataFrame:
    """Counts whose start is off the local interval grid: refused, or snapped with a note."""
    from forecasting.quality import grid_offset, snap_off_grid
    off = grid_offset(out["interval_start"], timezone, interval_s)
    if not off.any():
        return out
    r = int(np.flatnonzero(off)[0])
    row = out.index[r]
    local = pd.Timestamp(out["interval_start"].iat[r]).tz_convert(timezone)
    if policy != "snap":
        raise UserError(f"{where}: row {row} is {local:%Y-%m-%d %H:%M:%S} local, {int(off[r]) // 60} min "
                        f"{int(off[r]) % 60} s off the {interval_s // 60}-minute grid; expected interval "
                        "starts on the grid, or --off-grid snap to move each count to its nearest interval")
    findings: list[dict] = []
    snapped = snap_off_grid(out.assign(interval_s=np.int32(interval_s), quality="ok"), "snap", timezone, findings)
    for f in findings:
        notes.append(f"{where}: {f['intersection_id']} {f['day']}: {f['detail']}; {f['action']}")
    return snapped.drop(columns=["interval_s", "quality"])


def _gaps(counts: pd.DataFrame, interval_s: int, timezone: str, name: str) -> list[str]:
    """One line per stretch of missing intervals inside a series (the checks impute them)."""
    lines = []
    for key, g in counts.groupby(KEYS, sort=True):
        sid = " ".join(k for k in key if k != NO_KEY)
        t = pd.DatetimeIndex(g["interval_start"]).as_unit("s")
        step = np.diff(t.asi8)
        for k in np.flatnonzero(step > interval_s):
            a = (t[k] + pd.Timedelta(seconds=interval_s)).tz_convert(timezone)
            b = t[k + 1].tz_convert(timezone)
            last = t[k].tz_convert(timezone).tz_localize(None) + pd.Timedelta(seconds=interval_s)
            if b.tz_localize(None) == last and a.tz_localize(None) < last:   # the clock went back
                lines.append(f"{name}: series {sid}: the repeated hour of {a:%Y-%m-%d} (the clocks fall "
                             f"back) comes once, read as its first copy; the other copy, "
                             f"{int(step[k] // interval_s) - 1} intervals from {a:%H:%M}, is a gap, imputed "
                             "from the counted copy")
                continue
            lines.append(f"{name}: series {sid}: no counts from {a:%Y-%m-%d %H:%M} to {b:%H:%M} local "
                         f"({int(step[k] // interval_s) - 1} intervals of {interval_s // 60} min); "
                         "imputed from the same weekday and slot")
    if len(lines) > MAX_NOTES:
        lines = lines[:MAX_NOTES] + [f"{name}: and {len(lines) - MAX_NOTES} more gap(s), imputed the same way"]
    return lines


def _full_days(counts: pd.DataFrame, interval_s: int, timezone: str) -> pd.DataFrame:
    """Drop a partial first or last local day (an export cut mid-day is not a day of traffic)."""
    day = pd.DatetimeIndex(counts["interval_start"]).tz_convert(timezone).date
    per_day = pd.Series(day).value_counts().sort_index()
    n_series = counts[KEYS].drop_duplicates().shape[0]
    full = per_day >= 0.5 * n_series * 86400 // interval_s
    keep = per_day.index[full.cummax() & full[::-1].cummax()[::-1]]
    return counts[pd.Series(day).isin(keep).to_numpy()].reset_index(drop=True)


NEIGHBOUR_COLUMNS = (("from_detector", "to_detector"), ("from", "to"))


def read_neighbours(path: Path | str, series: set[str]) -> tuple[tuple[str, str], ...]:
    """An adjacency list (CSV or parquet: a row per pair of connected series, columns
    from_detector and to_detector, or from and to) as pairs of the table's series ids; the
    model reads each pair in both directions. Pairs naming a series the table lacks are left
    out; UserError when the file has neither column pair or names none of the series."""
    path = Path(path)
    raw = read_raw(path)
    cols = next(((a, b) for a, b in NEIGHBOUR_COLUMNS if a in raw.columns and b in raw.columns), None)
    if cols is None:
        raise UserError(f"{path}: no neighbour columns; expected " +
                        " or ".join(f"{a!r} and {b!r}" for a, b in NEIGHBOUR_COLUMNS) +
                        f" (columns: {', '.join(raw.columns)})")
    ends = raw[list(cols)].dropna()
    ids = [_ids(ends[c]) for c in cols]
    pairs = sorted({(a, b) for a, b in zip(*ids) if a != b})
    known = tuple((a, b) for a, b in pairs if a in series and b in series)
    if not known:
        named = sorted({i for p in pairs for i in p})
        raise UserError(f"{path}: none of its {len(pairs)} pair(s) joins two series of the counts "
                        f"(it names e.g. {', '.join(named[:3]) or 'nothing'}; the counts have e.g. "
                        f"{', '.join(sorted(series)[:3])}); expected the counts' key values")
    return known


def _ids(col: pd.Series) -> list[str]:
    """Ids as the counts' keys read them: whole numbers without a trailing '.0'."""
    if pd.api.types.is_float_dtype(col) and bool((col == col.round()).all()):
        col = col.astype("int64")
    return col.astype(str).str.strip().tolist()
