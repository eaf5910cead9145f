"""Stage 2, online: GRPO (TRL's GRPOTrainer) on the stage-1 prompts, each prompt's answers sampled in a
group and scored by `rewards.REWARDS` (a legal boxed answer, the lookahead outcome of the chosen phase,
the accepted action of an incident)."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from planner.training.checkpoints import KEEP, last_checkpoint
from planner.training.sft import TrainSettings, mixed_bf16


@dataclass(frozen=True)
class GroupSettings:
    """Sampling per prompt: answers per group and their length (the trained answers are ~60 tokens)."""

    generations: int = 4
    prompts_per_step: int = 2
    max_completion_tokens: int = 96
    temperature: float = 1.0


def train_grpo(base: Path, rows: Sequence[dict[str, Any]], out: Path, checkpoints: Path, settings: TrainSettings,
               group: GroupSettings = GroupSettings()) -> dict[str, Any]:
    """Train `base` (usually the stage-1 model) with GRPO and save the model folder at `out`."""
    from datasets import Dataset
    from trl import GRPOConfig, GRPOTrainer

    from planner.training.model_io import load_for_training, save_model
    from planner.training.rewards import REWARDS

    model, tokenizer = load_for_training(base, settings.train_layers)
    tokenizer.padding_side = "left"          # generation pads on the left
    data = Dataset.from_list([{"prompt": r["prompt"], "outcomes": r["outcomes"], "accepted": r["accepted"]}
                              for r in rows])
    args = GRPOConfig(
        output_dir=str(checkpoints), max_steps=settings.steps,
        per_device_train_batch_size=group.generations * group.prompts_per_step,
        num_generations=group.generations, max_completion_length=group.max_completion_tokens,
        temperature=group.temperature, learning_rate=settings.learning_rate / 10, beta=0.0,
        logging_steps=max(1, min(10, settings.steps // 10)), save_steps=max(1, settings.save_every),
        save_total_limit=KEEP, report_to="none", use_cpu=True, seed=settings.seed, data_seed=settings.seed,
        dataloader_num_workers=0, log_completions=False, bf16=mixed_bf16(),
        activation_checkpointing=False)   # TRL's default recomputes every forward; 135M fits without it
    trainer = GRPOTrainer(model=model, reward_funcs=list(REWARDS), args=args, train_dataset=data,
                          processing_class=tokenizer)
    resume = last_checkpoint(checkpoints)
    trainer.train(resume_from_checkpoint=str(resume) if resume else None)
    save_model(trainer.model, tokenizer, out)
    logs = [e for e in trainer.state.log_history if "reward" in e]
    last = logs[-1] if logs else {}
    return {"steps": trainer.state.global_step, "prompts": len(rows), "generations": group.generations,
            "resumed_from": str(resume) if resume else None, "bf16_autocast": bool(args.bf16),
            "first_reward": round(float(logs[0]["reward"]), 4) if logs else None,
            "final_reward": round(float(last["reward"]), 4) if last else None,
            # a reward that applied to no prompt of the last logged steps has no mean (None)
            "final_rewards_by_function": {k.removeprefix("rewards/").removesuffix("/mean"):
                                          None if v is None else round(float(v), 4)
                                          for k, v in last.items() if k.startswith("rewards/") and k.endswith("/mean")}}
