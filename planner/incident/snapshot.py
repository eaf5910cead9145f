"""An observation snapshot file (the shape a sensor feed sends) read as the paper's Observations.

Counts are vehicles per movement, lanes of a movement aggregated; `queued` are halted vehicles
(< 0.1 m/s), `segments` moving vehicles by third of the approach from the stop line (nearest
first). Pressure is the queued count (a feed has no exit-lane queues):

    {"time": "08:15",                                   # optional local HH:MM; else --at
     "intersections": {
       "B0": {"current_phase": "NTST",                 # optional
              "approaches": {
                "E": {"T": {"queued": 4, "segments": [2, 1, 0]}, "L": {"queued": 1, "segments": [0, 0, 1]}},
                "W": {...}, "N": {...}, "S": {...}}},
       "A0": {...}}}                                     # neighbours optional: those present also decide
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any, cast

from pipeline.errors import UserError
from pipeline.network import PHASE_MOVEMENTS, PHASES, Network
from planner.incident.text import parse_at
from planner.observation import PROMPT_PHASES, DirectionCounts, Observation, PhaseObservation


def _count(value: Any, where: str) -> int:
    if isinstance(value, bool) or not isinstance(value, int) or value < 0 or value > 10000:
        raise UserError(f"{where}: expected a whole vehicle count 0..10000, got {value!r}")
    return value


def observation_from_entry(intersection_id: str, entry: Any, time_s: float, where: str) -> Observation:
    """One intersection's snapshot entry (see the module doc) as the paper's Observation."""
    if not isinstance(entry, dict) or not isinstance(entry.get("approaches"), dict):
        raise UserError(f"{where}: expected {{\"approaches\": {{\"E\": {{\"T\": {{\"queued\": n, "
                        "\"segments\": [a, b, c]}, \"L\": ...}, ...}}")
    apps = entry["approaches"]
    phases = {}
    for phase in PROMPT_PHASES:
        directions, mov = PHASE_MOVEMENTS[phase]
        counts = []
        for app in directions:
            cell = (apps.get(app) or {}).get(mov) if isinstance(apps.get(app, {}), dict) else None
            if not isinstance(cell, dict):
                raise UserError(f"{where}: approach {app} has no movement {mov} "
                                f"(phase {phase} needs it): add \"{app}\": {{\"{mov}\": {{\"queued\": 0, "
                                "\"segments\": [0, 0, 0]}}")
            segs = cell.get("segments", [0, 0, 0])
            if not isinstance(segs, list) or len(segs) != 3:
                raise UserError(f"{where}: {app}.{mov}.segments: expected three counts, nearest segment first")
            q = _count(cell.get("queued", 0), f"{where}: {app}.{mov}.queued")
            s = [_count(v, f"{where}: {app}.{mov}.segments") for v in segs]
            counts.append(DirectionCounts(q, *s))
        phases[phase] = PhaseObservation(phase, cast("tuple[str, str]", directions), (counts[0], counts[1]),
                                         sum(c.early_queued for c in counts))
    current = entry.get("current_phase")
    if current is not None and current not in PHASES:
        raise UserError(f"{where}: current_phase {current!r}; expected one of {', '.join(PHASES)}")
    return Observation(intersection_id, float(time_s), phases, current)


def load_snapshot(path: Path, network: Network, intersection_id: str,
                  at_s: int) -> tuple[dict[str, Observation], int]:
    """Observations from a snapshot file, keyed by intersection, and the snapshot's time (s after midnight)."""
    path = Path(path)
    if not path.is_file():
        raise UserError(f"{path}: observation file not found")
    try:
        raw = json.loads(path.read_text())
    except (OSError, UnicodeDecodeError, json.JSONDecodeError) as exc:
        raise UserError(f"{path}: not readable JSON ({exc})") from exc
    if not isinstance(raw, dict) or not isinstance(raw.get("intersections"), dict):
        raise UserError(f"{path}: expected {{\"time\": \"HH:MM\", \"intersections\": {{ID: {{\"approaches\": ...}}}}}}")
    if raw.get("time"):
        at_s = parse_at(str(raw["time"]), "UTC")
    entries = raw["intersections"]
    if intersection_id not in entries:
        raise UserError(f"{path}: no observation for intersection {intersection_id!r}; it holds "
                        f"{', '.join(sorted(entries)) or 'none'}")
    out = {}
    for iid, entry in entries.items():
        if iid in network.intersections:
            out[iid] = observation_from_entry(iid, entry, at_s, f"{path}: {iid}")
    return out, at_s
