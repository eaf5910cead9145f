"""`signalplan train`: a district's own signal-control policy, by the paper's two-stage recipe at CPU scale."""

from __future__ import annotations

import argparse
import contextlib
import json
import sys
from pathlib import Path


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(
        "train", help="fine-tune a base model into the district's signal-control policy (SFT, then GRPO)",
        description="Stage 1 (sft): supervised on the district's own design hours in SUMO labelled by a one-step "
                    "lookahead teacher, the engineers' expert samples and templated incidents labelled by the "
                    "incident rules. Stage 2 (rl): GRPO on the same prompts, rewarded for a legal boxed answer, the "
                    "lookahead outcome of the chosen phase and the accepted incident action. Writes OUT/model (a "
                    "Hugging Face folder for --backend transformers or vllm) with model_card.json. Rerunning the "
                    "same command resumes from the last checkpoint.")
    p.add_argument("--district", metavar="DIR", help="district folder (default: the bundled sample)")
    p.add_argument("--base", required=True, type=Path, metavar="MODEL", help="local HF folder of a causal LM")
    p.add_argument("--out", required=True, type=Path, metavar="DIR", help="training folder (checkpoints, model)")
    p.add_argument("--stage", default="all", choices=("sft", "rl", "all"), help="stages to run (default: all)")
    p.add_argument("--steps", type=int, default=200, help="optimiser steps per stage (default: 200)")
    p.add_argument("--batch-size", type=int, default=4, help="stage-1 examples per step (default: 4)")
    p.add_argument("--learning-rate", type=float, default=5e-5, help="stage-1 rate; stage 2 uses a tenth")
    p.add_argument("--save-every", type=int, default=50, help="steps between checkpoints (default: 50)")
    p.add_argument("--generations", type=int, default=4,
                   help="stage-2 answers per prompt (default: 4); a step takes half --batch-size prompts")
    p.add_argument("--train-layers", type=int, default=6,
                   help="top decoder layers that learn, 0 for all (default: 6: a step costs half the CPU)")
    p.add_argument("--rollout-minutes", type=float, default=15.0,
                   help="simulated minutes of each design hour driven by the teacher (default: 15)")
    p.add_argument("--label-every", type=float, default=120.0, metavar="SECONDS",
                   help="simulated seconds between labelled decisions of a signal (default: 120)")
    p.add_argument("--explore", type=float, default=0.0, metavar="SHARE",
                   help="share of the unlabelled decisions between labels given a random phase, so the "
                        "rollouts reach states with long queues (default: 0)")
    p.add_argument("--periods", type=int, default=0, help="design hours used (default: 0, every period)")
    p.add_argument("--incidents", type=int, default=60, help="templated incident prompts (default: 60)")
    p.add_argument("--heldout", type=int, default=40, help="held-out prompts answered for the card (default: 40)")
    p.add_argument("--no-eval-sets", action="store_true", help="skip EAA on data/incidents/*.jsonl")
    p.add_argument("--runs", type=Path, default=Path("runs"), metavar="DIR",
                   help="runs root: nightly forecasts and expert_samples.jsonl (default: ./runs)")
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--force", action="store_true",
                   help="write the model as usable even when its held-out fallback rate is over 10 %%")
    p.add_argument("--json", action="store_true", help="print the model card as JSON")
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    from pipeline.district import load_district
    from pipeline.errors import UserError
    from planner.training.dataset import DatasetSize
    from planner.training.grpo import GroupSettings
    from planner.training.run import TrainRequest, check_request, train
    from planner.training.sft import TrainSettings
    if args.steps < 1:
        raise UserError(f"--steps {args.steps}: at least 1 optimiser step per stage is needed")
    if args.train_layers < 0:
        raise UserError(f"--train-layers {args.train_layers}: 0 (all) or more is needed")
    for name in ("batch_size", "save_every", "generations"):
        if getattr(args, name) < 1:
            raise UserError(f"--{name.replace('_', '-')} {getattr(args, name)}: at least 1 is needed")
    if args.rollout_minutes <= 0 or args.label_every <= 0 or args.incidents < 0 or args.heldout < 0:
        raise UserError("--rollout-minutes and --label-every must be positive; --incidents and --heldout at least 0")
    if not 0 <= args.explore <= 1:
        raise UserError(f"--explore {args.explore}: a share from 0 to 1 is expected")
    req = TrainRequest(
        district=load_district(args.district), base=args.base, out=args.out, stage=args.stage, runs_root=args.runs,
        size=DatasetSize(rollout_s=int(args.rollout_minutes * 60), label_every_s=args.label_every,
                         explore=args.explore,
                         max_periods=args.periods, incidents=args.incidents, seed=args.seed),
        settings=TrainSettings(steps=args.steps, batch_size=args.batch_size, learning_rate=args.learning_rate,
                               save_every=args.save_every, seed=args.seed, train_layers=args.train_layers),
        group=GroupSettings(generations=args.generations, prompts_per_step=max(1, args.batch_size // 2)),
        heldout_max=args.heldout, eval_sets=not args.no_eval_sets, force=args.force)
    check_request(req)
    log = (lambda m: print(f"signalplan train: {m}", file=sys.stderr)) if args.json else \
        (lambda m: print(f"signalplan train: {m}", flush=True))
    if args.json:      # the trainers print their logs on stdout; --json keeps stdout for the card alone
        with contextlib.redirect_stdout(sys.stderr):
            card = train(req, log)
    else:
        card = train(req, log)
    if args.json:
        json.dump(card, sys.stdout, indent=2, default=str)
        print()
        return 0
    h = card["heldout"]
    print(f"model: {card['path']}")
    print(f"  data: {card['data']['train_sizes']} (held out {card['data']['heldout_sizes']})")
    for name, st in card["stages"].items():
        tail = f"loss {st.get('first_loss')} -> {st.get('final_loss')}" if name == "sft" else \
            f"reward {st.get('first_reward')} -> {st.get('final_reward')}"
        print(f"  {name}: {st['steps']} steps, {tail}, {st['seconds']:.0f} s")
    if h.get("n"):
        print(f"  held out: {h['n']} prompts, fallback rate {h['fallback_rate']:.1%}, "
              f"agreement with the teacher {h['teacher_agreement']:.1%}")
    for name, e in card["eaa"].items():
        print(f"  EAA {name}: {e['eaa']:.1%} ({e['fallbacks']} unusable answers)")
    print(f"  usable: {'yes' if card['usable'] else 'NO'} ({card['usable_because']}); {card['wall_seconds']:.0f} s")
    return 0
