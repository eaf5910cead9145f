"""A run knows whether it finished: the state file, a killed run read as interrupted, the report
saying so, and an earlier run's later outputs set aside before a rerun writes."""

from __future__ import annotations

from pathlib import Path

from pipeline import runfolder as rf
from pipeline.runstate import PREVIOUS, read_state, set_aside_previous, write_state
from reports.render import render_report


def test_state_of_a_live_and_a_killed_run(tmp_path: Path, dead_pid: int) -> None:
    write_state(tmp_path, "running", stage="plan")
    assert read_state(tmp_path)["state"] == "running"          # this process is alive
    rec = rf.read_json(tmp_path / "state.json")
    rf.write_json(tmp_path / "state.json", {**rec, "pid": dead_pid})
    state = read_state(tmp_path)
    assert state["state"] == "interrupted" and state["stage"] == "plan" and "ended without finishing" in state["detail"]
    write_state(tmp_path, "complete", stage="report")
    assert read_state(tmp_path)["state"] == "complete"
    assert read_state(tmp_path / "nowhere") is None


def test_report_of_a_killed_run_says_interrupted(run_folder: Path, dead_pid: int) -> None:
    write_state(run_folder, "running", stage="validate")
    rec = rf.read_json(run_folder / "state.json")
    rf.write_json(run_folder / "state.json", {**rec, "pid": dead_pid})
    html = render_report(run_folder).read_text()
    assert "Run interrupted in stage validate: no verdict" in html
    assert '<div class="title">Recommended</div>' not in html


def test_a_rerun_sets_the_earlier_outputs_aside(run_folder: Path) -> None:
    render_report(run_folder)
    verdict = (run_folder / rf.VERDICT).read_bytes()
    moved = set_aside_previous(run_folder)
    assert {rf.PLAN, rf.PLAN_SUMO, rf.VERDICT, rf.VALIDATION, rf.REPORT, "report.json"} <= set(moved)
    assert not (run_folder / rf.VERDICT).exists() and not (run_folder / rf.REPORT).exists()
    assert (run_folder / PREVIOUS / rf.VERDICT).read_bytes() == verdict
    assert (run_folder / rf.FINDINGS).is_file() and (run_folder / rf.FORECAST).is_file()   # stage caches' files stay
    assert set_aside_previous(run_folder) == []


def test_the_run_s_own_report_stage_shows_its_verdict(run_folder: Path) -> None:
    """The nightly renders its report while its state still says running in stage report: that
    rendering (final) shows the verdict it has just written; anyone else's says the run is running."""
    write_state(run_folder, "running", stage="report")
    html = render_report(run_folder, final=True).read_text()
    assert '<div class="title">Recommended</div>' in html and "no verdict" not in html
    html = render_report(run_folder).read_text()
    assert "Run still running in stage report: no verdict" in html
    write_state(run_folder, "running", stage="validate")   # before its verdict: none, even from the run
    assert "Run still running in stage validate: no verdict" in render_report(run_folder, final=True).read_text()
