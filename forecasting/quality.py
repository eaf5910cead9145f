"""Data checks and repair of the count history before it is forecast from.

Each check records findings {check, intersection_id, approach, movement, day, rows, detail,
action}; every repaired interval is re-estimated from the same weekday and slot of the window
and flagged `imputed`, so bad data is never silently used. Lost is not broken: a missing record
is a gap, imputed for the features but never learnt from, and only faulty counts (stuck, dead,
impossible, outliers) or too few well-counted days exclude a series from the model; it is then
served by a fallback (`forecasting.fallback`), and the run stops, naming them, only when the
excluded series carry more than a set share of the district's volume.
"""

from __future__ import annotations

import datetime as dt
import warnings
from zoneinfo import ZoneInfo

import numpy as np
import pandas as pd

from forecasting.cube import Cube, from_cube, to_cube
from pipeline.errors import UserError
from pipeline.schema import KEYS

MAX_BAD_SHARE = 0.25        # above this share of faulty intervals a series is excluded
MIN_MODEL_DAYS = 7          # well-counted days a series needs to be learnt (a week: the weekly lag)
RECENT_DAYS = 7             # a series with no well-counted day this recent has no lags to read
MODEL_DAY_SHARE = 0.5       # a day with this share of its intervals counted is one to learn from
LOST_NOTE_SHARE = 0.1       # a modelled series losing this share of its records gets a finding
MAX_UNUSABLE_VOLUME_SHARE = 0.2   # excluded series may carry at most this share of the volume
STUCK_HOURS = 2.0           # the same non-zero count this long is a frozen detector
DEAD_HOURS = 4.0            # zeros this long where traffic is expected: a dead detector
OUTLIER_FACTOR = 4.0        # a count this many times the slot's usual level (plus margin)
LANE_CAPACITY_MARGIN = 1.5  # counts above saturation flow x lanes x this are impossible

REQUIRED = [*KEYS, "interval_start", "count"]


def check_and_repair(counts: pd.DataFrame, district=None, network=None,
                     max_bad_share: float = MAX_BAD_SHARE,
                     max_unusable_share: float | None = None,
                     expected: pd.DataFrame | None = None) -> tuple[pd.DataFrame, list[dict]]:
    """Check a Counts history, impute what is bad, and return (repaired counts, findings).

    The repaired frame covers every usable key and interval of every local day in the history,
    with quality `imputed` where a value was re-estimated. A series past `max_bad_share` keeps
    only its good rows and gets an `unusable_series` finding naming its fallback; UserError when
    such series carry more than `max_unusable_share` of the volume (default: the district's
    `[data] max_unusable_volume_share`). `expected` (KEYS columns) names series that must be
    there: one with no row in the window is then excluded like any other, not lost silently.
    """
    data = getattr(district, "data", None)
    if max_unusable_share is None:
        max_unusable_share = getattr(data, "max_unusable_volume_share", MAX_UNUSABLE_VOLUME_SHARE)
    with warnings.catch_warnings():   # medians of all-missing slots are NaN on purpose
        warnings.simplefilter("ignore", RuntimeWarning)
        return _check_and_repair(counts, district, network, max_bad_share, max_unusable_share,
                                 getattr(data, "off_grid", "refuse"), expected)


def _check_and_repair(counts: pd.DataFrame, district, network, max_bad_share: float,
                      max_unusable_share: float, off_grid: str,
                      expected: pd.DataFrame | None) -> tuple[pd.DataFrame, list[dict]]:
    missing = [c for c in REQUIRED if c not in counts.columns]
    if missing:
        raise UserError(f"counts lack column(s) {missing}; expected {REQUIRED}")
    tz = getattr(district, "timezone", "UTC") or "UTC"
    counts = counts.copy()
    if "interval_s" not in counts:
        raise UserError("counts lack column 'interval_s'")
    if counts["interval_s"].nunique() != 1:
        raise UserError(f"counts mix intervals {sorted(counts['interval_s'].unique())}; one interval expected")
    if "quality" not in counts:
        counts["quality"] = "ok"
    findings: list[dict] = []
    counts = snap_off_grid(counts, off_grid, tz, findings)
    counts = _duplicates(counts, tz, findings)
    once = _single_copies(counts, tz, findings)
    counts, impossible = _impossible(counts, tz, district, network, findings)
    keys = None
    if expected is not None:
        keys = (pd.concat([expected[KEYS], counts[KEYS]]).astype(str).drop_duplicates()
                .sort_values(KEYS).reset_index(drop=True))
    cube = to_cube(counts, tz, keys=keys)
    bad = np.zeros(cube.values.shape, dtype=bool)
    lost = _gaps(cube, impossible, findings, bad)
    _clock_changes(cube, findings)
    _stuck(cube, findings, bad)
    _dead(cube, findings, bad)
    _outliers(cube, findings, bad)
    bad |= impossible_mask(cube, impossible)
    absent = _absent_days(cube, impossible)
    unusable = _exclude_unusable(cube, bad, lost, max_bad_share, max_unusable_share, ~absent,
                                 district, network, findings)
    repaired = _impute(cube, bad)
    repaired.values[:, absent] = np.nan
    # an excluded series keeps its good rows only: its own-profile fallback reads them
    repaired.values[unusable] = np.where(bad[unusable], np.nan, cube.values[unusable])
    repaired.imputed[unusable] = False
    out = from_cube(repaired, {"count": repaired.values,
                               "imputed": repaired.imputed.astype(float)})
    out = out[out["count"].notna()].reset_index(drop=True)
    out["count"] = np.rint(out["count"]).astype(np.int32)
    out["quality"] = np.where(out.pop("imputed") > 0, "imputed", "ok")
    if not once.empty:   # both copies read the slot, which holds the counted one
        hit = _row_keys(out).isin(_row_keys(once))
        out.loc[hit, "quality"] = "imputed"
    return out, findings


def _finding(check: str, key: tuple | None, day, rows: int, detail: str, action: str) -> dict:
    k = key or (None, None, None)
    return {"check": check, "intersection_id": k[0], "approach": k[1], "movement": k[2],
            "day": None if day is None else str(day), "rows": int(rows), "detail": detail,
            "action": action}


def _local_day(ts: pd.Series, tz: str) -> pd.Series:
    return pd.Series(pd.DatetimeIndex(ts).tz_convert(ZoneInfo(tz)).date, index=ts.index)


def grid_offset(ts: pd.Series, tz: str, interval_s: int) -> np.ndarray:
    """Seconds each timestamp lies past the start of its local interval (0 on the grid)."""
    local = pd.DatetimeIndex(ts).tz_convert(ZoneInfo(tz))
    secs = np.asarray(local.hour * 3600 + local.minute * 60 + local.second, dtype=np.int64)
    return secs % interval_s


def snap_off_grid(counts: pd.DataFrame, policy: str, tz: str, findings: list[dict]) -> pd.DataFrame:
    """Counts off the interval grid: refused ("refuse"), or moved to the nearest interval with a
    finding ("snap"); a snapped count whose interval already has an on-grid count is dropped
    and named, never averaged into it."""
    interval_s = int(counts["interval_s"].iloc[0])
    off = grid_offset(counts["interval_start"], tz, interval_s)
    if not off.any():
        return counts
    where = np.flatnonzero(off)
    first = counts.iloc[where[0]]
    local = pd.Timestamp(first["interval_start"]).tz_convert(tz)
    if policy != "snap":
        raise UserError(f"counts: {where.size} interval start(s) off the {interval_s // 60}-minute grid, "
                        f"the first {_key_text(tuple(first[KEYS]))} at {local:%Y-%m-%d %H:%M:%S} local; "
                        "expected starts on the grid, or set [data] off_grid = \"snap\" to move each "
                        "to its nearest interval")
    shift = np.where(off >= interval_s / 2, interval_s - off, -off)
    moved = counts.copy()
    moved["interval_start"] = moved["interval_start"] + pd.to_timedelta(shift, unit="s")
    on_grid = counts.iloc[np.flatnonzero(off == 0)][[*KEYS, "interval_start"]]
    taken = moved.iloc[where][[*KEYS, "interval_start"]].merge(on_grid.assign(_taken=True), how="left",
                                                               on=[*KEYS, "interval_start"])["_taken"]
    clash = np.zeros(len(counts), dtype=bool)
    clash[where] = taken.fillna(False).to_numpy(dtype=bool)
    flagged = moved.iloc[where].assign(day=_local_day(moved["interval_start"].iloc[where], tz),
                                       clash=clash[where])
    for (i, a, m, day), g in flagged.groupby([*KEYS, "day"], sort=True):
        n_clash = int(g["clash"].sum())
        findings.append(_finding("off_grid", (i, a, m), day, len(g),
                                 f"{len(g)} count(s) off the {interval_s // 60}-minute grid",
                                 f"snapped to the nearest interval; {n_clash} dropped where that "
                                 "interval already had an on-grid count" if n_clash else
                                 "snapped to the nearest interval"))
    return moved[~clash].reset_index(drop=True)


def _duplicates(counts: pd.DataFrame, tz: str, findings: list[dict]) -> pd.DataFrame:
    cols = [*KEYS, "interval_start"]
    dup = counts.duplicated(cols, keep=False)
    if not dup.any():
        return counts
    d = counts[dup].copy()
    d["day"] = _local_day(d["interval_start"], tz)
    for (i, a, m, day), g in d.groupby([*KEYS, "day"], sort=True):
        per = g.groupby("interval_start")["count"]
        differ = int((per.nunique() > 1).sum())
        findings.append(_finding("duplicate_interval", (i, a, m), day, len(g) - per.ngroups,
                                 f"{per.ngroups} interval(s) reported more than once, {differ} with "
                                 "different counts", "kept one row per interval, the mean of the copies; "
                                 "differing copies flagged imputed"))
    agg = counts.groupby(cols, sort=False).agg(count=("count", "mean"), n=("count", "nunique"),
                                               interval_s=("interval_s", "first"),
                                               quality=("quality", "first")).reset_index()
    agg.loc[agg["n"] > 1, "quality"] = "imputed"
    return agg.drop(columns="n")


def _row_keys(frame: pd.DataFrame) -> pd.MultiIndex:
    """(series, UTC second) of each row, comparable whatever the timestamps' unit."""
    secs = pd.DatetimeIndex(frame["interval_start"]).as_unit("s").asi8
    return pd.MultiIndex.from_arrays([*(frame[k].astype(str).to_numpy() for k in KEYS), secs])


def _single_copies(counts: pd.DataFrame, tz: str, findings: list[dict]) -> pd.DataFrame:
    """Fall-back days whose repeated hour a series counted once (an export with the same
    intervals every day): the absent copy is a gap, a finding, and its rows come out imputed."""
    from forecasting.cube import day_intervals, local_day_and_slot
    interval_s = int(counts["interval_s"].iloc[0])
    counted = counts[counts["quality"] != "missing"]
    have = _row_keys(counted)
    lost = []
    for day in sorted(set(_local_day(counted["interval_start"], tz))):
        starts = day_intervals(day, tz, interval_s)
        if len(starts) * interval_s <= 86400:
            continue
        _, slot = local_day_and_slot(pd.Series(starts), tz, interval_s)
        twice = pd.Series(slot).duplicated(keep=False).to_numpy()
        rep = pd.DataFrame({"interval_start": starts[twice], "slot": slot[twice]})
        keys = counted.loc[counted["interval_start"].isin(rep["interval_start"]), KEYS].drop_duplicates()
        grid = keys.merge(rep, how="cross")
        grid["n"] = _row_keys(grid).isin(have)
        per_slot = grid.groupby([*KEYS, "slot"])["n"].transform("sum")
        absent = grid[~grid["n"] & (per_slot > 0)]
        for key, g in absent.groupby(KEYS, sort=True):
            local = pd.DatetimeIndex(g["interval_start"]).tz_convert(ZoneInfo(tz))
            findings.append(_finding("gap", tuple(key), day, len(g),
                                     f"the repeated hour {local.min():%H:%M}-{local.max():%H:%M} (the clocks "
                                     f"fall back) counted once: {len(g)} interval(s) of its other copy missing",
                                     "imputed from the counted copy of the same clock time"))
        lost.append(absent[[*KEYS, "interval_start"]])
    return pd.concat(lost, ignore_index=True) if lost else counts.iloc[:0][[*KEYS, "interval_start"]]


def _impossible(counts, tz, district, network, findings) -> tuple[pd.DataFrame, pd.DataFrame]:
    """Negative counts, and counts above what the movement's lanes can carry."""
    interval_h = float(counts["interval_s"].iloc[0]) / 3600
    sat = getattr(getattr(district, "signal", None), "saturation_flow_vphpl", 1800)
    lanes = np.full(len(counts), 4.0)   # no network: allow a wide four-lane movement
    if network is not None:
        n_lanes = pd.DataFrame([(i, a, m, max(1, len(inter.movement_lanes(a, m))))
                                for i, inter in network.intersections.items() for a, m in inter.exit_edges],
                               columns=[*KEYS, "lanes"])
        lanes = (counts[KEYS].astype(str).merge(n_lanes, how="left", on=KEYS)["lanes"]
                 .fillna(4).to_numpy(dtype=float))
    cap = lanes * sat * interval_h * LANE_CAPACITY_MARGIN
    bad = (counts["count"] < 0) | (counts["count"] > cap)
    if not bad.any():
        return counts, counts.iloc[:0]
    b = counts[bad].assign(day=_local_day(counts.loc[bad, "interval_start"], tz), cap=cap[bad.to_numpy()])
    for (i, a, m, day), g in b.groupby([*KEYS, "day"], sort=True):
        findings.append(_finding("impossible_value", (i, a, m), day, len(g),
                                 f"counts {sorted(g['count'].astype(int).unique())[:5]} outside 0.."
                                 f"{int(g['cap'].iloc[0])} (lane capacity)", "imputed"))
    return counts[~bad], counts[bad]


def impossible_mask(cube: Cube, removed: pd.DataFrame) -> np.ndarray:
    """Cells of the cube whose rows were removed as impossible."""
    mask = np.zeros(cube.values.shape, dtype=bool)
    if removed.empty:
        return mask
    from forecasting.cube import local_day_and_slot
    day, slot = local_day_and_slot(removed["interval_start"], cube.timezone, cube.interval_s)
    s = pd.MultiIndex.from_frame(cube.keys[KEYS]).get_indexer(pd.MultiIndex.from_frame(removed[KEYS]))
    pos = {d: n for n, d in enumerate(cube.days)}
    d = day.map(pos).to_numpy()
    mask[s, d.astype(int), slot] = True
    return mask


def _per_day(cube: Cube, mask: np.ndarray, check: str, detail, action: str, findings: list[dict]):
    """One finding per series and day that has flagged cells."""
    for s, d in zip(*np.nonzero(mask.any(axis=2))):
        key = tuple(cube.keys.iloc[s][KEYS])
        findings.append(_finding(check, key, cube.days[d], int(mask[s, d].sum()), detail(s, d), action))


def _absent_days(cube: Cube, impossible: pd.DataFrame) -> np.ndarray:
    """Days with no row at all (a weekday-only export, a lost partition): [D] bool."""
    seen = ~np.isnan(cube.values) | impossible_mask(cube, impossible)
    return ~seen.any(axis=(0, 2))


def _gaps(cube: Cube, impossible: pd.DataFrame, findings: list[dict], bad: np.ndarray) -> np.ndarray:
    """Intervals with no record (lost, not faulty): a finding per series and day, imputed; the mask."""
    absent = _absent_days(cube, impossible)
    for d in np.flatnonzero(absent):
        findings.append(_finding("missing_day", None, cube.days[d], 0, "no counts at all for the day",
                                 "left out: not imputed, its lags read as unknown"))
    gap = np.isnan(cube.values) & ~impossible_mask(cube, impossible) & ~absent[None, :, None]
    _per_day(cube, gap, "gap", lambda s, d: f"{int(gap[s, d].sum())} of {cube.slots} intervals "
             "missing or marked missing", "imputed from the same weekday and slot", findings)
    bad |= gap
    return gap


def _runs(x: np.ndarray):
    """(start, length, value) of runs of equal consecutive values in a 1-D array (NaN breaks runs)."""
    if x.size == 0:
        return
    change = np.ones(x.size, dtype=bool)
    change[1:] = ~(x[1:] == x[:-1])
    starts = np.flatnonzero(change)
    lengths = np.diff(np.append(starts, x.size))
    for s, n in zip(starts, lengths):
        yield s, n, x[s]


def _flag_runs(cube: Cube, check: str, keep, detail: str, action: str, findings, bad) -> None:
    flat = cube.values.reshape(len(cube.keys), -1)
    mask: np.ndarray = np.zeros(flat.shape, dtype=bool)
    for s in range(flat.shape[0]):
        for start, n, v in _runs(flat[s]):
            if not np.isnan(v) and keep(s, start, n, v):
                mask[s, start:start + n] = True
    mask = mask.reshape(cube.values.shape)
    _per_day(cube, mask, check, lambda s, d: detail.format(n=int(mask[s, d].sum()),
             v=int(np.nanmax(cube.values[s, d][mask[s, d]]))), action, findings)
    bad |= mask


def _stuck(cube: Cube, findings: list[dict], bad: np.ndarray) -> None:
    """The same non-zero count for hours: real counts fluctuate, a frozen detector does not."""
    n_min = max(4, int(STUCK_HOURS * 3600 / cube.interval_s))
    _flag_runs(cube, "stuck_detector",
               lambda s, start, n, v: v > 0 and (n >= n_min and v >= 5 or n >= 2 * n_min),
               "count frozen at {v} for {n} intervals", "imputed", findings, bad)


def _dead(cube: Cube, findings: list[dict], bad: np.ndarray) -> None:
    """Zeros for hours where the slot usually carries traffic."""
    n_min = max(4, int(DEAD_HOURS * 3600 / cube.interval_s))
    weekend = cube.weekdays() >= 5
    # a day of nothing but zeros is not a usual day: a detector dead on most of the window
    # would otherwise make zeros its usual level and hide its own death
    alive = np.where((np.nansum(cube.values, axis=2) > 0)[:, :, None], cube.values, np.nan)
    with np.errstate(all="ignore"):   # usual level by day type: Sunday mornings are quiet
        usual = np.stack([np.nan_to_num(np.nanmedian(alive[:, weekend == w], axis=1))
                          if (weekend == w).any() else np.zeros(cube.values.shape[::2])
                          for w in (False, True)])                      # [2, S, T]
    T = cube.slots

    def dead(s, start, n, v):
        if v != 0 or n < n_min:
            return False
        cells = np.arange(start, start + n)
        expected = usual[weekend[cells // T].astype(int), s, cells % T].sum()
        return expected >= max(20.0, n * 0.5)   # all zeros with 20 expected: Poisson odds ~e^-20
    _flag_runs(cube, "dead_detector", dead, "zero counts for {n} intervals where traffic is usual",
               "imputed", findings, bad)
    # zeros over days on end have no usual level to compare with: no movement of a signalised
    # junction carries nothing for a whole day and more
    flat = cube.values.reshape(len(cube.keys), -1)
    measured = ~np.isnan(flat)
    silent = (np.nansum(flat, axis=1) == 0) & (measured.sum(axis=1) >= cube.slots * 2)
    mask = np.zeros(flat.shape, dtype=bool)
    mask[silent] = measured[silent]
    mask = mask.reshape(cube.values.shape) & ~bad
    _per_day(cube, mask, "dead_detector", lambda s, d: "zero counts all day, and on every day of the window",
             "imputed", findings)
    bad |= mask


def _outliers(cube: Cube, findings: list[dict], bad: np.ndarray) -> None:
    """Spikes far above the slot's usual level and its own neighbours."""
    with np.errstate(all="ignore"):
        usual = np.nanmedian(cube.values, axis=1, keepdims=True)     # [S, 1, T]
        mad = np.nanmedian(np.abs(cube.values - usual), axis=1, keepdims=True)
        level = np.maximum(usual, 1.0)
        spike = (cube.values > OUTLIER_FACTOR * level + 20) & (cube.values > usual + 10 * 1.4826 * mad + 10)
    spike &= ~bad
    _per_day(cube, spike, "outlier", lambda s, d: f"{int(spike[s, d].sum())} count(s) up to "
             f"{int(np.nanmax(cube.values[s, d][spike[s, d]]))}, over {OUTLIER_FACTOR:g}x the slot's usual level",
             "imputed", findings)
    bad |= spike


def _clock_changes(cube: Cube, findings: list[dict]) -> None:
    """Days whose local clock changes (the district's DST rules): intervals are mapped by local time."""
    tz = ZoneInfo(cube.timezone)
    for day in cube.days:
        a = dt.datetime.combine(day, dt.time(0), tzinfo=tz)
        b = dt.datetime.combine(day + dt.timedelta(days=1), dt.time(0), tzinfo=tz)
        hours = (b.astimezone(dt.UTC) - a.astimezone(dt.UTC)).total_seconds() / 3600
        if hours != 24:
            findings.append(_finding("clock_change", None, day, 0, f"local day has {hours:g} hours",
                                     "intervals read by local time of day; a repeated hour is averaged"))
    _shifted_clocks(cube, findings)


def _shifted_clocks(cube: Cube, findings: list[dict]) -> None:
    """An intersection whose daily profile moves by a whole hour from one day on: a controller
    clock that changed (or missed a change). Reported, not shifted: which side is right is the
    engineer's call, and the model's lags absorb a consistent shift within a week."""
    per_hour = 3600 // cube.interval_s
    if per_hour < 1 or len(cube.days) < 8:
        return
    groups = cube.keys.groupby("intersection_id").indices
    for inter, idx in groups.items():
        prof = np.nan_to_num(np.nansum(cube.values[idx], axis=0))    # [D, T]
        weekend = cube.weekdays() >= 5
        refs = {w: np.median(prof[weekend == w], axis=0) for w in (False, True) if (weekend == w).any()}
        best: list[int] = []
        for d in range(len(cube.days)):
            ref = refs[weekend[d]]
            err = {k: np.abs(np.roll(prof[d], -k * per_hour) - ref).sum() for k in (-1, 0, 1)}
            best.append(min(err, key=lambda k: err[k]) if ref.sum() > 0 and err[0] > 1.15 * min(err.values()) else 0)
        for start, n, k in _runs(np.array(best).astype(float)):
            if k != 0 and n >= 3:     # a lasting shift, not one odd day
                days = [str(cube.days[d]) for d in range(start, start + n)]
                findings.append(_finding("clock_change", (inter, None, None), days[0], int(n),
                                         f"daily profile shifted {int(k):+d} h on {n} day(s) "
                                         f"({days[0]}..{days[-1]}): controller clock changed?",
                                         "reported; counts kept as recorded"))


def _exclude_unusable(cube: Cube, bad: np.ndarray, lost: np.ndarray, max_bad_share: float, max_share: float,
                      present: np.ndarray, district, network, findings: list[dict]) -> np.ndarray:
    """Series the model cannot learn from: [S] bool. Lost records are not faults: a series is
    unusable past `max_bad_share` of faulty intervals (stuck, dead, impossible, outlier), or with
    too few well-counted days to learn from, or none in its last week. Each gets a finding with
    its fallback and its share of the district's volume (estimated for the day after the
    history); UserError when together they carry more than `max_share` of it."""
    from forecasting.fallback import UNUSABLE, fill, unseen_slots
    if not present.any():
        raise UserError("no counts in the history window")
    S = len(cube.keys)
    faulty = (bad & ~lost)[:, present]
    fault_share = faulty.reshape(S, -1).mean(axis=1)
    share = bad[:, present].reshape(S, -1).mean(axis=1)     # faulty or lost: what it lacks
    counted = ~np.isnan(cube.values[:, present]) & ~faulty
    good = counted.mean(axis=2) >= MODEL_DAY_SHARE                       # [S, D present]
    n_days = int(present.sum())
    need = min(MIN_MODEL_DAYS, max(1, n_days // 2))
    recent = min(RECENT_DAYS, n_days)
    few = good.sum(axis=1) < need
    silent = ~good[:, -recent:].any(axis=1)
    unusable = (fault_share > max_bad_share) | few | silent
    lost_share = lost[:, present].reshape(S, -1).mean(axis=1)
    for s in np.flatnonzero(~unusable & (lost_share >= LOST_NOTE_SHARE)):
        f = _finding("lost_records", tuple(cube.keys.iloc[s][KEYS]), None, int(lost[s].sum()),
                     f"{lost_share[s]:.0%} of its intervals have no record, {fault_share[s]:.0%} are faulty",
                     "kept in the model: learnt from the counts that exist, the lost ones imputed for its features")
        f.update(lost_share=round(float(lost_share[s]), 4))
        findings.append(f)
    if not unusable.any():
        return unusable
    clean = np.where(bad, np.nan, cube.values)
    measured = Cube(cube.keys, cube.days, cube.interval_s, cube.timezone, clean, cube.imputed)
    target = cube.days[-1] + dt.timedelta(days=1)
    same = np.array([(d.weekday() >= 5) == (target.weekday() >= 5) for d in cube.days]) & present
    rows = clean[:, same] if same.any() else clean[:, present]
    with np.errstate(all="ignore"):
        typical = np.nan_to_num(np.nanmedian(rows, axis=1))                 # [S, T]
    planes = {q: typical.copy() for q in ("p10", "p50", "p90")}
    served = fill(cube.keys, unusable, planes, measured, target, network,
                  getattr(district, "incumbent_additional", None),
                  getattr(getattr(district, "signal", None), "saturation_flow_vphpl", 1800))
    volume = planes["p50"].sum(axis=1)
    unknown = np.zeros(len(volume), dtype=bool)
    for s in np.flatnonzero(unusable):
        if served[int(s)] == "none":       # no estimate: the little it counted is all we know of it
            unknown[s] = bool(np.isnan(clean[s]).all())
            with np.errstate(all="ignore"):
                volume[s] = float(np.nan_to_num(np.nanmean(clean[s]))) * cube.slots
    total = max(float(volume.sum()), 1e-9)
    names = []
    for s in np.flatnonzero(unusable):
        key = tuple(cube.keys.iloc[s][KEYS])
        days = [str(cube.days[d]) for d in np.flatnonzero(bad[s].mean(axis=1) > 0.25)]
        span = f"{days[0]}..{days[-1]}" if len(days) > 2 else ", ".join(days) or "scattered"
        unseen = unseen_slots(measured, int(s), target) if served[int(s)] == "own_profile" else 0
        why = (f"{fault_share[s]:.0%} of intervals faulty" if fault_share[s] > max_bad_share else
               f"counted well on {int(good[s].sum())} of {n_days} days, fewer than the {need} the model needs"
               if few[s] else f"no well-counted day in the last {recent}")
        f = _finding(UNUSABLE, key, None, int(bad[s].sum()),
                     f"{why}; {share[s]:.0%} of intervals faulty or lost (days {span}); " +
                     ("its volume is unknown: no good count in the window" if unknown[s] else
                      f"about {volume[s] / total:.1%} of the district's volume"),
                     (f"excluded from the model; forecast from {SERVED_BY[served[int(s)]]}" +
                      (f"; {unseen} of its {cube.slots} slots never counted on those days, read from the "
                       "slots beside them" if unseen else ""))
                     if served[int(s)] != "none" else "excluded from the model; no fallback: not forecast")
        f.update(fallback=served[int(s)], bad_share=round(float(share[s]), 4),
                 volume_share=None if unknown[s] else round(float(volume[s] / total), 4),
                 volume_limit=max_share)
        findings.append(f)
        names.append(f"{_key_text(key)} ({why}; days {span})")
    carried = float(volume[unusable].sum() / total)
    if carried > max_share:
        more = f" and {len(names) - 8} more" if len(names) > 8 else ""
        raise UserError(f"unusable series carry {carried:.0%} of the district's counted volume, over the "
                        f"limit of {max_share:.0%} ([data] max_unusable_volume_share): "
                        f"{'; '.join(names[:8])}{more}; repair these detectors or raise the limit")
    return unusable


SERVED_BY = {"own_profile": "its own weekday profile over its good days",
             "neighbours": "flow conservation with its upstream signal",
             "design": "the incumbent's capacity at the district's degree of saturation", "none": ""}


def _key_text(key: tuple) -> str:
    return " ".join(str(v) for v in key if v not in (None, "", "-"))


def _impute(cube: Cube, bad: np.ndarray) -> Cube:
    """Fill bad cells with the median of the same weekday and slot, else of the slot, else 0."""
    clean = np.where(bad, np.nan, cube.values)
    filled = clean.copy()
    wd = cube.weekdays()
    with np.errstate(all="ignore"):
        all_days = np.nanmedian(clean, axis=1)                        # [S, T]
        for w in np.unique(wd):
            cols = np.flatnonzero(wd == w)
            same = np.nanmedian(clean[:, cols], axis=1)               # [S, T]
            fill = np.where(np.isnan(same), all_days, same)
            for d in cols:
                filled[:, d] = np.where(bad[:, d], fill, clean[:, d])
    filled = np.nan_to_num(filled)
    return Cube(cube.keys, cube.days, cube.interval_s, cube.timezone, filled, cube.imputed | bad)
