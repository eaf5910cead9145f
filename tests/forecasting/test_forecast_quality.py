"""Each data check finds its defect on a crafted history, repairs it and flags it imputed."""

from __future__ import annotations

import datetime as dt

import numpy as np
import pandas as pd
import pytest

from forecasting.cube import PlainLocale
from forecasting.quality import check_and_repair
from forecasting.synthetic_counts import local_days, movement_keys, synthetic_counts
from pipeline.errors import UserError

LOC = PlainLocale("Asia/Shanghai", "CN")
FIRST = dt.date(2024, 4, 8)
KEY = ("I0", "E", "T")


@pytest.fixture(scope="module")
def clean() -> pd.DataFrame:
    return synthetic_counts(movement_keys(1), FIRST, 10, LOC.timezone, seed=1)


def _rows(c: pd.DataFrame, day: dt.date, hours: tuple[int, int], key=KEY) -> np.ndarray:
    local = pd.DatetimeIndex(c["interval_start"]).tz_convert(LOC.timezone)
    return ((c["intersection_id"] == key[0]) & (c["approach"] == key[1]) & (c["movement"] == key[2])
            & (local.date == day) & (local.hour >= hours[0]) & (local.hour < hours[1])).to_numpy()


def _checks(findings, check):
    return [f for f in findings if f["check"] == check]


def test_clean_history_has_no_findings(clean):
    out, findings = check_and_repair(clean, LOC)
    assert findings == [] and (out["quality"] == "ok").all() and len(out) == len(clean)


def test_gap_is_imputed_and_flagged(clean):
    day = FIRST + dt.timedelta(days=3)
    out, findings = check_and_repair(clean[~_rows(clean, day, (9, 11))], LOC)
    [f] = _checks(findings, "gap")
    assert (f["intersection_id"], f["approach"], f["movement"], f["day"], f["rows"]) == (*KEY, str(day), 8)
    assert len(out) == len(clean) and (out["quality"] == "imputed").sum() == 8


def test_duplicate_intervals_are_merged(clean):
    day = FIRST + dt.timedelta(days=2)
    dup = clean[_rows(clean, day, (12, 13))].assign(count=lambda d: d["count"] + 4)
    out, findings = check_and_repair(pd.concat([clean, dup]), LOC)
    [f] = _checks(findings, "duplicate_interval")
    assert f["day"] == str(day) and f["rows"] == 4 and len(out) == len(clean)


def test_negative_and_impossible_values(clean):
    c = clean.copy()
    day = FIRST + dt.timedelta(days=4)
    idx = np.flatnonzero(_rows(c, day, (10, 11)))
    c.loc[c.index[idx[0]], "count"] = -3
    c.loc[c.index[idx[1]], "count"] = 5000
    out, findings = check_and_repair(c, LOC)
    [f] = _checks(findings, "impossible_value")
    assert f["rows"] == 2 and f["day"] == str(day)
    assert out["count"].between(0, 4000).all()


def test_stuck_detector(clean):
    c = clean.copy()
    day = FIRST + dt.timedelta(days=5)
    c.loc[_rows(c, day, (9, 15)), "count"] = 57
    _, findings = check_and_repair(c, LOC)
    [f] = _checks(findings, "stuck_detector")
    assert f["rows"] == 24 and "57" in f["detail"] and f["action"] == "imputed"


def test_dead_detector_through_the_day(clean):
    c = clean.copy()
    day = FIRST + dt.timedelta(days=6)
    c.loc[_rows(c, day, (0, 24)), "count"] = 0
    out, findings = check_and_repair(c, LOC)
    [f] = _checks(findings, "dead_detector")
    assert f["day"] == str(day) and f["rows"] >= 60
    repaired = out[_rows(out, day, (7, 9))]
    assert (repaired["quality"] == "imputed").all() and repaired["count"].mean() > 10


def test_a_detector_dead_on_most_of_the_window_is_still_dead(clean):
    """Its zero days are not its usual level: with 7 of 10 days zero, the median of every slot is 0."""
    c = clean.copy()
    days = [FIRST + dt.timedelta(days=n) for n in range(3, 10)]
    for day in days:
        c.loc[_rows(c, day, (0, 24)), "count"] = 0
    _, findings = check_and_repair(c, LOC)
    flagged = {f["day"] for f in _checks(findings, "dead_detector")}
    # the run of zeros may start in the quiet night before the first dead day
    assert {str(d) for d in days} <= flagged <= {str(d) for d in [days[0] - dt.timedelta(days=1), *days]}
    [excluded] = _checks(findings, "unusable_series")
    assert (excluded["intersection_id"], excluded["approach"], excluded["movement"]) == KEY


def test_outlier_spike(clean):
    c = clean.copy()
    day = FIRST + dt.timedelta(days=7)
    c.loc[np.flatnonzero(_rows(c, day, (3, 4)))[:1], "count"] = 900
    _, findings = check_and_repair(c, LOC)
    [f] = _checks(findings, "outlier")
    assert f["rows"] == 1 and f["day"] == str(day)


def test_clock_change_day_is_reported():
    loc = PlainLocale("America/Chicago", "US")
    c = synthetic_counts(movement_keys(1).head(2), dt.date(2024, 10, 30), 6, loc.timezone)
    out, findings = check_and_repair(c, loc)
    [f] = _checks(findings, "clock_change")
    assert f["day"] == "2024-11-03" and "25 hours" in f["detail"]
    assert len(out) == len(c)


def test_shifted_controller_clock_is_reported(clean):
    c = clean.copy()
    late = ((local_days(c, LOC.timezone) >= FIRST + dt.timedelta(days=6)).to_numpy()
            & (c["intersection_id"] == "I0").to_numpy())
    c.loc[late, "interval_start"] = c.loc[late, "interval_start"] + pd.Timedelta(hours=1)
    _, findings = check_and_repair(c, LOC)
    shifted = [f for f in _checks(findings, "clock_change") if f["intersection_id"] == "I0"]
    assert shifted and "+1 h" in shifted[0]["detail"] and shifted[0]["day"] == str(FIRST + dt.timedelta(days=7))


def test_too_much_bad_data_excludes_the_series_and_names_its_days(clean):
    c = clean.copy()
    for k in range(4):
        c.loc[_rows(c, FIRST + dt.timedelta(days=k), (0, 24)), "count"] = 0
    out, findings = check_and_repair(c, LOC)
    [f] = _checks(findings, "unusable_series")
    assert (f["intersection_id"], f["approach"], f["movement"]) == KEY
    assert "2024-04-08" in f["detail"] and f["fallback"] == "own_profile" and 0 < f["volume_share"] < 0.2
    kept = out[_rows(out, FIRST, (0, 24)) | _rows(out, FIRST + dt.timedelta(days=5), (0, 24))]
    assert len(kept) == 96 and (kept["quality"] == "ok").all()   # only its good day is kept


def test_too_much_bad_data_over_the_volume_limit_stops(clean):
    c = clean.copy()
    for k in range(4):
        c.loc[_rows(c, FIRST + dt.timedelta(days=k), (0, 24)), "count"] = 0
    with pytest.raises(UserError, match=r"carry 1\d% .*max_unusable_volume_share.*I0 E T .*2024-04-08"):
        check_and_repair(c, LOC, max_unusable_share=0.01)
