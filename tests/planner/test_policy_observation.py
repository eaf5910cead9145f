"""The paper's observation read from a real libsumo simulation of the sample district."""

from __future__ import annotations

from pathlib import Path

import pytest

import pipeline.sumo  # noqa: F401

# isort: split
import libsumo
from conftest import SAMPLE, random_routes

from pipeline.errors import UserError
from pipeline.network import PHASE_MOVEMENTS, load_network
from pipeline.sumo import run_binary
from pipeline.sumo.simulation import Simulation
from planner.control.observation import Observer, observer_for

NET = SAMPLE / "network.net.xml"


@pytest.fixture(scope="module")
def network(sample_network):
    return sample_network


@pytest.fixture(scope="module")
def routes(tmp_path_factory) -> Path:
    return random_routes(tmp_path_factory.mktemp("demand"), end_s=300, period_s=0.5, seed=3)


def _heading(inter, app: str, mov: str) -> int:
    """Vehicles on the approach's upstream edges whose route turns `mov` at this junction."""
    exit_edge, n = inter.exit_edges[(app, mov)], 0
    for e in inter.approach_chains[app][1:]:
        for v in libsumo.edge.getLastStepVehicleIDs(e):
            r = list(libsumo.vehicle.getRoute(v))
            k = r.index(inter.approach_edges[app]) if inter.approach_edges[app] in r else -1
            n += 0 <= k < len(r) - 1 and r[k + 1] == exit_edge
    return n


def test_observation_counts_every_vehicle_on_the_approach(network, routes):
    inter = network.intersections["B0"]
    obs_ = Observer(inter)
    with Simulation(network, routes, None, 0, 400, 1) as sim:
        libsumo.trafficlight.setRedYellowGreenState(inter.tls_id, inter.red_state())  # queues build
        sim.step(200)
        obs = obs_.observe(sim.time_s, None)
        upstream_seen = 0
        for phase, (apps, mov) in PHASE_MOVEMENTS.items():
            po = obs.phases[phase]
            assert po.directions == apps
            for app, counts in zip(apps, po.counts):
                lanes = inter.movement_lanes(app, mov)
                on_lanes = sum(libsumo.lane.getLastStepVehicleNumber(ln) for ln in lanes)
                up = _heading(inter, app, mov)
                upstream_seen += up
                assert counts.early_queued + counts.segment_1 + counts.segment_2 + counts.segment_3 == on_lanes + up
                assert counts.early_queued >= sum(libsumo.lane.getLastStepHaltingNumber(ln) for ln in lanes)
        assert upstream_seen > 0                       # the 62 m pockets alone would miss them
        assert sum(po.total("early_queued") for po in obs.phases.values()) > 0   # red for 200 s
        assert max(po.pressure for po in obs.phases.values()) > 0
        assert obs.to_dict()["phases"]["ETWT"]["counts"][0].keys() >= {"early_queued", "segment_3"}
        sim.result()


def test_right_turn_only_lanes_are_not_observed(network):
    inter = network.intersections["B0"]
    right_only = {lk.from_lane for lk in inter.links if lk.movement == "R"} - {
        lk.from_lane for lk in inter.links if lk.movement != "R"}
    observed = {ln for lanes in Observer(inter)._in.values() for ln in lanes}
    assert observed and not (observed & right_only)


def test_a_three_leg_junction_is_observed_on_its_own_phases_and_an_unknown_one_is_a_clear_error(tmp_path):
    net = tmp_path / "t.net.xml"
    run_binary("netgenerate", ["--grid", "--grid.number", "3", "--grid.length", "200", "--grid.attach-length", "0",
                               "--default-junction-type", "traffic_light", "--no-turnarounds", "true", "-o", str(net)])
    n = load_network(net)
    three_leg = next(i for i, why in n.skipped.items() if "3-leg" in why)
    observer = observer_for(n, three_leg)
    assert not observer.phases.paper and len(observer.phases.sides) == 3
    assert observer.phases.names == tuple(g.name for g in n.signals[three_leg].groups)
    assert observer_for(n, next(iter(n.intersections))).phases.paper     # the centre cross: the paper's four
    with pytest.raises(UserError, match="no signalised intersection"):
        observer_for(n, "nowhere")
