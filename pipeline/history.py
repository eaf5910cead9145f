"""The history store: the Counts dataset on disk, one parquet partition per local date.

Layout: `<dataset>/date=YYYY-MM-DD/part-0.parquet`, the date being the district's LOCAL date
of `interval_start` (stored in UTC). Every partition is read with pyarrow, checked against
`pipeline.schema.COUNTS` and validated before it reaches a stage; any problem is a `UserError`
that names the file, the row (counted from 0) or the field, and what was expected.
"""

from __future__ import annotations

import datetime as dt
import re
from pathlib import Path
from zoneinfo import ZoneInfo

import numpy as np
import pandas as pd
import pyarrow as pa
import pyarrow.compute as pc
import pyarrow.parquet as pq

from pipeline.errors import UserError
from pipeline.network import APPROACHES, MOVEMENTS, Network
from pipeline.schema import COUNTS, INTERVAL_S, NO_KEY, QUALITY, arrow_table

PART_FILE = "part-0.parquet"
_PARTITION_RE = re.compile(r"^date=(\d{4}-\d{2}-\d{2})$")
# zstd + dictionary-encoded strings keep a 10-signal, 42-day history to a few MB
_COMPRESSION = "zstd"
_SORT = ["intersection_id", "approach", "movement", "interval_start"]
_LAYOUT = "expected partitions date=YYYY-MM-DD/part-0.parquet"


def write_counts(df: pd.DataFrame, dataset_dir: Path | str, timezone: str | None = None) -> list[Path]:
    """Write counts as one partition per local date, replacing those dates' partitions.

    The local date comes from `timezone` when given, else from the tz of `interval_start`
    itself (a column in the district's zone needs no `timezone`); a naive column is refused.
    """
    dataset_dir = Path(dataset_dir)
    missing = [f.name for f in COUNTS if f.name not in df.columns]
    if missing:
        raise UserError(f"counts to write lack field(s) {missing}; expected the Counts fields "
                        f"{COUNTS.names}")
    ts = df["interval_start"]
    if not isinstance(ts.dtype, pd.DatetimeTZDtype):
        raise UserError("counts to write: field 'interval_start' is not timezone-aware; "
                        "expected timestamps with a timezone (UTC or the district's zone)")
    local = ts.dt.tz_convert(ZoneInfo(timezone)) if timezone else ts
    dates = local.dt.tz_localize(None).dt.normalize()  # wall-clock midnight: the local date
    written = []
    for midnight, part in df.groupby(dates.to_numpy(), sort=True):
        day = pd.Timestamp(midnight).strftime("%Y-%m-%d")
        try:
            table = arrow_table(part, COUNTS)
        except (pa.ArrowInvalid, pa.ArrowTypeError, pa.ArrowNotImplementedError, ValueError, TypeError) as exc:
            raise UserError(f"counts to write for {day}: do not fit the Counts schema ({exc}); "
                            f"expected types {_schema_text()}") from None
        table = table.sort_by([(k, "ascending") for k in _SORT])  # runs of one key compress well
        path = dataset_dir / f"date={day}" / PART_FILE
        path.parent.mkdir(parents=True, exist_ok=True)
        pq.write_table(table, path, compression=_COMPRESSION)
        written.append(path)
    return written


def partition_dates(dataset_dir: Path | str) -> list[dt.date]:
    """Local dates held by a Counts dataset, oldest first; a missing or empty one is a UserError."""
    return sorted(_partitions(Path(dataset_dir)))


def read_counts(dataset_dir: Path | str, network: Network | None = None,
                start: dt.date | str | None = None, end: dt.date | str | None = None,
                off_grid: str = "refuse", detectors: set[str] | None = None) -> pd.DataFrame:
    """Read and validate the partitions of local dates `start`..`end` (both inclusive).

    With a network, every (intersection, approach, movement) must be one of its movements; with
    `detectors` (a detector district's ids) every series must be one of those detectors instead.
    A count off the 15-minute grid is refused unless `off_grid` is "snap" (the data checks then
    move it, with a finding). Returns the Counts columns, `interval_start` as tz-aware UTC, in
    local-date order.
    """
    dataset_dir = Path(dataset_dir)
    parts = _partitions(dataset_dir)
    lo, hi = _as_date(start, "start"), _as_date(end, "end")
    chosen = [d for d in sorted(parts) if (lo is None or d >= lo) and (hi is None or d <= hi)]
    if not chosen:
        span = f"{min(parts)} .. {max(parts)}"
        raise UserError(f"{dataset_dir}: no partitions between {lo or 'the start'} and "
                        f"{hi or 'the end'}; the history holds {span}")
    keys = (_detector_keys(detectors) if detectors is not None
            else _network_keys(network) if network is not None else None)
    tables = [_read_partition(parts[d], d, keys, off_grid) for d in chosen]
    # partitions come in date order, each sorted by key and time when write_counts wrote it;
    # a global re-sort would cost more than the whole validation on a large district
    return pa.concat_tables(tables).to_pandas()


def series_keys(dataset_dir: Path | str) -> pd.DataFrame:
    """Every (intersection, approach, movement) the dataset has ever counted: a series silent for a
    whole window is then known to be missing rather than never there."""
    parts = _partitions(Path(dataset_dir))
    keys = [pq.read_table(p, columns=_SORT[:3]).group_by(_SORT[:3]).aggregate([]) for p in parts.values()]
    return (pa.concat_tables(keys).to_pandas().drop_duplicates().sort_values(_SORT[:3])
            .reset_index(drop=True))


def history_window(dataset_dir: Path | str, target_date: dt.date | str, days: int,
                   network: Network, off_grid: str = "refuse", detectors: set[str] | None = None) -> pd.DataFrame:
    """The `days` local days just before `target_date`, validated against the network (or, for a
    detector district, against its detector ids)."""
    dataset_dir = Path(dataset_dir)
    target = _as_date(target_date, "target_date")
    if target is None:
        raise UserError("no target date given; expected the local date to plan, YYYY-MM-DD")
    if days < 1:
        raise UserError(f"history window of {days} days; expected at least 1")
    dates = sorted(_partitions(dataset_dir))
    first, last = dates[0], dates[-1]
    plannable_from = first + dt.timedelta(days=days)
    plannable_to = last + dt.timedelta(days=1)
    if plannable_from > plannable_to:
        raise UserError(f"{dataset_dir}: the history spans {first} .. {last} ({len(dates)} days), "
                        f"fewer than the {days}-day window needs; no date can be planned")
    if not plannable_from <= target <= plannable_to:
        raise UserError(f"{dataset_dir}: target date {target} is outside the history, which spans "
                        f"{first} .. {last}; with a {days}-day window the dates that can be planned "
                        f"are {plannable_from} .. {plannable_to} (the day after the last day at most)")
    start = target - dt.timedelta(days=days)
    return read_counts(dataset_dir, network, start, target - dt.timedelta(days=1), off_grid, detectors)


def _partitions(dataset_dir: Path) -> dict[dt.date, Path]:
    """Map local date -> partition file, refusing a missing or empty dataset folder."""
    if not dataset_dir.is_dir():
        raise UserError(f"{dataset_dir}: history folder not found; {_LAYOUT}")
    parts: dict[dt.date, Path] = {}
    for sub in sorted(dataset_dir.iterdir()):
        if not sub.is_dir() or sub.name.startswith((".", "_")):
            continue
        m = _PARTITION_RE.match(sub.name)
        if not m:
            raise UserError(f"{sub}: not a partition folder; {_LAYOUT}")
        try:
            day = dt.date.fromisoformat(m.group(1))
        except ValueError:
            raise UserError(f"{sub}: {m.group(1)!r} is not a calendar date; {_LAYOUT}") from None
        files = sorted(sub.glob("*.parquet"))
        if len(files) != 1:
            raise UserError(f"{sub}: holds {len(files)} parquet files; expected one, {PART_FILE}")
        parts[day] = files[0]
    if not parts:
        raise UserError(f"{dataset_dir}: history folder holds no partitions; {_LAYOUT}")
    return parts


def _read_partition(path: Path, day: dt.date, keys: set[tuple[str, str, str]] | None,
                    off_grid: str = "refuse") -> pa.Table:
    """Read one partition file and check its schema and every row."""
    try:
        table = pq.ParquetFile(path).read()  # the file alone: no hive 'date' column
    except (pa.ArrowException, OSError) as exc:
        raise UserError(f"{path}: not a readable parquet file ({exc})") from None
    _check_schema(path, table.schema)
    table = table.select(COUNTS.names)
    for name in COUNTS.names:
        nulls = table.column(name).null_count
        if nulls:
            row = _first(pc.is_null(table.column(name)))
            raise UserError(f"{path}: row {row}: field '{name}' is empty; expected a value in every row")
    try:
        if table.schema.field("interval_start").type != COUNTS.field("interval_start").type:
            table = table.set_column(COUNTS.get_field_index("interval_start"), COUNTS.field("interval_start"),
                                     table.column("interval_start").cast(COUNTS.field("interval_start").type))
        table = table.cast(COUNTS)  # only nullability is left to change
    except (pa.ArrowInvalid, pa.ArrowNotImplementedError) as exc:
        raise UserError(f"{path}: field 'interval_start' has times that are not whole seconds "
                        f"({exc}); expected interval starts on the second") from None
    # without keys to check against, a series may be a movement or a detector
    detector_keyed = keys is not None and all(k[1] == NO_KEY for k in keys)
    movement_keyed = keys is not None and not detector_keyed
    _check_values(path, table, "approach", (NO_KEY,) if detector_keyed else APPROACHES if movement_keyed
                  else (*APPROACHES, NO_KEY))
    _check_values(path, table, "movement", (NO_KEY,) if detector_keyed else MOVEMENTS if movement_keyed
                  else (*MOVEMENTS, NO_KEY))
    _check_values(path, table, "quality", QUALITY)
    counts = table.column("count")
    if len(table) and pc.min(counts).as_py() < 0:
        row = _first(pc.less(counts, 0))
        raise UserError(f"{path}: row {row}: field 'count' is {counts[row].as_py()}; "
                        "expected a count of 0 or more vehicles")
    bad_s = pc.not_equal(table.column("interval_s"), INTERVAL_S)
    if pc.any(bad_s).as_py():
        row = _first(bad_s)
        raise UserError(f"{path}: row {row}: field 'interval_s' is {table.column('interval_s')[row].as_py()}; "
                        f"expected {INTERVAL_S}")
    # a local date is at most 14 h away from its UTC date: anything farther is misfiled
    ts = table.column("interval_start").cast(pa.int64()).to_numpy()
    midnight = int(dt.datetime.combine(day, dt.time(0), dt.UTC).timestamp())
    off = (ts < midnight - 14 * 3600) | (ts >= midnight + 38 * 3600)
    if off.any():
        row = int(np.flatnonzero(off)[0])
        raise UserError(f"{path}: row {row}: field 'interval_start' is "
                        f"{table.column('interval_start')[row].as_py().isoformat()}; expected a "
                        f"time on local date {day}, the partition's date")
    off = ts % INTERVAL_S != 0      # every zone in use is a whole quarter hour from UTC
    if off_grid != "snap" and off.any():
        row = int(np.flatnonzero(off)[0])
        raise UserError(f"{path}: row {row}: field 'interval_start' is "
                        f"{table.column('interval_start')[row].as_py().isoformat()}, off the "
                        f"{INTERVAL_S // 60}-minute grid; expected interval starts on the grid, or set "
                        "[data] off_grid = \"snap\" to move each count to its nearest interval")
    if keys is not None:
        _check_keys(path, table, keys)
    return table


def _check_schema(path: Path, schema: pa.Schema) -> None:
    """Name the first field that is missing, extra or of another type than COUNTS declares."""
    for f in COUNTS:
        idx = schema.get_field_index(f.name)
        if idx < 0:
            raise UserError(f"{path}: field '{f.name}' is missing; expected the Counts fields "
                            f"{_schema_text()}")
        got = schema.field(idx).type
        if f.name == "interval_start" and pa.types.is_timestamp(got) and got.tz == "UTC":
            continue  # parquet has no seconds unit: ms/us/ns in UTC are the same field
        if got != f.type:
            raise UserError(f"{path}: field '{f.name}' is {got}; expected {f.type}")
    extra = [n for n in schema.names if n not in COUNTS.names]
    if extra:
        raise UserError(f"{path}: field '{extra[0]}' is not a Counts field; expected only "
                        f"{COUNTS.names}")


def _check_values(path: Path, table: pa.Table, name: str, allowed: tuple[str, ...]) -> None:
    col = table.column(name)
    bad = pc.invert(pc.is_in(col, value_set=pa.array(allowed)))
    if pc.any(bad).as_py():
        row = _first(bad)
        raise UserError(f"{path}: row {row}: field '{name}' is {col[row].as_py()!r}; "
                        f"expected one of {'/'.join(allowed)}")


def _check_keys(path: Path, table: pa.Table, keys: set[tuple[str, str, str]]) -> None:
    """Every row's intersection must be in the network, and its movement one of that signal's."""
    ids = {k[0] for k in keys}
    names = ["intersection_id", "approach", "movement"]
    if all(k[1] == NO_KEY for k in keys):   # a detector district: the id is the whole key
        for i in pc.unique(table.column("intersection_id")).to_pylist():
            if i not in ids:
                row = _first(pc.equal(table.column("intersection_id"), i))
                raise UserError(f"{path}: row {row}: detector {i!r} (field 'intersection_id') is not in the "
                                f"district's detectors.csv; expected one of its {len(ids)} detectors")
        return
    # few distinct keys per partition: check those, then find the row of a bad one
    for r in table.select(names).group_by(names).aggregate([]).to_pylist():
        i, a, m = (r[n] for n in names)
        if i not in ids:
            row = _first(pc.equal(table.column("intersection_id"), i))
            raise UserError(f"{path}: row {row}: intersection_id {i!r} is not in the network; expected "
                            f"one of its {len(ids)} signals ({', '.join(sorted(ids)[:5])}, ...)")
        if (i, a, m) not in keys:
            hit = pc.and_(pc.and_(pc.equal(table.column("intersection_id"), i),
                                  pc.equal(table.column("approach"), a)),
                          pc.equal(table.column("movement"), m))
            raise UserError(f"{path}: row {_first(hit)}: intersection {i} has no movement {m} on "
                            f"approach {a} in the network; expected one of its movements")


def _detector_keys(detectors: set[str]) -> set[tuple[str, str, str]]:
    return {(d, NO_KEY, NO_KEY) for d in detectors}


def _network_keys(network: Network) -> set[tuple[str, str, str]]:
    return {(r["intersection_id"], r["approach"], r["movement"]) for r in network.movement_table}


def _first(mask: pa.ChunkedArray | pa.Array) -> int:
    """Index of the first true value of a boolean column."""
    return int(np.flatnonzero(np.asarray(mask.to_numpy(zero_copy_only=False), dtype=bool))[0])


def _as_date(value: dt.date | str | None, name: str) -> dt.date | None:
    if value is None or (isinstance(value, dt.date) and not isinstance(value, dt.datetime)):
        return value
    if isinstance(value, dt.datetime):
        return value.date()
    try:
        return dt.date.fromisoformat(str(value))
    except ValueError:
        raise UserError(f"{name} {value!r} is not a date; expected YYYY-MM-DD") from None


def _schema_text() -> str:
    return ", ".join(f"{f.name}: {f.type}" for f in COUNTS)
