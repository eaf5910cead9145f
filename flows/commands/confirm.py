"""`signalplan confirm ID` and `signalplan dismiss ID`: the operator's decision on an incident record.

Both append a record of kind "incident" to <runs>/<district>/approvals.jsonl, the audit trail plan
approvals use; a confirmation then writes the record's override.json for the controller. A decision
on an incident is final.
"""

from __future__ import annotations

import argparse


def register(sub: argparse._SubParsersAction) -> None:
    for name, verb in (("confirm", "confirmed"), ("dismiss", "dismissed")):
        p = sub.add_parser(name, help=f"{name} an incident decision (signalplan incident printed its ID)",
                           description=f"{name.capitalize()} the proposed action of an incident record; the "
                                       "decision is logged in <runs>/<district>/approvals.jsonl.")
        p.add_argument("incident_id", metavar="ID", help="the incident id")
        p.add_argument("--operator", help="your name: who takes responsibility for the decision")
        p.add_argument("--note", help="why (required to dismiss)" if name == "dismiss" else "optional remark")
        p.add_argument("--out", metavar="DIR", default="runs", help="runs root (default: ./runs)")
        p.set_defaults(func=_decide, decision=verb)


def _decide(args: argparse.Namespace) -> int:
    from reports import incident_card  # here, not at import: building the parser stays fast
    rec = incident_card.decide_incident_record(args.out, args.incident_id, args.decision, args.operator, args.note)
    print(f"{rec['decision']}: incident {rec['incident_id']} ({rec['phase']} for {rec['hold_s']} s at "
          f"{rec['intersection_id']}) by {rec['operator']} at {rec['time']}")
    if rec["decision"] == "confirmed":
        print(f"override for the controller: {rec['record'].rsplit('/', 1)[0]}/{incident_card.OVERRIDE}")
    return 0
