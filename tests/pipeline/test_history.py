"""The history store: round trip against COUNTS, and one clear UserError per kind of bad input."""

from __future__ import annotations

import datetime as dt
from pathlib import Path

import pandas as pd
import pyarrow as pa
import pyarrow.parquet as pq
import pytest

from pipeline.errors import UserError
from pipeline.history import history_window, partition_dates, read_counts, write_counts
from pipeline.network import load_network
from pipeline.schema import COUNTS

SAMPLE_NET = Path(__file__).resolve().parents[2] / "districts" / "sample" / "network.net.xml"
TZ = "Asia/Shanghai"


@pytest.fixture(scope="module")
def network():
    return load_network(SAMPLE_NET)


def _counts(network, first: dt.date, days: int) -> pd.DataFrame:
    """Every sample movement, four intervals a local day: small but with the real keys."""
    rows = []
    for d in range(days):
        midnight = pd.Timestamp(first + dt.timedelta(days=d), tz=TZ)
        for k, r in enumerate(network.movement_table):
            for h in (0, 8, 12, 23):  # local 00:00 and 23:xx fall on other UTC dates
                rows.append({"intersection_id": r["intersection_id"], "approach": r["approach"],
                             "movement": r["movement"],
                             "interval_start": midnight + pd.Timedelta(hours=h, minutes=45),
                             "interval_s": 900, "count": (k + h + d) % 40, "quality": "ok"})
    return pd.DataFrame(rows)


@pytest.fixture()
def dataset(tmp_path, network) -> Path:
    write_counts(_counts(network, dt.date(2026, 9, 1), 5), tmp_path / "history", timezone=TZ)
    return tmp_path / "history"


def _part(dataset: Path, day: str = "2026-09-02") -> Path:
    return dataset / f"date={day}" / "part-0.parquet"


def test_round_trip_keeps_schema_and_values(tmp_path, network):
    df = _counts(network, dt.date(2026, 9, 1), 3)
    written = write_counts(df, tmp_path / "h", timezone=TZ)
    assert [p.parent.name for p in written] == ["date=2026-09-01", "date=2026-09-02", "date=2026-09-03"]
    # partitions by LOCAL date: local 00:45 on 09-02 is 09-01 in UTC, and still in 09-02's partition
    part = pq.ParquetFile(written[1]).read()
    local_days = {t.astimezone(pd.Timestamp(0, tz=TZ).tzinfo).date() for t in part.column("interval_start").to_pylist()}
    assert local_days == {dt.date(2026, 9, 2)}
    back = read_counts(tmp_path / "h", network)
    assert list(back.columns) == COUNTS.names   # (pa.Schema.from_pandas reads Series.values: Pandas4Warning)
    assert str(back["interval_start"].dtype) == "datetime64[s, UTC]"
    assert back["count"].dtype == "int32" and back["interval_s"].dtype == "int32"
    key = ["intersection_id", "approach", "movement", "interval_start"]
    want = df.assign(interval_start=df["interval_start"].dt.tz_convert("UTC")).sort_values(key).reset_index(drop=True)
    naive = {"interval_start": lambda f: f["interval_start"].dt.tz_convert(None)}
    back = back.sort_values(key).reset_index(drop=True)
    pd.testing.assert_frame_equal(back[COUNTS.names].assign(**naive), want[COUNTS.names].assign(**naive),
                                  check_dtype=False)
    assert partition_dates(tmp_path / "h") == [dt.date(2026, 9, d) for d in (1, 2, 3)]


def test_local_tz_column_needs_no_timezone(tmp_path, network):
    df = _counts(network, dt.date(2026, 9, 1), 1)
    write_counts(df, tmp_path / "h")
    assert partition_dates(tmp_path / "h") == [dt.date(2026, 9, 1)]


def test_read_between_dates_and_window(dataset, network):
    got = read_counts(dataset, start="2026-09-02", end="2026-09-03")
    assert got["interval_start"].dt.tz_convert(TZ).dt.date.nunique() == 2
    win = history_window(dataset, dt.date(2026, 9, 6), 3, network)
    assert sorted(win["interval_start"].dt.tz_convert(TZ).dt.date.unique()) == [dt.date(2026, 9, d) for d in (3, 4, 5)]


def test_missing_history_folder(tmp_path):
    with pytest.raises(UserError, match=r"nowhere: history folder not found"):
        read_counts(tmp_path / "nowhere")


def test_empty_history_folder(tmp_path):
    (tmp_path / "empty").mkdir()
    with pytest.raises(UserError, match=r"empty: history folder holds no partitions"):
        read_counts(tmp_path / "empty")


def test_schema_mismatch_names_file_and_field(dataset):
    table = pq.ParquetFile(_part(dataset)).read()
    table = table.set_column(table.schema.get_field_index("count"), "count", table.column("count").cast(pa.float64()))
    pq.write_table(table, _part(dataset))
    with pytest.raises(UserError, match=r"date=2026-09-02/part-0.parquet: field 'count' is double; expected int32"):
        read_counts(dataset)


def test_missing_field_names_file_and_field(dataset):
    pq.write_table(pq.ParquetFile(_part(dataset)).read().drop_columns(["quality"]), _part(dataset))
    with pytest.raises(UserError, match=r"date=2026-09-02/part-0.parquet: field 'quality' is missing"):
        read_counts(dataset)


def test_negative_count_names_file_and_row(dataset):
    table = pq.ParquetFile(_part(dataset)).read()
    counts = table.column("count").to_pylist()
    counts[7] = -3
    table = table.set_column(table.schema.get_field_index("count"), COUNTS.field("count"), pa.array(counts, pa.int32()))
    pq.write_table(table, _part(dataset))
    with pytest.raises(UserError, match=r"date=2026-09-02/part-0.parquet: row 7: field 'count' is -3"):
        read_counts(dataset)


def test_unknown_intersection_names_file_row_and_id(dataset, network):
    table = pq.ParquetFile(_part(dataset, "2026-09-04")).read()
    ids = table.column("intersection_id").to_pylist()
    ids[12] = "Z9"
    table = table.set_column(0, COUNTS.field("intersection_id"), pa.array(ids, pa.string()))
    pq.write_table(table, _part(dataset, "2026-09-04"))
    read_counts(dataset)  # without a network the id cannot be judged
    with pytest.raises(UserError, match=r"date=2026-09-04/part-0.parquet: row 12: "
                                        r"intersection_id 'Z9' is not in the network"):
        read_counts(dataset, network)


def test_bad_approach_names_row_and_field(dataset):
    table = pq.ParquetFile(_part(dataset)).read()
    apps = table.column("approach").to_pylist()
    apps[3] = "NE"
    table = table.set_column(1, COUNTS.field("approach"), pa.array(apps, pa.string()))
    pq.write_table(table, _part(dataset))
    with pytest.raises(UserError, match=r"row 3: field 'approach' is 'NE'; expected one of N/E/S/W"):
        read_counts(dataset)


def test_unreadable_partition_names_file(dataset):
    _part(dataset).write_bytes(b"not parquet")
    with pytest.raises(UserError, match=r"date=2026-09-02/part-0.parquet: not a readable parquet file"):
        read_counts(dataset)


def test_target_after_history_says_span_and_plannable_dates(dataset, network):
    with pytest.raises(UserError, match=r"target date 2026-09-09 is outside the history, which spans "
                                        r"2026-09-01 .. 2026-09-05; with a 3-day window the dates that "
                                        r"can be planned are 2026-09-04 .. 2026-09-06"):
        history_window(dataset, "2026-09-09", 3, network)


def test_target_before_window_fits(dataset, network):
    with pytest.raises(UserError, match=r"target date 2026-09-02 is outside the history"):
        history_window(dataset, dt.date(2026, 9, 2), 3, network)
    with pytest.raises(UserError, match=r"fewer than the 30-day window needs"):
        history_window(dataset, dt.date(2026, 9, 6), 30, network)


def test_naive_timestamps_refused_on_write(tmp_path, network):
    df = _counts(network, dt.date(2026, 9, 1), 1)
    df["interval_start"] = df["interval_start"].dt.tz_localize(None)
    with pytest.raises(UserError, match=r"'interval_start' is not timezone-aware"):
        write_counts(df, tmp_path / "h")
