"""`signalplan report RUN`: render a run folder's HTML report again (e.g. after a decision)."""

from __future__ import annotations

import argparse
from pathlib import Path

from pipeline.errors import UserError


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("report", help="render the HTML report of a run folder again",
                       description="Render report.html from the files of a run folder: verdict, plan, "
                                   "validation, forecast, data quality, policy reasoning, decisions so far.")
    p.add_argument("run", metavar="RUN", help="run folder: runs/<district>/<date>/<run-id>/")
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    from pipeline import runfolder as rf
    from reports.render import render_report
    folder = Path(args.run)
    if not (folder / rf.INPUTS).is_file():
        raise UserError(f"{folder}: not a run folder (no {rf.INPUTS}); expected runs/<district>/<date>/<run-id>/")
    print(render_report(folder))
    return 0
