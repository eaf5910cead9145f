"""`signalplan approve` / `reject`: refusals with clear messages, an append-only log, the active plan."""

from __future__ import annotations

import json
import shutil
from pathlib import Path

import pytest

from approval import gate
from flows.cli import main
from pipeline import runfolder as rf
from reports.render import render_report


def _cli(capsys: pytest.CaptureFixture[str], *argv: str) -> tuple[int, str, str]:
    code = main(list(argv))
    out, err = capsys.readouterr()
    return code, out, err


def _log(run: Path) -> list[dict]:
    return gate.read_log(run.parents[1])


@pytest.fixture
def reviewed(run_folder: Path) -> Path:
    """A run whose report has been rendered, so it can be decided on."""
    render_report(run_folder)
    return run_folder


def test_approve_logs_and_exports_the_active_plan(reviewed: Path, capsys) -> None:
    code, out, err = _cli(capsys, "approve", str(reviewed), "--reviewer", "J. Chen", "--note", "peak splits fine")
    assert code == 0, err
    assert "approved: plan" in out
    [rec] = _log(reviewed)
    plan = json.loads((reviewed / rf.PLAN).read_text())
    assert rec["decision"] == "approved" and rec["reviewer"] == "J. Chen" and rec["note"] == "peak splits fine"
    assert rec["plan_id"] == plan["plan_id"] and rec["plan_sha256"] == rf.sha256_file(reviewed / rf.PLAN)
    assert rec["run"] == str(reviewed.resolve()) and rec["time"].endswith("Z")
    active = reviewed.parents[1] / "active"
    meta = json.loads((active / "active.json").read_text())
    assert meta["plan_id"] == plan["plan_id"] and meta["approved_by"] == "J. Chen"
    assert meta["sha256"] == rf.sha256_file(active / "plan.json") == rec["plan_sha256"]
    assert (active / "plan.add.xml").read_bytes() == (reviewed / rf.PLAN_SUMO).read_bytes()


def test_unknown_run(tmp_path: Path, capsys) -> None:
    code, _, err = _cli(capsys, "approve", str(tmp_path / "runs" / "sample" / "x"), "--reviewer", "A")
    assert code == 2 and "no such run folder" in err and err.count("\n") == 1
    (tmp_path / "empty").mkdir()
    code, _, err = _cli(capsys, "approve", str(tmp_path / "empty"), "--reviewer", "A")
    assert code == 2 and "not a run folder (no inputs.json or plan.json)" in err


def test_missing_reviewer(reviewed: Path, capsys) -> None:
    for argv in (["approve", str(reviewed)], ["approve", str(reviewed), "--reviewer", "  "],
                 ["reject", str(reviewed), "--note", "too long cycles"]):
        code, _, err = _cli(capsys, *argv)
        assert code == 2 and "a reviewer is required: --reviewer NAME" in err
    assert _log(reviewed) == []


def test_no_report_no_decision(run_folder: Path, capsys) -> None:
    code, _, err = _cli(capsys, "approve", str(run_folder), "--reviewer", "A")
    assert code == 2 and "no report has been rendered" in err
    assert _log(run_folder) == []


def test_plan_changed_since_the_report(reviewed: Path, capsys) -> None:
    plan = json.loads((reviewed / rf.PLAN).read_text())
    plan["notes"] = ["edited after review"]
    plan.pop("plan_id")    # a consistent edit: the plan is valid, just not the one reviewed
    (reviewed / rf.PLAN).write_text(json.dumps(plan))
    code, _, err = _cli(capsys, "approve", str(reviewed), "--reviewer", "A")
    assert code == 2 and "plan.json changed since the report was made" in err
    assert _log(reviewed) == [] and not (reviewed.parents[1] / "active").exists()


def test_approving_twice(reviewed: Path, capsys) -> None:
    assert _cli(capsys, "approve", str(reviewed), "--reviewer", "A")[0] == 0
    code, _, err = _cli(capsys, "approve", str(reviewed), "--reviewer", "B")
    assert code == 2 and "was already approved by A at" in err
    assert [r["reviewer"] for r in _log(reviewed)] == ["A"]


def test_rejecting_after_approval(reviewed: Path, capsys) -> None:
    assert _cli(capsys, "approve", str(reviewed), "--reviewer", "A")[0] == 0
    before = (reviewed.parents[1] / "active" / "active.json").read_text()
    code, _, err = _cli(capsys, "reject", str(reviewed), "--reviewer", "B", "--note", "no")
    assert code == 2 and "was approved by A at" in err and "not undone by a rejection" in err
    assert [r["decision"] for r in _log(reviewed)] == ["approved"]
    assert (reviewed.parents[1] / "active" / "active.json").read_text() == before


def test_reject_needs_a_note_and_keeps_the_active_plan(reviewed: Path, tmp_path: Path, capsys) -> None:
    code, _, err = _cli(capsys, "reject", str(reviewed), "--reviewer", "A")
    assert code == 2 and "a rejection needs a reason: --note TEXT" in err
    code, out, err = _cli(capsys, "reject", str(reviewed), "--reviewer", "A", "--note", "evening cycle too long")
    assert code == 0, err
    assert [r["decision"] for r in _log(reviewed)] == ["rejected"]
    assert not (reviewed.parents[1] / "active").exists()
    code, _, err = _cli(capsys, "approve", str(reviewed), "--reviewer", "B")
    assert code == 2 and "was rejected by A" in err


def test_rejection_leaves_the_previous_active_plan(reviewed: Path, capsys) -> None:
    assert _cli(capsys, "approve", str(reviewed), "--reviewer", "A")[0] == 0
    active = reviewed.parents[1] / "active"
    snapshot = {p.name: p.read_bytes() for p in active.iterdir()}
    # Another run of the same district, with a different plan, is rejected.
    other = reviewed.parent / "otherrun0001"
    shutil.copytree(reviewed, other)
    plan = json.loads((other / rf.PLAN).read_text())
    plan["notes"] = ["second run"]
    plan.pop("plan_id")
    (other / rf.PLAN).write_text(json.dumps(plan))
    render_report(other)
    assert _cli(capsys, "reject", str(other), "--reviewer", "B", "--note", "worse at night")[0] == 0
    assert {p.name: p.read_bytes() for p in active.iterdir()} == snapshot
    assert [r["decision"] for r in _log(reviewed)] == ["approved", "rejected"]


def test_rejection_with_expert_action_is_a_sample(reviewed: Path, capsys) -> None:
    code, out, err = _cli(capsys, "reject", str(reviewed), "--reviewer", "A", "--note", "serve the arterial",
                          "--period", "06:30-09:30", "--intersection", "B1", "--action", "ETWT")
    assert code == 0, err and "expert sample" in out
    [sample] = [json.loads(line) for line in (reviewed.parents[1] / "expert_samples.jsonl").read_text().splitlines()]
    assert sample["intersection_id"] == "B1" and sample["period"] == "06:30-09:30"
    assert sample["expert"] == {"action": "ETWT"} and sample["observation"]["queue_veh"]
    assert len(sample["prompt_sha256"]) == 64 and sample["model_phase"] in ("NTST", "NLSL", "ETWT", "ELWL")
    assert _log(reviewed)[0]["expert_sample"] is True


def test_rejection_with_splits(reviewed: Path, capsys) -> None:
    code, _, err = _cli(capsys, "reject", str(reviewed), "--reviewer", "A", "--note", "more for the side street",
                        "--period", "16:30-19:30", "--intersection", "A0", "--split", "NTST=40", "ETWT=40")
    assert code == 0, err
    sample = json.loads((reviewed.parents[1] / "expert_samples.jsonl").read_text())
    assert sample["expert"] == {"splits": {"NTST": 40, "ETWT": 40}}


@pytest.mark.parametrize("extra, message", [
    (["--period", "06:30-09:30", "--intersection", "B1"], "needs --period HH:MM-HH:MM, --intersection ID and"),
    (["--period", "6.30", "--intersection", "B1", "--action", "ETWT"], "expected HH:MM-HH:MM"),
    (["--period", "06:30-09:30", "--intersection", "Z9", "--action", "ETWT"], "'Z9' is not in plan"),
    (["--period", "06:30-09:30", "--intersection", "B1", "--action", "GO"], "expected one of NTST"),
    (["--period", "09:30-16:30", "--intersection", "B1", "--split", "PED=20"], "does not have"),
    (["--period", "06:30-09:30", "--intersection", "B1", "--split", "NTST=x"], "PHASE=SECONDS"),
])
def test_bad_expert_correction(reviewed: Path, capsys, extra: list[str], message: str) -> None:
    code, _, err = _cli(capsys, "reject", str(reviewed), "--reviewer", "A", "--note", "n", *extra)
    assert code == 2 and message in err, err
    assert _log(reviewed) == []


def test_log_is_only_appended(reviewed: Path, capsys) -> None:
    log = reviewed.parents[1] / "approvals.jsonl"
    log.write_text('{"plan_id": "older", "decision": "approved", "reviewer": "Z", "time": "t"}\n')
    first = log.read_bytes()
    assert _cli(capsys, "reject", str(reviewed), "--reviewer", "A", "--note", "n")[0] == 0
    assert log.read_bytes().startswith(first) and len(log.read_text().splitlines()) == 2
