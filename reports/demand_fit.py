"""How well the simulated demand matches the forecast it was sampled from.

Every SUMO figure in the report is only as good as the routes behind it: routeSampler may leave
turn counts short where no candidate route serves them, and an engineer judging the plan should
see that, per demand level and seed, beside what ran.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

from reports.runview import RunView

GOOD_SHARE = 0.85           # GEH < 5 on at least this share of counts: the usual calibration target


def _fits(run_dir: Path) -> list[dict[str, Any]]:
    out = []
    for path in sorted((run_dir / "demand").glob("fit-*.json")):
        try:
            data = json.loads(path.read_text())
        except (OSError, UnicodeDecodeError, json.JSONDecodeError):
            out.append({"file": path.name, "unreadable": True})
            continue
        if isinstance(data, dict):
            out.append({"file": path.name, **data})
    return out


def demand_fit_section(view: RunView) -> dict[str, Any]:
    """One line per demand level and seed: vehicles short or extra, share of counts within GEH 5."""
    lines = []
    for f in _fits(view.run_dir):
        if f.get("unreadable") or not isinstance(f.get("counted"), int):
            lines.append({"label": f["file"], "text": "could not be read", "good": False})
            continue
        counted, short, extra = f["counted"], int(f.get("short", 0)), int(f.get("extra", 0))
        share = float(f.get("geh_ok_share", 0.0))
        lines.append({"label": f"{str(f.get('level', '?')).upper()}, seed {f.get('seed', '?')}",
                      "text": f"{share:.1%} of {f.get('counts', 0):,} turn counts within GEH "
                              f"{f.get('geh_threshold', 5):g} (worst {float(f.get('geh_max', 0)):.1f}); "
                              f"{short:,} of {counted:,} counted turning movements short "
                              f"({short / max(counted, 1):.2%}), "
                              f"{extra:,} extra",
                      "good": share >= GOOD_SHARE})
    if not lines:
        return {"available": False, "why": "no demand fit in the run folder (demand/fit-*.json)"}
    return {"available": True, "lines": lines, "good_share": GOOD_SHARE}
