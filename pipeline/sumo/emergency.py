"""Emergency vehicles among a demand, and their travel and waiting times: the paper's AETT and AEWT.

A seeded pick of the demand's own vehicles, one in every `every_s` seconds of departures, becomes
an emergency vehicle (SUMO's vehicle class `emergency`): each keeps its route and departure, so the
demand a policy faces is the same and only the vehicles measured apart change. A vehicle picked
from a flow (routeSampler writes flows) leaves it as a vehicle of its own, and the flow's `number`
drops by one. They carry no blue-light device: they stop at a red light like any vehicle, so their
times say how much the signal control itself delays them.
"""

from __future__ import annotations

import copy
import math
import xml.etree.ElementTree as ET
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from pipeline.errors import UserError
from pipeline.sumo.user_demand import departures

EMERGENCY_TYPE = "signalplan-emergency"


@dataclass
class EmergencyMetrics:
    """AETT and AEWT over the emergency vehicles of one run, unfinished ones counted to the end."""

    vehicles: int = 0
    unfinished: int = 0
    mean_travel_time_s: float = 0.0   # AETT
    mean_waiting_s: float = 0.0       # AEWT


def with_emergency_vehicles(routes: Path, out: Path, every_s: float, seed: int,
                            span_s: tuple[int, int] | None = None) -> list[str]:
    """Write `routes` to `out` with one vehicle in every `every_s` seconds of departures (within
    `span_s` when given) turned into an emergency vehicle; return their ids."""
    if not every_s > 0:
        raise UserError(f"emergency vehicles every {every_s} s: expected a positive number of seconds")
    try:
        tree = ET.parse(routes)
    except (OSError, ET.ParseError) as exc:
        raise UserError(f"{routes}: not a readable SUMO route file ({exc})") from None
    root = tree.getroot()
    begin, end = span_s if span_s else (-math.inf, math.inf)
    windows: dict[int, list[tuple[ET.Element, float]]] = {}
    for el in root:
        numeric = el.get("depart", "").replace(".", "", 1).isdigit()
        if el.tag in ("vehicle", "trip") and numeric or el.tag == "flow" and el.get("number"):
            for t in departures(el):
                if begin <= t < end:
                    windows.setdefault(int(t // every_s), []).append((el, t))
    if not windows:
        raise UserError(f"{routes}: no vehicle, trip or flow with a number of vehicles departing"
                        + (f" from {begin} to {end} s" if span_s else "") + " to make an emergency vehicle of")
    rng = np.random.default_rng(seed)
    ids = []
    for _, picks in sorted(windows.items()):
        el, t = picks[int(rng.integers(len(picks)))]
        if el.tag == "flow":
            el = _out_of_flow(root, el, t)
        el.set("type", EMERGENCY_TYPE)
        ids.append(str(el.get("id")))
    root.insert(0, ET.Element("vType", id=EMERGENCY_TYPE, vClass="emergency", guiShape="emergency",
                              color="1,0,0"))
    out.parent.mkdir(parents=True, exist_ok=True)
    tree.write(out, encoding="UTF-8", xml_declaration=True)
    return ids


def _out_of_flow(root: ET.Element, flow: ET.Element, depart_s: float) -> ET.Element:
    """One of the flow's vehicles as a vehicle of its own, placed in departure order; the flow
    keeps the rest (SUMO loads a route file in order, so a late vehicle early in it would wait)."""
    left = int(float(flow.get("number", "0"))) - 1
    attrib = {k: v for k, v in flow.attrib.items() if k in _VEHICLE_ATTRIBUTES}
    vehicle = ET.Element("vehicle", attrib | {"id": f"{flow.get('id')}.emergency.{depart_s:g}",
                                              "depart": f"{depart_s:.2f}"})
    vehicle.extend(copy.deepcopy(child) for child in flow)
    if left:
        flow.set("number", str(left))
    else:
        root.remove(flow)
    at = next((i for i, e in enumerate(root) if e.tag in ("vehicle", "trip", "flow") and _start(e) > depart_s),
              len(root))
    root.insert(at, vehicle)
    return vehicle


def _start(el: ET.Element) -> float:
    """When a demand element's first vehicle may depart."""
    return float(el.get("begin", 0)) if el.tag == "flow" else departures(el)[0]


# what a flow's vehicle carries over (SUMO's vehicle attributes a flow also has)
_VEHICLE_ATTRIBUTES = ("route", "from", "to", "via", "type", "departLane", "departPos", "departSpeed",
                       "arrivalLane", "arrivalPos", "arrivalSpeed", "color", "line", "personNumber",
                       "containerNumber", "reroute", "departPosLat", "arrivalPosLat", "insertionChecks")


def emergency_metrics(trips: list[dict[str, str]]) -> EmergencyMetrics | None:
    """The emergency vehicles' means from tripinfo attributes; None when the run had none."""
    ev = [t for t in trips if t.get("vType") == EMERGENCY_TYPE]
    if not ev:
        return None
    travel = [float(t.get("duration", 0)) for t in ev]
    waiting = [float(t.get("waitingTime", 0)) for t in ev]
    return EmergencyMetrics(len(ev), sum(1 for t in ev if float(t.get("arrival", -1)) < 0),
                            round(float(np.mean(travel)), 2), round(float(np.mean(waiting)), 2))
