"""Stage cache keys: the same inputs and code hit the cache; new file content or new code miss it."""

from __future__ import annotations

from pathlib import Path

from flows import caching
from flows.caching import PACKAGES, FileContentInputs, source_version


def _key(**inputs) -> str:
    return FileContentInputs().compute_key(None, inputs, {})


def test_key_follows_file_content_not_its_path(tmp_path: Path):
    f = tmp_path / "routes.rou.xml"
    f.write_text("<routes/>")
    first = _key(routes=str(f), seed=1)
    assert _key(routes=str(f), seed=1) == first
    assert _key(routes=str(f), seed=2) != first
    f.write_text("<routes><route id='r' edges='a b'/></routes>")
    assert _key(routes=str(f), seed=1) != first


def test_key_changes_with_the_product_source(tmp_path: Path, monkeypatch):
    """An upgraded forecaster or planner never reuses the last version's stage outputs."""
    for pkg in PACKAGES:
        (tmp_path / pkg).mkdir()
        (tmp_path / pkg / "__init__.py").write_text("")
    (tmp_path / "forecasting" / "model.py").write_text("ROUNDS = 150\n")
    before = source_version(tmp_path)
    assert source_version(tmp_path) == before
    (tmp_path / "forecasting" / "model.py").write_text("ROUNDS = 120\n")
    after = source_version(tmp_path)
    assert after != before
    key = _key(seed=1)
    monkeypatch.setattr(caching, "CODE_VERSION", after)
    assert _key(seed=1) != key


def test_a_simulation_job_is_keyed_by_the_programs_it_runs_not_their_path(tmp_path: Path):
    """A screening trial's programs are rewritten at one path: the key is what the file holds."""
    from planner.search.selection import SimJob
    programs = tmp_path / "trial.add.xml"
    programs.write_text("<additional/>")
    job = SimJob("net.net.xml", "routes.rou.xml", (str(programs),), 0, 600, 1)
    first = _key(job=job)
    assert _key(job=SimJob("net.net.xml", "routes.rou.xml", (str(programs),), 0, 600, 1)) == first
    assert _key(job=SimJob("net.net.xml", "routes.rou.xml", (str(programs),), 0, 600, 2)) != first
    programs.write_text("<additional><tlLogic id='J1' type='static' programID='t' offset='0'/></additional>")
    assert _key(job=job) != first


def test_a_finished_candidate_run_is_replayed_from_the_cache(prefect_harness, sample_network, tmp_path: Path):
    """A rerun of the plan stage after a stop takes the trials SUMO already ran from the result
    storage: the same rows, the task Cached; a trial whose programs changed runs again."""
    from prefect import flow

    from flows.nightly import simulate_job_task
    from pipeline.sumo import run_tool
    from planner.search.selection import SimJob
    routes = tmp_path / "demand.rou.xml"
    run_tool("randomTrips.py", ["-n", str(sample_network.path), "-r", str(routes), "-o", str(tmp_path / "trips.xml"),
                                "-b", "0", "-e", "120", "-p", "1.0", "--fringe-factor", "max", "--validate",
                                "--seed", "7"])
    programs = tmp_path / "trial.add.xml"
    programs.write_text("<additional/>")
    job = SimJob(str(sample_network.path), str(routes), (str(programs),), 0, 180, 1)

    store = tmp_path / "results"
    store.mkdir()

    @flow(result_storage=store)
    def twice() -> list:
        first = simulate_job_task(job, return_state=True)
        again = simulate_job_task(job, return_state=True)
        programs.write_text("<additional><!-- another trial --></additional>")
        changed = simulate_job_task(job, return_state=True)
        return [(s.name, s.result()) for s in (first, again, changed)]

    (n1, r1), (n2, r2), (n3, r3) = twice()
    assert n1 == "Completed" and n2 == "Cached" and n3 == "Completed"
    assert r1[0]["vehicles_loaded"] > 50 and r2 == r1 and r3[0] == r1[0]
