"""What a signal is told of an emergency vehicle coming at it, as incident text in its observation.

A pre-emption detector (or the vehicle's own transponder) tells a controller that an emergency
vehicle is on one of its approaches, how far from the stop line, and where it turns. That notice
is the observation's incident text, so the LLM reads it in its prompt as the paper's model does, the
incident rules serve its path, and max-pressure and fixed-time ignore it, as they do any text.
"""

from __future__ import annotations

from pipeline.network import Network
from pipeline.sumo.emergency import EMERGENCY_TYPE
from pipeline.sumo.live import libsumo

SIDE = {"N": "north", "E": "east", "S": "south", "W": "west"}
TURN = {"L": "turning left", "T": "heading straight through", "R": "turning right"}


def emergency_notices(network: Network, within_m: float | None = None) -> dict[str, str]:
    """Per intersection, the notice of the nearest emergency vehicle on its approaches (none if none);
    with `within_m`, only of one that near the stop line, as a detector of that range would tell."""
    nearest: dict[str, tuple[float, str]] = {}
    for vid in libsumo.vehicle.getIDList():
        if libsumo.vehicle.getTypeID(vid) != EMERGENCY_TYPE:
            continue
        road, route = libsumo.vehicle.getRoadID(vid), list(libsumo.vehicle.getRoute(vid))
        for inter in network.intersections.values():
            for app, chain in inter.approach_chains.items():
                if road not in chain:
                    continue
                ahead = chain[:chain.index(road)]           # a chain runs from the stop line upstream
                metres = libsumo.lane.getLength(libsumo.vehicle.getLaneID(vid)) - libsumo.vehicle.getLanePosition(vid)
                metres += sum(libsumo.lane.getLength(f"{e}_0") for e in ahead)
                if within_m is not None and metres > within_m:
                    continue
                stop = inter.approach_edges[app]
                after = route[route.index(stop) + 1] if stop in route[:-1] else None
                turn = next((m for (a, m), e in inter.exit_edges.items() if a == app and e == after), None)
                text = (f"An emergency vehicle is approaching on the {SIDE[app]} approach, {metres:.0f} m from "
                        f"the stop line" + (f", {TURN[turn]}" if turn else "") + ".")
                if inter.id not in nearest or metres < nearest[inter.id][0]:
                    nearest[inter.id] = (metres, text)
    return {i: text for i, (_, text) in nearest.items()}
