"""The printable timing sheet per signal: the run's timing-sheets/*.csv as the engineer keys them in.

The section reads the CSV files themselves (not the plan), so what the report prints is what the
files say, cell for cell: the phase table, each pattern with its cycle, offset and its reference,
sequence and splits (a value changed against the incumbent marked with the incumbent's), and the
time-of-day schedule.
"""

from __future__ import annotations

import csv
from pathlib import Path
from typing import Any

from pipeline import runfolder as rf
from pipeline import timing_sheets as ts
from reports.runview import RunView


def _rows(path: Path) -> tuple[list[str], list[dict[str, str]]]:
    with open(path, newline="", encoding="utf-8") as f:
        reader = csv.DictReader(f)
        rows = list(reader)
        return list(reader.fieldnames or []), rows


def timing_sheets_section(view: RunView) -> dict[str, Any]:
    """Per signal: its phases, patterns and schedule rows, straight from the CSV files."""
    folder = Path(view.run_dir) / rf.TIMING_SHEETS
    lacking = [n for n in (ts.PHASES_CSV, ts.PATTERNS_CSV, ts.SCHEDULE_CSV) if not (folder / n).is_file()]
    if lacking:
        return {"available": False, "why": f"no {rf.TIMING_SHEETS}/{lacking[0]} in the run folder"}
    phase_fields, phases = _rows(folder / ts.PHASES_CSV)
    pattern_fields, patterns = _rows(folder / ts.PATTERNS_CSV)
    schedule_fields, schedule = _rows(folder / ts.SCHEDULE_CSV)
    actuation: list[dict[str, str]] = []
    actuation_fields: list[str] = list(ts.ACTUATION_FIELDS)
    if (folder / ts.ACTUATION_CSV).is_file():
        actuation_fields, actuation = _rows(folder / ts.ACTUATION_CSV)
    signals = sorted({r["signal"] for r in phases} | {r["signal"] for r in patterns})
    items: list[dict[str, Any]] = []
    for sid in signals:
        mine = [r for r in patterns if r["signal"] == sid]
        # the split columns this signal uses, in number order, and the other columns as the file has them
        used = [f for f in pattern_fields if f.startswith("split_") and any(r.get(f) for r in mine)]
        shown = [f for f in pattern_fields if f not in ("signal", "changed_from_incumbent")
                 and (not f.startswith("split_") or f in used)]
        rows = []
        for r in mine:
            was = dict(m.split(" ", 1) for m in (r.get("changed_from_incumbent") or "").split("; ") if " " in m)
            rows.append({"cells": [{"field": f, "value": r.get(f, ""), "was": was.get(f)} for f in shown],
                         "changes": r.get("changed_from_incumbent", "")})
        items.append({
            "signal": sid, "anchor": f"sheet-{len(items)}",
            "phase_fields": [f for f in phase_fields if f != "signal"],
            "phases": [[r.get(f, "") for f in phase_fields if f != "signal"] for r in phases if r["signal"] == sid],
            "pattern_fields": shown, "patterns": rows,
            "schedule_fields": [f for f in schedule_fields if f != "signal"],
            "schedule": [[r.get(f, "") for f in schedule_fields if f != "signal"] for r in schedule
                         if r["signal"] == sid],
            "actuation_fields": [f for f in actuation_fields if f != "signal"],
            "actuation": [[r.get(f, "") for f in actuation_fields if f != "signal"] for r in actuation
                          if r["signal"] == sid]})
    return {"available": True, "items": items, "folder": f"{rf.TIMING_SHEETS}/"}
