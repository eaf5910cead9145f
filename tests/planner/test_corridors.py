"""Corridors from a network's own roads and flows, and green waves along them, checked in SUMO."""

from __future__ import annotations

from pathlib import Path

import pytest

from pipeline.network import load_network
from pipeline.sumo import run_binary
from pipeline.sumo.programs import plan_to_additional
from planner.design.candidates import design_vehicles
from planner.design.corridors import (
    common_cycles,
    coordinate,
    corridor_links,
    count_vehicles,
    find_corridors,
    green_wave,
)
from planner.design.retiming import incumbent_program, plan_of
from planner.search.selection import SimJob, simulate_job

HOUR = 3600


def _flows(path: Path, flows: dict[tuple[str, str], int]) -> Path:
    rows = [f'  <flow id="f{k}" from="{a}" to="{b}" begin="0" end="{HOUR}" vehsPerHour="{v}" departSpeed="max"/>'
            for k, ((a, b), v) in enumerate(flows.items())]
    path.write_text("<routes>\n" + "\n".join(rows) + "\n</routes>\n")
    return path


@pytest.fixture(scope="module")
def two_rows(tmp_path_factory):
    """Two signalled rows of four junctions, 250 m apart; B1 is a priority junction, not a signal."""
    d = tmp_path_factory.mktemp("rows")
    full, net = d / "full.net.xml", d / "rows.net.xml"
    run_binary("netgenerate", ["--grid", "--grid.x-number", "4", "--grid.y-number", "2", "--grid.length", "250",
                               "--grid.attach-length", "150", "--default-junction-type", "traffic_light",
                               "-o", str(full)])
    fringe = [f"{side}{k}" for side, n in (("left", 2), ("right", 2), ("bottom", 4), ("top", 4)) for k in range(n)]
    run_binary("netconvert", ["-s", str(full), "--tls.unset", ",".join(["B1", *fringe]), "-o", str(net)])
    return load_network(net)


def _routed(network, tmp_path, flows) -> Path:
    """Flows routed by duarouter, then the design-hour file the planner writes from them."""
    trips = _flows(tmp_path / "flows.xml", flows)
    routes = tmp_path / "routes.rou.xml"
    run_binary("duarouter", ["-n", str(network.path), "-r", str(trips), "-o", str(routes), "--no-step-log"])
    return design_vehicles(routes, 0, HOUR, tmp_path / "veh.rou.xml")


def test_corridors_follow_the_heaviest_roads_straight_on(two_rows, tmp_path):
    signals = two_rows.signals
    assert "B1" not in signals
    veh = _routed(two_rows, tmp_path, {("left0A0", "D0right0"): 600, ("right0D0", "A0left0"): 400,
                                       ("left1A1", "D1right1"): 500, ("bottom2C0", "C1top2"): 100,
                                       ("bottom0A0", "A1top0"): 60, ("bottom3D0", "D1top3"): 60})
    links = count_vehicles(corridor_links(two_rows.path, signals), veh)
    through_b1 = [lk for lk in links if (lk.upstream, lk.downstream) == ("A1", "C1")]
    assert through_b1 and through_b1[0].edges == ("A1B1", "B1C1") and through_b1[0].vehicles > 400
    chains = {c.signals if c.signals[0] < c.signals[-1] else c.signals[::-1]
              for c in find_corridors(links, signals)}
    # the column roads carry less and would turn the corner at A0/A1 or D0/D1: not corridors
    assert chains == {("A0", "B0", "C0", "D0"), ("A1", "C1", "D1")}


def test_a_one_way_green_wave_lets_the_platoon_arrive_on_green(two_rows, tmp_path):
    signals = two_rows.signals
    flows = {("left0A0", "D0right0"): 700, ("bottom1B0", "B1top1"): 80, ("bottom2C0", "C1top2"): 80}
    veh = _routed(two_rows, tmp_path, flows)
    corridors = find_corridors(count_vehicles(corridor_links(two_rows.path, signals), veh), signals)
    row = next(c for c in corridors if "A0" in c.signals)
    programs = {s: incumbent_program(sig, "00:00", "24:00") for s, sig in signals.items()}
    cycle = programs["A0"].cycle_s
    assert set(common_cycles(corridors, {s: p.cycle_s for s, p in programs.items()}).values()) == {cycle}
    offsets = green_wave(row, signals, programs)
    order = list(row.signals) if row.signals[0] == "A0" else list(row.signals[::-1])
    lags = {lk.downstream: round(lk.travel_s + 2.0) for ab, ba in row.pairs for lk in (ab, ba) if lk}
    for a, b in zip(order, order[1:]):   # identical programs: each green starts one link's travel later
        assert (offsets[b] - offsets[a]) % cycle == lags[b] % cycle
    # and SUMO agrees that the wave pays against every signal starting its cycle at once
    waved = coordinate(corridors, signals, programs)
    together = {s: p.__class__(p.start, p.end, p.cycle_s, 0, p.phases) for s, p in programs.items()}
    delay = {}
    for name, progs in (("wave", waved), ("together", together)):
        plan = plan_of({s: [p] for s, p in progs.items()}, district="rows", target_date="", name=name)
        add = plan_to_additional(plan, two_rows, tmp_path / f"{name}.add.xml", timezone="UTC")
        net_row, _ = simulate_job(SimJob(str(two_rows.path), str(veh), (str(add),), 0, 1200, 1))
        delay[name] = net_row["mean_delay_s"]
    assert delay["wave"] < 0.9 * delay["together"], delay
