"""The nightly flow with `[planning] policy = "llm"`: the small model drives the planning rollouts.

SmolLM2-135M-Instruct through the transformers backend, loaded once for the run; each period's
rollout is cut to one minute of its design hour (`rollout_minutes`), the day is one period and the
answer budget a few tokens, so the whole chain stays a test (a CPU-bound one: every decision is a
real generation). The small model rarely closes `\\boxed{}`: its fallbacks
must be counted, not hidden, in decisions.jsonl, rollouts.json and the report.
"""

from __future__ import annotations

import importlib.util
import json
import os
from pathlib import Path

import pytest
from markupsafe import escape

from pipeline import runfolder as rf

ROOT = Path(__file__).resolve().parents[2]
HF = Path(os.environ.get("SIGNALPLAN_MODEL_CACHE", ROOT / ".cache" / "models")) / "SmolLM2-135M-Instruct"

pytestmark = [
    pytest.mark.slow, pytest.mark.llm,
    pytest.mark.skipif(importlib.util.find_spec("transformers") is None, reason="transformers not installed"),
    pytest.mark.skipif(not (HF / "config.json").is_file(), reason=f"no SmolLM2 at {HF}: run tools/fetch_smollm2.py"),
]


@pytest.fixture
def llm_district(district_copy):
    cfg = district_copy / "district.toml"
    text = cfg.read_text().replace('policy = "max-pressure"', 'policy = "llm"')
    # half an hour validated and a week of history: the decisions are checked here, not the plan
    text = text.replace("[planning]\n", '[planning]\nvalidation_span = ["07:00", "07:30"]\n'
                        'demand_levels = ["p50"]\nperiod_boundaries = ["00:00"]\n'
                        f'backend = "transformers"\nmodel = "{HF}"\nmax_new_tokens = 24\nrollout_minutes = 1\n')
    text = text.replace("refine_budget_runs = 18", "refine_budget_runs = 0").replace("history_days = 30",
                                                                                     "history_days = 7")
    assert "history_days = 7" in text
    cfg.write_text(text)
    return district_copy


def test_nightly_with_the_llm_policy_records_its_decisions_and_reasoning(prefect_harness, llm_district, tmp_path):
    from flows.nightly import nightly, preflight
    target = preflight(str(llm_district), None)
    summary = nightly(district_dir=str(llm_district), target_date=target.isoformat(), out=str(tmp_path / "runs"),
                      echo=False)
    run = Path(summary["run_dir"])
    inputs = rf.read_json(run / rf.INPUTS)
    assert inputs["policy"]["policy"] == "llm" and inputs["policy"]["model"] == "SmolLM2-135M-Instruct"
    assert inputs["policy"]["is_traffic_r1"] is False and inputs["policy"]["sampling"]["max_new_tokens"] == 24

    decisions = [json.loads(line) for line in (run / rf.DECISIONS).read_text().splitlines()]
    assert {d["period"] for d in decisions} == {"00:00-24:00"}
    assert len(decisions) >= 10 * 2               # every signal decides at least twice in the minute
    for d in decisions:
        assert d["policy"]["model"] == "SmolLM2-135M-Instruct" and len(d["prompt_sha256"]) == 64
        assert d["phase"] in ("NTST", "NLSL", "ETWT", "ELWL")
        assert d["fallback"] == bool(d["fallback_reason"])
    generated = [d for d in decisions if not d["cached"]]
    assert generated and all(d["output_tokens"] > 0 for d in generated)
    reasoned = [d for d in decisions if d["reasoning"]]
    assert len(reasoned) >= len(decisions) // 2    # the model's own words, usable answer or not

    rollouts = rf.read_json(run / rf.ROLLOUTS)
    fallbacks = sum(d["fallback"] for d in decisions)
    assert sum(r["fallbacks"] for r in rollouts) == fallbacks
    assert sum(r["cache_hits"] for r in rollouts) == sum(d["cached"] for d in decisions)
    assert sum(r["n_decisions"] for r in rollouts) == len(decisions)

    page = (run / rf.REPORT).read_text()
    assert "SmolLM2-135M-Instruct" in page
    share = f"{100 * fallbacks / len(decisions):.1f} %"
    assert f"<b>{fallbacks}</b> ({share}) fell back to max-pressure" in page
    assert "Decision cache:" in page and f"of {len(decisions)} model decisions" in page
    shown = [d for d in reasoned if str(escape(d["reasoning"])) in page]
    assert shown, "no decision's reasoning appears in the report"
