"""Green-wave offsets: geometry of the arterials, the offset arithmetic, and SUMO's reading of it."""

from __future__ import annotations

import pipeline.sumo  # noqa: F401  (SUMO_HOME before libsumo)

# isort: split
import libsumo
import pytest
from conftest import SAMPLE

from pipeline.district import SignalSettings
from pipeline.network import load_network
from pipeline.plan import IntersectionPlan, Plan
from pipeline.sumo.programs import plan_to_additional, program_id
from planner.design.offsets import START_UP_S, arterial_links, arterials, coordinate_period, green_wave, pair_offset
from planner.design.synthesis import program_from_greens

SIG = SignalSettings()


@pytest.fixture(scope="module")
def network():
    return load_network(SAMPLE / "network.net.xml")


def test_the_sample_has_two_arterials_west_to_east(network):
    assert arterials(network) == [["A0", "B0", "C0", "D0", "E0"], ["A1", "B1", "C1", "D1", "E1"]]
    for link in arterial_links(network, ["A0", "B0", "C0"]):
        # about distance / speed limit (13.89 m/s): the edges stop short of the junction centres
        d = network.distance_m(link.west, link.east)
        assert 0.85 * d / 13.89 <= link.eastbound_s <= 1.15 * d / 13.89


def test_one_way_wave_offset_is_travel_time_mod_cycle(network):
    chain = arterials(network)[0]
    programs = {i: program_from_greens(network.intersections[i], "10:00", "12:00",
                                       {"ETWT": 40, "ELWL": 10, "NTST": 25, "NLSL": 10}, SIG, cycle_s=90)
                for i in chain}
    eastbound_only = {i: (1000.0, 0.0) for i in chain}
    offsets = green_wave(network, chain, programs, eastbound_only)
    for link in arterial_links(network, chain):
        diff = (offsets[link.east] - offsets[link.west]) % 90
        assert abs(diff - (link.eastbound_s + START_UP_S) % 90) <= 1.0
    westbound_only = {i: (0.0, 1000.0) for i in chain}
    offsets = green_wave(network, chain, programs, westbound_only)
    for link in arterial_links(network, chain):
        diff = (offsets[link.west] - offsets[link.east]) % 90
        assert abs(diff - (link.westbound_s + START_UP_S) % 90) <= 1.0


def test_two_way_wave_favours_the_heavier_direction(network):
    link = arterial_links(network, ["B0", "C0"])[0]
    east = pair_offset(100, 40, 40, link, 900, 100)
    west = pair_offset(100, 40, 40, link, 100, 900)
    assert abs(east - (link.eastbound_s + START_UP_S)) <= 1
    assert abs((-west) % 100 - (link.westbound_s + START_UP_S)) <= 1


def test_coordinated_period_shares_one_cycle_per_arterial_and_stays_safe(network):
    from planner.judge.constraints import violations
    progs = {i: program_from_greens(inter, "07:00", "09:00", {"ETWT": 20 + k, "NTST": 10}, SIG)
             for k, (i, inter) in enumerate(sorted(network.intersections.items()))}
    out = coordinate_period(network, progs, SIG, {})
    for chain in arterials(network):
        assert len({out[i].cycle_s for i in chain}) == 1
        assert out[chain[0]].cycle_s == max(progs[i].cycle_s for i in chain)
    assert all(violations(p, network.intersections[i], SIG) == [] for i, p in out.items())


def test_sumo_starts_the_program_at_its_offset(network, tmp_path):
    """The offsets above assume SUMO's convention: a program's first phase begins at t = offset."""
    inter = network.intersections["B0"]
    prog = program_from_greens(inter, "00:00", "24:00", {"ETWT": 30, "NTST": 30}, SIG, cycle_s=90, offset_s=37)
    plan = Plan("sample", "2026-10-19", "wave", {}, {}, (IntersectionPlan("B0", (prog,)),))
    add = plan_to_additional(plan, network, tmp_path / "wave.add.xml", timezone="Asia/Shanghai")
    libsumo.start([pipeline.sumo.binary("sumo"), "-n", str(network.path), "-a", str(add), "--no-step-log",
                   "--no-warnings"])
    try:
        assert libsumo.trafficlight.getProgram(inter.tls_id) == program_id("wave", prog)
        names = {}
        for _ in range(0, 130):
            names[int(libsumo.simulation.getTime())] = libsumo.trafficlight.getPhaseName(inter.tls_id)
            libsumo.simulationStep()
    finally:
        libsumo.close()
    starts = [t for t in range(1, 130) if names[t] == "ETWT" and names[t - 1] != "ETWT"]
    # the switch falls in the step that ends one second after the offset
    assert starts and all(t % 90 in (37, 38) for t in starts)


def test_arterials_are_aligned_along_their_cross_streets_without_losing_their_own_wave(network):
    from planner.design.offsets import align_arterials, cross_links, green_start
    chains = arterials(network)
    progs = {}
    for chain in chains:
        base = {i: program_from_greens(network.intersections[i], "10:00", "12:00",
                                       {"ETWT": 40, "ELWL": 10, "NTST": 25, "NLSL": 10}, SIG, cycle_s=90)
                for i in chain}
        progs.update(coordinate_period(network, base, SIG, {i: (800.0, 700.0) for i in chain}))
    northbound_only = {i: (600.0, 0.0) for i in network.intersections}
    out = align_arterials(network, chains, progs, northbound_only)
    south, north = chains
    links = cross_links(network, south, north)
    assert len(links) == 5                      # every column of the grid joins the two arterials
    for s, n, nb_s, _ in links:
        leave = out[s].offset_s + green_start(out[s], "NTST")
        arrive = out[n].offset_s + green_start(out[n], "NTST")
        assert abs((arrive - leave) % 90 - (nb_s + START_UP_S) % 90) <= 1.0
    for chain in chains:   # the shift is the same along an arterial: its green wave is kept
        assert len({(out[i].offset_s - progs[i].offset_s) % 90 for i in chain}) == 1
