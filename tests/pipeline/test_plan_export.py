"""Plan JSON <-> SUMO additional file: lossless, and SUMO itself loads and switches the programs."""

from __future__ import annotations

import json
import re

import pytest
from conftest import SAMPLE

from pipeline.errors import UserError
from pipeline.network import load_network
from pipeline.plan import IntersectionPlan, PeriodProgram, PhaseTiming, Plan
from pipeline.sumo.programs import plan_from_additional, plan_to_additional


def _plan(network) -> Plan:
    def prog(start, end, greens, offset, ped=False):
        phases = tuple(PhaseTiming(n, g, 3, 2) for n, g in zip(("ETWT", "ELWL", "NTST", "NLSL"), greens))
        if ped:
            phases += (PhaseTiming("PED", 22, 0, 2),)
        return PeriodProgram(start, end, sum(p.duration_s for p in phases), offset, phases)
    periods = (prog("00:00", "07:00", (30, 8, 22, 8), 0), prog("07:00", "09:00", (40, 12, 24, 10), 17, True),
               prog("09:00", "24:00", (34, 9, 22, 9), 5))
    return Plan(district="sample", target_date="2026-10-19", name="candidate", inputs={"history": "ab"},
                policy={"policy": "max-pressure"},
                intersections=tuple(IntersectionPlan(i, periods) for i in sorted(network.intersections)))


def test_plan_round_trips_through_sumo_file(tmp_path):
    network = load_network(SAMPLE / "network.net.xml")
    plan = _plan(network)
    add = plan_to_additional(plan, network, tmp_path / "plan.add.xml", timezone="Asia/Shanghai")
    back = plan_from_additional(add, network, district=plan.district, target_date=plan.target_date,
                                name=plan.name, inputs=plan.inputs, policy=plan.policy)
    assert back.plan_id == plan.plan_id
    assert back.to_dict() == plan.to_dict()
    again = Plan.from_dict(json.loads(plan.to_json()))
    assert again.plan_id == plan.plan_id


def test_edited_plan_json_is_refused(tmp_path):
    network = load_network(SAMPLE / "network.net.xml")
    d = _plan(network).to_dict()
    d["intersections"][0]["periods"][0]["offset_s"] = 9
    (tmp_path / "p.json").write_text(json.dumps(d))
    with pytest.raises(UserError, match="does not match its id"):
        Plan.read(tmp_path / "p.json")


def test_sumo_loads_the_programs_and_switches_by_time(tmp_path):
    import libsumo

    import pipeline.sumo  # noqa: F401
    network = load_network(SAMPLE / "network.net.xml")
    add = plan_to_additional(_plan(network), network, tmp_path / "plan.add.xml", timezone="Asia/Shanghai")
    libsumo.start([pipeline.sumo.binary("sumo"), "-n", str(network.path), "-a", str(add),
                   "-b", str(7 * 3600 - 60), "-e", str(7 * 3600 + 60), "--no-step-log", "--no-warnings"])
    try:
        libsumo.simulationStep(7 * 3600 - 30)
        before = libsumo.trafficlight.getProgram("B0")
        libsumo.simulationStep(7 * 3600 + 30)
        after = libsumo.trafficlight.getProgram("B0")
        logic = [lg for lg in libsumo.trafficlight.getAllProgramLogics("B0") if lg.programID == after][0]
    finally:
        libsumo.close()
    assert before == "candidate@00:00"
    assert after == "candidate@07:00"
    assert sum(p.duration for p in logic.phases) == 40 + 12 + 24 + 10 + 20 + 24
    assert [p.name for p in logic.phases][-2:] == ["PED", "PED:r"]


def test_an_actuated_plan_round_trips_and_passes_the_monitor(tmp_path):
    from dataclasses import replace

    from pipeline.district import load_district
    from planner.judge import monitor
    district = load_district()
    network = load_network(SAMPLE / "network.net.xml")
    plan = _plan(network)
    plan = replace(plan, intersections=tuple(IntersectionPlan(ip.intersection_id, tuple(
        replace(p, phases=tuple(replace(ph, min_green_s=ph.green_s, max_green_s=ph.green_s + 3)
                                for ph in p.phases)) for p in ip.periods)) for ip in plan.intersections))
    add = plan_to_additional(plan, network, tmp_path / "plan.add.xml", timezone="Asia/Shanghai")
    back = plan_from_additional(add, network, district=plan.district, target_date=plan.target_date,
                                name=plan.name, inputs=plan.inputs, policy=plan.policy)
    assert back.to_dict() == plan.to_dict()
    # the ranges add no fault to the fixed plan's own (its periods break the sample's pedestrian windows)
    fixed = plan_to_additional(_plan(network), network, tmp_path / "fixed.add.xml", timezone="Asia/Shanghai")
    known = monitor.check_file(fixed, network.path, district.signal, load_in_sumo=False)
    assert monitor.check_file(add, network.path, district.signal, load_in_sumo=False) == known
    assert monitor.sumo_load_faults(add.read_bytes(), network.path) == []
    # a minimum under the district's minimum green is what the monitor is there to stop
    text = re.sub(r'minDur="\d+"', 'minDur="3"', add.read_text(), count=1)
    (tmp_path / "short.add.xml").write_text(text)
    new = set(monitor.check_file(tmp_path / "short.add.xml", network.path, district.signal, load_in_sumo=False))
    assert any("green 3 s, below the minimum" in f for f in new - set(known)), new - set(known)
