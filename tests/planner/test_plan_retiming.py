"""SUMO's tools on the incumbent's phases: tlsCoordinator offsets from the design-hour vehicles the planner writes."""

from __future__ import annotations

from pipeline.network import load_network
from pipeline.sumo import run_binary, run_tool
from pipeline.sumo.programs import plan_to_additional
from planner.design.candidates import design_vehicles
from planner.design.retiming import coordinator_offsets, incumbent_program, plan_of


def test_tls_coordinator_sees_every_vehicle_of_the_design_hour(tmp_path):
    net = tmp_path / "row.net.xml"
    run_binary("netgenerate", ["--grid", "--grid.x-number", "4", "--grid.y-number", "1", "--grid.length", "250",
                               "--grid.attach-length", "150", "--default-junction-type", "traffic_light",
                               "-o", str(net)])
    routes = tmp_path / "r.rou.xml"
    run_tool("randomTrips.py", ["-n", str(net), "-r", str(routes), "-o", str(tmp_path / "t.xml"), "-e", "600",
                                "-p", "3", "--fringe-factor", "max", "--validate", "--seed", "5"])
    network = load_network(net)
    # the planner's design-hour file holds every vehicle on one line; the tool reads routes line by line
    veh = design_vehicles(routes, 0, 600, tmp_path / "veh.rou.xml")
    plan = plan_of({s: [incumbent_program(sig, "00:00", "24:00")] for s, sig in network.signals.items()},
                   district="row", target_date="", name="inc")
    add = plan_to_additional(plan, network, tmp_path / "p.add.xml", timezone="UTC")
    offsets = coordinator_offsets(net, add, veh, tmp_path / "o.add.xml")
    assert {"A0", "B0", "C0", "D0"} <= set(offsets)   # every junction of the row is coordinated
