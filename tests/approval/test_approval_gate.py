"""The approval gate as a safety boundary: every mutation of an exported plan is refused by
`signalplan approve` with one line, exit 2, nothing published and the approvals log unchanged;
the unmodified plan is still approved."""

from __future__ import annotations

import json
import xml.etree.ElementTree as ET
from collections.abc import Callable
from pathlib import Path

import pytest

from approval import gate
from flows.cli import main
from pipeline import runfolder as rf
from pipeline.district import SAMPLE_DISTRICT, load_district
from pipeline.network import load_network
from pipeline.plan import Plan
from pipeline.runstate import read_state, write_state
from pipeline.sumo.programs import plan_to_additional
from planner.judge import monitor
from reports.render import render_report

PROGRAM = ("B1", "policy-distilled@09:30")     # the junction and program the mutations edit


def _cli(capsys: pytest.CaptureFixture[str], *argv: str) -> tuple[int, str, str]:
    code = main(list(argv))
    out, err = capsys.readouterr()
    return code, out, err


@pytest.fixture
def reviewed(run_folder: Path) -> Path:
    render_report(run_folder)
    return run_folder


def _program(root: ET.Element) -> ET.Element:
    return next(tl for tl in root.iter("tlLogic") if (tl.get("id"), tl.get("programID")) == PROGRAM)


def _phase(tl: ET.Element, name: str) -> ET.Element:
    return next(ph for ph in tl.iter("phase") if ph.get("name") == name)


def _all_green_etwt(tl: ET.Element) -> None:   # the case: one ETWT phase all green for 1 s
    ph = _phase(tl, "ETWT")
    ph.set("state", "G" * len(ph.get("state")))
    ph.set("duration", "1")


def _ns_through_into_etwt(tl: ET.Element) -> None:   # one conflicting protected through, nothing else
    ph = _phase(tl, "ETWT")
    state = list(ph.get("state"))
    state[1] = "G"                       # link 1: the north approach's through
    ph.set("state", "".join(state))


def _yellow_1s(tl: ET.Element) -> None:
    _phase(tl, "ETWT:y").set("duration", "1")


def _no_all_red(tl: ET.Element) -> None:
    tl.remove(_phase(tl, "ETWT:r"))


def _min_green(tl: ET.Element) -> None:
    _phase(tl, "NLSL").set("duration", "3")


def _cycle_over(tl: ET.Element) -> None:
    ph = _phase(tl, "ETWT")
    ph.set("duration", str(int(ph.get("duration")) + 100))


def _offset_outside(tl: ET.Element) -> None:
    cycle = sum(int(ph.get("duration")) for ph in tl.iter("phase"))
    tl.set("offset", str(cycle + 5))


def _phase_removed(tl: ET.Element) -> None:
    for name in ("NLSL", "NLSL:y", "NLSL:r"):
        tl.remove(_phase(tl, name))


def _phase_added(tl: ET.Element) -> None:
    phases = list(tl.iter("phase"))
    at = list(tl).index(phases[-1]) + 1
    for k, name in enumerate(("NTST", "NTST:y", "NTST:r")):
        tl.insert(at + k, ET.fromstring(ET.tostring(_phase(tl, name))))


def _disagrees_with_plan_json(tl: ET.Element) -> None:   # still a safe program, just not the plan
    a, b = _phase(tl, "ETWT"), _phase(tl, "NTST")
    a.set("duration", str(int(a.get("duration")) - 1))
    b.set("duration", str(int(b.get("duration")) + 1))


MUTATIONS: list[tuple[str, Callable[[ET.Element], None], str]] = [
    ("all-green ETWT", _all_green_etwt, "conflict and are green together"),
    ("conflicting throughs", _ns_through_into_etwt, "link 1 (N T) and link 5 (E T) conflict"),
    ("yellow of 1 s", _yellow_1s, "1 s of yellow, the district sets 3 s"),
    ("no all-red", _no_all_red, "below the all-red of 2 s"),
    ("min green broken", _min_green, "green 3 s, below the minimum 7 s"),
    ("cycle over the limit", _cycle_over, "outside the district's 60-150 s"),
    ("offset outside the cycle", _offset_outside, "outside the cycle"),
    ("phase removed", _phase_removed, "phase NLSL missing"),
    ("phase added", _phase_added, "is not the SUMO export of plan.json"),
    ("plan.json and plan.add.xml disagree", _disagrees_with_plan_json, "is not the SUMO export of plan.json"),
]


def _published(run: Path) -> bool:
    return (run.parents[1] / gate.ACTIVE).exists()


@pytest.mark.parametrize("name, mutate, message", MUTATIONS, ids=[m[0] for m in MUTATIONS])
def test_every_mutation_is_refused(reviewed: Path, capsys, name: str, mutate, message: str) -> None:
    path = reviewed / rf.PLAN_SUMO
    root = ET.fromstring(path.read_bytes())
    mutate(_program(root))
    path.write_text(ET.tostring(root, encoding="unicode") + "\n")
    log_before = gate.read_log(reviewed.parents[1])
    code, out, err = _cli(capsys, "approve", str(reviewed), "--reviewer", "A", "--override", "--note", "n")
    assert code == 2 and err.count("\n") == 1 and "Traceback" not in err, err
    assert message in err, err
    assert not _published(reviewed) and gate.read_log(reviewed.parents[1]) == log_before


def test_unmodified_plan_is_approved_with_the_checked_bytes(reviewed: Path, capsys) -> None:
    code, out, err = _cli(capsys, "approve", str(reviewed), "--reviewer", "A")
    assert code == 0, err
    [rec] = gate.read_log(reviewed.parents[1])
    active = reviewed.parents[1] / gate.ACTIVE
    assert (active / rf.PLAN_SUMO).read_bytes() == (reviewed / rf.PLAN_SUMO).read_bytes()
    assert rec["sumo_sha256"] == rf.sha256_file(active / rf.PLAN_SUMO) and rec["override"] is False


def _replan(run: Path, note: str, *, seal: bool) -> Plan:
    """Write another plan into the run folder (plan.json and its SUMO file), reviewed again;
    sealed into validation and verdict only when `seal`."""
    old = Plan.read(run / rf.PLAN)
    plan = Plan(district=old.district, target_date=old.target_date, name=old.name, inputs=old.inputs,
                policy=old.policy, intersections=old.intersections, notes=(note,))
    plan.write(run / rf.PLAN)
    plan_to_additional(plan, load_network(SAMPLE_DISTRICT / "network.net.xml"), run / rf.PLAN_SUMO,
                       timezone=load_district(SAMPLE_DISTRICT).timezone)
    if seal:
        for name in (rf.VALIDATION, rf.VERDICT):
            rf.write_json(run / name, {**rf.read_json(run / name), **rf.plan_seal(run, plan.plan_id)})
    render_report(run)
    return plan


def test_swapped_plan_files_were_never_validated(reviewed: Path, capsys) -> None:
    plan = _replan(reviewed, "another plan's files", seal=False)
    code, _, err = _cli(capsys, "approve", str(reviewed), "--reviewer", "A")
    assert code == 2 and err.count("\n") == 1
    assert f"not plan {plan.plan_id} of plan.json: this plan was never validated" in err
    assert not _published(reviewed) and gate.read_log(reviewed.parents[1]) == []


@pytest.mark.parametrize("damage, message", [
    (lambda run: write_state(run, "running", stage="validate") and None, None),
    (lambda run: (run / rf.VALIDATION).unlink(), "no validation.json, so plan"),
    (lambda run: (run / rf.VERDICT).unlink(), "no verdict.json, so plan"),
    (lambda run: (run / "state.json").unlink(), "no state.json"),
])
def test_an_unfinished_run_is_refused(reviewed: Path, capsys, damage, message: str | None,
                                      dead_pid: int) -> None:
    damage(reviewed)
    if message is None:   # a run killed during validation: its process is gone
        state = rf.read_json(reviewed / "state.json")
        state["pid"] = dead_pid
        rf.write_json(reviewed / "state.json", state)
        assert read_state(reviewed)["state"] == "interrupted"
        message = "the run is interrupted in stage validate"
    code, _, err = _cli(capsys, "approve", str(reviewed), "--reviewer", "A")
    assert code == 2 and err.count("\n") == 1 and message in err, err
    assert not _published(reviewed) and gate.read_log(reviewed.parents[1]) == []


def test_not_recommended_needs_an_override_with_a_note(reviewed: Path, capsys) -> None:
    verdict = rf.read_json(reviewed / rf.VERDICT)
    rf.write_json(reviewed / rf.VERDICT, {**verdict, "verdict": "not recommended",
                                          "reasons": ["P90 mean delay 50.1 s is worse than the incumbent's 48.0 s"]})
    code, _, err = _cli(capsys, "approve", str(reviewed), "--reviewer", "A")
    assert code == 2 and "did not recommend" in err and "P90 mean delay" in err and "--override" in err
    code, _, err = _cli(capsys, "approve", str(reviewed), "--reviewer", "A", "--override")
    assert code == 2 and "--override needs --note" in err
    assert gate.read_log(reviewed.parents[1]) == [] and not _published(reviewed)
    code, _, err = _cli(capsys, "approve", str(reviewed), "--reviewer", "A", "--override", "--note", "P90 rare")
    assert code == 0, err
    [rec] = gate.read_log(reviewed.parents[1])
    assert rec["override"] is True and rec["verdict"] == "not recommended" and rec["note"] == "P90 rare"
    assert rf.read_json(reviewed.parents[1] / gate.ACTIVE / gate.ACTIVE_JSON)["override"] is True


def test_a_second_approval_for_the_date_supersedes_the_first(reviewed: Path, capsys) -> None:
    import shutil
    first = Plan.read(reviewed / rf.PLAN).plan_id
    assert _cli(capsys, "approve", str(reviewed), "--reviewer", "A")[0] == 0
    other = reviewed.parent / "secondrun001"
    shutil.copytree(reviewed, other)
    inputs = rf.read_json(other / rf.INPUTS)
    rf.write_json(other / rf.INPUTS, {**inputs, "run_id": other.name})
    second = _replan(other, "second run", seal=True).plan_id
    code, _, err = _cli(capsys, "approve", str(other), "--reviewer", "B")
    assert code == 0, err
    log = gate.read_log(reviewed.parents[1])
    assert [(r["decision"], r["plan_id"]) for r in log] == [("approved", first), ("approved", second),
                                                            ("superseded", first)]
    assert log[2]["superseded_by"] == second and log[2]["approved_by"] == "A"
    active = rf.read_json(reviewed.parents[1] / gate.ACTIVE / gate.ACTIVE_JSON)
    assert active["plan_id"] == second and [s["plan_id"] for s in active["superseded"]] == [first]


def test_report_commands_work_from_any_folder(run_folder: Path, monkeypatch, tmp_path: Path) -> None:
    monkeypatch.chdir(run_folder.parents[3])
    render_report(run_folder.relative_to(run_folder.parents[3]))
    html = (run_folder / rf.REPORT).read_text()
    assert f"signalplan approve {run_folder.resolve()} --reviewer" in html


def test_monitor_passes_the_sample_district_plans(run_folder: Path) -> None:
    district = load_district(SAMPLE_DISTRICT)
    assert monitor.check_file(run_folder / rf.PLAN_SUMO, district.network_file, district.signal) == []
    # The plan on the street today: four phases with a pedestrian phase, right turns on red.
    assert monitor.check_file(district.incumbent_file, district.network_file, district.signal) == []


def test_permissive_left_may_run_with_the_opposing_through_a_protected_one_may_not() -> None:
    district = load_district(SAMPLE_DISTRICT)
    sig = monitor.network_conflicts(str(district.network_file.resolve()))["A1"]
    through = "rGGrrrrrrGGrrrrr"          # N and S throughs (links 1-2, 9-10)
    assert monitor.concurrent_conflicts(through, sig) == []
    assert monitor.concurrent_conflicts(through[:3] + "g" + through[4:], sig) == []      # N left permissive
    assert (3, 9) in monitor.concurrent_conflicts(through[:3] + "G" + through[4:], sig)  # N left protected
    assert (1, 5) in monitor.concurrent_conflicts("rGGrrGGrrrrrrrrr", sig)               # N and E throughs


def test_plan_json_with_an_edited_cycle_is_one_line(reviewed: Path, capsys) -> None:
    plan = json.loads((reviewed / rf.PLAN).read_text())
    plan["intersections"][0]["periods"][0]["cycle_s"] += 7
    (reviewed / rf.PLAN).write_text(json.dumps(plan))
    code, _, err = _cli(capsys, "approve", str(reviewed), "--reviewer", "A")
    assert code == 2 and err.count("\n") == 1 and "plan.json: not a readable plan" in err and "cycle is" in err


def test_the_verdict_refuses_programs_the_monitor_fails(run_folder: Path) -> None:
    from planner.judge.verdict import judge
    district = load_district(SAMPLE_DISTRICT)
    network = load_network(district.network_file)
    plan = Plan.read(run_folder / rf.PLAN)
    rows = rf.read_json(run_folder / rf.VALIDATION)
    ok = judge(plan, network, district, rows["network"], rows["approaches"], programs=run_folder / rf.PLAN_SUMO)
    assert ok["monitor"] == [] and not any(r.startswith("conflict monitor") for r in ok["reasons"])
    root = ET.fromstring((run_folder / rf.PLAN_SUMO).read_bytes())
    _all_green_etwt(_program(root))
    bad = run_folder / "mutated.add.xml"
    bad.write_text(ET.tostring(root, encoding="unicode"))
    verdict = judge(plan, network, district, rows["network"], rows["approaches"], programs=bad)
    assert verdict["verdict"] == "not recommended" and verdict["monitor"]
    assert any(r.startswith("conflict monitor: B1 program policy-distilled@09:30") for r in verdict["reasons"])
