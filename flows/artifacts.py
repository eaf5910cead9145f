"""What the Prefect UI shows for each nightly run: a link to the report, the headline metrics, the verdict.

The figures come from the run folder (validation.json, verdict.json), so the UI and the report
never disagree. Artifact keys are per district, so the UI keeps one history per artifact.
"""

from __future__ import annotations

import re
from pathlib import Path
from statistics import mean

from pipeline import runfolder as rf

HEADLINE = (("mean_delay_s", "mean delay (s)"), ("mean_travel_time_s", "mean travel time (s)"),
            ("mean_waiting_s", "mean waiting (s)"), ("mean_stops", "stops per vehicle"),
            ("queue_max_veh", "worst queue (veh)"), ("throughput_veh", "throughput (veh)"),
            ("unfinished", "unfinished"), ("teleports", "teleports"))


def artifact_key(district: str, what: str) -> str:
    """Prefect keys allow lowercase letters, digits and dashes only."""
    return re.sub(r"[^a-z0-9-]+", "-", f"{district}-{what}".lower()).strip("-")


def headline_rows(network_rows: list[dict]) -> list[dict]:
    """One row per (variant, demand): the validation metrics averaged over seeds."""
    groups: dict[tuple[str, str], list[dict]] = {}
    for r in network_rows:
        groups.setdefault((r["variant"], r["demand"]), []).append(r)
    out = []
    for (variant, demand), rows in sorted(groups.items(), key=lambda kv: (kv[0][1], kv[0][0])):
        row = {"variant": variant, "demand": demand, "seeds": len(rows)}
        for key, label in HEADLINE:
            row[label] = round(mean(float(r.get(key, 0.0)) for r in rows), 2)
        out.append(row)
    return out


def verdict_markdown(summary: dict, verdict: dict) -> str:
    lines = [f"# {verdict['verdict'].capitalize()}: plan `{summary['plan_id']}` for {summary['target_date']}", ""]
    lines += [f"- {r}" for r in verdict.get("reasons", [])] or ["- safe, and better than the incumbent"]
    if verdict.get("notes"):
        lines += ["", *[f"- {n}" for n in verdict["notes"]]]
    lines += ["", f"Run folder: `{summary['run_dir']}` (run id `{summary['run_id']}`). "
                  "Nothing is published until an engineer approves it: "
                  f"`signalplan approve {summary['run_dir']} --reviewer NAME`."]
    return "\n".join(lines)


def publish_run_artifacts(run_dir: Path, summary: dict, district: str) -> None:
    """Link, table and markdown artifacts of one nightly run (inside a flow run only)."""
    from prefect.artifacts import create_link_artifact, create_markdown_artifact, create_table_artifact
    run_dir = Path(run_dir)
    validation = rf.read_json(run_dir / rf.VALIDATION)
    verdict = rf.read_json(run_dir / rf.VERDICT)
    report = summary.get("report")
    if report:
        create_link_artifact(key=artifact_key(district, "report"), link=Path(report).resolve().as_uri(),
                             link_text=f"report {summary['target_date']} ({summary['run_id']})",
                             description=f"Run report for {district}, {summary['target_date']}")
    create_table_artifact(key=artifact_key(district, "metrics"), table=headline_rows(validation["network"]),
                          description=f"Validation of plan {summary['plan_id']} against the incumbent")
    create_markdown_artifact(key=artifact_key(district, "verdict"), markdown=verdict_markdown(summary, verdict),
                             description=f"Verdict on plan {summary['plan_id']}")
