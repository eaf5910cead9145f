"""A program's capacity for the design hour, and the screen's derived starts that exceed it (not run)."""

from __future__ import annotations

from pathlib import Path

import pytest

from pipeline.district import District, load_district
from pipeline.network import load_network
from pipeline.signals import with_programs
from planner.design.capacity import busiest_lane, lane_greens, worst_saturation
from planner.design.retiming import greens, incumbent_program, program
from planner.search.period_search import PeriodSearch
from planner.search.probe import Probe, whole_day

SAMPLE = Path(__file__).resolve().parents[2] / "districts" / "sample"


@pytest.fixture
def street(tmp_path):
    net = with_programs(SAMPLE / "network.net.xml", [SAMPLE / "incumbent.add.xml"], tmp_path / "street.net.xml")
    return load_network(net), load_district(SAMPLE)


def test_a_lane_s_capacity_is_its_share_of_green_in_every_phase_that_serves_it(street):
    network, district = street
    sig = network.signals["A0"]
    prog = whole_day(incumbent_program(sig, "00:00", "24:00"))
    served = lane_greens(sig)
    lane = next(ln for ln, gs in served.items() if len(gs) == 1)
    (group,) = served[lane]
    green = greens(prog)[group]
    at = busiest_lane(sig, prog, {lane: 900.0}, 1800)
    assert at is not None and at.lane == lane
    assert at.capacity_vph == pytest.approx(1800 * green / prog.cycle_s)
    assert at.x == pytest.approx(900 / (1800 * green / prog.cycle_s))
    assert busiest_lane(sig, prog, {}, 1800) is None     # no traffic, nothing over capacity


def _search(network, district: District, flows: dict[str, float], tmp_path: Path) -> PeriodSearch:
    probe = Probe(network, tmp_path / "none.rou.xml", (0, 3600), 1, tmp_path, None, [], "0700", "UTC")
    return PeriodSearch(network, district, dict(network.signals), [], tmp_path / "none.rou.xml", flows, probe,
                        tmp_path, "0700", ("06:45", "09:15"))


def test_the_screen_does_not_run_a_shorter_cycle_that_its_busiest_lane_cannot_serve(street, tmp_path):
    """Webster's greens on a 0.6 x cycle, with a lane offered 95 % of what Webster's own cycle
    serves, are over capacity: logged as not run, with the lane; the longer cycle is run."""
    network, district = street
    sig = network.signals["A0"]
    settings = district.signal
    web = {s: whole_day(program(g, "00:00", "24:00", {p.name: 25.0 for p in g.groups}, settings, cycle_s=120))
           for s, g in network.signals.items()}
    lane = next(ln for ln, gs in lane_greens(sig).items() if len(gs) == 1)
    at = busiest_lane(sig, web["A0"], {lane: 1.0}, settings.saturation_flow_vphpl)
    assert at is not None
    flows = {lane: 0.95 * at.capacity_vph}
    search = _search(network, district, flows, tmp_path)
    cycles = {s: p.cycle_s for s, p in web.items()}
    splits = {s: {k: float(v) for k, v in greens(p).items()} for s, p in web.items()}
    derived = [(f"cycle x{f}", {s: round(c * f) for s, c in cycles.items()}, splits) for f in (0.6, 1.25)]
    kept = search.within_capacity(derived, web)
    assert [name for name, _, _ in kept] == ["cycle x1.25"]
    (row,) = search.probe.log
    assert row["trial"] == "cycle x0.6" and "not_run" in row and f"A0 lane {lane}" in row["not_run"]
    short = worst_saturation(network.signals, search.fixed_time(*derived[0][1:]), flows,
                             settings.saturation_flow_vphpl)
    assert short is not None and short.x > 1.0
    # with the lane quiet, every derived start is run
    quiet = _search(network, district, {lane: 0.3 * at.capacity_vph}, tmp_path)
    assert len(quiet.within_capacity(derived, web)) == 2 and quiet.probe.log == []


def test_counts_near_the_street_s_capacity_are_named_once_per_period(street):
    """Loops count what a signal serves: a design hour counted at 90 % of what the street's program
    serves at a lane is a note that demand may be hiding behind the queue (and that the period is
    searched on the forecast's P90, where the nightly has its routes); at half of it, none."""
    from planner.search.incumbent_search import counted_near_capacity
    from planner.search.period_search import street_program
    network, district = street
    signals = dict(network.signals)
    sig = signals["A0"]
    lane = next(ln for ln, gs in lane_greens(sig).items() if len(gs) == 1)
    at = busiest_lane(sig, street_program(sig), {lane: 1.0}, district.signal.saturation_flow_vphpl)
    assert at is not None
    busy = {lane: 0.9 * at.capacity_vph}
    (note,) = counted_near_capacity(signals, busy, district.signal, "07:00", "09:00")
    assert note.startswith("07:00-09:00: the design hour's counts load 1 signal(s) to 90% ")
    assert f"A0 lane {lane}" in note and "demand queued behind it is unseen" in note
    assert note.endswith("the plan may meet more traffic than it was designed for")
    (searched,) = counted_near_capacity(signals, busy, district.signal, "07:00", "09:00", on_p90=True)
    assert searched.endswith("so the period is searched on the routes of the forecast's P90")
    assert counted_near_capacity(signals, {lane: 0.5 * at.capacity_vph}, district.signal, "07:00", "09:00") == []


def _one_phase_lane(network, district: District):
    """The sample's signals, a lane of A0 that one phase serves, and what the street's program lets through it."""
    from planner.search.period_search import street_program
    signals = dict(network.signals)
    lane = next(ln for ln, gs in lane_greens(signals["A0"]).items() if len(gs) == 1)
    at = busiest_lane(signals["A0"], street_program(signals["A0"]), {lane: 1.0}, district.signal.saturation_flow_vphpl)
    assert at is not None
    return signals, lane, at.capacity_vph


def test_a_period_counted_near_capacity_is_searched_on_the_p90_routes(street, tmp_path):
    """The nightly's counts near the street's capacity: the P90 forecast's routes where it has them,
    its P50 otherwise (said in the note); `plan`'s routes are demand, not counts, and stay."""
    from planner.search.incumbent_search import design_routes
    network, district = street
    signals, lane, capacity = _one_phase_lane(network, district)
    p50, p90 = tmp_path / "p50.rou.xml", tmp_path / "p90.rou.xml"
    busy, quiet = {lane: 0.9 * capacity}, {lane: 0.5 * capacity}
    routes, (note,) = design_routes(signals, busy, district.signal, "07:00", "09:00", p50, p90, counted=True)
    assert routes == p90 and note.endswith("searched on the routes of the forecast's P90")
    routes, (note,) = design_routes(signals, busy, district.signal, "07:00", "09:00", p50, None, counted=True)
    assert routes == p50 and note.endswith("more traffic than it was designed for")
    assert design_routes(signals, quiet, district.signal, "07:00", "09:00", p50, p90, counted=True) == (p50, [])
    assert design_routes(signals, busy, district.signal, "07:00", "09:00", p50, p90, counted=False) == (p50, [])


def test_counts_beyond_the_street_s_capacity_are_read_as_the_demand(street, tmp_path):
    """A street cannot serve more than its capacity, so counts beyond it were not held to it: the
    period stays on them, and the note says why."""
    from planner.search.incumbent_search import design_routes
    network, district = street
    signals, lane, capacity = _one_phase_lane(network, district)
    p50, p90 = tmp_path / "p50.rou.xml", tmp_path / "p90.rou.xml"
    routes, (note,) = design_routes(signals, {lane: 1.1 * capacity}, district.signal, "16:00", "18:00",
                                    p50, p90, counted=True)
    assert routes == p50 and "(x = 1.10)" in note and note.endswith("the period is searched on them")
