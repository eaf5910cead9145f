"""Spatio-temporal features, declared as transforms of the days *before* a target day.

Each transform receives a `DayContext` whose `past` holds only the days strictly before the
target day, so a feature for day D cannot read day D: the day-ahead forecast is built exactly
like every training row. Calendar features read the target date itself, which is known ahead.
"""

from __future__ import annotations

import datetime as dt
import warnings
from collections.abc import Callable
from dataclasses import dataclass, field

import holidays as holidays_lib
import numpy as np
import pandas as pd

from forecasting.cube import Cube
from pipeline.errors import UserError
from pipeline.schema import KEYS


@dataclass
class DayContext:
    """What a transform may read for one target day: the past, the calendar, the road graph."""

    past: np.ndarray            # [S, d, T], days before the target only
    past_days: list[dt.date]
    target: dt.date
    calendar: Calendar
    group: np.ndarray           # [S] intersection index of each series
    upstream: np.ndarray        # [S] intersection index feeding the series' approach, -1 if none
    n_groups: int
    near: np.ndarray = field(default_factory=lambda: np.zeros((2, 0), dtype=np.int64))
    # [2, E] (series, neighbour series) pairs: the roads each series connects to

    def lag(self, k: int) -> np.ndarray:
        """The same slot k days before the target (NaN when the history is shorter)."""
        if self.past.shape[1] >= k:
            return self.past[:, -k]
        return np.full((self.past.shape[0], self.past.shape[2]), np.nan)

    def mean_over(self, mask: np.ndarray) -> np.ndarray:
        """Mean of each slot over the past days selected by a boolean mask."""
        if not mask.any():
            return np.full((self.past.shape[0], self.past.shape[2]), np.nan)
        sel = self.past[:, mask]
        n = np.sum(~np.isnan(sel), axis=1)
        return np.where(n > 0, np.nansum(sel, axis=1) / np.maximum(n, 1), np.nan)

    def workday(self, day: dt.date) -> bool:
        return self.calendar.day_type(day) == 0

    def weekday_mask(self, weekday: int) -> np.ndarray:
        return np.array([d.weekday() == weekday and d not in self.calendar.holidays for d in self.past_days],
                        dtype=bool)

    def daytype_mask(self, same_weekday: bool = False) -> np.ndarray:
        """Past days of the target's day type (and weekday): a working Sunday is a working day."""
        kind = self.calendar.day_type(self.target)
        return np.array([self.calendar.day_type(d) == kind and (not same_weekday or d.weekday() ==
                         self.target.weekday()) for d in self.past_days], dtype=bool)

    def group_sum(self, plane: np.ndarray) -> np.ndarray:
        """Sum of a [S, T] plane over the series of each intersection: [G, T]."""
        out = np.zeros((self.n_groups, plane.shape[1]))
        np.add.at(out, self.group, np.nan_to_num(plane))
        return out

    def district_sum(self, plane: np.ndarray, like: np.ndarray | None = None) -> np.ndarray:
        """Sum of a [S, T] plane over every series, on the cells where `like` (default: the plane
        itself) is known too: two district totals compared this way cover the same detectors."""
        known = ~np.isnan(plane) if like is None else ~np.isnan(plane) & ~np.isnan(like)
        return np.where(known, plane, 0.0).sum(axis=0)

    def near_sum(self, plane: np.ndarray) -> np.ndarray:
        """Each series gets the sum of a [S, T] plane over its neighbours (NaN counts as 0)."""
        out = np.zeros(plane.shape)
        np.add.at(out, self.near[0], np.nan_to_num(plane[self.near[1]]))
        return out

    def has_near(self) -> np.ndarray:
        """[S] bool: the series has a neighbour."""
        return np.bincount(self.near[0], minlength=self.past.shape[0]) > 0

    def upstream_of(self, plane: np.ndarray) -> np.ndarray:
        """Each series gets its upstream intersection's total of a [S, T] plane (NaN if none)."""
        g = self.group_sum(plane)
        out = np.full(plane.shape, np.nan)
        has = self.upstream >= 0
        out[has] = g[self.upstream[has]]
        return out


@dataclass(frozen=True)
class Transform:
    """A named feature: a function of the day context giving one value per `per` unit."""

    name: str
    fn: Callable[[DayContext], np.ndarray]
    doc: str
    per: str = "series-slot"    # "series-slot" [S, T], "series" [S], "slot" [T], "day" scalar


def _smooth(plane: np.ndarray, k: int = 1) -> np.ndarray:
    """Mean of each slot and its k neighbours either side: a profile with less count noise."""
    padded = np.pad(plane, ((0, 0), (k, k)), mode="edge")
    T = plane.shape[1]
    return np.nanmean(np.stack([padded[:, i:i + T] for i in range(2 * k + 1)]), axis=0)


def _quarter_hour(c: DayContext) -> int:
    """Slots within 15 minutes either side for sub-quarter-hour data (noisy); none at 15 min and above."""
    interval_s = 86400 // c.past.shape[2]
    return 900 // interval_s if interval_s < 900 else 0


def _profile_smooth(c: DayContext, plane: np.ndarray) -> np.ndarray:
    """A profile with its slot-to-slot count noise averaged out: a mean of a few days' counts
    scatters by slot about as much as it rises into a peak. Below 15-minute data, the mean of
    the 15 minutes either side; at 15 minutes, a quarter of each neighbouring slot; coarser
    data (an hour holds the peak itself) as it is."""
    interval_s = 86400 // plane.shape[1]
    if interval_s != 900:
        return _smooth(plane, _quarter_hour(c))
    return quarter_neighbours(plane)


def quarter_neighbours(plane: np.ndarray) -> np.ndarray:
    """Each 15-minute slot as half itself and a quarter of each neighbour ([S, T], NaN-tolerant:
    a slot unknown with both its neighbours stays NaN, without a warning)."""
    padded = np.pad(plane, ((0, 0), (1, 1)), mode="edge")
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)
        return np.nanmean(np.stack([plane, plane, padded[:, :-2], padded[:, 2:]]), axis=0)


def _daily_total(c: DayContext, days_back: range) -> np.ndarray:
    """Mean daily total of each series over the given days back (1 = yesterday)."""
    d = c.past.shape[1]
    idx = [d - k for k in days_back if d - k >= 0]
    if not idx:
        return np.full(c.past.shape[0], np.nan)
    with np.errstate(all="ignore"):
        per_day = np.nanmean(c.past[:, idx], axis=2) * c.past.shape[2]
        return np.nanmean(per_day, axis=1)


def _yesterday_vs_usual(c: DayContext) -> np.ndarray:
    """Yesterday's total over the usual total of its weekday, on the slots both know: is this week
    running slow or busy? NaN, not 0, when yesterday has no counts or was a holiday (not a trend)."""
    if c.past.shape[1] < 2 or c.past_days[-1] in c.calendar.holidays:
        return np.full(c.past.shape[0], np.nan)
    y = c.past_days[-1]
    mask = c.weekday_mask(y.weekday())
    mask[-1] = False
    if not mask.any():
        return np.full(c.past.shape[0], np.nan)
    usual, last = c.mean_over(mask), c.past[:, -1]
    both = ~np.isnan(usual) & ~np.isnan(last)
    return _ratio(np.where(both, last, 0).sum(axis=1), np.where(both, usual, 0).sum(axis=1))


def _ratio(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """a over b, NaN where b is not positive."""
    with np.errstate(all="ignore"):
        return np.where(b > 0, a / np.where(b > 0, b, 1.0), np.nan)


def _profile(c: DayContext) -> np.ndarray:
    """The target's same-type-and-weekday profile, smoothed: what the model's level is built from."""
    return _profile_smooth(c, c.mean_over(c.daytype_mask(same_weekday=True)))


def _lag_1d_vs_usual(c: DayContext) -> np.ndarray:
    """Yesterday's slot over yesterday's usual weekday slot (both smoothed): ran it busy or slow?"""
    if c.past.shape[1] < 2:
        return np.full((c.past.shape[0], c.past.shape[2]), np.nan)
    mask = c.weekday_mask(c.past_days[-1].weekday())
    mask[-1] = False
    k = max(_quarter_hour(c), 1)
    return _ratio(_smooth(c.lag(1), k), _smooth(c.mean_over(mask), k))


def _median_over(c: DayContext, mask: np.ndarray) -> np.ndarray:
    """Median of each slot over the selected past days: one odd day does not move it."""
    if not mask.any():
        return np.full((c.past.shape[0], c.past.shape[2]), np.nan)
    return np.nanmedian(c.past[:, mask], axis=1)


def _weekday_median(c: DayContext) -> np.ndarray:
    """Median over past days of the target's type and weekday, smoothed like the profile."""
    return _profile_smooth(c, _median_over(c, c.daytype_mask(same_weekday=True)))


MIDWEEK = (1, 2, 3)         # Tuesday to Thursday: one commuter pattern, so their days pool


def _midweek_median(c: DayContext) -> np.ndarray:
    """Median over past days of the target's type whose weekday is in its group (Tuesday to
    Thursday pooled, other weekdays alone): three times the days behind a midweek profile."""
    kind, wd = c.calendar.day_type(c.target), c.target.weekday()
    group = MIDWEEK if wd in MIDWEEK else (wd,)
    mask = np.array([c.calendar.day_type(d) == kind and d.weekday() in group for d in c.past_days], dtype=bool)
    return _profile_smooth(c, _median_over(c, mask))


def _usual_of(c: DayContext, back: int) -> np.ndarray:
    """The usual slot of the day `back` days before the target: the mean of the other past days
    of its weekday (holidays left out), so a day is never its own usual."""
    day = c.past_days[-back]
    mask = c.weekday_mask(day.weekday())
    mask[-back] = False
    return c.mean_over(mask)


def _district_day_vs_usual(c: DayContext, back: int) -> np.ndarray:
    """The whole district's total on the day `back` days before the target over its usual total
    on the cells both know: the district's busy-or-slow factor. One count per day, pooled over
    every series, so one detector's noise barely moves it; NaN when that day is a holiday."""
    if c.past.shape[1] <= back or c.past_days[-back] in c.calendar.holidays:
        return np.array([np.nan])
    last, usual = c.past[:, -back], _usual_of(c, back)
    return _ratio(np.array([c.district_sum(last, usual).sum()]), np.array([c.district_sum(usual, last).sum()]))


def _district_lag_1d_vs_usual(c: DayContext) -> np.ndarray:
    """The district's slot yesterday over its usual slot (15 minutes either side): a spell that
    sits in one part of the day (a closure, a school run) across every series."""
    if c.past.shape[1] < 2:
        return np.full(c.past.shape[2], np.nan)
    last, usual = c.past[:, -1], _usual_of(c, 1)
    k = max(_quarter_hour(c), 1)
    a, b = c.district_sum(last, usual)[None], c.district_sum(usual, last)[None]
    return _ratio(_smooth(a, k), _smooth(b, k))[0]


def _group_lag_1d_vs_usual(c: DayContext) -> np.ndarray:
    """The series' intersection (every movement of it) yesterday over its usual, per slot: the
    neighbours' yesterday, scale-free so one tree reads every intersection."""
    if c.past.shape[1] < 2:
        return np.full((c.past.shape[0], c.past.shape[2]), np.nan)
    last, usual = c.past[:, -1], _usual_of(c, 1)
    known = ~np.isnan(last) & ~np.isnan(usual)
    k = max(_quarter_hour(c), 1)
    a, b = c.group_sum(np.where(known, last, np.nan)), c.group_sum(np.where(known, usual, np.nan))
    return _ratio(_smooth(a, k), _smooth(b, k))[c.group]


def _near_ratio(c: DayContext, last: np.ndarray, usual: np.ndarray, per_slot: bool) -> np.ndarray:
    """The neighbours' counts over their usual counts, on the cells both know: per series and
    slot (15 minutes either side), or per series over the whole day; NaN without neighbours."""
    known = ~np.isnan(last) & ~np.isnan(usual)
    a, b = c.near_sum(np.where(known, last, 0.0)), c.near_sum(np.where(known, usual, 0.0))
    if per_slot:
        k = max(_quarter_hour(c), 1)
        ratio = _ratio(_smooth(a, k), _smooth(b, k))
        return np.where(c.has_near()[:, None], ratio, np.nan)
    return np.where(c.has_near(), _ratio(a.sum(axis=1), b.sum(axis=1)), np.nan)


def _near_day_vs_usual(c: DayContext, back: int) -> np.ndarray:
    """The neighbours' total on the day `back` days before the target over their usual total:
    whether the roads around the series ran busy or slow (a closure, an event, a diversion).
    A neighbour's deviation is its own and the series' noise is not in it. NaN on a holiday."""
    S = c.past.shape[0]
    if c.past.shape[1] <= back or c.past_days[-back] in c.calendar.holidays:
        return np.full(S, np.nan)
    return _near_ratio(c, c.past[:, -back], _usual_of(c, back), per_slot=False)


def _near_lag_1d_vs_usual(c: DayContext) -> np.ndarray:
    """The neighbours' slot the day before over their usual slot: where in the day they ran off."""
    if c.past.shape[1] < 2:
        return np.full((c.past.shape[0], c.past.shape[2]), np.nan)
    return _near_ratio(c, c.past[:, -1], _usual_of(c, 1), per_slot=True)


def _near_recent_vs_profile(c: DayContext, days: int = 7) -> np.ndarray:
    """The neighbours' last `days` days against what their weekdays' usual expected: a level that
    drifted on the roads around the series (roadworks, a diversion onto or off them)."""
    return np.where(c.has_near(), _ratio(*_recent_and_usual(c, days, c.near_sum)), np.nan)


def _last_k_weekdays(c: DayContext, k: int) -> np.ndarray:
    """Mean of the slot over the last k past days of the target's type and weekday."""
    mask = c.daytype_mask(same_weekday=True)
    keep = np.flatnonzero(mask)[-k:]
    last = np.zeros_like(mask)
    last[keep] = True
    return c.mean_over(last)


def _district_profile(c: DayContext, same_weekday: bool = True) -> np.ndarray:
    """Each series' own mean level times the district's pooled shape of the target's day type
    (and weekday): every detector's days estimate one time-of-day curve, far less noisy than any
    one series' few days where the series share a pattern (detectors of one road), a poor level
    where they do not. The level is the series' own: its mean over the same days."""
    own = c.mean_over(c.daytype_mask(same_weekday=same_weekday))
    pooled = c.mean_over(c.daytype_mask())                            # every day of the type: the share
    scale = np.nanmean(pooled, axis=1)                                # [S]
    full = ~np.isnan(own).any(axis=1) & ~np.isnan(pooled).any(axis=1) & (scale > 0)
    if not full.any():
        return np.full(own.shape, np.nan)
    shape = own[full].sum(axis=0) / scale[full].sum()                 # volume-weighted mean shape
    return _profile_smooth(c, scale[:, None] * shape[None])


def _recent_vs_profile(c: DayContext, days: int = 7) -> np.ndarray:
    """The series' total over its last `days` past days against what their weekdays' usual
    slots expected, on the cells both know: a level that has drifted (roadworks, a season)."""
    return _ratio(*_recent_and_usual(c, days))


def _recent_and_usual(c: DayContext, days: int, over=None) -> tuple[np.ndarray, np.ndarray]:
    """Per series, the counts of its last `days` past days (holidays left out) and what their
    weekdays' usual slots expected, on the cells both know; `over` sums them over other series
    first (the neighbours)."""
    S = c.past.shape[0]
    got, expected = np.zeros(S), np.zeros(S)
    for back in range(1, min(days, c.past.shape[1] - 1) + 1):
        if c.past_days[-back] in c.calendar.holidays:
            continue
        last, usual = c.past[:, -back], _usual_of(c, back)
        known = ~np.isnan(last) & ~np.isnan(usual)
        seen, wanted = np.where(known, last, 0.0), np.where(known, usual, 0.0)
        if over is not None:
            seen, wanted = over(seen), over(wanted)
        got += seen.sum(axis=1)
        expected += wanted.sum(axis=1)
    return got, expected


def _recent(c: DayContext, days: int) -> np.ndarray:
    """Past days within the last `days` days."""
    return np.arange(c.past.shape[1]) >= c.past.shape[1] - days


TRANSFORMS: tuple[Transform, ...] = (
    Transform("lag_1d", lambda c: c.lag(1), "same slot, the day before"),
    Transform("lag_7d", lambda c: c.lag(7), "same slot, same weekday last week"),
    Transform("lag_1d_smooth", lambda c: _smooth(c.lag(1)), "the day before, mean of slot and its neighbours"),
    Transform("weekday_mean", lambda c: c.mean_over(c.weekday_mask(c.target.weekday())),
              "mean of the same weekday and slot over the window (holidays left out)"),
    Transform("daytype_mean", lambda c: c.mean_over(c.daytype_mask()),
              "mean of the slot over past days of the same type (working day, weekend, holiday)"),
    Transform("daytype_weekday_mean", lambda c: c.mean_over(c.daytype_mask(same_weekday=True)),
              "mean of the slot over past days of the same type and weekday"),
    Transform("daytype_weekday_smooth", lambda c: _profile_smooth(
                  c, c.mean_over(c.daytype_mask(same_weekday=True))),
              "the same-type-and-weekday profile with its slot noise smoothed out (_profile_smooth)"),
    Transform("weekday_smooth", lambda c: _profile_smooth(c, c.mean_over(c.weekday_mask(c.target.weekday()))),
              "the same-weekday profile with its slot noise smoothed out (_profile_smooth)"),
    Transform("slot_mean_7d", lambda c: c.mean_over(np.arange(c.past.shape[1]) >= c.past.shape[1] - 7),
              "mean of the slot over the last 7 days"),
    Transform("total_1d", lambda c: _daily_total(c, range(1, 2)), "the day before's total", "series"),
    Transform("total_7d", lambda c: _daily_total(c, range(1, 8)), "mean daily total, last 7 days", "series"),
    Transform("trend_7d", lambda c: _daily_total(c, range(1, 8)) / _daily_total(c, range(8, 15)),
              "last 7 days' mean daily total over the 7 days before: growth or decline", "series"),
    Transform("yesterday_vs_usual", _yesterday_vs_usual, "the day before against its weekday's usual total", "series"),
    Transform("upstream_lag_1d", lambda c: c.upstream_of(c.lag(1)),
              "upstream intersection's total in the slot, the day before"),
    Transform("upstream_weekday_mean", lambda c: c.upstream_of(c.mean_over(c.weekday_mask(c.target.weekday()))),
              "upstream intersection's same-weekday mean in the slot"),
    Transform("lag_14d", lambda c: c.lag(14), "same slot, same weekday two weeks back"),
    Transform("weekday_median", lambda c: _median_over(c, c.weekday_mask(c.target.weekday())),
              "median of the same weekday and slot (robust to one odd day)"),
    Transform("daytype_weekday_median", _weekday_median,
              "median of the slot over past days of the same type and weekday, smoothed like the profile"),
    Transform("daytype_midweek_median", _midweek_median,
              "median of the slot over past days of the same type, Tuesday to Thursday pooled"),
    Transform("median_mix", lambda c: (_weekday_median(c) + _midweek_median(c)) / 2,
              "mean of the same-weekday and the midweek-pooled medians: two estimates of one profile"),
    Transform("daytype_smooth", lambda c: _profile_smooth(c, c.mean_over(c.daytype_mask())),
              "the whole day type's profile with its slot noise smoothed out (_profile_smooth)"),
    Transform("weekday_recent", lambda c: c.mean_over(c.weekday_mask(c.target.weekday()) & _recent(c, 14)),
              "mean of the same weekday and slot over the last two weeks only"),
    Transform("lag_1d_vs_usual", _lag_1d_vs_usual, "the day before's slot against its weekday's usual slot"),
    Transform("lag_7d_vs_profile", lambda c: _ratio(c.lag(7), _profile(c)),
              "last week's slot against the profile the level is built from"),
    Transform("daytype_vs_profile", lambda c: _ratio(c.mean_over(c.daytype_mask()), _profile(c)),
              "the whole day type's slot mean against the same-weekday profile"),
    Transform("weekday_last3", lambda c: _last_k_weekdays(c, 3),
              "mean of the slot over the last three past days of the target's type and weekday"),
    Transform("district_profile", _district_profile,
              "the series' mean level times the district's pooled same-weekday shape"),
    Transform("district_daytype_profile", lambda c: _district_profile(c, same_weekday=False),
              "the series' mean level times the district's pooled shape of the whole day type"),
    Transform("district_mix", lambda c: (_district_profile(c) + _district_profile(c, same_weekday=False)) / 2,
              "mean of the district-shaped weekday and day-type levels: more days behind one curve"),
    Transform("district_vs_profile", lambda c: _ratio(_district_profile(c), _profile(c)),
              "the district-shaped level against the series' own profile: where its shape differs"),
    Transform("recent_vs_profile", _recent_vs_profile,
              "the series' last 7 days against their weekdays' usual: a drifted level", "series"),
    Transform("district_yesterday_vs_usual", lambda c: _district_day_vs_usual(c, 1),
              "the whole district's day before against its usual total", "day"),
    Transform("district_lastweek_vs_usual", lambda c: _district_day_vs_usual(c, 7),
              "the whole district's same weekday last week against its usual total", "day"),
    Transform("district_lag_1d_vs_usual", _district_lag_1d_vs_usual,
              "the district's slot the day before against its usual slot", "slot"),
    Transform("group_lag_1d_vs_usual", _group_lag_1d_vs_usual,
              "the series' intersection's slot the day before against its usual: the neighbours' yesterday"),
    Transform("near_yesterday_vs_usual", lambda c: _near_day_vs_usual(c, 1),
              "the neighbouring roads' day before against their usual total", "series"),
    Transform("near_lastweek_vs_usual", lambda c: _near_day_vs_usual(c, 7),
              "the neighbouring roads' same weekday last week against their usual total", "series"),
    Transform("near_lag_1d_vs_usual", _near_lag_1d_vs_usual,
              "the neighbouring roads' slot the day before against their usual slot"),
    Transform("near_recent_vs_profile", _near_recent_vs_profile,
              "the neighbouring roads' last 7 days against their weekdays' usual: a drifted level", "series"),
    Transform("slot", lambda c: np.arange(c.past.shape[2], dtype=float), "time of day (slot index)", "slot"),
    Transform("weekday", lambda c: np.array([c.target.weekday()], dtype=float), "day of week of the target", "day"),
    Transform("day_type", lambda c: np.array([float(c.calendar.day_type(c.target))]),
              "working day 0, weekend 1, holiday 2 (working weekends and bridge days included)", "day"),
    Transform("workday", lambda c: np.array([float(c.workday(c.target))]), "target is a working day", "day"),
    Transform("day_type_1d", lambda c: np.array([float(c.calendar.day_type(c.target - dt.timedelta(days=1)))]),
              "day type of the day before (its lag is atypical when it differs)", "day"),
    Transform("day_type_7d", lambda c: np.array([float(c.calendar.day_type(c.target - dt.timedelta(days=7)))]),
              "day type of the same day last week", "day"),
)
FEATURES = [t.name for t in TRANSFORMS] + KEYS   # KEYS enter as categoricals: series identity


@dataclass(frozen=True)
class Calendar:
    """Public holidays and the weekend days a country makes working days (China's swaps)."""

    holidays: frozenset[dt.date]
    weekend_workdays: frozenset[dt.date]

    def off(self, day: dt.date) -> bool:
        return day in self.holidays or (day.weekday() >= 5 and day not in self.weekend_workdays)

    def day_type(self, day: dt.date) -> int:
        """0 working day, 1 weekend, 2 holiday; a day off between two holidays is a holiday."""
        if day in self.holidays:
            return 2
        if not self.off(day):
            return 0
        one = dt.timedelta(days=1)
        return 2 if (day - one) in self.holidays and (day + one) in self.holidays else 1


def holiday_calendar(country: str, days: list[dt.date]) -> Calendar:
    """The district's country calendar over the years the days span (empty without a country)."""
    if not country:
        return Calendar(frozenset(), frozenset())
    years = sorted({d.year for d in days} | {days[0].year - 1, days[-1].year + 1})
    try:
        cal = holidays_lib.country_holidays(country, years=years)
    except NotImplementedError as exc:
        raise UserError(f"country {country!r} has no public-holiday calendar in the holidays "
                        "library; use an ISO 3166 code such as 'CN' or 'US'") from exc
    return Calendar(frozenset(cal), frozenset(getattr(cal, "weekend_workdays", ()) or ()))


@dataclass
class Graph:
    """Series-to-intersection and upstream links, and neighbour pairs; empty when the table has
    no road network and no adjacency list."""

    group: np.ndarray
    upstream: np.ndarray
    n_groups: int
    near: np.ndarray = field(default_factory=lambda: np.zeros((2, 0), dtype=np.int64))

    @classmethod
    def of(cls, keys: pd.DataFrame, network=None, neighbours: tuple[tuple[str, str], ...] = ()) -> Graph:
        """`neighbours` pairs intersection (series) ids whose roads connect, in either direction:
        every series of one is a neighbour of every series of the other; ids not in the table
        are left out."""
        ids = sorted(keys["intersection_id"].unique())
        index = {i: n for n, i in enumerate(ids)}
        group = keys["intersection_id"].map(index).to_numpy()
        upstream = np.full(len(keys), -1)
        if network is not None:
            for n, (i, a) in enumerate(zip(keys["intersection_id"], keys["approach"])):
                u = network.upstream(i, a) if i in network.intersections else None
                upstream[n] = index.get(u, -1) if u else -1
        members: dict[str, list[int]] = {}
        for n, i in enumerate(keys["intersection_id"].astype(str)):
            members.setdefault(i, []).append(n)
        pairs = {(s, t) for a, b in neighbours if a != b for x, y in ((a, b), (b, a))
                 for s in members.get(str(x), []) for t in members.get(str(y), [])}
        near = np.array(sorted(pairs), dtype=np.int64).T.reshape(2, -1)
        return cls(group, upstream, len(ids), near)


def day_features(cube: Cube, day_pos: int, target: dt.date, hol: Calendar,
                 graph: Graph, categories: dict[str, list[str]]) -> pd.DataFrame:
    """Feature rows [S*T] for `target`, reading only the cube's days before position `day_pos`."""
    ctx = DayContext(cube.values[:, :day_pos], cube.days[:day_pos], target, hol,
                     graph.group, graph.upstream, graph.n_groups, graph.near)
    S, T = cube.values.shape[0], cube.slots
    cols: dict[str, np.ndarray] = {}
    with np.errstate(all="ignore"), warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)   # means of all-missing slots are NaN on purpose
        for t in TRANSFORMS:
            a = np.asarray(t.fn(ctx), dtype=float)
            plane = {"series-slot": lambda a=a: a,
                     "series": lambda a=a: np.repeat(a[:, None], T, axis=1),
                     "slot": lambda a=a: np.repeat(a[None, :], S, axis=0),
                     "day": lambda a=a: np.full((S, T), a.reshape(-1)[0])}[t.per]()
            cols[t.name] = np.where(np.isfinite(plane), plane, np.nan).reshape(-1)
    frame = pd.DataFrame(cols)
    for k in KEYS:
        frame[k] = pd.Categorical(np.repeat(cube.keys[k].to_numpy(), T), categories=categories[k])
    return frame
