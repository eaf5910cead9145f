"""`signalplan evaluate`: FixedTime / MaxPressure / LLM policies, and the training's lookahead teacher,
compared in SUMO on any network and demand."""

from __future__ import annotations

import argparse
import json
import sys
import tempfile
from dataclasses import asdict
from pathlib import Path
from typing import TYPE_CHECKING, Any

from pipeline.errors import UserError

if TYPE_CHECKING:
    from planner.policies.base import Policy

LOOKAHEAD = "lookahead"
RULES = "rules"


def register(subparsers) -> None:
    p = subparsers.add_parser(
        "evaluate", help="compare signal-control policies in closed-loop SUMO runs",
        description="Drive every signal of a SUMO network with each policy (a four-leg cross on the paper's "
                    "four phases, any other signal on its own; 15 s green, 3 s "
                    "yellow, 2 s all-red) and report ATT, AWT, delay and fallbacks; with "
                    "--emergency-every, the emergency vehicles' AETT and AEWT too.")
    p.add_argument("--net", required=True, type=Path, help="SUMO .net.xml")
    p.add_argument("--routes", required=True, type=Path, help="SUMO route file (demand)")
    p.add_argument("--policy", default="fixed-time,max-pressure",
                   help="comma-separated: fixed-time, max-pressure, llm, lookahead (the training teacher: each "
                        "decision tries every phase for 20 s in SUMO and keeps the least queue), rules "
                        "(max-pressure that serves the road an observation's incident text names) "
                        "(default: fixed-time,max-pressure)")
    p.add_argument("--backend", choices=("transformers", "vllm", "openai"), help="backend of the llm policy")
    p.add_argument("--model", help="local HF folder or .gguf file; for openai, the served model name")
    p.add_argument("--server", default="http://127.0.0.1:8000/v1", help="OpenAI-compatible server (openai backend)")
    p.add_argument("--timeout", type=float, default=120.0, help="seconds to wait for the LLM server")
    p.add_argument("--max-new-tokens", type=int, default=512)
    p.add_argument("--temperature", type=float, default=0.0)
    p.add_argument("--begin", type=int, default=0)
    p.add_argument("--end", type=int, default=3600)
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--emergency-every", type=float, metavar="S",
                   help="turn one vehicle of the demand in every S seconds of departures into an emergency "
                        "vehicle (seeded by --seed) and report their mean travel and waiting time (AETT, AEWT); "
                        "a signal's observation then names an emergency vehicle on its approaches")
    p.add_argument("--notice-within", type=float, metavar="M",
                   help="with --emergency-every: a signal is told of an emergency vehicle only within M metres "
                        "of its stop line, as a pre-emption detector of that range would (default: anywhere on "
                        "the approach)")
    p.add_argument("--decisions", type=Path, help="write every decision as JSON lines to this file")
    p.add_argument("--json", action="store_true", help="print the results as JSON")
    p.set_defaults(func=run)


def _card_usable(policy: str, backend: str | None, model: str | None) -> bool | None:
    """What the model card of a district-trained model says (None: no card, or not a local model)."""
    if policy != "llm" or backend == "openai" or not model:
        return None
    from planner.training.card import read_card
    card = read_card(Path(model))
    return None if card is None else bool(card.get("usable"))


def run(args: argparse.Namespace) -> int:
    from pipeline.network import load_network
    from planner.control.rollout import run_rollout
    from planner.policies.llm import Sampling
    from planner.policies.registry import POLICIES, make_policy

    names = [n.strip() for n in args.policy.split(",") if n.strip()]
    known = (*POLICIES, LOOKAHEAD, RULES)
    for n in names:
        if n not in known:
            raise UserError(f"unknown policy {n!r}; expected one of {', '.join(known)}")
    if not args.routes.is_file():
        raise UserError(f"{args.routes}: route file not found")
    if args.notice_within is not None and (args.emergency_every is None or args.notice_within <= 0):
        raise UserError(f"--notice-within {args.notice_within:g}: needs --emergency-every, and metres above 0")
    if args.end <= args.begin:
        raise UserError(f"--end ({args.end}) must be after --begin ({args.begin})")
    from planner.control.phases import phase_lists
    network = load_network(args.net)
    if not phase_lists(network):
        raise UserError(f"{args.net}: no signal a policy can drive: "
                        + "; ".join(f"{k}: {v.untimable()}" for k, v in sorted(network.signals.items())))
    if LOOKAHEAD in names and not network.intersections:
        raise UserError(f"{args.net}: the {LOOKAHEAD} teacher drives four-leg crosses on the paper's phases, "
                        "and this network has none")
    sampling = Sampling(max_new_tokens=args.max_new_tokens, temperature=args.temperature, seed=args.seed)
    rows: list[dict[str, Any]] = []
    work = tempfile.TemporaryDirectory(prefix="signalplan-evaluate-")
    routes, emergency_ids = args.routes, []
    log = None
    try:
        if args.emergency_every is not None:
            from pipeline.sumo.emergency import with_emergency_vehicles
            routes = Path(work.name) / "with-emergency.rou.xml"
            emergency_ids = with_emergency_vehicles(args.routes, routes, args.emergency_every, args.seed,
                                                    (args.begin, args.end))
        if args.decisions:
            args.decisions.parent.mkdir(parents=True, exist_ok=True)
            log = open(args.decisions, "w")
        for name in names:
            if name == LOOKAHEAD:      # needs the running simulation, so it is made here, not by name
                from planner.training.teacher import LookaheadTeacher
                policy: Policy = LookaheadTeacher(network)
            elif name == RULES:
                from planner.incident.rules import IncidentRulePolicy
                policy = IncidentRulePolicy()
            else:
                # measuring a model its card calls not usable is what evaluation is for; the row says so
                policy = make_policy(name, args.backend, args.model, sampling, args.server, args.timeout,
                                     require_usable=False)
            # every signal on its own phases; the lookahead teacher knows the paper's four only
            r = run_rollout(network, routes, args.begin, args.end, policy, args.seed,
                            emergency_notices=bool(emergency_ids), notice_within_m=args.notice_within,
                            every_signal=name != LOOKAHEAD)
            if log:
                for d in r.decisions:
                    log.write(json.dumps(d) + "\n")
            m = r.metrics.network
            ident = r.policy_identity
            rows.append({"policy": name, "model": ident.get("model"), "backend": ident.get("backend"),
                         "att_s": r.att_s, "awt_s": r.awt_s, "delay_s": m.mean_delay_s,
                         "throughput": m.throughput_veh, "unfinished": m.unfinished, "teleports": m.teleports,
                         "decisions": len(r.decisions), "fallbacks": r.fallbacks, "cache_hits": r.cache_hits,
                         "identity": ident, "card_usable": _card_usable(name, args.backend, args.model),
                         "emergency": None if r.metrics.emergency is None else asdict(r.metrics.emergency)})
            close = getattr(getattr(policy, "generator", None), "close", None)
            if close:
                close()
    finally:
        work.cleanup()
        if log:
            log.close()
    if args.json:
        json.dump({"net": str(args.net), "routes": str(args.routes), "begin": args.begin, "end": args.end,
                   "seed": args.seed, "skipped": network.skipped, "emergency_vehicles": emergency_ids,
                   "notice_within_m": args.notice_within,
                   "results": rows}, sys.stdout, indent=2)
        print()
        return 0
    print(f"{args.net.name}: {len(network.intersections)} signals, {args.begin}-{args.end} s, seed {args.seed}"
          + (f"; not controlled: {', '.join(sorted(network.skipped))}" if network.skipped else ""))
    print(f"{'policy':<14}{'model':<24}{'ATT s':>8}{'AWT s':>8}{'delay s':>9}{'through':>9}{'unfin':>7}"
          f"{'decisions':>10}{'fallbacks':>10}{'cached':>8}")
    for row in rows:
        model = str(row["model"] or "-")[:23]
        print(f"{row['policy']:<14}{model:<24}{row['att_s']:>8.1f}{row['awt_s']:>8.1f}{row['delay_s']:>9.1f}"
              f"{row['throughput']:>9}{row['unfinished']:>7}{row['decisions']:>10}{row['fallbacks']:>10}"
              f"{row['cache_hits']:>8}")
        ev = row["emergency"]
        if emergency_ids:
            print(f"  emergency vehicles: {len(emergency_ids)} picked, {ev['vehicles'] if ev else 0} ran, "
                  f"{ev['unfinished'] if ev else 0} unfinished; "
                  + (f"AETT {ev['mean_travel_time_s']:.1f} s, AEWT {ev['mean_waiting_s']:.1f} s" if ev else
                     "none entered the network (a lane closed to class emergency?)"))
        if row["card_usable"] is False:
            print(f"  {row['model']}: its model card marks it not usable; measured here, refused for planning")
    return 0
