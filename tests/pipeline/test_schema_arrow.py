"""Frames written as the contracts' arrow tables: the same instants, in UTC, and no library warning."""

from __future__ import annotations

import warnings

import pandas as pd
import pytest

from pipeline.schema import FORECAST, arrow_table


def _forecast(tz: str) -> pd.DataFrame:
    return pd.DataFrame({"intersection_id": ["A0", "A0"], "approach": ["N", "N"], "movement": ["T", "T"],
                         "interval_start": pd.date_range("2026-10-19 07:00", periods=2, freq="15min", tz=tz),
                         "interval_s": [900, 900], "p10": [4.0, 5.0], "p50": [6.0, 7.0], "p90": [8.0, 9.0]})


@pytest.mark.parametrize("tz", ["Asia/Shanghai", "UTC", "America/New_York"])
def test_a_forecast_table_keeps_its_instants_in_utc_without_a_warning(tz: str) -> None:
    fc = _forecast(tz)
    with warnings.catch_warnings():
        warnings.simplefilter("error")   # pyarrow's own conversion of a tz-aware Series warns under pandas 3.1
        table = arrow_table(fc, FORECAST)
    assert table.schema == FORECAST
    back = table.to_pandas()["interval_start"]
    assert list(back) == list(fc["interval_start"].dt.tz_convert("UTC"))


def test_an_empty_quantile_is_refused_by_name() -> None:
    fc = _forecast("UTC")
    fc.loc[1, "p50"] = float("nan")
    with pytest.raises(ValueError, match="field 'p50' has empty values"):
        arrow_table(fc, FORECAST)
