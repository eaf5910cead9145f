"""Every signal constraint: each check fires on a program that breaks it, and refused settings say why."""

from __future__ import annotations

from dataclasses import replace

import pytest
from conftest import SAMPLE

from pipeline.district import SignalSettings
from pipeline.errors import UserError
from pipeline.network import load_network
from pipeline.plan import PeriodProgram, PhaseTiming
from planner.design.synthesis import program_from_greens, retime
from planner.judge.constraints import check_settings, minimum_greens, pedestrian_time_s, violations

SIG = SignalSettings(pedestrian_phase_hours=("07:00-09:00",))


@pytest.fixture(scope="module")
def inter():
    return load_network(SAMPLE / "network.net.xml").intersections["B0"]


def _program(start="10:00", end="12:00", greens=(30, 10, 25, 10), yellow=3, all_red=2, ped=None):
    phases = [PhaseTiming(n, g, yellow, all_red) for n, g in zip(("ETWT", "ELWL", "NTST", "NLSL"), greens)]
    if ped is not None:
        phases.append(PhaseTiming("PED", ped, 0, all_red))
    return PeriodProgram(start, end, sum(p.duration_s for p in phases), 0, tuple(phases))


def test_a_sound_program_passes(inter):
    assert violations(_program(), inter, SIG) == []


def test_minimum_green(inter):
    broken = violations(_program(greens=(30, 5, 25, 10)), inter, SIG)
    assert any("ELWL: green 5 s below the minimum 7 s" in v for v in broken)


def test_yellow_and_all_red(inter):
    assert any("yellow 4 s" in v for v in violations(_program(yellow=4), inter, SIG))
    assert any("all-red 1 s below 2 s" in v for v in violations(_program(all_red=1), inter, SIG))


def test_pedestrian_minimum_from_crosswalk_length(inter):
    # B0's legs are 16 m kerb to kerb: 7 s walk + ceil(16 / 1.07) = 22 s beside a through phase
    assert inter.crossing_m["E"] == 16.0 and pedestrian_time_s(16.0, SIG) == 22
    assert minimum_greens(inter, SIG, exclusive_ped=False)["NTST"] == 22
    assert minimum_greens(inter, SIG, exclusive_ped=True)["NTST"] == SIG.min_green_s
    broken = violations(_program(greens=(30, 10, 20, 10)), inter, SIG)
    assert any("NTST: green 20 s below the minimum 22 s" in v for v in broken)


def test_max_cycle(inter):
    broken = violations(_program(greens=(70, 10, 50, 10)), inter, SIG)
    assert any("above the maximum 150 s" in v for v in broken)


def test_mandatory_pedestrian_phase(inter):
    assert any("no pedestrian phase" in v for v in violations(_program("07:30", "08:30"), inter, SIG))
    ok = _program("07:30", "08:30", greens=(30, 10, 10, 10), ped=22)
    assert violations(ok, inter, SIG) == []
    short = _program("07:30", "08:30", greens=(30, 10, 10, 10), ped=15)
    assert any("PED: green 15 s below the minimum 22 s" in v for v in violations(short, inter, SIG))


def test_programs_built_from_any_greens_are_safe(inter):
    for start, end in (("06:00", "07:00"), ("07:00", "09:00")):
        for greens in ({"ETWT": 200}, {"NLSL": 1}, {}, {"ETWT": 40, "NTST": 3, "ELWL": 0, "NLSL": 90}):
            prog = program_from_greens(inter, start, end, greens, SIG)
            assert violations(prog, inter, SIG) == [], (start, greens)
            for cycle in (60, 95, 150, 400):
                assert violations(retime(prog, inter, SIG, cycle), inter, SIG) == []


def test_refused_settings_name_the_setting(inter):
    with pytest.raises(UserError, match="min_green_s=40"):
        check_settings(replace(SIG, min_green_s=40))
    with pytest.raises(UserError, match="min_cycle_s=160"):
        check_settings(replace(SIG, min_cycle_s=160))
    with pytest.raises(UserError, match="pedestrian_phase_hours"):
        check_settings(replace(SIG, max_cycle_s=70, min_cycle_s=60), inter)
    with pytest.raises(UserError, match="pedestrian_phase_hours entry '09:00-07:00': start must be before"):
        check_settings(replace(SIG, pedestrian_phase_hours=("09:00-07:00",)))
    with pytest.raises(ValueError, match="pedestrian_phase_hours"):   # not HH:MM-HH:MM: refused by the type
        replace(SIG, pedestrian_phase_hours=("9-7",))
    check_settings(SIG, inter)
