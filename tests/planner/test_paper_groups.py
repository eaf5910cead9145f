"""A policy's greens on the paper's four phases read as the street program's own phase groups."""

from __future__ import annotations

from pathlib import Path

import pytest

from pipeline.network import load_network
from pipeline.signals import PED_PHASE, with_programs
from planner.control.phases import paper_groups
from planner.search.incumbent_search import _own_phase_greens

REPO = Path(__file__).resolve().parents[2]
SAMPLE = REPO / "districts" / "sample"
KN_HZ = REPO.parent / "shared" / "data" / "networks" / "hangzhou_1x1_kn-hz_18041608_1h"


def test_the_paper_phases_are_the_street_groups_that_serve_the_same_movements(tmp_path):
    net = with_programs(SAMPLE / "network.net.xml", [SAMPLE / "incumbent.add.xml"], tmp_path / "street.net.xml")
    network = load_network(net)
    inter = network.intersections["A0"]
    assert paper_groups(inter, network.signals[inter.tls_id]) == {"ETWT": "P0", "ELWL": "P1", "NTST": "P2",
                                                                  "NLSL": "P3"}
    rollout = {"A0": {"ETWT": 40.0, "ELWL": 10.0, "NTST": 25.0, "NLSL": 0.0}, "B0": {"ETWT": 0.0}}
    greens = _own_phase_greens(rollout, network.signals, network)
    # the walk gets no green from a policy: the search runs it by the hour; a rollout without green starts nothing
    assert greens == {"A0": {"P0": 40.0, "P1": 10.0, "P2": 25.0, "P3": 0.0, PED_PHASE: 0.0}}


def test_a_street_program_whose_phases_are_not_the_paper_four_takes_no_policy_greens():
    # netconvert's own programs on the sample network let the lefts go with the throughs
    network = load_network(SAMPLE / "network.net.xml")
    inter = network.intersections["A0"]
    assert paper_groups(inter, network.signals[inter.tls_id]) == {}
    assert _own_phase_greens({"A0": {"ETWT": 40.0, "NTST": 20.0}}, network.signals, network) == {}


def test_a_real_cross_maps_in_its_own_order():
    if not KN_HZ.exists():
        pytest.skip("the shared networks are not on this machine")
    network = load_network(next(KN_HZ.glob("*.net.xml")))
    inter = next(iter(network.intersections.values()))
    assert paper_groups(inter, network.signals[inter.tls_id]) == {"ETWT": "P0", "NTST": "P1", "ELWL": "P2",
                                                                  "NLSL": "P3"}


def test_a_four_phase_program_runs_on_the_street_groups_with_its_cycle_offset_and_greens(tmp_path):
    from dataclasses import replace

    from pipeline.district import load_district
    from planner.design.retiming import from_four_phases
    from planner.design.synthesis import program_from_greens
    net = with_programs(SAMPLE / "network.net.xml", [SAMPLE / "incumbent.add.xml"], tmp_path / "street.net.xml")
    network = load_network(net)
    settings = load_district(SAMPLE).signal   # pedestrian-phase hours 07:00-09:00 and 17:00-19:00
    inter = network.intersections["A0"]
    sig = network.signals[inter.tls_id]
    greens = {"ETWT": 40, "ELWL": 12, "NTST": 25, "NLSL": 10}
    for start, end, walk in (("09:30", "16:30", False), ("06:30", "09:30", True)):
        four = replace(program_from_greens(inter, start, end, greens, settings), offset_s=17)
        assert any(p.name == PED_PHASE for p in four.phases) is walk
        own = from_four_phases(sig, inter, four, settings, start, end)
        assert own is not None and (own.cycle_s, own.offset_s) == (four.cycle_s, 17)
        assert [(p.name, p.green_s) for p in own.phases] == [
            ("P0", next(p.green_s for p in four.phases if p.name == "ETWT")),
            ("P1", next(p.green_s for p in four.phases if p.name == "ELWL")),
            ("P2", next(p.green_s for p in four.phases if p.name == "NTST")),
            ("P3", next(p.green_s for p in four.phases if p.name == "NLSL")),
            *([(PED_PHASE, 22)] if walk else [])]
    # netconvert's own programs serve other movements together: no four-phase program maps onto them
    bare = load_network(SAMPLE / "network.net.xml")
    four = program_from_greens(bare.intersections["A0"], "09:30", "16:30", greens, settings)
    assert from_four_phases(bare.signals["A0"], bare.intersections["A0"], four, settings, "09:30", "16:30") is None


def test_a_four_phase_plan_is_a_start_on_the_crosses_it_maps_and_webster_elsewhere(tmp_path):
    from pipeline.district import load_district
    from pipeline.plan import IntersectionPlan, Plan
    from planner.design.synthesis import program_from_greens
    from planner.search.incumbent_search import _on_groups
    net = with_programs(SAMPLE / "network.net.xml", [SAMPLE / "incumbent.add.xml"], tmp_path / "street.net.xml")
    network = load_network(net)
    settings = load_district(SAMPLE).signal
    greens = {"ETWT": 40, "ELWL": 12, "NTST": 25, "NLSL": 10}
    # one cross of the plan on the four phases; the others missing from it keep their Webster program
    plan = Plan(district="sample", target_date="2026-10-19", name="webster+progression", inputs={}, policy={},
                intersections=(IntersectionPlan("A0", (
                    program_from_greens(network.intersections["A0"], "00:00", "09:30", greens, settings, offset_s=9),
                    program_from_greens(network.intersections["A0"], "09:30", "24:00", greens, settings))),))
    web = {s: sentinel for s, sentinel in zip(network.signals, range(len(network.signals)))}
    progs = _on_groups(plan, network, network.signals, web, settings, "06:30", "09:30")
    assert progs is not None and progs["A0"].offset_s == 9 and [p.name for p in progs["A0"].phases][-1] == PED_PHASE
    assert {s: v for s, v in progs.items() if s != "A0"} == {s: v for s, v in web.items() if s != "A0"}
    bare = load_network(SAMPLE / "network.net.xml")   # nothing maps: no such start
    assert _on_groups(plan, bare, bare.signals, web, settings, "06:30", "09:30") is None
