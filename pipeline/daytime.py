"""A local day as simulation time: its wall-clock "HH:MM" as seconds elapsed since local midnight.

Simulation time 0 is local midnight of the plan's day (`pipeline.sumo.programs`), and SUMO's clock
runs in elapsed seconds. On a clock-change day the day lasts 23 or 25 hours, so local 07:00 is not
25 200 s: after a spring-forward it is 21 600 s, after a fall-back 28 800 s. Plans keep local
wall-clock periods; this is where one of their times becomes simulation seconds.
"""

from __future__ import annotations

import datetime as dt
from dataclasses import dataclass

import pandas as pd

from pipeline.errors import UserError

WALL_DAY_S = 86_400   # a wall-clock day, 00:00..24:00, whatever the clocks do


@dataclass(frozen=True)
class LocalDay:
    """One calendar day in one IANA zone."""

    date: dt.date
    timezone: str

    @property
    def midnight(self) -> pd.Timestamp:
        """Local midnight, simulation time 0 (tz-aware)."""
        return _instant(self.date, 0, self.timezone)

    @property
    def length_s(self) -> int:
        """Seconds from this midnight to the next: 86 400, or 82 800 / 90 000 on a clock-change day."""
        return int((_instant(self.date + dt.timedelta(days=1), 0, self.timezone) - self.midnight).total_seconds())

    def wall_to_elapsed(self, wall_s: int) -> int:
        """Elapsed seconds at the wall-clock time `wall_s` seconds after 00:00 (0..86 400).

        A wall time the clocks skip (02:30 on a spring-forward day) is the instant they jump to; a
        repeated one (01:30 on a fall-back day) is its first occurrence; 24:00 is the day's end.
        """
        if not 0 <= wall_s <= WALL_DAY_S:
            raise ValueError(f"wall-clock time {wall_s} s is outside 00:00..24:00")
        if wall_s == WALL_DAY_S:
            return self.length_s
        return int((_instant(self.date, wall_s, self.timezone) - self.midnight).total_seconds())

    def seconds(self, hhmm: str) -> int:
        """Elapsed seconds after local midnight at the local clock time "HH:MM" ("24:00": the day's end)."""
        return self.wall_to_elapsed(wall_seconds(hhmm))

    def span_s(self, start: str, end: str) -> tuple[int, int]:
        """A local "HH:MM".."HH:MM" span as [begin, end) elapsed seconds of this day."""
        return self.seconds(start), self.seconds(end)

    def clock(self, elapsed_s: int) -> str:
        """The local clock's "HH:MM" `elapsed_s` seconds after midnight ("24:00" at the day's end);
        inside the repeated hour of a fall-back day the clock reads the same twice."""
        if elapsed_s == self.length_s:
            return "24:00"
        if not 0 <= elapsed_s < self.length_s:
            raise ValueError(f"{elapsed_s} s is outside the {self.length_s} s of {self.date} in {self.timezone}")
        t = (self.midnight + pd.Timedelta(seconds=elapsed_s)).tz_convert(self.timezone)
        return f"{t.hour:02d}:{t.minute:02d}"


def wall_seconds(hhmm: str) -> int:
    """Seconds after 00:00 on the clock face of "HH:MM" ("24:00" allowed); UserError otherwise."""
    h, sep, m = hhmm.partition(":")
    if not (sep and h.isdigit() and m.isdigit() and len(m) == 2 and int(m) < 60
            and int(h) * 60 + int(m) <= 24 * 60):
        raise UserError(f"time {hhmm!r}; expected a local clock time HH:MM between 00:00 and 24:00")
    return int(h) * 3600 + int(m) * 60


def local_day(day: dt.date | str, timezone: str) -> LocalDay:
    """The LocalDay of an ISO date string or a date (a plan's `target_date`, a run's day)."""
    if isinstance(day, str):
        try:
            day = dt.date.fromisoformat(day)
        except ValueError:
            raise UserError(f"date {day!r}; expected YYYY-MM-DD") from None
    return LocalDay(day, timezone)


def _instant(day: dt.date, wall_s: int, timezone: str) -> pd.Timestamp:
    # shift_forward: a skipped time is the jump itself; ambiguous=True: the first of a repeated time
    # (pandas takes the offset in force before the transition, in either hemisphere)
    naive = pd.Timestamp(dt.datetime.combine(day, dt.time(0)) + dt.timedelta(seconds=wall_s))
    return naive.tz_localize(timezone, ambiguous=True, nonexistent="shift_forward")
