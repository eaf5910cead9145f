"""User mistakes stop `signalplan nightly` with one line naming the file, row or field; no traceback."""

from __future__ import annotations

import shutil

import pyarrow as pa
import pyarrow.parquet as pq
import pytest

from flows.cli import main


def _nightly(capsys, district, *extra) -> str:
    rc = main(["nightly", "--district", str(district), *extra])
    err = capsys.readouterr().err
    assert rc == 2, err
    assert "Traceback" not in err and len(err.strip().splitlines()) == 1, err
    return err


def _partition(district, day="2026-10-10"):
    return district / "history" / f"date={day}" / "part-0.parquet"


def test_missing_history(capsys, district_copy):
    shutil.rmtree(district_copy / "history")
    assert "history" in _nightly(capsys, district_copy)


def test_empty_history(capsys, district_copy):
    shutil.rmtree(district_copy / "history")
    (district_copy / "history").mkdir()
    assert "history" in _nightly(capsys, district_copy)


def test_partition_with_wrong_schema(capsys, district_copy):
    path = _partition(district_copy)
    t = pq.ParquetFile(path).read()
    pq.write_table(t.set_column(t.schema.get_field_index("count"), "count",
                                pa.array([str(v) for v in t.column("count").to_pylist()])), path)
    err = _nightly(capsys, district_copy)
    assert "date=2026-10-10" in err and "count" in err


def test_negative_count(capsys, district_copy):
    path = _partition(district_copy)
    t = pq.ParquetFile(path).read()
    counts = t.column("count").to_pylist()
    counts[5] = -3
    pq.write_table(t.set_column(t.schema.get_field_index("count"), "count",
                                pa.array(counts, pa.int32())), path)
    err = _nightly(capsys, district_copy)
    assert "date=2026-10-10" in err and "negative" in err.lower()


def test_unknown_intersection(capsys, district_copy):
    path = _partition(district_copy)
    t = pq.ParquetFile(path).read()
    ids = t.column("intersection_id").to_pylist()
    ids[7] = "Z9"
    pq.write_table(t.set_column(t.schema.get_field_index("intersection_id"), "intersection_id",
                                pa.array(ids, pa.string())), path)
    err = _nightly(capsys, district_copy)
    assert "Z9" in err and "date=2026-10-10" in err


def test_network_without_signals(capsys, district_copy):
    from pipeline.sumo import run_binary
    net = district_copy / "network.net.xml"
    run_binary("netgenerate", ["--grid", "--grid.number", "3", "--default-junction-type", "priority",
                               "-o", str(net)])
    err = _nightly(capsys, district_copy)
    assert "network.net.xml" in err and "signal" in err


def test_date_outside_history(capsys, district_copy):
    err = _nightly(capsys, district_copy, "--date", "2027-03-01")
    assert "2027-03-01" in err


def test_malformed_date(capsys, district_copy):
    assert "YYYY-MM-DD" in _nightly(capsys, district_copy, "--date", "tomorrow")


def test_help_names_every_command(capsys):
    with pytest.raises(SystemExit):
        main(["--help"])
    assert "nightly" in capsys.readouterr().out


def test_dask_address_that_does_not_answer(capsys, district_copy, tmp_path):
    """A scheduler address nobody listens on is one line within seconds, before any stage runs."""
    import socket
    import time
    with socket.socket() as s:   # a port just freed: nothing listens there
        s.bind(("127.0.0.1", 0))
        port = s.getsockname()[1]
    t0 = time.perf_counter()
    err = _nightly(capsys, district_copy, "--out", str(tmp_path / "runs"), "--runner", "dask",
                   "--dask-address", f"tcp://127.0.0.1:{port}")
    assert f"--dask-address tcp://127.0.0.1:{port}: no Dask scheduler answered within 10 s" in err, err
    assert time.perf_counter() - t0 < 30 and not (tmp_path / "runs").exists()
    err = _nightly(capsys, district_copy, "--runner", "dask", "--dask-address", "tpc://127.0.0.1:8786")
    assert "unknown scheme 'tpc'" in err, err


def test_dask_address_of_a_live_scheduler_passes_the_check():
    from distributed import LocalCluster

    from flows.runners import check_dask_address
    with LocalCluster(n_workers=0, processes=False, protocol="tcp", host="127.0.0.1",
                      dashboard_address=None) as cluster:
        check_dask_address(cluster.scheduler_address)
