"""The exclusive pedestrian interval of a street program (every vehicle link red while pedestrians
cross, as the sample district's 22 s "PED"): a phase group of its own, run as the street times it
and left out only outside the district's pedestrian-phase hours."""

from __future__ import annotations

from pathlib import Path

from pipeline.district import SignalSettings
from pipeline.plan import IntersectionPlan, Plan
from pipeline.signals import PED_PHASE, read_signals, with_programs
from pipeline.sumo.programs import additional_to_periods, plan_to_additional
from planner.control.phases import signal_phases
from planner.design.retiming import can_skip, lean_structures, min_greens, program, violations, walk_left_out

SAMPLE = Path(__file__).resolve().parents[2] / "districts" / "sample"
HOURS = SignalSettings(pedestrian_phase_hours=("07:00-09:00",))


def _sample_signal(tmp_path: Path):
    net = with_programs(SAMPLE / "network.net.xml", [SAMPLE / "incumbent.add.xml"], tmp_path / "net.xml")
    return net, read_signals(net)["A0"]


def test_a_long_all_red_phase_is_the_walk_not_part_of_the_change_before_it(tmp_path):
    _, sig = _sample_signal(tmp_path)
    assert [g.name for g in sig.groups] == ["P0", "P1", "P2", "P3", PED_PHASE]
    p3, walk = sig.group("P3"), sig.group(PED_PHASE)
    assert (p3.yellow_s, p3.all_red_s) == (3, 2)            # its own clearance only, not the walk's 22 s
    assert (walk.green_s, walk.all_red_s, walk.is_walk) == (22, 2, True)
    assert sig.cycle_s == 130                               # the program still runs as the street does
    assert min_greens(sig, HOURS)[PED_PHASE] == 22          # no plan shortens what the street gives pedestrians
    assert PED_PHASE not in signal_phases(sig).names        # a policy calls vehicle phases only


def test_a_clearance_all_red_stays_in_the_change_interval():
    from pipeline.signals import phase_groups
    groups, _ = phase_groups([("GGrr", 30), ("yyrr", 3), ("rrrr", 5), ("rrGG", 30), ("rryy", 3), ("rrrr", 5)])
    assert [g.name for g in groups] == ["P0", "P1"] and all(g.all_red_s == 5 for g in groups)


def test_the_walk_runs_in_the_pedestrian_hours_and_is_left_out_outside_them(tmp_path):
    _, sig = _sample_signal(tmp_path)
    asked = {"P0": 30, "P1": 10, "P2": 20, "P3": 10, PED_PHASE: 60}   # a search's greens never time the walk
    night = program(sig, "00:00", "06:30", asked, HOURS, skip=walk_left_out(sig, HOURS, "00:00", "06:30"))
    peak = program(sig, "06:30", "09:30", asked, HOURS, skip=walk_left_out(sig, HOURS, "06:30", "09:30"))
    assert [p.name for p in night.phases] == ["P0", "P1", "P2", "P3"] and violations(night, sig, HOURS) == []
    assert next(p.green_s for p in peak.phases if p.name == PED_PHASE) == 22
    assert peak.cycle_s == night.cycle_s + 24 and violations(peak, sig, HOURS) == []
    # left out in its hours, the program breaks a constraint the judge reads
    broken = program(sig, "07:00", "08:00", asked, HOURS, skip=frozenset({PED_PHASE}))
    assert any("exclusive pedestrian interval" in v for v in violations(broken, sig, HOURS))
    # a district that names no pedestrian hours keeps the street's walk all day
    assert walk_left_out(sig, SignalSettings(), "00:00", "06:30") == frozenset()
    assert violations(night, sig, SignalSettings()) != []
    # the fewest-phases starts leave out vehicle phases only; the walk goes by the hour
    assert all(PED_PHASE not in skip for skip in lean_structures(sig, {g.name: 10.0 for g in sig.groups}, HOURS, n=5))
    assert can_skip(sig, frozenset({PED_PHASE}), HOURS)


def test_a_plan_without_the_walk_writes_and_reads_back_and_the_walk_is_all_red(tmp_path):
    from pipeline.network import load_network
    net, _ = _sample_signal(tmp_path)
    network = load_network(net)
    sig = network.signals["A0"]
    night = program(sig, "00:00", "06:30", {}, HOURS, skip=walk_left_out(sig, HOURS, "00:00", "06:30"))
    peak = program(sig, "06:30", "24:00", {}, HOURS)
    plan = Plan(district="sample", target_date="2026-10-19", name="walk", inputs={}, policy={},
                intersections=(IntersectionPlan("A0", (night, peak)),))
    add = plan_to_additional(plan, network, tmp_path / "plan.add.xml", timezone="UTC")
    assert additional_to_periods(add, network)["A0"] == [night, peak]
    text = add.read_text()
    assert text.count(f'name="{PED_PHASE}"') == 1
    assert f'duration="22" state="{sig.group(PED_PHASE).green_state}"' in text


def test_timing_sheets_of_a_plan_on_the_street_groups_carry_the_walk_and_read_back(tmp_path):
    import shutil

    from pipeline.district import load_district
    from pipeline.network import load_network
    from pipeline.timing_sheets import plan_from_sheets, write_plan_sheets
    d = tmp_path / "district"
    d.mkdir()
    shutil.copy(SAMPLE / "district.toml", d)
    shutil.copy(SAMPLE / "incumbent.add.xml", d)
    (d / "history").symlink_to(SAMPLE / "history")
    with_programs(SAMPLE / "network.net.xml", [SAMPLE / "incumbent.add.xml"], d / "network.net.xml")
    district = load_district(d)
    network = load_network(district.network_file)
    settings = district.signal   # the sample's pedestrian-phase hours: 07:00-09:00 and 17:00-19:00
    periods = {s: (program(sig, "00:00", "07:00", {}, settings, skip=walk_left_out(sig, settings, "00:00", "07:00")),
                   program(sig, "07:00", "24:00", {}, settings)) for s, sig in network.signals.items()}
    plan = Plan(district="sample", target_date="2026-10-19", name="walk", inputs={}, policy={},
                intersections=tuple(IntersectionPlan(s, ps) for s, ps in sorted(periods.items())))
    write_plan_sheets(plan, network, district, tmp_path / "sheets")
    rows = (tmp_path / "sheets" / "phases.csv").read_text().splitlines()
    assert "A0,5,PED,,,,0,22,0,2,0,0" in rows   # numbered in the street's order, its least green the street's walk
    # changes are marked against the street program the groups come from (the incumbent file names NEMA phases)
    first = next(r for r in (tmp_path / "sheets" / "patterns.csv").read_text().splitlines() if r.startswith("A0,1,"))
    assert "split_1 43" in first and "split_5 24" in first   # ETWT's 38 + 3 + 2 s; the walk left out at night
    back = plan_from_sheets(tmp_path / "sheets", network, settings, district="sample", target_date="2026-10-19")
    assert {ip.intersection_id: ip.periods for ip in back.intersections} == periods
