"""The notice a signal gets of an emergency vehicle on its approaches, read from a running SUMO."""

from __future__ import annotations

import re

from pipeline.sumo.emergency import EMERGENCY_TYPE
from pipeline.sumo.simulation import Simulation
from planner.control.emergency_notice import emergency_notices


def test_a_signal_is_told_the_approach_distance_and_turn(sample_network, tmp_path):
    inter = sample_network.intersections[sorted(sample_network.intersections)[0]]
    app = next(a for a in ("N", "E", "S", "W") if (a, "L") in inter.exit_edges and inter.approach_chains.get(a))
    edges = " ".join([*reversed(inter.approach_chains[app]), inter.exit_edges[(app, "L")]])   # stop line last
    routes = tmp_path / "ev.rou.xml"
    routes.write_text(f'<routes><vType id="{EMERGENCY_TYPE}" vClass="emergency"/><vType id="car"/>'
                      f'<vehicle id="ev" type="{EMERGENCY_TYPE}" depart="0"><route edges="{edges}"/></vehicle>'
                      f'<vehicle id="car" type="car" depart="0"><route edges="{edges}"/></vehicle></routes>')
    side = {"N": "north", "E": "east", "S": "south", "W": "west"}[app]
    seen: list[float] = []
    near: list[float] = []          # what a detector reaching 60 m up the approach tells
    with Simulation(sample_network, routes, None, 0, 120, 1) as sim:
        for _ in range(60):
            sim.step()
            notice = emergency_notices(sample_network).get(inter.id)
            short = emergency_notices(sample_network, within_m=60.0).get(inter.id)
            if short:
                near.append(float(re.findall(r"(\d+) m from", short)[0]))
                assert short == notice
            if notice:
                m = re.fullmatch(rf"An emergency vehicle is approaching on the {side} approach, (\d+) m from "
                                 r"the stop line, turning left\.", notice)
                assert m, notice
                seen.append(float(m.group(1)))
            assert set(emergency_notices(sample_network)) <= {inter.id}   # no other signal is told
    assert len(seen) >= 3 and seen == sorted(seen, reverse=True) and seen[0] > seen[-1]
    # the ranged notices are the last of the full ones: the vehicle only comes nearer
    assert near and len(near) < len(seen) and near == seen[-len(near):] and max(near) <= 60.5 < seen[0]
