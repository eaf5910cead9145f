"""`signalplan incident`: an immediate, SUMO-checked action for an incident at one intersection, for the operator.

The text is checked first (empty, over 2,000 characters, control characters, or instructions to the
model are refused); the answer is always one of the four phases. The record lands in
<runs>/<district>/incidents/<id>/ only when every step succeeded, and nothing is applied until
`signalplan confirm ID` (or `signalplan dismiss ID`).
"""

from __future__ import annotations

import argparse
import json
import sys


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("incident", help="decide and check an immediate action for an incident at one intersection",
                       description="Build the intersection's current observation (from --observation, or from a "
                                   "SUMO run of the district under its active plan up to --at), ask the policy for "
                                   "an action with the incident text, pass its message to the neighbours, check the "
                                   "action against keeping the plan in a 10-minute SUMO run, and write a decision "
                                   "record for the operator to confirm or dismiss.")
    p.add_argument("--intersection", required=True, metavar="ID", help="the signal where the incident is")
    p.add_argument("--text", required=True, help="what happened, in plain words (at most 2,000 characters)")
    p.add_argument("--district", metavar="DIR", help="district folder with district.toml (default: the bundled sample)")
    p.add_argument("--out", metavar="DIR", default="runs", help="runs root (default: ./runs)")
    p.add_argument("--at", metavar="HH:MM", help="local time of the incident (default: now in the district's zone)")
    p.add_argument("--observation", metavar="FILE",
                   help="observation snapshot JSON (per intersection, approach and movement: queued and three "
                        "segment counts; see planner/incident/snapshot.py); default: simulate the district")
    p.add_argument("--backend", help="rules, max-pressure, transformers, vllm or openai (default: the district's "
                                     "LLM, else rules: the incident's category from the text, with the observation)")
    p.add_argument("--model", help="local HF folder or .gguf file; for openai, the served model name")
    p.add_argument("--server", default="http://127.0.0.1:8000/v1", help="OpenAI-compatible server (openai backend)")
    p.add_argument("--timeout", type=float, default=60.0, help="seconds to wait for the LLM server (default 60)")
    p.add_argument("--max-new-tokens", type=int, default=512)
    p.add_argument("--json", action="store_true", help="print the decision record as JSON")
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    from planner.incident.text import clean_incident_text
    clean_incident_text(args.text)      # a bad text is refused before Prefect, SUMO or a model load
    from flows.incident import prepare, run_incident
    req = prepare(args.district, args.out, args.intersection, args.text, args.at, args.observation, args.backend,
                  args.model, args.server, args.timeout, args.max_new_tokens)
    folder, rec = run_incident(req)
    if args.json:
        json.dump({**rec, "record_dir": str(folder)}, sys.stdout, indent=2, default=str)
        print()
        return 0
    a, chk = rec["action"], rec["check"]
    pol = rec["policy"]
    who = pol.get("model") and f"{pol.get('backend')}, {pol.get('model')}" or pol.get("policy")
    print(f"incident {rec['incident_id']} at {rec['intersection_id']} {rec['at']}: {a['phase']} "
          f"({a['phase_label']}) for {a['hold_s']} s  "
          f"[{who}{', fallback: ' + a['fallback_reason'] if a['fallback'] else ''}]")
    if a["reasoning"]:
        print(f"  reasoning: {a['reasoning'][:300]}")
    rule = rec.get("rule") or {}
    if rule and not rule.get("decided_by_rules"):
        verdict = "agree" if rule["agrees"] else "DISAGREE: check before confirming"
        print(f"  rules: {rule['phase']} ({rule.get('category') or 'no incident category'}); model and rules {verdict}")
    for m in a["messages_out"]:
        print(f"  message to {m['to']}: {m['text'][:120]}")
    for n in rec["neighbours"]:
        print(f"  neighbour {n['intersection_id']} (next half-step): {n['phase']} for {n['hold_s']} s")
    print(f"  check {chk['from']}-{chk['to']} (action held vs plan), {chk['scenario']['label']}:")
    ev = chk.get("emergency_vehicle")
    if ev:
        print(f"    emergency vehicle travel {ev['plan']['emergency_travel_s']} -> "
              f"{ev['action']['emergency_travel_s']} s, "
              f"waiting {ev['plan']['emergency_waiting_s']} -> {ev['action']['emergency_waiting_s']} s")
    for row in chk["rows"]:
        if row["scope"] in ("intersection", "network") or row["affected"]:
            print(f"    {row['label']:<16} delay {row['plan']['delay_veh_s']:>9.0f} -> "
                  f"{row['action']['delay_veh_s']:>9.0f} "
                  f"veh*s   queue mean {row['plan']['queue_mean_veh']:>6.1f} -> {row['action']['queue_mean_veh']:>6.1f}"
                  f"   max {row['plan']['queue_max_veh']:>4.0f} -> {row['action']['queue_max_veh']:>4.0f}")
    print(f"  record: {folder}  (card: {folder / 'card.html'})")
    print(f"  nothing is applied until: signalplan confirm {rec['incident_id']} --operator NAME"
          f"   (or: signalplan dismiss {rec['incident_id']} --operator NAME --note TEXT)")
    return 0
