"""The table contracts between stages, declared once as pyarrow schemas.

Counts: one row per (intersection, approach, movement, interval) for movement counts. A district
counted per detector (`detectors.csv`) keeps the same table with the detector id in
`intersection_id` and NO_KEY as approach and movement: the forecaster's series key either way.
Forecast: the same keys for the target day with quantiles instead of a count.
Timestamps are timezone-aware (UTC on disk; local time comes from the district's timezone).
"""

from __future__ import annotations

import pandas as pd
import pyarrow as pa

KEYS = ["intersection_id", "approach", "movement"]
NO_KEY = "-"            # approach and movement of a series that is not a movement (a detector's)
QUALITY = ("ok", "imputed", "missing")
INTERVAL_S = 900

COUNTS = pa.schema([
    pa.field("intersection_id", pa.string(), nullable=False),
    pa.field("approach", pa.string(), nullable=False),      # N/E/S/W: where traffic comes from
    pa.field("movement", pa.string(), nullable=False),      # L/T/R
    pa.field("interval_start", pa.timestamp("s", tz="UTC"), nullable=False),
    pa.field("interval_s", pa.int32(), nullable=False),
    pa.field("count", pa.int32(), nullable=False),          # vehicles in the interval
    pa.field("quality", pa.string(), nullable=False),       # ok / imputed / missing
])

FORECAST = pa.schema([
    pa.field("intersection_id", pa.string(), nullable=False),
    pa.field("approach", pa.string(), nullable=False),
    pa.field("movement", pa.string(), nullable=False),
    pa.field("interval_start", pa.timestamp("s", tz="UTC"), nullable=False),
    pa.field("interval_s", pa.int32(), nullable=False),
    pa.field("p10", pa.float64(), nullable=False),
    pa.field("p50", pa.float64(), nullable=False),
    pa.field("p90", pa.float64(), nullable=False),
])


def arrow_column(values: pd.Series, f: pa.Field) -> pa.Array:
    """One pandas column as a contract field's arrow type; categoricals become plain strings.

    A timezone-aware timestamp goes through its UTC instants as plain numbers: pyarrow's own
    conversion of such a Series reads `Series.values`, which pandas 3.1 warns about (apache/arrow
    issue 51302), and that warning would reach the user's terminal."""
    if isinstance(values.dtype, pd.DatetimeTZDtype):
        secs = values.dt.tz_convert("UTC").dt.tz_localize(None).to_numpy(dtype="datetime64[s]")
        return pa.array(secs).cast(f.type)
    if values.isna().any():
        raise ValueError(f"field '{f.name}' has empty values")
    arr = pa.array(values.to_numpy() if not isinstance(values.dtype, pd.CategoricalDtype) else values)
    return arr.cast(f.type, safe=True)


def arrow_table(frame: pd.DataFrame, schema: pa.Schema) -> pa.Table:
    """A frame's contract columns as an arrow table of that schema (`arrow_column` per field)."""
    return pa.Table.from_arrays([arrow_column(frame[f.name], f) for f in schema], schema=schema)
