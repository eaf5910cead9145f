"""The report renders from a complete run folder, from a partial one, and escapes what it shows."""

from __future__ import annotations

import json
import shutil
from pathlib import Path

import pytest

from pipeline import runfolder as rf
from pipeline.los import level_of_service
from reports.render import REPORT_JSON, render_report

INJECTION = '<script>alert("x")</script><img src=x onerror=alert(1)>'


def test_complete_run_has_every_section(run_folder: Path) -> None:
    out = render_report(run_folder)
    html = out.read_text()
    assert out == run_folder / rf.REPORT
    for text in ("Recommended", "2026-12-15", "sample", "traffic-r1", "transformers",
                 "SmolLM2-135M-Instruct (smoke model)", "Plan against the incumbent", "Unfinished vehicles",
                 "Teleported vehicles", "Webster", "How the plan was chosen", "Webster, progression cycle",
                 "refined in SUMO (1 evaluations)", "Intersection A0", "Control delay and LOS per approach",
                 "Forecast for the day", "2026-12-08", "dead_detector", "imputed", "Representative decisions",
                 "max-pressure fallback", "signalplan approve", "signalplan reject"):
        assert text in html, text
    assert "Not available" not in html
    quality = html[html.index('<section id="quality">'):].split("</section>")[0]
    assert "<th>Approach</th><th>Movement</th>" in quality and "<th>Detector</th>" not in quality
    # plotly.js is inlined exactly once; every chart after the first reuses it
    assert html.count("window.PlotlyConfig") == 1
    assert html.count("Plotly.newPlot") >= 21
    # nothing is loaded from outside the file (the browser test also watches the requests)
    assert "<script src" not in html and "<link" not in html


def test_a_district_trained_model_shows_its_card(run_folder: Path) -> None:
    from planner.training.card import card_summary
    card = {"base_model": "SmolLM2-135M-Instruct", "district": "sample",
            "data": {"train_sizes": {"rollout": 81, "expert": 0, "incident": 26}},
            "stages": {"sft": {"steps": 48}},
            "heldout": {"n": 13, "fallback_rate": 0.0, "teacher_agreement": 0.692,
                        "control": {"n": 9, "model_score": 0.839, "max_pressure_score": 0.844}},
            "eaa": {"district_set": {"eaa": 0.471, "rule_eaa": 0.794}},
            "usable": True, "usable_because": "its phases leave more queue than max-pressure's", "forced": True,
            "wall_seconds": 1348.3}
    inputs = rf.read_json(run_folder / rf.INPUTS)
    rf.write_json(run_folder / rf.INPUTS, {**inputs, "policy": {**inputs["policy"], "card": card_summary(card)}})
    html = render_report(run_folder).read_text()
    ran = html[html.index('<section id="what-ran">'):].split("</section>")[0]
    assert "<dt>Model card</dt>" in ran
    assert ("Trained from: SmolLM2-135M-Instruct on district sample: 26 incident, 81 rollout prompts; "
            "sft 48 steps; 22.5 min") in ran
    assert ("Held out: 13 prompts: 0% fell back, the teacher&#39;s phase on 69%; lookahead score 0.84 against "
            "max-pressure&#39;s 0.84") in ran
    assert '<li class="warn">EAA, district set: 0.47 (the incident rules: 0.79)</li>' in ran
    assert ('<li class="warn">Usable: forced past its card: its phases leave more queue than '
            "max-pressure&#39;s</li>") in ran
    # a model not trained here (or no model) has no card line
    rf.write_json(run_folder / rf.INPUTS, inputs)
    assert "<dt>Model card</dt>" not in render_report(run_folder).read_text()


def test_a_card_without_the_rules_eaa_shows_the_models_alone() -> None:
    from reports.whatran import card_lines
    lines = card_lines({"eaa": {"paper_examples": {"eaa": 0.4, "rule_eaa": None}}, "usable": False})
    assert {"label": "EAA, paper examples", "text": "0.40", "good": True} in lines


def test_demand_fit_is_shown_and_a_short_level_flagged(run_folder: Path) -> None:
    html = render_report(run_folder).read_text()
    assert "P50, seed 1: 100.0% of 4,800 turn counts within GEH 5 (worst 3.1); 0 of 60,000" in html
    assert '<li class="warn">P90, seed 1: 83.3% of 4,800 turn counts' in html
    assert "2,400 of 60,000 counted turning movements short (4.00%)" in html
    for fit in (run_folder / "demand").glob("fit-*.json"):
        fit.unlink()
    assert "no demand fit in the run folder" in render_report(run_folder).read_text()


def test_report_json_records_the_plan_hash(run_folder: Path) -> None:
    render_report(run_folder)
    meta = json.loads((run_folder / REPORT_JSON).read_text())
    plan = json.loads((run_folder / rf.PLAN).read_text())
    assert meta["plan_sha256"] == rf.sha256_file(run_folder / rf.PLAN)
    assert meta["plan_id"] == plan["plan_id"]
    assert meta["report_sha256"] == rf.sha256_file(run_folder / rf.REPORT)
    assert meta["plan_sha256"] in (run_folder / rf.REPORT).read_text()


@pytest.mark.parametrize("gone", [rf.VALIDATION, rf.FORECAST, rf.DECISIONS, rf.FINDINGS, rf.VERDICT,
                                  rf.INCUMBENT, rf.PLAN, rf.INPUTS])
def test_missing_file_says_not_available(run_folder: Path, gone: str) -> None:
    (run_folder / gone).unlink()
    html = render_report(run_folder).read_text()
    assert ("No verdict" if gone == rf.VERDICT else "Not available") in html or gone == rf.INCUMBENT
    assert f"{gone} is not in the run folder" in html


def test_early_run_with_only_inputs(run_folder: Path) -> None:
    for p in run_folder.iterdir():
        if p.is_dir():
            shutil.rmtree(p)
        elif p.name != rf.INPUTS:
            p.unlink()
    html = render_report(run_folder).read_text()
    assert "No verdict" in html and html.count("Not available") >= 5
    assert "window.PlotlyConfig" not in html  # no chart, so no plotly.js either


def test_history_absent_still_shows_forecast(run_folder: Path) -> None:
    inputs = rf.read_json(run_folder / rf.INPUTS)
    inputs["history"] = str(run_folder / "nowhere")
    rf.write_json(run_folder / rf.INPUTS, inputs)
    html = render_report(run_folder).read_text()
    assert "Forecast for the day" in html and "is not on this machine" in html


def test_malformed_files_cost_only_their_section(run_folder: Path) -> None:
    (run_folder / rf.VALIDATION).write_text("{not json")
    (run_folder / rf.FORECAST).write_bytes(b"PAR1 torn")
    with open(run_folder / rf.DECISIONS, "a") as f:
        f.write('{"period": "00:00-06:30", "torn')
    html = render_report(run_folder).read_text()
    assert "validation.json could not be read" in html
    assert "forecast.parquet does not match the Forecast schema" in html
    assert "1 unreadable line(s) in decisions.jsonl skipped" in html
    assert "Intersection A0" in html


def test_text_from_the_run_is_escaped(tmp_path: Path) -> None:
    from report_pages.report_runs import build_run  # the fixture builder, with hostile reasoning and plan note

    run = build_run(tmp_path, reasoning=INJECTION, plan_note=INJECTION)
    html = render_report(run).read_text()
    assert INJECTION not in html
    assert "&lt;script&gt;alert(&#34;x&#34;)&lt;/script&gt;&lt;img src=x onerror=alert(1)&gt;" in html


def test_level_of_service_thresholds() -> None:
    assert [level_of_service(d) for d in (10, 10.1, 20, 35, 55, 80, 80.1)] == list("ABBCDEF")


def test_an_actuated_green_shows_its_range(run_folder: Path) -> None:
    from dataclasses import replace

    from pipeline.plan import IntersectionPlan, Plan
    plan = Plan.read(run_folder / rf.PLAN)
    first = plan.intersections[0]
    period = first.periods[0]
    ranged = replace(period, phases=(replace(period.phases[0], min_green_s=period.phases[0].green_s,
                                             max_green_s=period.phases[0].green_s + 11), *period.phases[1:]))
    plan = replace(plan, intersections=(IntersectionPlan(first.intersection_id, (ranged, *first.periods[1:])),
                                        *plan.intersections[1:]))
    plan.write(run_folder / rf.PLAN)
    html = render_report(run_folder).read_text()
    g = period.phases[0].green_s
    assert f"{period.phases[0].name} {g} s · actuated {g}–{g + 11} s" in html


def test_each_seed_and_the_paired_interval_are_shown(run_folder: Path) -> None:
    """Per KPI: each seed's incumbent and plan figure, their difference, and the mean difference's
    95 % interval (Student t over the three seeds), as computed from validation.json."""
    from scipy import stats
    rows = rf.read_json(run_folder / rf.VALIDATION)["network"]
    html = render_report(run_folder).read_text()
    table = html[html.index('<table class="by-seed">'):].split("</table>")[0]
    assert [f"<th class=\"num\">Seed {s}</th>" in table for s in (1, 2, 3)] == [True] * 3
    assert "95 % interval" in table and "Mean delay" in table and "Teleported vehicles" in table
    delay = {(r["variant"], r["seed"]): r["mean_delay_s"] for r in rows if r["demand"] == "p50"}
    diffs = [delay[("candidate", s)] - delay[("incumbent", s)] for s in (1, 2, 3)]
    mean, half = sum(diffs) / 3, stats.t.ppf(0.975, 2) * stats.tstd(diffs) / 3 ** 0.5
    line = table[table.index("Mean delay"):].split("</tr>")[0]
    assert f"{delay[('incumbent', 1)]:.1f} → {delay[('candidate', 1)]:.1f}" in line
    assert f"[−{abs(mean - half):.2f}, −{abs(mean + half):.2f}]" in line, line
    assert "One seed:" not in html
