"""What a complete nightly run folder holds, checked on the run a test finished (no test of its own)."""

from __future__ import annotations

import json
import shutil
from pathlib import Path

import pyarrow.parquet as pq
import pytest

from pipeline import runfolder as rf
from pipeline.plan import Plan
from pipeline.schema import FORECAST


def assert_complete_run(run: Path, periods: set[str]) -> dict:
    """Every file of the run, each to its contract: the forecast's schema and size, a plan that covers
    the day in the engineer's `periods`, validation of the three variants, a verdict with its reasons,
    the policy's decisions, the stage times, a clean conflict monitor and one seal; returns the verdict."""
    for name in (rf.INPUTS, rf.FINDINGS, rf.FORECAST, rf.PLAN, rf.PLAN_SUMO, rf.INCUMBENT,
                 rf.ROLLOUTS, rf.DECISIONS, rf.VALIDATION, rf.VERDICT, rf.SUMMARY, rf.REPORT):
        assert (run / name).is_file(), name
    summary = rf.read_json(run / rf.SUMMARY)
    forecast = pq.read_table(run / rf.FORECAST)
    assert forecast.schema.names == FORECAST.names
    forecast = forecast.cast(FORECAST)  # parquet keeps timestamps in ms; the contract's values cast back
    assert forecast.num_rows == 10 * 12 * 96
    plan = Plan.read(run / rf.PLAN)
    assert plan.plan_id == summary["plan_id"] and len(plan.intersections) == 10
    assert all(p.periods[0].start == "00:00" and p.periods[-1].end == "24:00" for p in plan.intersections)
    validation = rf.read_json(run / rf.VALIDATION)
    assert {r["variant"] for r in validation["network"]} == {"incumbent", "candidate", "webster+tlsCoordinator"}
    # one search per period on the street's own phases, the four-phase progression plan among its starts
    screening = rf.read_json(run / rf.SCREENING)
    trials = screening["network"]
    assert {t["period"] for t in trials} == {p.split("-")[0].replace(":", "") for p in periods}
    names = {t["trial"] for t in trials}
    assert {"incumbent", "webster+tlsCoordinator", "four-phase webster+progression"} <= names, names
    assert any("actuated" in n for n in names)   # each start's greens actuated beside the fixed ones
    assert "design-hour runs" in plan.notes[0]
    for row in validation["network"]:
        assert row["vehicles_loaded"] > 0 and row["mean_delay_s"] > 0
    # the plan and the incumbent on every seed the district names (the sample's three), paired
    seeds = rf.read_json(run / rf.INPUTS)["seeds"]
    for variant in ("incumbent", "candidate"):
        ran = [r["seed"] for r in validation["network"] if r["variant"] == variant and r["demand"] == "p50"]
        assert sorted(ran) == sorted(seeds), (variant, ran, seeds)
    verdict = rf.read_json(run / rf.VERDICT)
    assert verdict["verdict"] in ("recommended", "not recommended")
    # the sample's peak hours load its street near capacity, where the loops cannot count the queue behind
    assert any("of what the street's program serves" in n for n in verdict["notes"]), verdict["notes"]
    assert verdict["verdict"] == "recommended" or verdict["reasons"]
    decisions = [json.loads(line) for line in (run / rf.DECISIONS).read_text().splitlines()]
    assert decisions and all(d["phase"] in ("NTST", "NLSL", "ETWT", "ELWL") for d in decisions)
    assert set(summary["stage_seconds"]) == {"load", "forecast", "demand", "plan", "validate", "report"}
    # The planner's real plan passes the conflict monitor and is sealed into what validation wrote.
    assert rf.read_json(run / rf.MONITOR)["faults"] == [] and verdict["monitor"] == []
    seal = rf.plan_seal(run, plan.plan_id)
    assert {k: validation[k] for k in seal} == seal == {k: verdict[k] for k in seal}
    return verdict


def verdict_in_chromium(report: Path) -> str:
    """The verdict title of a report as headless Chromium shows it (playwright drives the system
    Chromium; skipped where it is not installed, as the browser tests are)."""
    chromium = shutil.which("chromium") or "/usr/bin/chromium"
    if not Path(chromium).exists():
        pytest.skip("Chromium is not installed (apt-get install chromium)")
    sync_api = pytest.importorskip("playwright.sync_api")
    with sync_api.sync_playwright() as p:
        browser = p.chromium.launch(executable_path=chromium, headless=True,
                                    args=["--headless", "--no-sandbox", "--disable-gpu"])
        try:
            page = browser.new_page()
            page.goto(report.resolve().as_uri(), wait_until="load")
            return page.locator(".verdict .title").inner_text()
        finally:
            browser.close()
