"""The district's deployments on a Prefect server: the nightly plan on its cron, the incident flow on demand.

One long-running process serves both (Prefect's `serve`): it polls the server, starts each flow
run in a subprocess with the flow object configured here (task runner, result storage), and
pauses the deployments when it is stopped, so a restart picks the schedule up again.
"""

from __future__ import annotations

import inspect
import logging
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from flows.runners import RunnerKind, configured
from pipeline.district import District, load_district
from pipeline.errors import UserError

log = logging.getLogger(__name__)

DEFAULT_API_URL = "http://127.0.0.1:4200/api"
NIGHTLY_FLOW = "nightly-plan"


@dataclass(frozen=True)
class ServedDeployments:
    """What `serve` will run, with the names an operator triggers them by."""

    deployments: list[Any]
    names: list[str]                  # "flow/deployment", as `prefect deployment run` takes them
    district: District
    incident_missing: str | None      # why the incident flow is not served, when it is not


def incident_flow() -> tuple[Any | None, str | None]:
    """The incident flow when its module is importable, else None and the reason."""
    try:
        from flows.incident import incident
    except ImportError as exc:
        return None, f"flows.incident is not importable ({exc})"
    return incident, None


def build_deployments(district_dir: str | None, out: str | Path = "runs", runner: RunnerKind = "processes",
                      workers: int | None = None, dask_address: str | None = None) -> ServedDeployments:
    """The nightly deployment (cron and timezone from district.toml) and, when available, the incident one."""
    from prefect.schedules import Cron

    from flows.nightly import nightly

    district = load_district(district_dir)
    root = str(district.root.resolve())
    out_dir = str(Path(out).resolve())
    try:
        schedule = Cron(district.schedule_cron, timezone=district.timezone)
    except ValueError as exc:
        raise UserError(f"{district.root / 'district.toml'}: [schedule] cron "
                        f"{district.schedule_cron!r}: {exc}") from None
    nightly_flow = configured(nightly, out_dir, runner, workers, dask_address)
    deployments = [nightly_flow.to_deployment(
        name=district.name, schedule=schedule,
        parameters={"district_dir": root, "out": out_dir, "echo": False},
        # one nightly run at a time per district: a late run must not race the next one
        concurrency_limit=1, tags=["signalplan", "nightly", district.name],
        description=f"Tomorrow's signal plan for {district.name}: forecast, plan, validate, report "
                    f"({district.schedule_cron}, {district.timezone})")]
    names = [f"{NIGHTLY_FLOW}/{district.name}"]
    incident, missing = incident_flow()
    if incident is not None:
        accepted = inspect.signature(incident.fn).parameters
        defaults = {k: v for k, v in {"district_dir": root, "out": out_dir}.items() if k in accepted}
        deployments.append(incident.to_deployment(
            name=district.name, parameters=defaults, tags=["signalplan", "incident", district.name],
            description=f"Operator-triggered incident decision for {district.name}"))
        names.append(f"{incident.name}/{district.name}")
    return ServedDeployments(deployments, names, district, missing)


def api_reachable(api_url: str, timeout_s: float = 5.0) -> bool:
    """True when a Prefect server answers its health check at api_url."""
    import urllib.request
    try:
        with urllib.request.urlopen(api_url.rstrip("/") + "/health", timeout=timeout_s) as resp:
            return resp.status == 200
    except OSError:
        return False


def serve_deployments(served: ServedDeployments, limit: int | None = None) -> None:
    """Block, serving the deployments until interrupted (SIGTERM pauses them on the server)."""
    from prefect import serve
    serve(*served.deployments, limit=limit, print_starting_message=False)
