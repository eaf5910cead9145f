"""The progression cycle: slack to the arterial, HCM delay with arrivals on green, the cycle it picks."""

from __future__ import annotations

import pytest
from conftest import SAMPLE

from pipeline.district import SignalSettings
from pipeline.network import load_network
from pipeline.plan import PeriodProgram
from planner.design.offsets import arterial_links, arterials, coordinate_chain
from planner.design.progression import (
    arterial_delay,
    movement_delay_s,
    progress_period,
    progression_cycle,
    through_flows,
    with_slack,
)
from planner.design.synthesis import DesignFlows, greens_of, program_from_greens
from planner.judge.constraints import violations

SIG = SignalSettings()


@pytest.fixture(scope="module")
def network():
    return load_network(SAMPLE / "network.net.xml")


def off_peak(network, cycle_s: int | None = None) -> dict[str, PeriodProgram]:
    """Programs at the pedestrian floor, as Webster gives them in a quiet hour."""
    return {i: program_from_greens(inter, "10:00", "16:00", {"ETWT": 10, "NTST": 10}, SIG, cycle_s=cycle_s)
            for i, inter in network.intersections.items()}


def arterial_heavy(network) -> dict[str, DesignFlows]:
    flows = {("W", "T"): 700.0, ("E", "T"): 650.0, ("N", "T"): 150.0, ("S", "T"): 150.0,
             ("W", "L"): 60.0, ("E", "L"): 60.0, ("N", "L"): 30.0, ("S", "L"): 30.0,
             ("W", "R"): 50.0, ("E", "R"): 50.0, ("N", "R"): 30.0, ("S", "R"): 30.0}
    return {i: DesignFlows(dict(flows)) for i in network.intersections}


def test_slack_goes_to_the_coordinated_phase_only(network):
    inter = network.intersections["B0"]
    prog = off_peak(network)["B0"]
    longer = with_slack(prog, inter, SIG, prog.cycle_s + 14)
    before, after = greens_of(prog), greens_of(longer)
    assert longer.cycle_s == prog.cycle_s + 14
    assert after["ETWT"] == before["ETWT"] + 14
    assert {p: g for p, g in after.items() if p != "ETWT"} == {p: g for p, g in before.items() if p != "ETWT"}
    assert violations(longer, inter, SIG) == []


def test_hcm_delay_falls_with_arrivals_on_green():
    random = movement_delay_s(90, 40, 600, 3600)
    assert movement_delay_s(90, 40, 600, 3600, arrive_on_green=40 / 90) == pytest.approx(random)
    good, perfect = movement_delay_s(90, 40, 600, 3600, 0.8), movement_delay_s(90, 40, 600, 3600, 1.0)
    assert perfect < good < random
    assert movement_delay_s(90, 40, 1800, 3600) > 3 * random   # past capacity (1600 veh/h) the overflow term dominates


def test_green_wave_offsets_score_better_than_no_offsets(network):
    chain = arterials(network)[0]
    design = arterial_heavy(network)
    programs = {i: p for i, p in off_peak(network, 96).items() if i in chain}
    waved = coordinate_chain(network, chain, programs, SIG, through_flows(design), 96)
    assert (arterial_delay(network, chain, waved, design, SIG)
            < 0.9 * arterial_delay(network, chain, programs, design, SIG))


def test_progression_cycle_is_found_between_webster_and_the_maximum(network):
    chain = arterials(network)[0]
    design = arterial_heavy(network)
    programs = off_peak(network)
    cycle, scores = progression_cycle(network, [chain], programs, design, SIG)
    lowest = max(programs[i].cycle_s for i in chain)
    assert min(scores) == lowest and max(scores) <= SIG.max_cycle_s
    assert scores[cycle] == min(scores.values())
    # the sample's links take 45-56 s: two-way progression wants a cycle near twice that, not the floor
    travel = [t for link in arterial_links(network, chain) for t in (link.eastbound_s, link.westbound_s)]
    assert cycle > lowest and cycle <= 2.5 * max(travel)


def test_progressed_period_is_safe_and_shares_a_cycle_per_arterial(network):
    out = progress_period(network, off_peak(network), SIG, arterial_heavy(network))
    for chain in arterials(network):
        assert len({out[i].cycle_s for i in chain}) == 1
    assert all(violations(p, network.intersections[i], SIG) == [] for i, p in out.items())
