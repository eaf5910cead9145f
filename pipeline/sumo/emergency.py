"""Emergency vehicles among a demand, and their travel and waiting times: the paper's AETT and AEWT.

A seeded pick of the demand's own vehicles, one in every `every_s` seconds of departures, becomes
an emergency vehicle (SUMO's vehicle class `emergency`): each keeps its route and departure, so the
demand a policy faces is the same and only the vehicles measured apart change. They carry no
blue-light device: they stop at a red light like any vehicle, so their times say how much the
signal control itself delays them. Flows have no single vehicle to pick and are left as they are.
"""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from pipeline.errors import UserError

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
    """Write `routes` to `out` with one vehicle (or trip) in every `every_s` seconds of departures
    (within `span_s` when given) turned into an emergency vehicle; return their ids."""
    if not every_s > 0:
        raise UserError(f"emergency vehicles every {every_s} s: expected a positive number of seconds")
    try:
        tree = ET.parse(routes)
    except (OSError, ET.ParseError) as exc:
        raise UserError(f"{routes}: not a readable SUMO route file ({exc})") from None
    root = tree.getroot()
    begin, end = span_s if span_s else (-math.inf, math.inf)
    windows: dict[int, list[ET.Element]] = {}
    for el in root:
        dep = el.get("depart", "")
        if el.tag in ("vehicle", "trip") and dep.replace(".", "", 1).isdigit() and begin <= float(dep) < end:
            windows.setdefault(int(float(dep) // every_s), []).append(el)
    if not windows:
        raise UserError(f"{routes}: no vehicle or trip with a numeric departure"
                        + (f" from {begin} to {end} s" if span_s else "")
                        + " to make an emergency vehicle of; flows are not picked from")
    rng = np.random.default_rng(seed)
    chosen = [els[int(rng.integers(len(els)))] for _, els in sorted(windows.items())]
    for el in chosen:
        el.set("type", EMERGENCY_TYPE)
    root.insert(0, ET.Element("vType", id=EMERGENCY_TYPE, vClass="emergency", guiShape="emergency",
                              color="1,0,0"))
    out.parent.mkdir(parents=True, exist_ok=True)
    tree.write(out, encoding="UTF-8", xml_declaration=True)
    return [str(el.get("id")) for el in chosen]


def emergency_metrics(trips: list[dict[str, str]]) -> EmergencyMetrics | None:
    """The emergency vehicles' means from tripinfo attributes; None when the run had none."""
    ev = [t for t in trips if t.get("vType") == EMERGENCY_TYPE]
    if not ev:
        return None
    travel = [float(t.get("duration", 0)) for t in ev]
    waiting = [float(t.get("waitingTime", 0)) for t in ev]
    return EmergencyMetrics(len(ev), sum(1 for t in ev if float(t.get("arrival", -1)) < 0),
                            round(float(np.mean(travel)), 2), round(float(np.mean(waiting)), 2))
