"""The incumbent from the city's timing sheets: `district init --timings` and `district timings`
build its SUMO programs and WAUT from the sheets, checked against the network and by the conflict
monitor, and SUMO then runs the sheets' timing; bad sheets are one line naming the file, row and
field, and nothing is written."""

from __future__ import annotations

import csv
import tomllib
from pathlib import Path

import libsumo
import pytest

from flows.cli import main
from pipeline import runfolder as rf
from pipeline import timing_sheets as ts
from pipeline.district import SignalSettings, load_district
from pipeline.errors import UserError
from pipeline.network import load_network
from pipeline.plan import IntersectionPlan, PeriodProgram, PhaseTiming, Plan
from pipeline.street import street
from pipeline.sumo import run_binary
from pipeline.sumo.simulation import Simulation

HANGZHOU = Path(__file__).resolve().parents[2].parent / "shared" / "data" / "networks" / \
    "hangzhou_1x1_bc-tyc_18041610_1h"
NET = HANGZHOU / f"{HANGZHOU.name}.net.xml"
ROUTES = HANGZHOU / f"{HANGZHOU.name}.rou.xml"
SID = "intersection_1_1"
ORDER = ("ETWT", "ELWL", "NTST", "NLSL")
# two patterns: cycle 85 s from midnight, 115 s from 00:05; the network's own program runs 280 s
EARLY, LATE = (25, 10, 20, 10), (40, 12, 30, 13)

pytestmark = pytest.mark.skipif(not NET.is_file(), reason="the shared hangzhou network is not here")


def _period(start: str, end: str, greens: tuple[int, ...], offset: int) -> PeriodProgram:
    phases = tuple(PhaseTiming(name, g, 3, 2) for name, g in zip(ORDER, greens))
    return PeriodProgram(start, end, sum(p.duration_s for p in phases), offset, phases)


@pytest.fixture(scope="module")
def sheets(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """The city's sheets for the hangzhou cross: not the network's own 280-s program."""
    plan = Plan(district="city", target_date="2026-03-02", name="street", inputs={}, policy={},
                intersections=(IntersectionPlan(SID, (_period("00:00", "00:05", EARLY, 7),
                                                      _period("00:05", "24:00", LATE, 20))),))
    folder = tmp_path_factory.mktemp("city") / "sheets"
    ts.sheets_from_plan(plan, load_network(NET), SignalSettings()).write(folder)
    return folder


def _cli(capsys, *argv: str) -> tuple[int, str, str]:
    code = main(list(argv))
    out, err = capsys.readouterr()
    return code, out, err


def _snapshot(root: Path) -> dict[str, bytes]:
    return {str(p.relative_to(root)): p.read_bytes() for p in sorted(root.rglob("*")) if p.is_file()}


def _cycles_run(district: Path, until_s: int) -> dict[str, list[tuple[float, str, float]]]:
    """What libsumo runs at the signal: per program, each time its first phase starts, and each
    phase's duration there."""
    network = load_network(district / "network.net.xml")
    starts: dict[str, list[float]] = {}
    durations: dict[str, list[float]] = {}
    with Simulation(network, ROUTES, [district / "incumbent.add.xml"], 0, until_s, 1) as sim:
        last = None
        while sim.time_s < until_s - 1:
            sim.step()
            prog, k = libsumo.trafficlight.getProgram(SID), libsumo.trafficlight.getPhase(SID)
            if k == 0 and last != (prog, 0):
                starts.setdefault(prog, []).append(sim.time_s)
            if prog not in durations:
                logic = next(lg for lg in libsumo.trafficlight.getAllProgramLogics(SID) if lg.programID == prog)
                durations[prog] = [ph.duration for ph in logic.phases]
            last = (prog, k)
    return {p: [(t, p, sum(durations[p])) for t in ts_] for p, ts_ in starts.items()}


def test_init_with_timings_runs_the_sheets_timing(tmp_path: Path, sheets: Path, capsys) -> None:
    out = tmp_path / "d"
    code, _, err = _cli(capsys, "district", "init", "--net", str(NET), "--out", str(out), "--timings", str(sheets))
    assert code == 0, err
    cfg = tomllib.loads((out / "district.toml").read_text())["district"]
    assert cfg["incumbent_source"] == "timing-sheets" and cfg["incumbent_sheets"] == "incumbent-sheets"
    district = load_district(out)
    copied = out / "incumbent-sheets"
    assert district.incumbent_sheets_sha256 == rf.sha256_tree(copied) == cfg["incumbent_sheets_sha256"]
    assert {p.name: p.read_bytes() for p in copied.iterdir()} == \
        {n: (sheets / n).read_bytes() for n in ts.FILES if (sheets / n).is_file()}
    assert district.incumbent_provenance["source"] == "timing-sheets"
    assert district.incumbent_provenance["sheets"] == str(copied.resolve())
    # its patterns switch by time of day: the search reads each period's pattern on the signal's one model
    on_street = street(district.network_file, district.incumbent_additional, tmp_path / "street")
    assert on_street.switches and on_street.notes == []
    early_net, late_net = on_street.in_period("00:00", "00:05"), on_street.in_period("00:05", "24:00")
    assert (early_net.signals[SID].cycle_s, late_net.signals[SID].cycle_s) == (85, 115)

    # SUMO runs the sheets' two patterns, switched by the schedule: 85-s cycles, then 115-s from 00:05
    runs = _cycles_run(out, 600)
    assert set(runs) == {"incumbent@00:00", "incumbent@00:05"}
    early = [t for t, _, _ in runs["incumbent@00:00"]]
    late = [t for t, _, _ in runs["incumbent@00:05"] if t > 300]
    assert {b - a for a, b in zip(early, early[1:])} == {85.0}
    assert {b - a for a, b in zip(late, late[1:])} == {115.0}
    assert runs["incumbent@00:00"][0][2] == 85 and runs["incumbent@00:05"][0][2] == 115
    # each pattern's offset (7 s and 20 s to the start of 2+6 green, the program's first phase): its
    # greens start at offset + k cycles after midnight (libsumo shows a phase from the step after)
    assert {(t - 1 - 7) % 85 for t in early} == {0}
    assert {(t - 1 - 20) % 115 for t in late} == {0}


def test_without_timings_the_district_says_the_incumbent_is_the_networks(tmp_path: Path, capsys) -> None:
    out = tmp_path / "d"
    code, _, err = _cli(capsys, "district", "init", "--net", str(NET), "--out", str(out))
    assert code == 0, err
    district = load_district(out)
    assert district.incumbent_source == "network" and district.incumbent_sheets_dir is None
    assert district.incumbent_provenance == {"source": "network", "file": "incumbent.add.xml", "sheets": None,
                                             "sheets_sha256": None}
    assert not street(district.network_file, district.incumbent_additional, tmp_path / "street").switches


def test_existing_district_takes_the_sheets_and_keeps_its_settings(tmp_path: Path, sheets: Path, capsys) -> None:
    out = tmp_path / "d"
    assert _cli(capsys, "district", "init", "--net", str(NET), "--out", str(out))[0] == 0
    before = (out / "district.toml").read_text()
    toml = before.replace("min_green_s = 7 ", "min_green_s = 6 ")   # an engineer's own setting
    (out / "district.toml").write_text(toml)
    code, printed, err = _cli(capsys, "district", "timings", "--district", str(out), "--timings", str(sheets))
    assert code == 0, err
    assert "incumbent built from the timing sheets" in printed
    after = (out / "district.toml").read_text()
    assert "min_green_s = 6 " in after and 'incumbent_source = "timing-sheets"' in after
    assert after.count("incumbent_source") == 1
    # every other line of the config is kept as it was
    kept = [ln for ln in toml.splitlines() if not ln.startswith("incumbent_")]
    assert [ln for ln in after.splitlines() if not ln.startswith("incumbent_")] == kept
    district = load_district(out)
    assert district.incumbent_sheets_sha256 == rf.sha256_tree(out / "incumbent-sheets")
    runs = _cycles_run(out, 200)
    assert [c for _, _, c in runs["incumbent@00:00"]][:1] == [85]
    assert not [p for p in out.iterdir() if p.name.startswith(".timings-")]   # no work folder left


def _edit(folder: Path, name: str, row: int, field: str, value: str) -> None:
    path = folder / name
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
        fields = list(rows[0])
    rows[row - 2][field] = value
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=fields)
        w.writeheader()
        w.writerows(rows)


BAD = [
    # file, row (as the spreadsheet numbers it: the header is row 1), field, value, what the line says
    (ts.PATTERNS_CSV, 2, "split_2", "20", "patterns.csv row 2 split_2"),
    (ts.PHASES_CSV, 2, "movements", "E X", "phases.csv row 2 movements"),
    (ts.PHASES_CSV, 3, "signal", "nowhere", "phases.csv row 3 signal"),
    (ts.SCHEDULE_CSV, 3, "start", "00:00", "schedule.csv row 3 start"),
    # splits that hold every phase rule but a cycle beyond the district's longest: the conflict monitor
    (ts.PATTERNS_CSV, 3, "split_4", "80", "conflict monitor"),
]


@pytest.mark.parametrize(("name", "row", "field", "value", "says"), BAD, ids=[b[-1] for b in BAD])
def test_bad_sheets_are_refused_with_nothing_written(tmp_path: Path, sheets: Path, capsys, name: str, row: int,
                                                      field: str, value: str, says: str) -> None:
    bad = tmp_path / "bad"
    bad.mkdir()
    for n in ts.FILES:
        (bad / n).write_bytes((sheets / n).read_bytes())
    _edit(bad, name, row, field, value)
    if says == "conflict monitor":   # the pair's other split and the cycle follow, so only the monitor refuses
        _edit(bad, name, row, "split_8", "80")
        _edit(bad, name, row, "cycle_s", str(115 - 35 + 80))
    # a new district: refused, and no folder made
    new = tmp_path / "new"
    code, _, err = _cli(capsys, "district", "init", "--net", str(NET), "--out", str(new), "--timings", str(bad))
    assert code != 0 and not new.exists()
    assert says in err, err
    # an existing district: refused, and not a byte of it changed
    old = tmp_path / "old"
    assert _cli(capsys, "district", "init", "--net", str(NET), "--out", str(old))[0] == 0
    before = _snapshot(old)
    code, _, err = _cli(capsys, "district", "timings", "--district", str(old), "--timings", str(bad))
    assert code != 0 and says in err, err
    assert _snapshot(old) == before
    assert sorted(p.name for p in old.iterdir()) == sorted({k.split("/")[0] for k in before})


def test_timings_are_refused_on_a_network_of_other_signals(tmp_path: Path, sheets: Path, capsys) -> None:
    """Where a signal is not a plain four-leg cross the nightly plans against the network's own
    programs: sheets are refused there, in one line, before anything is written."""
    net_file = tmp_path / "grid.net.xml"
    run_binary("netgenerate", ["--grid", "--grid.x-number", "2", "--grid.y-number", "2", "--grid.length", "200",
                               "--default-junction-type", "traffic_light", "-o", str(net_file)])
    assert load_network(net_file).skipped
    out = tmp_path / "d"
    code, _, err = _cli(capsys, "district", "init", "--net", str(net_file), "--out", str(out), "--timings",
                        str(sheets))
    assert code != 0 and not out.exists()
    assert "not plain four-leg crosses" in err and len(err.strip().splitlines()) == 1, err


def test_a_source_of_sheets_must_name_them(tmp_path: Path, capsys) -> None:
    out = tmp_path / "d"
    assert _cli(capsys, "district", "init", "--net", str(NET), "--out", str(out))[0] == 0
    cfg = out / "district.toml"
    cfg.write_text(cfg.read_text().replace('incumbent_source = "network"', 'incumbent_source = "timing-sheets"'))
    with pytest.raises(UserError, match="incumbent_sheets"):
        load_district(out)
