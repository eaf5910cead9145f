"""The decision as Prefect run input: what can be checked without a Prefect server."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pydantic
import pytest

from approval import gate
from pipeline import runfolder as rf
from reports.render import render_report


def test_approval_input_validates_the_decision() -> None:
    from flows.pause_for_approval import ApprovalInput

    ok = ApprovalInput(decision="rejected", reviewer="A", note="n", period="06:30-09:30", intersection="B1",
                       action="ETWT")
    assert ok.expert() == gate.ExpertCorrection("B1", "06:30-09:30", "ETWT", {})
    assert ApprovalInput(decision="approved", reviewer="A").expert() is None
    with pytest.raises(pydantic.ValidationError):
        ApprovalInput(decision="maybe", reviewer="A")


def test_no_pause_outside_a_deployment(run_folder: Path) -> None:
    from flows.pause_for_approval import wait_and_record, wait_for_approval

    assert wait_for_approval(run_folder, timeout_s=1) is None
    assert wait_and_record(run_folder, timeout_s=1) is None
    assert "flow_run_id" not in rf.read_json(run_folder / rf.INPUTS)


def test_resume_needs_a_flow_run_and_a_reachable_api(run_folder: Path) -> None:
    from prefect.settings import PREFECT_API_URL, temporary_settings

    from flows.pause_for_approval import resume_if_paused

    assert resume_if_paused(run_folder, "approved", "A", None) is False      # no flow_run_id
    inputs = rf.read_json(run_folder / rf.INPUTS)
    inputs["flow_run_id"] = "0b7f1b1e-8a57-4c1e-9d7c-3f1d2e4a5b6c"
    rf.write_json(run_folder / rf.INPUTS, inputs)
    with temporary_settings(restore_defaults={PREFECT_API_URL}):
        assert resume_if_paused(run_folder, "approved", "A", None) is False  # standalone: no API configured
    with temporary_settings({PREFECT_API_URL: "http://127.0.0.1:9/api"}):
        assert resume_if_paused(run_folder, "approved", "A", None) is False  # configured but unreachable


def test_cli_records_directly_when_the_flow_cannot_be_resumed(run_folder: Path, capsys) -> None:
    from prefect.settings import PREFECT_API_URL, temporary_settings

    from flows.cli import main

    inputs = rf.read_json(run_folder / rf.INPUTS)
    inputs["flow_run_id"] = "0b7f1b1e-8a57-4c1e-9d7c-3f1d2e4a5b6c"
    rf.write_json(run_folder / rf.INPUTS, inputs)
    render_report(run_folder)
    with temporary_settings({PREFECT_API_URL: "http://127.0.0.1:9/api"}):
        assert main(["approve", str(run_folder), "--reviewer", "A"]) == 0
    assert [r["decision"] for r in gate.read_log(run_folder.parents[1])] == ["approved"]
    assert "approved: plan" in capsys.readouterr().out


def test_command_module_does_not_import_prefect() -> None:
    code = "import sys, flows.commands.approve; print('prefect' in sys.modules)"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout
    assert out.strip() == "False"


@pytest.mark.slow
def test_plain_flow_run_does_not_pause(run_folder: Path, prefect_harness) -> None:
    """Inside a flow run that no deployment started, nobody could resume it, so it must not pause."""
    from prefect import flow

    from flows.pause_for_approval import wait_for_approval

    @flow
    def nightly_tail(run: str) -> object:
        return wait_for_approval(Path(run), timeout_s=5)

    assert nightly_tail(str(run_folder)) is None


@pytest.mark.slow
def test_cli_resumes_a_paused_flow_run(run_folder: Path, prefect_harness) -> None:
    """A paused flow run (on the test server) gets the reviewer's decision as its run input."""
    import threading
    import time

    from prefect import flow
    from prefect.context import FlowRunContext
    from prefect.flow_runs import pause_flow_run

    from flows.pause_for_approval import ApprovalInput, resume_if_paused

    got: dict[str, object] = {}

    @flow
    def paused(run: str) -> None:
        inputs = rf.read_json(Path(run) / rf.INPUTS)
        inputs["flow_run_id"] = str(FlowRunContext.get().flow_run.id)
        rf.write_json(Path(run) / rf.INPUTS, inputs)
        got["input"] = pause_flow_run(wait_for_input=ApprovalInput, timeout=90, poll_interval=1)

    worker = threading.Thread(target=paused, args=(str(run_folder),), daemon=True)
    worker.start()
    resumed = False
    for _ in range(120):
        time.sleep(0.5)
        correction = gate.ExpertCorrection("B1", "06:30-09:30", "ETWT")
        if gate.flow_run_id(run_folder) and resume_if_paused(run_folder, "rejected", "A", "night cycle",
                                                                  correction):
            resumed = True
            break
    worker.join(60)
    assert resumed and isinstance(got.get("input"), ApprovalInput)
    answer = got["input"]
    assert (answer.decision, answer.reviewer, answer.note) == ("rejected", "A", "night cycle")
    assert answer.expert() == gate.ExpertCorrection("B1", "06:30-09:30", "ETWT", {})
