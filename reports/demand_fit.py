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


# what drove the demand, by the fit's counts_kind (a run from before detector districts: turn counts)
AGAINST = {"movement": "turn counts (movement counts)",
           "detector": "edge counts and turning ratios (detector counts)"}


def _regions_text(regions: Any) -> str:
    """How a large district's demand was sampled region by region and joined (pipeline.sumo.stitching)."""
    if not isinstance(regions, dict):
        return ""
    return (f"; sampled in {regions.get('regions', '?')} regions, {int(regions.get('joined', 0)):,} trips "
            f"joined across their boundaries into one vehicle, {int(regions.get('unmatched_exits', 0)):,} left "
            f"ending and {int(regions.get('unmatched_entries', 0)):,} starting on a road between regions")


def demand_fit_section(view: RunView) -> dict[str, Any]:
    """One line per demand level and seed: vehicles short or extra, share of counts within GEH 5,
    and what kind of counts the demand was sampled for."""
    lines = []
    kinds = set()
    for f in _fits(view.run_dir):
        if f.get("unreadable") or not isinstance(f.get("counted"), int):
            lines.append({"label": f["file"], "text": "could not be read", "good": False})
            continue
        counted, short, extra = f["counted"], int(f.get("short", 0)), int(f.get("extra", 0))
        share = float(f.get("geh_ok_share", 0.0))
        kind = str(f.get("counts_kind", "movement"))
        kinds.add(kind)
        noun, unit = ("edge counts", "vehicles") if kind == "detector" else ("turn counts", "turning movements")
        ratio = f.get("ratio_mismatch")
        ratio_text = (f"; sampled turning ratios {float(ratio) * 100:.1f} points from the given ones "
                      "(vehicle-weighted mean)" if isinstance(ratio, (int, float)) else "")
        lines.append({"label": f"{str(f.get('level', '?')).upper()}, seed {f.get('seed', '?')}",
                      "text": f"{share:.1%} of {f.get('counts', 0):,} {noun} within GEH "
                              f"{f.get('geh_threshold', 5):g} (worst {float(f.get('geh_max', 0)):.1f}); "
                              f"{short:,} of {counted:,} counted {unit} short "
                              f"({short / max(counted, 1):.2%}), "
                              f"{extra:,} extra{ratio_text}{_regions_text(f.get('regions'))}",
                      "good": share >= GOOD_SHARE})
    if not lines:
        return {"available": False, "why": "no demand fit in the run folder (demand/fit-*.json)"}
    against = " and ".join(AGAINST.get(k, k) for k in sorted(kinds)) or AGAINST["movement"]
    return {"available": True, "lines": lines, "good_share": GOOD_SHARE, "against": against,
            "counts_kind": "/".join(sorted(kinds))}
