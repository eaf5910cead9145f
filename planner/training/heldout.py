"""The trained model judged on what it was not trained on: held-out prompts (fallback rate, agreement with
the teacher's or the rules' phase, and on rollout prompts how much queue its phase leaves against
max-pressure's) and the evaluation incident sets (EAA), through the transformers backend."""

from __future__ import annotations

import json
from collections.abc import Sequence
from pathlib import Path
from typing import Any

from planner.control.answer import parse_answer
from planner.control.prompt import Prompt
from planner.incident.examples import evaluate_set, load_examples
from planner.policies.llm import LLMPolicy, Sampling
from planner.training.incident_prompts import EVAL_SETS
from planner.training.rewards import outcome_score

EVAL_MAX_NEW_TOKENS = 160        # the trained answers are ~60 tokens; an answer that runs on is a fallback


def heldout_metrics(model: Path, rows: Sequence[dict[str, Any]],
                    max_new_tokens: int = EVAL_MAX_NEW_TOKENS) -> dict[str, Any]:
    """Greedy answers to the held-out prompts: the share unusable (fallback) and the share equal to the label."""
    from planner.policies.transformers_backend import TransformersGenerator
    if not rows:
        return {"n": 0, "fallback_rate": None, "teacher_agreement": None}
    gen = TransformersGenerator(Path(model), Sampling(max_new_tokens=max_new_tokens))
    prompts = [Prompt(r["prompt"][0]["content"], r["prompt"][1]["content"]) for r in rows]
    outs = gen.generate(prompts)
    phases = [parse_answer(o.text).phase for o in outs]
    by_source: dict[str, dict[str, int]] = {}
    for r, p in zip(rows, phases):
        s = by_source.setdefault(r["source"], {"n": 0, "fallbacks": 0, "agree": 0})
        s["n"] += 1
        s["fallbacks"] += p is None
        s["agree"] += p == r["phase"]
    n = len(rows)
    return {"n": n, "fallback_rate": round(sum(p is None for p in phases) / n, 3),
            "teacher_agreement": round(sum(p == r["phase"] for r, p in zip(rows, phases)) / n, 3),
            "by_source": by_source, "control": control_against_max_pressure(rows, phases),
            "mean_output_tokens": round(sum(o.output_tokens for o in outs) / n, 1)}


def control_against_max_pressure(rows: Sequence[dict[str, Any]], phases: Sequence[str | None]) -> dict[str, Any]:
    """On the held-out rollout prompts, the lookahead outcome of the model's phase against max-pressure's.

    The score is the reward's (1: the phase that leaves the least queue over the next step, 0: the
    most); a fallback scores max-pressure's phase, since that is what the product then runs. The
    teacher scores 1 by construction. Regret is the vehicle-seconds of queue above the best phase's.
    """
    model_score = mp_score = model_regret = mp_regret = 0.0
    n = 0
    for r, p in zip(rows, phases):
        if not r.get("outcomes") or not r.get("max_pressure"):
            continue
        outcomes = json.loads(r["outcomes"])
        chosen, mp = p or r["max_pressure"], r["max_pressure"]
        best = min(outcomes.values())
        n += 1
        model_score += outcome_score(outcomes, chosen)
        mp_score += outcome_score(outcomes, mp)
        model_regret += outcomes.get(chosen, max(outcomes.values())) - best
        mp_regret += outcomes[mp] - best
    if not n:
        return {"n": 0, "model_score": None, "max_pressure_score": None}
    return {"n": n, "model_score": round(model_score / n, 3), "max_pressure_score": round(mp_score / n, 3),
            "model_regret_veh_s": round(model_regret / n, 1), "max_pressure_regret_veh_s": round(mp_regret / n, 1)}


def eaa_on_sets(model: Path, sets: Sequence[Path] = (), max_new_tokens: int = EVAL_MAX_NEW_TOKENS) -> dict[str, Any]:
    """EAA of the trained model on each evaluation incident set (default: every set in data/incidents)."""
    from planner.policies.transformers_backend import TransformersGenerator
    files = list(sets) or sorted(EVAL_SETS.glob("*.jsonl"))
    policy = LLMPolicy(TransformersGenerator(Path(model), Sampling(max_new_tokens=max_new_tokens)),
                       allow_messages=False)
    out = {}
    for f in files:
        res = evaluate_set(policy, load_examples(f))
        out[Path(f).stem] = {"n": res["n"], "eaa": res["eaa"], "fallbacks": res["fallbacks"],
                             "rule_eaa": res.get("rule_eaa")}
    return out
