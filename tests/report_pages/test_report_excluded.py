"""The data-quality section names each series excluded from the model, its fallback and volume."""

from __future__ import annotations

from pathlib import Path

from pipeline import runfolder as rf
from reports.render import render_report


def test_excluded_series_are_named_with_fallback_and_volume(run_folder: Path) -> None:
    findings = rf.read_json(run_folder / rf.FINDINGS)
    findings.append({"check": "unusable_series", "intersection_id": "C1", "approach": "W", "movement": "T",
                     "day": None, "rows": 2600, "detail": "93% of intervals bad", "action": "excluded",
                     "fallback": "neighbours", "bad_share": 0.93, "volume_share": 0.041, "volume_limit": 0.2})
    rf.write_json(run_folder / rf.FINDINGS, findings)
    html = render_report(run_folder).read_text()
    section = html[html.index('id="excluded-series"'):html.index("</table>", html.index('id="excluded-series"'))]
    assert "C1 W T" in section and "93%" in section and "4.1%" in section
    assert "flow conservation with its upstream neighbour" in section and "above 20%" in section
