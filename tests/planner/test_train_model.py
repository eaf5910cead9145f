"""`signalplan train` for a handful of steps on a tiny dataset of the sample district: both stages with TRL
on SmolLM2-135M, a resume from a checkpoint, a model folder the transformers backend loads and answers
from, its card; and the bad-input messages of the command."""

from __future__ import annotations

import json
import shutil
from collections import namedtuple
from pathlib import Path

import pytest

from flows.cli import main
from planner.policies.precision import cpu_dtype

REPO = Path(__file__).resolve().parents[2]
BASE = REPO / ".cache" / "models" / "SmolLM2-135M-Instruct"
TINY = ["--district", str(REPO / "districts" / "sample"), "--batch-size", "1", "--save-every", "1",
        "--generations", "2", "--rollout-minutes", "2", "--periods", "1", "--incidents", "5",
        "--heldout", "3", "--no-eval-sets"]

needs_model = pytest.mark.skipif(not BASE.is_dir(), reason="tools/fetch_smollm2.py has not fetched the small model")


def _cli(capsys, *argv: str) -> tuple[int, str, str]:
    code = main(["train", *argv])
    out, err = capsys.readouterr()
    return code, out, err


@needs_model
@pytest.mark.llm
@pytest.mark.slow
def test_train_both_stages_resume_and_load(tmp_path, capsys) -> None:
    out, runs = tmp_path / "train", tmp_path / "runs"
    code, _, err = _cli(capsys, *TINY, "--base", str(BASE), "--out", str(out), "--runs", str(runs),
                        "--stage", "sft", "--steps", "1", "--force", "--json")
    assert code == 0, err
    assert (out / "checkpoints" / "sft" / "checkpoint-1" / "trainer_state.json").is_file()
    rows = [json.loads(x) for x in (out / "dataset.jsonl").read_text().splitlines()]
    assert {r["source"] for r in rows} >= {"rollout", "incident"}
    assert all(r["prompt"][0]["content"] == "You are a helpful traffic control agent." for r in rows)
    assert all(r["max_pressure"] in ("ETWT", "ELWL", "NTST", "NLSL") for r in rows if r["source"] == "rollout")

    # more steps: stage 1 goes on from its checkpoint, then stage 2 runs; the dataset is reused
    code, stdout, err = _cli(capsys, *TINY, "--base", str(BASE), "--out", str(out), "--runs", str(runs),
                             "--stage", "all", "--steps", "2", "--force", "--json")
    assert code == 0, err
    assert "dataset: reusing" in err
    card = json.loads(stdout)
    assert card["stages"]["sft"]["steps"] == 2 and card["stages"]["sft"]["resumed_from"].endswith("checkpoint-1")
    assert card["stages"]["rl"]["steps"] == 2 and card["stages"]["rl"]["final_reward"] is not None
    assert card["stages"]["sft"]["final_loss"] > 0
    native = cpu_dtype() == "bfloat16"     # emulated bfloat16 autocast made every step several times slower
    assert card["stages"]["sft"]["bf16_autocast"] is native and card["stages"]["rl"]["bf16_autocast"] is native
    assert card["data"]["train_sizes"]["rollout"] > 0 and card["data"]["train_sizes"]["incident"] > 0
    assert card["base_model"] == str(BASE) and card["is_traffic_r1"] is False
    held = card["heldout"]
    assert held["n"] >= 1 and 0 <= held["fallback_rate"] <= 1 and 0 <= held["teacher_agreement"] <= 1
    assert "control" in held and (held["control"]["n"] == 0 or 0 <= held["control"]["model_score"] <= 1)
    assert card["wall_seconds"] > 0 and isinstance(card["usable"], bool)
    model = Path(card["path"])
    assert json.loads((model / "model_card.json").read_text())["stages"] == card["stages"]

    # the folder loads as it is in the transformers backend and answers
    from planner.incident.examples import DEFAULT_EVAL_OBSERVATION
    from planner.incident.snapshot import observation_from_entry
    from planner.policies.llm import Sampling
    from planner.policies.registry import make_policy
    policy = make_policy("llm", "transformers", str(model), Sampling(max_new_tokens=48))
    [decision] = policy.decide([observation_from_entry("B1", DEFAULT_EVAL_OBSERVATION, 0.0, "test")], [[]])
    assert decision.phase in ("ETWT", "ELWL", "NTST", "NLSL") and decision.output_tokens > 0
    assert policy.identity()["model"] == "model"
    shown = policy.identity()["card"]           # what inputs.json records and the report shows
    assert shown["steps"] == {"sft": 2, "rl": 2} and shown["train_sizes"] == card["data"]["train_sizes"]
    assert shown["heldout"]["n"] == held["n"] and shown["forced"] is True

    # marked not usable, the registry refuses the folder
    card_file = model / "model_card.json"
    why = "held-out fallback rate 60% is over 10%"
    card_file.write_text(json.dumps({**card, "usable": False, "usable_because": why}))
    from pipeline.errors import UserError
    with pytest.raises(UserError, match="marks it not usable .held-out fallback rate 60%"):
        make_policy("llm", "transformers", str(model))
    # ... but `signalplan evaluate` measures it, and says what its card says
    routes = Path(_demand_routes(out))
    assert main(["evaluate", "--net", str(REPO / "districts" / "sample" / "network.net.xml"), "--routes",
                 str(routes), "--policy", "llm", "--backend", "transformers", "--model", str(model),
                 "--max-new-tokens", "48", "--end", "20", "--json"]) == 0
    [row] = json.loads(capsys.readouterr().out)["results"]
    assert row["card_usable"] is False and row["decisions"] > 0
    one = out / "one_incident.jsonl"
    lines = (REPO / "data" / "incidents" / "paper_examples.jsonl").read_text().splitlines()
    one.write_text(next(x for x in lines if x.startswith("{")) + "\n")
    assert main(["incidents-eval", "--set", str(one), "--backend", "transformers", "--model", str(model),
                 "--max-new-tokens", "48", "--json"]) == 0
    assert json.loads(capsys.readouterr().out)["n"] == 1
    shutil.rmtree(out)             # about 4 GB of checkpoints and models: not left for pytest's kept folders


def _demand_routes(out: Path) -> str:
    """A route file the training built (its vehicles depart later than the check runs: the check is that the
    model is measured and that the row says what its card says)."""
    return str(min((out / "demand").glob("*.rou.xml")))


Usage = namedtuple("Usage", "total used free")


@pytest.mark.parametrize("case, message", [
    ("steps", "--steps 0: at least 1 optimiser step"),
    ("missing", "not found (a local Hugging Face model folder is expected"),
    ("not-causal", "is not a causal language model"),
    ("gguf", "not a Hugging Face model folder"),
    ("empty-experts", "expert sample file is empty"),
    ("disk", "GB free on its disk; training needs about"),
    ("explore", "--explore 1.5: a share from 0 to 1"),
])
def test_bad_input_is_one_line(case, message, tmp_path, capsys, monkeypatch) -> None:
    base, runs, steps, extra = BASE, tmp_path / "runs", "3", []
    if case == "explore":
        extra = ["--explore", "1.5"]
    elif case == "steps":
        steps = "0"
    elif case == "missing":
        base = tmp_path / "nowhere"
    elif case == "not-causal":
        pytest.importorskip("transformers", reason="reading a model's config needs the 'llm' extra (make llm)")
        base = tmp_path / "vit"
        base.mkdir()
        (base / "config.json").write_text(json.dumps({"model_type": "vit"}))
    elif case == "gguf":
        base = tmp_path / "model.gguf"
        base.write_bytes(b"GGUF")
    elif case == "empty-experts":
        (runs / "sample").mkdir(parents=True)
        (runs / "sample" / "expert_samples.jsonl").write_text("\n")
    elif case == "disk":
        monkeypatch.setattr(shutil, "disk_usage", lambda p: Usage(10**12, 10**12 - 10**8, 10**8))
    if case in ("empty-experts", "disk") and not BASE.is_dir():
        pytest.skip("tools/fetch_smollm2.py has not fetched the small model")
    code, out, err = _cli(capsys, *TINY, "--base", str(base), "--out", str(tmp_path / "train"),
                          "--runs", str(runs), "--steps", steps, *extra)
    assert code == 2 and out == ""
    assert err.count("\n") == 1 and err.startswith("signalplan train: error: ") and message in err, err
    assert not (tmp_path / "train").exists()        # nothing started
