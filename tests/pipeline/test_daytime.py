"""Local wall-clock times of clock-change days as simulation seconds after local midnight."""

from __future__ import annotations

import datetime as dt

import pytest

from pipeline.daytime import LocalDay, local_day, wall_seconds
from pipeline.errors import UserError

H = 3600
MELBOURNE, NEW_YORK = "Australia/Melbourne", "America/New_York"


@pytest.mark.parametrize("zone, day, length", [
    (NEW_YORK, dt.date(2026, 3, 8), 23 * H),       # spring forward 02:00 -> 03:00
    (NEW_YORK, dt.date(2026, 11, 1), 25 * H),      # fall back 02:00 -> 01:00
    (MELBOURNE, dt.date(2026, 10, 4), 23 * H),     # spring forward 02:00 -> 03:00
    (MELBOURNE, dt.date(2026, 4, 5), 25 * H),      # fall back 03:00 -> 02:00
    (NEW_YORK, dt.date(2026, 3, 9), 24 * H),
    ("Asia/Shanghai", dt.date(2026, 3, 8), 24 * H),
])
def test_day_length_and_24_00(zone, day, length):
    d = LocalDay(day, zone)
    assert d.length_s == length
    assert d.seconds("24:00") == length
    assert d.seconds("00:00") == 0


def test_new_york_spring_forward():
    d = LocalDay(dt.date(2026, 3, 8), NEW_YORK)
    assert d.seconds("01:59") == H + 59 * 60
    assert d.seconds("02:00") == 2 * H     # skipped: the instant the clocks jump to (03:00 EDT)
    assert d.seconds("02:30") == 2 * H
    assert d.seconds("03:00") == 2 * H
    assert d.seconds("07:00") == 6 * H
    assert d.seconds("23:45") == 22 * H + 45 * 60


def test_new_york_fall_back():
    d = LocalDay(dt.date(2026, 11, 1), NEW_YORK)
    assert d.seconds("01:30") == H + 30 * 60   # repeated: its first occurrence (EDT)
    assert d.seconds("02:00") == 3 * H         # the hour 01:00-02:00 ran twice
    assert d.seconds("07:00") == 8 * H
    assert d.span_s("23:00", "24:00") == (24 * H, 25 * H)


def test_melbourne_fall_back():
    d = LocalDay(dt.date(2026, 4, 5), MELBOURNE)
    assert d.seconds("02:00") == 2 * H         # first 02:00 (AEDT), before the clocks go back at 03:00
    assert d.seconds("02:30") == 2 * H + 30 * 60
    assert d.seconds("03:00") == 4 * H
    assert d.seconds("07:00") == 8 * H


def test_melbourne_spring_forward():
    d = LocalDay(dt.date(2026, 10, 4), MELBOURNE)
    assert d.seconds("02:30") == 2 * H         # skipped: the jump to 03:00 AEDT
    assert d.seconds("03:00") == 2 * H
    assert d.seconds("07:00") == 6 * H
    assert d.midnight.isoformat() == "2026-10-04T00:00:00+10:00"


def test_ordinary_day_is_the_clock_face():
    d = local_day("2026-06-15", NEW_YORK)
    assert [d.seconds(t) for t in ("00:15", "07:00", "17:45")] == [15 * 60, 7 * H, 17 * H + 45 * 60]


@pytest.mark.parametrize("bad", ["7", "07:60", "24:15", "25:00", "07-00", ""])
def test_bad_clock_time_is_one_user_error(bad):
    with pytest.raises(UserError, match="expected a local clock time HH:MM"):
        wall_seconds(bad)


def test_bad_date_is_one_user_error():
    with pytest.raises(UserError, match="expected YYYY-MM-DD"):
        local_day("2026-13-01", NEW_YORK)


def test_clock_reads_local_time_of_elapsed_seconds():
    spring, fall = LocalDay(dt.date(2026, 3, 8), NEW_YORK), LocalDay(dt.date(2026, 11, 1), NEW_YORK)
    assert [spring.clock(s) for s in (0, 2 * H, 6 * H, 23 * H)] == ["00:00", "03:00", "07:00", "24:00"]
    assert [fall.clock(s) for s in (H + 30 * 60, 2 * H + 30 * 60, 8 * H, 25 * H)] == \
        ["01:30", "01:30", "07:00", "24:00"]
    for day in (spring, fall):   # clock and seconds are inverse wherever the clock is unambiguous
        assert all(day.seconds(day.clock(s)) == s for s in range(3 * H, day.length_s, 900))
    with pytest.raises(ValueError, match="outside"):
        spring.clock(23 * H + 1)
