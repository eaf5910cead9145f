"""`signalplan incidents-eval`: the paper's emergency action accuracy (EAA) of a policy on a set of incidents."""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("incidents-eval", help="emergency action accuracy of a policy on an incident set",
                       description="EAA: the share of incidents whose chosen phase is among the accepted actions. "
                                   "The set is JSON lines: {\"id\", \"text\", \"accepted\": [PHASE, ...], "
                                   "optional \"observation\"} (see data/incidents/).")
    p.add_argument("--set", required=True, type=Path, dest="set_file", metavar="FILE", help="incident set (.jsonl)")
    p.add_argument("--district", metavar="DIR", help="district whose configured policy is the default")
    p.add_argument("--backend", help="rules, max-pressure, transformers, vllm or openai (default: rules, the "
                                     "incident categories of the text with the observation; "
                                     "max-pressure ignores the text)")
    p.add_argument("--model", help="local HF folder or .gguf file; for openai, the served model name")
    p.add_argument("--server", default="http://127.0.0.1:8000/v1")
    p.add_argument("--timeout", type=float, default=60.0)
    p.add_argument("--max-new-tokens", type=int, default=512)
    p.add_argument("--json", action="store_true", help="print the result with every item as JSON")
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    from pipeline.district import load_district
    from planner.incident.examples import evaluate_set, load_examples
    from planner.incident.policy import incident_policy
    examples = load_examples(args.set_file)
    district = load_district(args.district)
    policy = incident_policy(district, args.backend or "rules", args.model, args.server, args.timeout,
                             args.max_new_tokens, require_usable=False)   # a score, not a decision
    t0 = time.perf_counter()
    res = evaluate_set(policy, examples)
    res["seconds"] = round(time.perf_counter() - t0, 2)
    res["set"] = str(args.set_file)
    close = getattr(getattr(policy, "generator", None), "close", None)
    if close:
        close()
    if args.json:
        json.dump(res, sys.stdout, indent=2, default=str)
        print()
        return 0
    ident = res["policy"]
    print(f"{args.set_file.name}: {res['n']} incidents, policy {ident.get('model') or ident.get('policy')} "
          f"({ident.get('backend')}): EAA {res['eaa']:.1%}, {res['fallbacks']} unusable answers "
          f"(max-pressure chose), {res['seconds']:.1f} s")
    if "rule_agreement" in res:
        print(f"  the rule policy agrees on {res['rule_agreement']:.0%} of the incidents (EAA of the rules "
              f"alone {res['rule_eaa']:.1%})")
    for r in res["rows"]:
        mark = "ok " if r["correct"] else "-- "
        cat = f"[{r['category'] or 'no category'}]"
        print(f"  {mark}{r['id']:<8} {r['phase']}{'*' if r['fallback'] else ' '} "
              f"accepted {'/'.join(r['accepted']):<10} "
              f"{cat:<20} {r['text'][:70]}")
    return 0
