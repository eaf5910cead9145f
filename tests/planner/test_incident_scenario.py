"""The incident modelled in the SUMO check: a blocked lane closed, an emergency vehicle on its path."""

from __future__ import annotations

from pathlib import Path

import pytest

from pipeline.district import load_district
from pipeline.network import load_network
from planner.incident.check import _branch, check_action
from planner.incident.decision import decide_incident
from planner.incident.rules import IncidentRulePolicy, read_incident
from planner.incident.scenario import Scenario, scenario_for
from planner.incident.state import active_plan_file, incident_demand, simulated_state

pytestmark = pytest.mark.slow
AT_S = 8 * 3600 + 15 * 60


@pytest.fixture(scope="module")
def setting(tmp_path_factory):
    district = load_district(None)
    network = load_network(district.network_file)
    out = tmp_path_factory.mktemp("runs")
    plan, _ = active_plan_file(out, district)
    routes, _ = incident_demand(out, district, network, AT_S)
    return network, routes, plan


def test_scenario_follows_the_category():
    inter = load_network(load_district(None).network_file).intersections["B0"]
    assert scenario_for(inter, read_incident("A stalled truck blocks the westbound lane.")).closed_on == ("E",)
    assert scenario_for(inter, read_incident("Ambulance approaching from the west.")).emergency_from == "W"
    assert scenario_for(inter, read_incident("Heavy southbound traffic.")) == Scenario()


def test_a_blocked_lane_is_closed_in_both_runs_and_costs_its_approach(setting):
    network, routes, plan = setting
    scenario = scenario_for(network.intersections["B0"], read_incident("A stalled truck blocks the westbound lane."))
    normal = _branch(network, Path(routes), Path(plan), AT_S, 1, "B0", None, 0)
    blocked = _branch(network, Path(routes), Path(plan), AT_S, 1, "B0", None, 0, scenario)
    assert blocked["incident"]["closed_lanes"] == [f"{network.intersections['B0'].approach_edges['E']}_0"]
    assert blocked["B0:E"]["delay_veh_s"] > normal["B0:E"]["delay_veh_s"]


def test_an_emergency_vehicle_is_timed_under_the_plan_and_the_action(setting):
    network, routes, plan = setting
    text = "Ambulance approaching from the west."
    scenario = scenario_for(network.intersections["B0"], read_incident(text))
    # the hold the product decides on the live state at the incident time, not a test's own number
    obs = simulated_state(network, Path(routes), Path(plan), AT_S)
    decision = decide_incident(IncidentRulePolicy(), network, obs, "B0", text)
    assert decision.action.phase == "ETWT"
    res = check_action(network, Path(routes), Path(plan), AT_S, "B0", "ETWT", decision.action.hold_s, ["W"], 1,
                       scenario)
    ev = res["emergency_vehicle"]
    assert res["scenario"]["emergency_from"] == "W"
    for branch in ("plan", "action"):
        assert ev[branch]["emergency_travel_s"] is not None and ev[branch]["emergency_travel_s"] > 0
        assert 0 <= ev[branch]["emergency_waiting_s"] <= ev[branch]["emergency_travel_s"]
    # holding its path green until it has come down the approach, it waits no longer than under the plan
    assert ev["action"]["emergency_waiting_s"] <= ev["plan"]["emergency_waiting_s"]
    assert ev["action"]["emergency_travel_s"] <= ev["plan"]["emergency_travel_s"]
    print("emergency vehicle, hold", decision.action.hold_s, "s:", ev)
