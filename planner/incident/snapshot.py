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

At a signal that is no four-phase cross the same cells (movements T, L, R, U per approach) are read
for its own phases (`planner.control.phases`): each phase's count per approach sums the movements it serves
there, and `current_phase` is one of its phases (P0, P1, ...).
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any, cast

from pipeline.errors import UserError
from pipeline.network import PHASE_MOVEMENTS, PHASES, Network
from planner.control.observation import PROMPT_PHASES, DirectionCounts, Observation, PhaseObservation
from planner.control.phases import PhaseList, phase_lists
from planner.incident.text import parse_at


def _count(value: Any, where: str) -> int:
    if isinstance(value, bool) or not isinstance(value, int) or value < 0 or value > 10000:
        raise UserError(f"{where}: expected a whole vehicle count 0..10000, got {value!r}")
    return value


def _cell(apps: dict, app: str, mov: str, phase: str, where: str) -> DirectionCounts:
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
    return DirectionCounts(q, *s)


def observation_from_entry(intersection_id: str, entry: Any, time_s: float, where: str,
                           phase_list: PhaseList | None = None) -> Observation:
    """One intersection's snapshot entry (see the module doc) as the paper's Observation, or, given a
    signal's `phase_list` that is not the paper's, as the observation of its own phases."""
    if not isinstance(entry, dict) or not isinstance(entry.get("approaches"), dict):
        raise UserError(f"{where}: expected {{\"approaches\": {{\"E\": {{\"T\": {{\"queued\": n, "
                        "\"segments\": [a, b, c]}, \"L\": ...}, ...}}")
    apps = entry["approaches"]
    phases = {}
    if phase_list is None or phase_list.paper:
        for phase in PROMPT_PHASES:
            directions, mov = PHASE_MOVEMENTS[phase]
            counts = [_cell(apps, app, mov, phase, where) for app in directions]
            phases[phase] = PhaseObservation(phase, cast("tuple[str, str]", directions), (counts[0], counts[1]),
                                             sum(c.early_queued for c in counts))
        names: tuple[str, ...] = PHASES
    else:
        for ph in phase_list.phases:
            cols = []
            for app, movs in ph.columns:
                cells = [_cell(apps, app, m, ph.name, where) for m in movs]
                cols.append(DirectionCounts(*(sum(getattr(c, f) for c in cells) for f in
                                              ("early_queued", "segment_1", "segment_2", "segment_3"))))
            phases[ph.name] = PhaseObservation(ph.name, tuple(a for a, _ in ph.columns), tuple(cols),
                                               sum(c.early_queued for c in cols), ph.label, ph.serves)
        names = phase_list.names
    current = entry.get("current_phase")
    if current is not None and current not in names:
        raise UserError(f"{where}: current_phase {current!r}; expected one of {', '.join(names)}")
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
    lists = phase_lists(network)
    out = {}
    for iid, entry in entries.items():
        if iid in lists:
            out[iid] = observation_from_entry(iid, entry, at_s, f"{path}: {iid}", lists[iid])
    return out, at_s
