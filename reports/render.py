"""The run report: one self-contained HTML file an engineer reads before approving a plan.

`render_report(run_dir)` reads the run folder (any file may be missing), has each section's module
build its part, renders `templates/report.html.j2` with autoescaping, and writes `report.html`
plus `report.json`, which records the sha256 of the plan.json the engineer was shown; approval
checks it.
"""

from __future__ import annotations

import datetime as dt
import logging
from collections.abc import Callable
from pathlib import Path
from typing import Any

import jinja2

from approval import gate
from pipeline import runfolder as rf
from reports import charts
from reports.choice import choice_section
from reports.demand_fit import demand_fit_section
from reports.forecast import forecast_section, quality_section
from reports.intersections import intersections_section
from reports.reasoning import reasoning_section
from reports.runview import load_run
from reports.summary import summary_section
from reports.timing_sheets import timing_sheets_section
from reports.verdict import decisions_log_section, verdict_section
from reports.whatran import incumbent_source_section, policy_section, reproducibility_section

log = logging.getLogger(__name__)

REPORT_JSON = gate.REPORT_JSON


def _safe(name: str, build: Callable[[], dict[str, Any]], **fallback: Any) -> dict[str, Any]:
    """A malformed file costs its own section, never the whole report."""
    try:
        return build()
    except Exception as exc:  # noqa: BLE001 - any reader error is reported in the section instead
        log.exception("report section %s failed", name)
        return {**fallback, "available": False, "why": f"could not be shown: {type(exc).__name__}: {exc}"}


def environment() -> jinja2.Environment:
    """Jinja environment over the packaged templates; autoescape everywhere, undefined names fail."""
    return jinja2.Environment(loader=jinja2.PackageLoader("reports", "templates"), autoescape=True,
                              undefined=jinja2.StrictUndefined, trim_blocks=True, lstrip_blocks=True)


def render_report(run_dir: Path, final: bool = False) -> Path:
    """Write run_dir/report.html (and report.json with the plan hash it shows); return the HTML path.

    `final`: the run renders its own report in its last stage, with the verdict it has just written."""
    run_dir = Path(run_dir)
    view = load_run(run_dir)
    chartset = charts.ChartSet()
    generated = dt.datetime.now(dt.UTC).replace(microsecond=0)
    context = {
        "district": view.district, "target_date": view.target_date, "run_id": view.run_id,
        "generated": generated.isoformat().replace("+00:00", "Z"),
        "plan_name": view.plan.name if view.plan else None,
        "verdict": _safe("verdict", lambda: verdict_section(view, final), state="unknown", title="No verdict",
                         reasons=[], notes=[], stale=False),
        "policy": _safe("policy", lambda: policy_section(view)),
        "incumbent_source": _safe("incumbent_source", lambda: incumbent_source_section(view), given=False,
                                  text="The run does not record where its incumbent came from."),
        "summary": _safe("summary", lambda: summary_section(view)),
        "choice": _safe("choice", lambda: choice_section(view)),
        "demand_fit": _safe("demand_fit", lambda: demand_fit_section(view)),
        "intersections": _safe("intersections", lambda: intersections_section(view, chartset)),
        "timing_sheets": _safe("timing_sheets", lambda: timing_sheets_section(view)),
        "forecast": _safe("forecast", lambda: forecast_section(view, chartset)),
        "quality": _safe("quality", lambda: quality_section(view)),
        "reasoning": _safe("reasoning", lambda: reasoning_section(view)),
        "repro": _safe("reproducibility", lambda: reproducibility_section(view)),
        "recorded": decisions_log_section(view),
        "notes": [str(n) for n in (view.plan.notes if view.plan else ())],
        "missing": sorted(v for k, v in view.missing.items() if not k.endswith(":torn")),
        "chart": chartset.html,
    }
    html = environment().get_template("report.html.j2").render(**context)
    out = run_dir / rf.REPORT
    tmp = out.with_suffix(".html.tmp")
    tmp.write_text(html, encoding="utf-8")
    tmp.replace(out)
    rf.write_json(run_dir / REPORT_JSON, {
        "run_id": view.run_id, "district": view.district, "target_date": view.target_date,
        "plan_id": view.plan.plan_id if view.plan else None, "plan_sha256": view.plan_sha256,
        "verdict": (view.verdict or {}).get("verdict") if isinstance(view.verdict, dict) else None,
        "report_sha256": rf.sha256_file(out), "rendered_at": context["generated"],
        "missing": context["missing"]})
    return out
