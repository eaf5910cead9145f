"""`signalplan approve RUN` and `signalplan reject RUN`: an engineer's decision on a run's plan.

Every refusal is checked first. If the nightly flow that made the run is paused waiting for this
decision on a reachable Prefect server, the decision resumes it and the flow records it; otherwise
(a standalone run) the command records it here. Prefect is imported only in the first case.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path
from typing import TYPE_CHECKING

from pipeline.errors import UserError

if TYPE_CHECKING:  # approval.gate reads networks (sumolib): loaded when a decision is made, not to parse
    from approval import gate


def register(subparsers: argparse._SubParsersAction) -> None:
    p = subparsers.add_parser("approve", help="approve a run's plan and publish it as the district's active plan",
                              description="Approve the plan of a run folder after reading its report.html. "
                                          "The decision is logged in <runs>/<district>/approvals.jsonl and the "
                                          "plan is exported to <runs>/<district>/active/.")
    p.add_argument("run", metavar="RUN", help="run folder: runs/<district>/<date>/<run-id>/")
    p.add_argument("--reviewer", help="your name: who takes responsibility for the decision")
    p.add_argument("--note", help="optional remark kept with the decision (required with --override)")
    p.add_argument("--override", action="store_true",
                   help="approve a plan that validation did not recommend; needs --note, logged as an override "
                        "(never overrides the conflict monitor or an incomplete run)")
    p.set_defaults(func=_approve)

    r = subparsers.add_parser("reject", help="reject a run's plan (the active plan stays as it is)",
                              description="Reject the plan of a run folder, with a reason. Optionally say what "
                                          "you would have done: --period and --intersection with --action PHASE "
                                          "or --split PHASE=SECONDS; it is kept as an expert sample.")
    r.add_argument("run", metavar="RUN", help="run folder: runs/<district>/<date>/<run-id>/")
    r.add_argument("--reviewer", help="your name: who takes responsibility for the decision")
    r.add_argument("--note", help="why the plan is rejected (required)")
    r.add_argument("--period", metavar="HH:MM-HH:MM", help="the period the correction is for")
    r.add_argument("--intersection", metavar="ID", help="the intersection the correction is for")
    r.add_argument("--action", metavar="PHASE", help="the phase you would have given (NTST, NLSL, ETWT, ELWL)")
    r.add_argument("--split", metavar="PHASE=SECONDS", nargs="+", default=[],
                   help="the green seconds you would have given each phase in that period")
    r.set_defaults(func=_reject)


def _expert(args: argparse.Namespace) -> gate.ExpertCorrection | None:
    from approval import gate
    given = [n for n in ("period", "intersection", "action") if getattr(args, n)] + (["split"] if args.split else [])
    if not given:
        return None
    if not args.period or not args.intersection or not (args.action or args.split):
        raise UserError("an expert correction needs --period HH:MM-HH:MM, --intersection ID and "
                        "--action PHASE or --split PHASE=SECONDS ...")
    return gate.ExpertCorrection(intersection_id=args.intersection, period=gate.parse_period(args.period),
                                     action=args.action, splits=gate.parse_splits(args.split))


def _decide(args: argparse.Namespace, decision: gate.Decision,
            expert: gate.ExpertCorrection | None) -> int:
    from approval import gate
    run = gate.load_run_for_review(Path(args.run))
    override = bool(getattr(args, "override", False))
    gate.check_decision(run, decision, args.reviewer, args.note, override=override)
    if override and run.verdict != "recommended":
        # The engineer may overrule validation; the log keeps the verdict and the override.
        print(f"warning: validation marked plan {run.plan.plan_id} {run.verdict!s}; approving it as an override",
              file=sys.stderr)
    if gate.flow_run_id(run.run_dir):
        from flows.pause_for_approval import resume_if_paused  # Prefect loads only for runs made by a flow run
        if resume_if_paused(run.run_dir, decision, args.reviewer.strip(), args.note, expert, override=override):
            print(f"{decision}: resumed flow run {gate.flow_run_id(run.run_dir)}, which records the decision "
                  f"for plan {run.plan.plan_id}")
            return 0
    rec = gate.decide(run.run_dir, decision, args.reviewer, args.note, expert=expert, override=override)
    where = run.district_dir
    print(f"{decision}: plan {rec['plan_id']} of run {rec['run_id']} by {rec['reviewer']} at {rec['time']} "
          f"(logged in {where / gate.APPROVALS})")
    if decision == "approved":
        print(f"active plan for district {run.district}: {where / gate.ACTIVE}")
    if rec["expert_sample"]:
        print(f"expert sample added to {where / gate.EXPERT_SAMPLES}")
    return 0


def _approve(args: argparse.Namespace) -> int:
    return _decide(args, "approved", None)


def _reject(args: argparse.Namespace) -> int:
    return _decide(args, "rejected", _expert(args))
