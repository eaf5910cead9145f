"""Stage 1, expert-guided: supervised fine-tuning (TRL's SFTTrainer) on the teacher's, the engineers' and
the incident rules' answers; the loss is on the answer only, the full weights train (135M fits a CPU)."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from planner.policies.precision import cpu_dtype
from planner.training.checkpoints import KEEP, last_checkpoint


@dataclass(frozen=True)
class TrainSettings:
    """Optimiser settings shared by both stages; `steps` is each stage's number of optimiser steps."""

    steps: int = 200
    batch_size: int = 4
    learning_rate: float = 5e-5
    save_every: int = 50
    seed: int = 1
    max_length: int = 1024
    train_layers: int = 6             # top decoder layers that learn (0: all); see model_io.load_for_training


def mixed_bf16() -> bool:
    """bfloat16 autocast only where the CPU has it natively. TRL's configs turn it on by default, and
    emulated it made a step 7x slower here (one 776-token example: 37 s against 5.5 s in float32)."""
    return cpu_dtype() == "bfloat16"


def train_sft(base: Path, rows: Sequence[dict[str, Any]], out: Path, checkpoints: Path,
              settings: TrainSettings) -> dict[str, Any]:
    """Train `base` on the rows (prompt/completion chats) and save the model folder at `out`.

    A run killed half-way resumes from its newest checkpoint under `checkpoints`.
    """
    from datasets import Dataset
    from trl import SFTConfig, SFTTrainer

    from planner.training.model_io import load_for_training, save_model

    model, tokenizer = load_for_training(base, settings.train_layers)
    data = Dataset.from_list([{"prompt": r["prompt"], "completion": r["completion"]} for r in rows])
    args = SFTConfig(
        output_dir=str(checkpoints), max_steps=settings.steps, per_device_train_batch_size=settings.batch_size,
        learning_rate=settings.learning_rate, lr_scheduler_type="cosine", warmup_steps=min(10, settings.steps // 10),
        logging_steps=max(1, min(10, settings.steps // 10)), save_steps=max(1, settings.save_every),
        save_total_limit=KEEP, report_to="none", use_cpu=True, seed=settings.seed, data_seed=settings.seed,
        max_length=settings.max_length, dataloader_num_workers=0, completion_only_loss=True,
        activation_checkpointing=False, bf16=mixed_bf16())
    trainer = SFTTrainer(model=model, args=args, train_dataset=data, processing_class=tokenizer)
    resume = last_checkpoint(checkpoints)
    trainer.train(resume_from_checkpoint=str(resume) if resume else None)
    save_model(trainer.model, tokenizer, out)
    losses = [e["loss"] for e in trainer.state.log_history if "loss" in e]
    return {"steps": trainer.state.global_step, "examples": len(rows), "resumed_from": str(resume) if resume else None,
            "bf16_autocast": bool(args.bf16),
            "first_loss": round(losses[0], 4) if losses else None,
            "final_loss": round(losses[-1], 4) if losses else None}
