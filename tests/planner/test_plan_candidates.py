"""Candidates on a small real grid: tlsCycleAdaptation's output as a safe Plan, and the choice among plans."""

from __future__ import annotations

import datetime as dt
from dataclasses import replace
from pathlib import Path

import pytest

from pipeline.district import District, SignalSettings
from pipeline.network import PHASES, load_network
from pipeline.sumo import run_binary, run_tool
from planner.design.candidates import (
    WEBSTER,
    WEBSTER_ACTUATED,
    WEBSTER_OFFSETS,
    WEBSTER_PROGRESSION,
    assert_safe,
    build_candidates,
    design_vehicles,
    name_greens,
    run_cycle_adaptation,
    with_actuation,
)
from planner.search.selection import select_plan

DAY = dt.date(2000, 1, 1)


@pytest.fixture(scope="module")
def grid(tmp_path_factory) -> tuple[Path, Path]:
    """A 3x3 netgenerate grid (four-phase, left lanes) and 30 minutes of random trips through it."""
    d = tmp_path_factory.mktemp("grid")
    net = d / "grid.net.xml"
    run_binary("netgenerate", ["--grid", "--grid.number", "3", "--grid.length", "300", "--grid.attach-length",
                               "200", "--default-junction-type", "traffic_light", "-L", "2", "--turn-lanes", "1",
                               "--turn-lanes.length", "60", "--no-turnarounds", "true", "--tls.layout",
                               "opposites", "-o", str(net)])
    routes = d / "grid.rou.xml"
    run_tool("randomTrips.py", ["-n", str(net), "-r", str(routes), "-o", str(d / "trips.xml"), "-b", "0",
                                "-e", "1800", "-p", "1.2", "--fringe-factor", "max", "--validate", "--seed", "7",
                                "--min-distance", "300"])
    return net, routes


def _district(net: Path, tmp: Path) -> District:
    return District(name="grid", root=tmp, timezone="UTC", country="", network_file=net, incumbent_file=net,
                    history_dir=tmp, actual_dir=None,
                    signal=SignalSettings(pedestrian_phase_hours=("00:00-00:15",)))


def test_foreign_phases_are_named_by_their_protected_links(grid):
    network = load_network(grid[0])
    inter = network.intersections["B1"]
    # netgenerate's own program: N-S through with permissive lefts, N-S lefts, E-W through, E-W lefts
    own = [("GGGgrrrrGGGgrrrr", 33), ("yyygrrrryyygrrrr", 3), ("rrrGrrrrrrrGrrrr", 6), ("rrryrrrrrrryrrrr", 3),
           ("rrrrGGGgrrrrGGGg", 30), ("rrrryyygrrrryyyg", 3), ("rrrrrrrGrrrrrrrG", 8), ("rrrrrrryrrrrrrry", 3)]
    assert name_greens(inter, own) == {"NTST": 33, "NLSL": 6, "ETWT": 30, "ELWL": 8}


@pytest.mark.slow
def test_cycle_adaptation_becomes_a_safe_named_plan(grid, tmp_path):
    net, routes = grid
    network = load_network(net)
    district = _district(net, tmp_path)
    veh = design_vehicles(routes, 0, 1800, tmp_path / "veh.rou.xml")
    assert veh.read_text().count("<vehicle") > 1000
    tool = run_cycle_adaptation(network, district, veh, 0, tmp_path / "webster.add.xml")
    for iid, inter in network.intersections.items():
        greens = name_greens(inter, tool[inter.tls_id])
        assert set(greens) == set(PHASES) and all(g > 0 for g in greens.values()), iid
    from flows.commands.plan import counts_from_routes
    demand = counts_from_routes(routes, network, DAY, "UTC")
    plans = build_candidates(network, district, demand, DAY, [("00:00", "00:15"), ("00:15", "24:00")], routes,
                             {}, inputs={}, policy={})
    assert {WEBSTER, WEBSTER_OFFSETS, WEBSTER_PROGRESSION, WEBSTER_ACTUATED, "flow-ratio",
            "flow-ratio+offsets"} == set(plans)
    for plan in plans.values():
        assert_safe(plan, network, district)
        for ip in plan.intersections:   # the mandatory pedestrian window got its PED phase
            assert [p.name for p in ip.periods[0].phases][-1] == "PED"
            assert "PED" not in [p.name for p in ip.periods[1].phases]
    web = plans[WEBSTER].intersection("B1").periods[1]
    assert 60 <= web.cycle_s <= 150
    # the progression cycle only ever lengthens Webster's, and the whole network shares it
    progression = {ip.intersection_id: ip.periods[1] for ip in plans[WEBSTER_PROGRESSION].intersections}
    assert len({p.cycle_s for p in progression.values()}) == 1
    assert progression["B1"].cycle_s >= max(ip.periods[1].cycle_s for ip in plans[WEBSTER].intersections)
    # the actuated candidate starts from Webster's greens, each up to twice as long, the walk fixed
    act = plans[WEBSTER_ACTUATED].intersection("B1")
    for fixed_p, act_p in zip(plans[WEBSTER].intersection("B1").periods, act.periods):
        assert [p.green_s for p in act_p.phases] == [p.green_s for p in fixed_p.phases]
        for p in act_p.phases:
            if p.name == "PED":
                assert not p.actuated
            elif p.actuated:
                assert p.min_green_s is not None and p.max_green_s is not None
                assert p.min_green_s <= p.green_s < p.max_green_s <= 2 * p.green_s
    assert any(p.actuated for period in act.periods for p in period.phases)
    # where the district's detectors leave a lane of B1 uncounted, B1 keeps Webster's fixed greens
    lanes = {iid: {lk.from_lane for lk in inter.links} for iid, inter in network.intersections.items()}
    blind = sorted(lanes["B1"])[0]
    partly = with_actuation(plans[WEBSTER], network, replace(district, detectors_file=tmp_path / "detectors.csv"),
                            WEBSTER_ACTUATED, detected=frozenset().union(*lanes.values()) - {blind})
    assert partly.intersection("B1").periods == plans[WEBSTER].intersection("B1").periods
    assert all(any(p.actuated for p in partly.intersection(iid).periods) for iid in lanes if iid != "B1")
    assert any("detectors.csv" in n and f"B1 (no detector on {blind})" in n for n in partly.notes)


def test_select_plan_least_delay_within_the_queue_guard():
    rows = {
        "incumbent": [{"mean_delay_s": 100.0, "queue_max_veh": 20}],
        "webster": [{"mean_delay_s": 80.0, "queue_max_veh": 21}],
        "refined": [{"mean_delay_s": 70.0, "queue_max_veh": 30}],     # fast but the worst queue grows
        "webster+offsets": [{"mean_delay_s": 75.0, "queue_max_veh": 19}, {"mean_delay_s": 77.0, "queue_max_veh": 21}],
    }
    name, reasons = select_plan(rows)
    assert name == "webster+offsets" and "least mean delay" in reasons[0]
    assert any("refined" in r and "queue guard" in r for r in reasons)
    name, reasons = select_plan({"incumbent": rows["incumbent"], "refined": rows["refined"]})
    assert name == "refined" and "no plan within the max-queue guard" in reasons[0]
    with pytest.raises(ValueError):
        select_plan({"incumbent": rows["incumbent"]})
