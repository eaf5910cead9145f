"""The Dask task runner for real: two region simulations of the sample run in two worker processes."""

from __future__ import annotations

import os

import pytest

from pipeline.district import SAMPLE_DISTRICT as SAMPLE

pytestmark = pytest.mark.slow


def test_dask_runner_runs_two_simulations_in_two_processes(prefect_harness, tmp_path):
    from flows.regional import regional_simulation, regions_of
    from flows.runners import make_task_runner

    regions = regions_of(str(SAMPLE), max_signals=5)
    assert [len(r.intersection_ids) for r in regions] == [5, 5]
    flow = regional_simulation.with_options(task_runner=make_task_runner("dask", workers=2))
    res = flow(district_dir=str(SAMPLE), day="2026-10-18", begin="07:00", end="07:05", max_signals=5,
               out=str(tmp_path / "runs"))
    assert res["regions"] == 2 and res["signals"] == 10
    assert len(res["pids"]) == 2 and os.getpid() not in res["pids"]
    assert res["network"]["vehicles_loaded"] > 0
    assert {a["intersection_id"] for a in res["approaches"]} == {i for r in regions for i in r.intersection_ids}


def test_regions_are_connected_and_cover_every_signal_once():
    from pipeline.network import load_network
    from pipeline.regions import split_regions
    network = load_network(SAMPLE / "network.net.xml")
    for size in (1, 3, 5, 10):
        regions = split_regions(network, size)
        ids = [i for r in regions for i in r.intersection_ids]
        assert sorted(ids) == sorted(network.intersections) and len(ids) == len(set(ids))
        for r in regions:
            assert len(r.intersection_ids) <= size
            if len(r.intersection_ids) > 1:  # every member has a neighbour inside its region
                assert all(set(network.neighbours(i)) & set(r.intersection_ids) for i in r.intersection_ids)
