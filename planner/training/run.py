"""A whole training run: check the inputs, build (or reuse) the dataset, train the stages, judge the model,
write its card. Every output lives under `out`; rerunning the same command resumes where it stopped.

    out/dataset.jsonl, out/heldout.jsonl, out/dataset.json   the samples and where they came from
    out/checkpoints/sft/, out/checkpoints/rl/                the newest checkpoints of each stage
    out/sft/                                                 the stage-1 model (stage 2 starts from it)
    out/model/                                               the trained model, with model_card.json
"""

from __future__ import annotations

import hashlib
import json
import time
from collections.abc import Callable
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any

from pipeline.district import District
from pipeline.errors import UserError
from planner.training.card import usability, write_card
from planner.training.checkpoints import check_disk
from planner.training.dataset import DatasetSize
from planner.training.grpo import GroupSettings
from planner.training.model_io import check_base
from planner.training.sft import TrainSettings

STAGES = ("sft", "rl", "all")
DONE = ".complete"              # marks a stage's model folder as finished (a killed save leaves none)


@dataclass
class TrainRequest:
    """What `signalplan train` was asked for."""

    district: District
    base: Path
    out: Path
    stage: str = "all"
    runs_root: Path = Path("runs")
    size: DatasetSize = field(default_factory=DatasetSize)
    settings: TrainSettings = field(default_factory=TrainSettings)
    group: GroupSettings = field(default_factory=GroupSettings)
    heldout_max: int = 40            # held-out prompts answered for the card
    eval_sets: bool = True           # EAA on data/incidents/*.jsonl
    force: bool = False


def expert_file(req: TrainRequest) -> Path:
    return Path(req.runs_root) / req.district.name / "expert_samples.jsonl"


def check_request(req: TrainRequest) -> str:
    """Everything that can be checked before work starts; returns the base's architecture."""
    if req.stage not in STAGES:
        raise UserError(f"--stage {req.stage!r}; expected one of {', '.join(STAGES)}")
    if req.settings.steps < 1:
        raise UserError(f"--steps {req.settings.steps}: at least 1 optimiser step per stage is needed")
    arch = check_base(req.base)
    if expert_file(req).is_file() and not expert_file(req).read_text(encoding="utf-8").strip():
        raise UserError(f"{expert_file(req)}: the expert sample file is empty; remove it, or record a sample "
                        "with `signalplan reject RUN ... --action PHASE`")
    check_disk(req.out, req.base, 2 if req.stage == "all" else 1)
    return arch


DATASET_FORMAT = "2"             # rollout rows carry the max-pressure phase (the card compares against it)


def _dataset_key(req: TrainRequest) -> str:
    expert = expert_file(req)
    parts = [DATASET_FORMAT, json.dumps(asdict(req.size), sort_keys=True), str(req.district.root.resolve()),
             hashlib.sha256(expert.read_bytes()).hexdigest() if expert.is_file() else "no experts"]
    return hashlib.sha256("|".join(parts).encode()).hexdigest()[:16]


def build_or_reuse_dataset(req: TrainRequest, progress: Callable[[str], None]) -> dict[str, Any]:
    """The dataset summary; the samples are in out/dataset.jsonl and out/heldout.jsonl (reused when the
    district, the sizes and the expert samples are unchanged)."""
    from pipeline.network import load_network
    from planner.training import dataset as ds
    from planner.training.design_hours import design_hours
    summary_path = req.out / "dataset.json"
    key = _dataset_key(req)
    if summary_path.is_file():
        summary = json.loads(summary_path.read_text())
        if summary.get("key") == key and (req.out / "dataset.jsonl").is_file():
            progress(f"dataset: reusing {req.out / 'dataset.jsonl'} ({summary['train_sizes']})")
            return dict(summary)
    t0 = time.perf_counter()
    network = load_network(req.district.network_file)
    hours, demand = design_hours(req.district, network, req.runs_root, req.out / "demand", req.size.seed,
                                 req.size.max_periods)
    progress(f"dataset: {len(hours)} design hours from the {demand}")
    rollout, states = ds.rollout_samples(network, hours, req.size, progress)
    experts, splits_only = ds.expert_samples(expert_file(req)) if expert_file(req).is_file() else ([], 0)
    incidents = ds.incident_samples(req.size.incidents, req.size.seed, states)
    samples = rollout + experts + incidents
    ds.check_no_evaluation_text(samples)
    train, held = ds.split(samples, req.size.heldout_percent)
    ds.write_rows(train, req.out / "dataset.jsonl")
    ds.write_rows(held, req.out / "heldout.jsonl")
    summary = {"key": key, "demand": demand, "design_hours": [[h.period, h.begin_s, h.end_s] for h in hours],
               "size": asdict(req.size), "train_sizes": ds.sizes(train), "heldout_sizes": ds.sizes(held),
               "expert_file": str(expert_file(req)) if experts or splits_only else None,
               "expert_splits_only": splits_only, "seconds": round(time.perf_counter() - t0, 1)}
    summary_path.write_text(json.dumps(summary, indent=2) + "\n")
    progress(f"dataset: {summary['train_sizes']} for training, {summary['heldout_sizes']} held out "
             f"({summary['seconds']:.0f} s)")
    return summary


def _stage(name: str, fn: Callable[..., dict[str, Any]], base: Path, rows: list, req: TrainRequest,
           *extra: Any) -> tuple[Path, dict[str, Any]]:
    """Run one stage unless its model folder is already complete (then reuse its record)."""
    out = req.out / name
    record = out / DONE
    if record.is_file():
        done = json.loads(record.read_text())
        if done.get("steps") == req.settings.steps:
            return out, done
        record.unlink()          # more steps asked for: go on from the newest checkpoint
    t0 = time.perf_counter()
    result = fn(base, rows, out, req.out / "checkpoints" / name, req.settings, *extra)
    result["seconds"] = round(time.perf_counter() - t0, 1)
    record.write_text(json.dumps(result) + "\n")
    return out, result


def train(req: TrainRequest, progress: Callable[[str], None] = print) -> dict[str, Any]:
    """The whole run; returns the model card (also written to out/model/model_card.json)."""
    from planner.training.dataset import read_rows
    t0 = time.perf_counter()
    arch = check_request(req)
    req.out.mkdir(parents=True, exist_ok=True)
    summary = build_or_reuse_dataset(req, progress)
    rows = read_rows(req.out / "dataset.jsonl")
    if not rows:
        raise UserError(f"{req.district.root}: the rollouts gave no labelled decision; raise --rollout-minutes")
    stages: dict[str, Any] = {}
    model = req.base
    if req.stage in ("sft", "all"):
        from planner.training.sft import train_sft
        progress(f"stage 1 (SFT): {len(rows)} examples, {req.settings.steps} steps")
        model, stages["sft"] = _stage("sft", train_sft, model, rows, req)
    if req.stage in ("rl", "all"):
        from planner.training.grpo import train_grpo
        progress(f"stage 2 (GRPO): {len(rows)} prompts, {req.settings.steps} steps, "
                 f"{req.group.generations} answers per prompt")
        model, stages["rl"] = _stage("rl", train_grpo, model, rows, req, req.group)
    final = req.out / "model"
    _publish(model, final)
    progress("judging the model on the held-out prompts" + (" and the incident sets" if req.eval_sets else ""))
    from planner.training.heldout import eaa_on_sets, heldout_metrics
    held = read_rows(req.out / "heldout.jsonl")[: req.heldout_max] if (req.out / "heldout.jsonl").is_file() else []
    metrics = heldout_metrics(final, held)
    eaa = eaa_on_sets(final) if req.eval_sets else {}
    ok, because = usability(metrics, req.force)
    card = {
        "model": final.name, "path": str(final.resolve()), "base_model": str(req.base), "base_architecture": arch,
        "is_traffic_r1": False, "district": req.district.name, "stage": req.stage,
        "recipe": "stage 1: SFT on lookahead-teacher, expert and incident-rule answers; stage 2: GRPO "
                  "(rewards: legal answer, lookahead outcome, accepted action)",
        "data": {k: summary[k] for k in ("demand", "train_sizes", "heldout_sizes", "expert_splits_only", "size")},
        "stages": stages, "heldout": metrics, "eaa": eaa, "usable": ok, "usable_because": because,
        "forced": bool(req.force and not usability(metrics, False)[0]),
        "wall_seconds": round(time.perf_counter() - t0, 1),
    }
    write_card(final, card)
    (req.out / "model_card.json").write_text(json.dumps(card, indent=2, default=str) + "\n")
    return card


def _publish(model: Path, final: Path) -> None:
    """Copy the last stage's model folder to out/model (the folder a district configures)."""
    import shutil
    if final.exists():
        shutil.rmtree(final)
    shutil.copytree(model, final, ignore=shutil.ignore_patterns(DONE, "model_card.json"))
