"""`signalplan serve`: keep the district's deployments running against a Prefect server.

Start the server first (`prefect server start --host 127.0.0.1 --port 4200 --analytics-off`);
then trigger runs from the UI or with `prefect deployment run 'nightly-plan/<district>'`.
"""

from __future__ import annotations

import argparse
import os

from flows.runtime import quiet_prefect
from pipeline.errors import UserError


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("serve", help="serve the nightly plan (on the district's schedule) and the incident flow",
                       description="Serve two Prefect deployments for a district: the nightly plan on the "
                                   "cron schedule and timezone of district.toml, and the incident flow for "
                                   "manual runs. Needs a running Prefect server (PREFECT_API_URL, default "
                                   "http://127.0.0.1:4200/api).")
    p.add_argument("--district", metavar="DIR", help="district folder (default: the bundled sample district)")
    p.add_argument("--out", metavar="DIR", default="runs", help="runs root (default: ./runs)")
    p.add_argument("--runner", choices=("threads", "processes", "dask"), default="processes",
                   help="task runner of the nightly runs (default: processes)")
    p.add_argument("--dask-address", metavar="ADDR", help="scheduler of a running Dask cluster")
    p.add_argument("--workers", type=int, metavar="N", help="pool size or local Dask workers")
    p.add_argument("--limit", type=int, metavar="N", help="flow runs this process runs at once (default: no limit)")
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    if args.dask_address and args.runner != "dask":
        raise UserError("--dask-address needs --runner dask")
    os.environ.setdefault("PREFECT_API_URL", "http://127.0.0.1:4200/api")
    quiet_prefect()
    from flows.serve import api_reachable, build_deployments, serve_deployments
    api = os.environ["PREFECT_API_URL"]
    if not api_reachable(api):
        raise UserError(f"no Prefect server answers at {api}; start one with "
                        "`prefect server start --host 127.0.0.1 --port 4200 --analytics-off` "
                        "or set PREFECT_API_URL")
    served = build_deployments(args.district, args.out, args.runner, args.workers, args.dask_address)
    print(f"serving {', '.join(served.names)} on {api}")
    print(f"nightly schedule: {served.district.schedule_cron} ({served.district.timezone})")
    if served.incident_missing:
        print(f"incident flow not served: {served.incident_missing}")
    print(f"trigger: prefect deployment run '{served.names[0]}'", flush=True)
    serve_deployments(served, limit=args.limit)
    return 0
