"""Timing sheets: a run's plan exported as the CSV set, checked field by field against plan.json and
the SUMO file; read back to the same SUMO programs; published by `approve` only as exported; and
bad sheets refused with a line per defect naming the file, row and field."""

from __future__ import annotations

import csv
import re
import shutil
import xml.etree.ElementTree as ET
from pathlib import Path

import pytest

from approval import gate
from flows.cli import main
from pipeline import runfolder as rf
from pipeline import timing_sheets as ts
from pipeline.district import SAMPLE_DISTRICT, load_district
from pipeline.errors import UserError
from pipeline.network import load_network
from pipeline.plan import Plan
from pipeline.sumo import run_binary
from pipeline.sumo.programs import plan_to_additional
from planner.design.retiming import incumbent_program, plan_of
from planner.judge.constraints import pedestrian_time_s
from reports.render import render_report


@pytest.fixture(scope="module")
def network():
    return load_network(SAMPLE_DISTRICT / "network.net.xml")


@pytest.fixture(scope="module")
def district():
    return load_district(SAMPLE_DISTRICT)


def _rows(path: Path) -> list[dict[str, str]]:
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def _programs(path: Path) -> list[tuple[str, str, str, list[tuple[str, str, str]]]]:
    """Every tlLogic as (id, programID, offset, phases) and every WAUT switch: what SUMO runs."""
    root = ET.parse(path).getroot()
    out = [(tl.get("id", ""), tl.get("programID", ""), tl.get("offset", ""),
            [(ph.get("duration", ""), ph.get("state", ""), ph.get("name", "")) for ph in tl.iter("phase")])
           for tl in root.iter("tlLogic")]
    out += [("waut", w.get("id", ""), "", [(s.get("time", ""), s.get("to", ""), "") for s in w.iter("wautSwitch")])
            for w in root.iter("WAUT")]
    return out


def test_export_matches_plan_json_and_the_sumo_file_field_by_field(run_folder: Path, network, district) -> None:
    sheets = run_folder / rf.TIMING_SHEETS
    plan = Plan.read(run_folder / rf.PLAN)
    phases, patterns, schedule = (_rows(sheets / n) for n in (ts.PHASES_CSV, ts.PATTERNS_CSV, ts.SCHEDULE_CSV))
    sumo = {(tl.get("id"), tl.get("programID")): tl
            for tl in ET.parse(run_folder / rf.PLAN_SUMO).getroot().iter("tlLogic")}
    table = {(r["signal"], int(r["phase"])): r for r in phases}
    assert len(patterns) == sum(len(ip.periods) for ip in plan.intersections) == 50
    for ip in plan.intersections:
        rows = [r for r in patterns if r["signal"] == ip.intersection_id]
        days = [r for r in schedule if r["signal"] == ip.intersection_id]
        assert [(d["start"], d["day_type"]) for d in days] == [(p.start, plan.target_date) for p in ip.periods]
        for row, day, period in zip(rows, days, ip.periods):
            tl = sumo[(network.intersections[ip.intersection_id].tls_id, f"{plan.name}@{period.start}")]
            assert int(row["pattern"]) == int(day["pattern"])
            assert int(row["cycle_s"]) == period.cycle_s == sum(int(ph.get("duration")) for ph in tl.iter("phase"))
            # the sequence, in NEMA pairs, runs the plan's phases in the SUMO file's order
            seq = [tuple(int(n) for n in g.split("+")) for g in row["sequence"].split(", ")]
            greens = [ph.get("name") for ph in tl.iter("phase") if ":" not in ph.get("name")]
            assert [ts.NEMA_PAIR[n] for n in greens] == seq == [ts.NEMA_PAIR[ph.name] for ph in period.phases]
            for ph in period.phases:
                for n in ts.NEMA_PAIR[ph.name]:
                    assert int(row[f"split_{n}"]) == ph.duration_s
                    phase_row = table[(ip.intersection_id, n)]
                    assert phase_row["name"] == ph.name
                    assert (int(phase_row["yellow_s"]), int(phase_row["all_red_s"])) == (ph.yellow_s, ph.all_red_s)
                    assert int(row[f"split_{n}"]) - ph.yellow_s - ph.all_red_s == int(
                        next(x.get("duration") for x in tl.iter("phase") if x.get("name") == ph.name))
            assert not {f"split_{n}" for n in range(1, 10)} - set(row) and all(
                row[f"split_{n}"] == "" for n in range(1, 10) if not any(n in g for g in seq))
            # the offset: SUMO's first phase starts at tl's offset; the sheet refers to 2+6's green start
            assert row["offset_reference"] == "start of 2+6 green"
            lead = sum(ph.duration_s for ph in period.phases[:[p.name for p in period.phases].index("ETWT")])
            assert int(row["offset_s"]) == (int(tl.get("offset")) + lead) % period.cycle_s
            assert row["mode"] == "fixed" and tl.get("type") == "static"


def test_pedestrian_walk_and_clearance_per_crosswalk(run_folder: Path, network, district) -> None:
    rows = {(r["signal"], int(r["phase"])): r for r in _rows(run_folder / rf.TIMING_SHEETS / ts.PHASES_CSV)}
    inter = network.intersections["A0"]
    for number, leg in ((2, "S"), (6, "N"), (4, "W"), (8, "E")):
        r = rows[("A0", number)]
        assert r["crosswalks"] == f"{leg} leg" and float(r["crosswalk_m"]) == inter.crossing_m[leg]
        assert int(r["walk_s"]) == district.signal.pedestrian_walk_s
        assert int(r["walk_s"]) + int(r["ped_clearance_s"]) == pedestrian_time_s(inter.crossing_m[leg], district.signal)
    for number in (1, 3, 5, 7):   # protected lefts: no crosswalk, no pedestrian time
        assert (rows[("A0", number)]["crosswalks"], rows[("A0", number)]["walk_s"]) == ("", "0")
    assert rows[("A0", 9)]["name"] == "PED" and float(rows[("A0", 9)]["crosswalk_m"]) == max(inter.crossing_m.values())


def test_changes_are_marked_against_the_incumbent(run_folder: Path) -> None:
    patterns = _rows(run_folder / rf.TIMING_SHEETS / ts.PATTERNS_CSV)
    incumbent = Plan.read(run_folder / rf.INCUMBENT).intersection("A1").periods[0]   # 130 s, offset 0, all day
    first = next(r for r in patterns if (r["signal"], r["pattern"]) == ("A1", "1"))
    marks = dict(m.split(" ") for m in first["changed_from_incumbent"].split("; "))
    assert marks["cycle_s"] == str(incumbent.cycle_s) != first["cycle_s"]
    assert marks["offset_s"] == "0" and first["offset_s"] == "17"
    eastwest = next(p for p in incumbent.phases if p.name == "ETWT")
    assert marks["split_2"] == marks["split_6"] == str(eastwest.duration_s) != first["split_2"]
    assert marks["split_9"] == str(next(p for p in incumbent.phases if p.name == "PED").duration_s)   # left out now
    peak = next(r for r in patterns if (r["signal"], r["pattern"]) == ("A1", "4"))   # the incumbent's cycle kept
    assert "cycle_s" not in peak["changed_from_incumbent"] and peak["cycle_s"] == str(incumbent.cycle_s)


def test_yellow_start_reference_moves_the_offset_by_the_green(run_folder: Path, network, district) -> None:
    plan = Plan.read(run_folder / rf.PLAN)
    signal = district.signal.__class__(**{**district.signal.__dict__, "offset_reference": "yellow_start"})
    sheets = ts.sheets_from_plan(plan, network, signal)
    period = plan.intersection("A1").periods[0]
    pattern = next(p for p in sheets.patterns if (p.signal, p.pattern) == ("A1", 1))
    green = next(p.green_s for p in period.phases if p.name == "ETWT")
    assert pattern.offset_reference == "start of 2+6 yellow"
    assert pattern.offset_s == (period.offset_s + green) % period.cycle_s
    back = _import(sheets, run_folder / "yellow", network, signal, plan)
    assert back.intersection("A1").periods == plan.intersection("A1").periods


def _import(sheets: ts.TimingSheets, folder: Path, network, signal, plan: Plan) -> Plan:
    sheets.write(folder)
    return ts.plan_from_sheets(folder, network, signal, district=plan.district, target_date=plan.target_date,
                               name=plan.name, inputs=plan.inputs)


def test_round_trip_gives_the_same_sumo_programs(run_folder: Path, network, district, tmp_path: Path) -> None:
    plan = Plan.read(run_folder / rf.PLAN)
    back = ts.plan_from_sheets(run_folder / rf.TIMING_SHEETS, network, district.signal, district=plan.district,
                               target_date=plan.target_date, name=plan.name, inputs=plan.inputs)
    assert back.intersections == plan.intersections
    again = plan_to_additional(back, network, tmp_path / "again.add.xml", timezone=district.timezone)
    assert _programs(again) == _programs(run_folder / rf.PLAN_SUMO) and len(_programs(again)) == 60
    # and the sheets of the plan read back are the same bytes
    assert ts.district_sheets(back, network, district).files() == {
        n: (run_folder / rf.TIMING_SHEETS / n).read_bytes() for n in ts.FILES}


def test_round_trip_on_a_signals_own_phases(tmp_path: Path, district) -> None:
    """Signals that are not plain crosses (a netgenerate grid with U-turns, T-junctions and
    crosswalks) keep their street program's phase order: phase n is its n-th green."""
    net_file = tmp_path / "real.net.xml"
    run_binary("netgenerate", ["--grid", "--grid.x-number", "3", "--grid.y-number", "2", "--grid.length", "200",
                               "--default-junction-type", "traffic_light", "-L", "2",
                               "--sidewalks.guess", "--crossings.guess", "-o", str(net_file)])
    net = load_network(net_file)
    assert net.skipped
    plan = plan_of({s: [incumbent_program(sig, "00:00", "07:00"), incumbent_program(sig, "07:00", "24:00")]
                    for s, sig in net.signals.items()}, district="grid", target_date="2026-12-15", name="street")
    sheets = ts.sheets_from_plan(plan, net, district.signal)
    for sid, sig in net.signals.items():
        rows = [p for p in sheets.phases if p.signal == sid]
        assert [(p.number, p.name, p.ring) for p in rows] == [(k + 1, g.name, "") for k, g in enumerate(sig.groups)]
        for row, g in zip(rows, sig.groups):
            walk, clear = ts.walk_and_clearance(sig.crossing_time_m(g), district.signal)
            assert (row.walk_s, row.ped_clearance_s, row.yellow_s, row.all_red_s) == (walk, clear, g.yellow_s,
                                                                                      g.all_red_s)
    assert any(p.crosswalks and p.walk_s for p in sheets.phases)   # the grid's crosswalks are on the sheets
    back = _import(sheets, tmp_path / "own", net, district.signal, plan)
    a = plan_to_additional(plan, net, tmp_path / "a.add.xml", timezone=district.timezone)
    b = plan_to_additional(back, net, tmp_path / "b.add.xml", timezone=district.timezone)
    assert _programs(a) == _programs(b) and len(_programs(a)) >= 2 * len(net.signals)


def test_the_gap_ending_an_actuated_green_is_on_the_sheet_and_reads_back(tmp_path: Path, network, district) -> None:
    """An actuated pattern's gap (a controller's passage time) is a column of patterns.csv: 2 s where
    the plan sets it, SUMO's 3 s where it does not, blank for fixed time; it reads back as it was,
    and a gap that is no number is named by file, row and column."""
    from dataclasses import replace

    from planner.design.retiming import actuated
    sigs = dict(sorted(network.signals.items())[:3])
    progs = {s: [actuated(sig, incumbent_program(sig, "00:00", "07:00"), district.signal, 2.0),
                 incumbent_program(sig, "07:00", "24:00")] for s, sig in sigs.items()}
    first = next(iter(progs))
    progs[first][0] = replace(progs[first][0], max_gap_s=2.0)
    plan = plan_of(progs, district="sample", target_date="2026-12-15", name="gap")
    sheets = ts.sheets_from_plan(plan, network, district.signal)
    assert [(p.signal, p.pattern, p.max_gap_s) for p in sheets.patterns if p.signal in sigs] == [
        (s, k, (2.0 if s == first else 3.0) if k == 1 else None) for s in sigs for k in (1, 2)]
    back = _import(sheets, tmp_path / "gap", network, district.signal, plan)
    assert [ip.periods for ip in back.intersections] == [ip.periods for ip in plan.intersections]
    rows = list(csv.DictReader((tmp_path / "gap" / ts.PATTERNS_CSV).open()))
    assert (rows[0]["signal"], rows[0]["max_gap_s"]) == (first, "2")
    _edit(tmp_path / "gap", ts.PATTERNS_CSV, lambda t: t.replace(",actuated,,2,", ",actuated,,soon,", 1))
    with pytest.raises(UserError, match="patterns.csv row 2 max_gap_s: 'soon'; expected seconds"):
        ts.plan_from_sheets(tmp_path / "gap", network, district.signal, district="sample", target_date="2026-12-15")


# --- approval ---------------------------------------------------------------------------------------

def _cli(capsys, *argv: str) -> tuple[int, str, str]:
    code = main(list(argv))
    out, err = capsys.readouterr()
    return code, out, err


def test_approve_publishes_the_sheets_as_exported(run_folder: Path, capsys) -> None:
    render_report(run_folder)
    code, _, err = _cli(capsys, "approve", str(run_folder), "--reviewer", "A")
    assert code == 0, err
    active = run_folder.parents[1] / gate.ACTIVE
    record = rf.read_json(active / gate.ACTIVE_JSON)
    for name in ts.FILES:
        data = (active / name).read_bytes()
        assert data == (run_folder / rf.TIMING_SHEETS / name).read_bytes() and data
        assert record["timing_sheets_sha256"][name] == rf.sha256_file(active / name)
    [rec] = gate.read_log(run_folder.parents[1])
    assert rec["timing_sheets_sha256"] == record["timing_sheets_sha256"]


@pytest.mark.parametrize("name, edit, message", [
    ("a split moved", lambda t: t.replace("12,29,12,27,12,29,12,27", "12,28,12,28,12,28,12,28", 1),
     "patterns.csv is not the timing sheet of plan.json"),
    ("a walk shortened", lambda t: re.sub(r"(A0,2,ETWT,1,W T; W R,S leg,[0-9.]+,7,3,2,)7,", r"\g<1>5,", t),
     "phases.csv is not the timing sheet of plan.json"),
    ("a file removed", None, "actuation.csv: not readable"),
])
def test_approval_refuses_a_tampered_sheet(run_folder: Path, capsys, name: str, edit, message: str) -> None:
    render_report(run_folder)
    target = run_folder / rf.TIMING_SHEETS / (message.split(" ")[0].split(":")[0])
    if edit is None:
        target.unlink()
    else:
        before = target.read_text()
        target.write_text(edit(before))
        assert target.read_text() != before
    code, _, err = _cli(capsys, "approve", str(run_folder), "--reviewer", "A")
    assert code == 2 and err.count("\n") == 1 and message in err, err
    assert not (run_folder.parents[1] / gate.ACTIVE).exists() and gate.read_log(run_folder.parents[1]) == []


def test_approval_refuses_a_run_without_sheets(run_folder: Path, capsys) -> None:
    render_report(run_folder)
    shutil.rmtree(run_folder / rf.TIMING_SHEETS)
    code, _, err = _cli(capsys, "approve", str(run_folder), "--reviewer", "A")
    assert code == 2 and "no timing-sheets/" in err and gate.read_log(run_folder.parents[1]) == []


# --- bad input -----------------------------------------------------------------------------------------

def _edit(folder: Path, name: str, fn) -> None:
    path = folder / name
    path.write_text(fn(path.read_text()))


BAD = [
    ("a signal the network lacks", ts.PHASES_CSV, lambda t: t.replace("\nA0,1,", "\nZ9,1,", 1),
     "phases.csv row 2 signal: 'Z9' is not a signal of network.net.xml"),
    ("a phase the network lacks", ts.PHASES_CSV, lambda t: t.replace("\nA0,3,NLSL,1,S L,", "\nA0,3,XLXL,1,S L,", 1),
     "phases.csv row 4 name: 'XLXL' is not a phase of signal A0"),
    ("a movement the signal lacks", ts.PHASES_CSV, lambda t: t.replace("A0,1,ELWL,1,E L,", "A0,1,ELWL,1,E U,", 1),
     "phases.csv row 2 movements: 'E U': signal A0 has no such movement"),
    ("splits not summing to the cycle", ts.PATTERNS_CSV, lambda t: t.replace("\nA0,1,80,", "\nA0,1,85,", 1),
     "patterns.csv row 2 cycle_s: splits sum to 80 s, the cycle is 85 s"),
    ("a split below min green and clearance", ts.PATTERNS_CSV,
     lambda t: t.replace("\nA0,1,80,0,start of 2+6 green,\"2+6, 1+5, 4+8, 3+7\",12,29,12,27,12,29,12,27",
                         "\nA0,1,80,0,start of 2+6 green,\"2+6, 1+5, 4+8, 3+7\",8,33,12,27,8,33,12,27", 1),
     "patterns.csv row 2 split_1: 8 s leaves 3 s of green; phase 1 needs at least 7 s (minimum green)"),
    ("overlapping schedule", ts.SCHEDULE_CSV, lambda t: t.replace("A0,2026-12-15,09:30,3", "A0,2026-12-15,06:30,3"),
     "schedule.csv row 4 start: A0 at 06:30: two patterns overlap (row 3 also starts then)"),
    ("missing times in the schedule", ts.SCHEDULE_CSV, lambda t: t.replace("A1,2026-12-15,00:00,1\n", ""),
     "schedule.csv row 7 start: A1's day starts at 06:30: the time from 00:00 has no pattern"),
]


@pytest.mark.parametrize("what, name, edit, message", BAD, ids=[b[0] for b in BAD])
def test_bad_sheets_name_file_row_and_field(run_folder: Path, network, district, what: str, name: str, edit,
                                           message: str) -> None:
    folder = run_folder / rf.TIMING_SHEETS
    before = (folder / name).read_text()
    _edit(folder, name, edit)
    assert (folder / name).read_text() != before
    with pytest.raises(UserError) as exc:
        ts.plan_from_sheets(folder, network, district.signal, district="sample", target_date="2026-12-15")
    lines = str(exc.value).splitlines()
    assert any(message in line for line in lines), lines
    assert all(str(folder) in line for line in lines)
