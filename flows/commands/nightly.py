"""`signalplan nightly`: plan tomorrow for a district, validate it in SUMO and write the report."""

from __future__ import annotations

import argparse
import json
import time

from flows.runtime import quiet_prefect


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("nightly", help="forecast tomorrow, plan, validate in SUMO, write the HTML report",
                       description="Run the nightly planning flow on one district: check the count "
                                   "history, forecast the next day, plan per time-of-day period, "
                                   "validate against the incumbent in SUMO, and write the report. "
                                   "Run again after a stop, it resumes: the stages and simulations "
                                   "that finished come from the task cache under --out.")
    p.add_argument("--district", metavar="DIR", help="district folder with district.toml "
                                                     "(default: the bundled sample district)")
    p.add_argument("--date", metavar="YYYY-MM-DD", help="day to plan (default: the day after the history)")
    p.add_argument("--out", metavar="DIR", default="runs", help="runs root (default: ./runs)")
    p.add_argument("--json", action="store_true", help="print a one-line JSON summary at the end")
    p.add_argument("--runner", choices=("threads", "processes", "dask"), default="processes",
                   help="where simulations run: a thread pool (they take turns: one libsumo per process), "
                        "a process pool (default), or a Dask cluster")
    p.add_argument("--dask-address", metavar="ADDR", help="scheduler of a running Dask cluster, e.g. "
                   "tcp://127.0.0.1:8786 (default with --runner dask: a local cluster)")
    p.add_argument("--workers", type=int, metavar="N", help="pool size or local Dask workers "
                   "(default: one per core, at most 8)")
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    if args.date:
        import datetime as dt

        from pipeline.errors import UserError
        try:
            dt.date.fromisoformat(args.date)
        except ValueError:
            raise UserError(f"--date {args.date!r}: expected YYYY-MM-DD") from None
    if args.dask_address and args.runner != "dask":
        from pipeline.errors import UserError
        raise UserError("--dask-address needs --runner dask")
    if args.workers is not None and args.workers < 1:
        from pipeline.errors import UserError
        raise UserError(f"--workers {args.workers}: expected at least 1")
    from pipeline.district import load_district
    load_district(args.district)   # a config mistake is one line in the first second, before Prefect loads
    if args.dask_address:
        from flows.runners import check_dask_address
        check_dask_address(args.dask_address)
    quiet_prefect()
    from flows.nightly import nightly, preflight
    from flows.runtime import one_line_user_errors
    one_line_user_errors(terminal=False)
    from flows.runners import configured
    t0 = time.perf_counter()
    target = preflight(args.district, args.date)
    flow = configured(nightly, args.out, args.runner, args.workers, args.dask_address)
    from flows.reaper import Guard
    from pipeline.errors import UserError
    guard = Guard()   # killed, this process takes its workers and Prefect servers with it
    try:
        summary = flow(district_dir=args.district, target_date=target.isoformat(), out=args.out,
                       echo=not args.json)
    except UserError:
        guard.done()
        raise
    guard.done()
    summary["wall_s"] = round(time.perf_counter() - t0, 1)
    if args.json:
        print(json.dumps({k: summary[k] for k in ("run_dir", "verdict", "stage_seconds", "wall_s",
                                                   "plan_id", "report")}))
    else:
        print(f"verdict: {summary['verdict']}")
        for r in summary.get("reasons", []):
            print(f"  - {r}")
        print(f"report: {summary.get('report')}")
    return 0
