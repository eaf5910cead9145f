"""A plan's local periods on clock-change days: the SUMO file switches at the local time."""

from __future__ import annotations

import datetime as dt
import xml.etree.ElementTree as ET
from dataclasses import replace

import pytest
from conftest import SAMPLE

from pipeline.network import load_network
from pipeline.plan import IntersectionPlan, PeriodProgram, PhaseTiming, Plan
from pipeline.sumo.programs import plan_from_additional, plan_to_additional

H = 3600
NEW_YORK = "America/New_York"


@pytest.fixture(scope="module")
def network():
    return load_network(SAMPLE / "network.net.xml")


def _plan(network, day: str, bounds=("07:00", "09:00")) -> Plan:
    def prog(start, end, greens):
        phases = tuple(PhaseTiming(n, g, 3, 2) for n, g in zip(("ETWT", "ELWL", "NTST", "NLSL"), greens))
        return PeriodProgram(start, end, sum(p.duration_s for p in phases), 0, phases)
    cuts = ("00:00", *bounds, "24:00")
    periods = tuple(prog(a, b, (30 + 4 * k, 8, 22, 8)) for k, (a, b) in enumerate(zip(cuts, cuts[1:])))
    return Plan(district="ny", target_date=day, name="candidate", inputs={}, policy={},
                intersections=tuple(IntersectionPlan(i, periods) for i in sorted(network.intersections)))


def _switches(add) -> dict[str, int]:
    waut = next(ET.parse(add).getroot().iter("WAUT"))
    return {s.get("to"): int(s.get("time")) for s in waut.iter("wautSwitch")}


@pytest.mark.parametrize("day, at_07, at_09", [
    ("2026-03-08", 6 * H, 8 * H),     # spring forward: 23 h day
    ("2026-11-01", 8 * H, 10 * H),    # fall back: 25 h day
    ("2026-06-15", 7 * H, 9 * H),
])
def test_waut_switches_at_local_time_and_reads_back_losslessly(network, tmp_path, day, at_07, at_09):
    plan = _plan(network, day)
    add = plan_to_additional(plan, network, tmp_path / "plan.add.xml", timezone=NEW_YORK)
    assert _switches(add) == {"candidate@00:00": 0, "candidate@07:00": at_07, "candidate@09:00": at_09}
    back = plan_from_additional(add, network, district=plan.district, target_date=plan.target_date,
                                name=plan.name)
    assert back.to_dict() == plan.to_dict()   # the plan keeps local "HH:MM" periods


def test_a_period_in_the_skipped_hour_never_switches_in(network, tmp_path):
    plan = _plan(network, "2026-03-08", bounds=("02:00", "02:30", "07:00"))
    add = plan_to_additional(plan, network, tmp_path / "plan.add.xml", timezone=NEW_YORK)
    # 02:00-02:30 does not exist that day: 02:30-07:00 starts where the clocks jump, 2 h after midnight
    assert _switches(add) == {"candidate@00:00": 0, "candidate@02:30": 2 * H, "candidate@07:00": 6 * H}
    assert plan_from_additional(add, network, district="ny", target_date="2026-03-08",
                                name="candidate").plan_id == plan.plan_id


def test_sumo_switches_at_six_hours_elapsed_on_a_spring_forward_day(network, tmp_path):
    import libsumo

    import pipeline.sumo
    add = plan_to_additional(_plan(network, "2026-03-08"), network, tmp_path / "plan.add.xml", timezone=NEW_YORK)
    libsumo.start([pipeline.sumo.binary("sumo"), "-n", str(network.path), "-a", str(add),
                   "-b", str(6 * H - 60), "-e", str(6 * H + 60), "--no-step-log", "--no-warnings"])
    try:
        libsumo.simulationStep(6 * H - 30)
        before = libsumo.trafficlight.getProgram("B0")
        libsumo.simulationStep(6 * H + 30)
        after = libsumo.trafficlight.getProgram("B0")
    finally:
        libsumo.close()
    assert (before, after) == ("candidate@00:00", "candidate@07:00")


def test_one_period_plans_need_no_day(network, tmp_path):
    """A whole-day program has no switch, so a probe plan with no date still exports."""
    plan = replace(_plan(network, "2026-03-08", bounds=()), target_date="")
    add = plan_to_additional(plan, network, tmp_path / "plan.add.xml", timezone=NEW_YORK)
    assert not list(ET.parse(add).getroot().iter("WAUT"))


def test_incumbent_switch_times_move_to_the_local_hours_of_a_clock_change_day(network, tmp_path):
    from pipeline.daytime import LocalDay
    from pipeline.errors import UserError
    from pipeline.sumo.programs import on_day
    # a street's file as districts have it: switch times in seconds of an ordinary day
    street = plan_to_additional(_plan(network, "2026-06-15"), network, tmp_path / "street.add.xml", timezone=NEW_YORK)
    fall = on_day(street, LocalDay(dt.date(2026, 11, 1), NEW_YORK), tmp_path / "fall.add.xml")
    assert _switches(fall) == {"candidate@00:00": 0, "candidate@07:00": 8 * H, "candidate@09:00": 10 * H}
    assert on_day(street, LocalDay(dt.date(2026, 6, 15), NEW_YORK), tmp_path / "same.add.xml") == street
    assert not (tmp_path / "same.add.xml").exists()
    assert on_day(SAMPLE / "incumbent.add.xml", LocalDay(dt.date(2026, 3, 8), NEW_YORK),
                  tmp_path / "one.add.xml") == SAMPLE / "incumbent.add.xml"   # one program all day
    bad = tmp_path / "bad.add.xml"
    bad.write_text(street.read_text().replace('time="25200"', 'time="soon"'))
    with pytest.raises(UserError, match="has time 'soon'; expected seconds"):
        on_day(bad, LocalDay(dt.date(2026, 11, 1), NEW_YORK), tmp_path / "x.add.xml")
