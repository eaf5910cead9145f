"""The engineer's decision as a pause in the nightly flow.

Run as a Prefect deployment, the nightly flow calls `wait_and_record(run_dir)` after the report:
the flow run pauses until `signalplan approve|reject` resumes it with an `ApprovalInput`, then
records the decision through approval.gate (the same checks and log as the command line).
Run standalone (no deployment), nothing pauses: the command line records the decision itself.
"""

from __future__ import annotations

import asyncio
import logging
from pathlib import Path
from typing import Any, Literal
from uuid import UUID

from prefect.input import RunInput

from approval import gate
from pipeline import runfolder as rf

log = logging.getLogger(__name__)

APPROVAL_TIMEOUT_S = 20 * 3600     # the plan is for tomorrow: after that a decision is moot
HEALTHCHECK_TIMEOUT_S = 5.0


class ApprovalInput(RunInput):
    """What the reviewer decided, handed to the paused flow run."""

    decision: Literal["approved", "rejected"]
    reviewer: str
    note: str | None = None
    period: str | None = None           # expert correction on a rejection (optional)
    intersection: str | None = None
    action: str | None = None
    splits: dict[str, int] | None = None
    override: bool = False              # approve against a "not recommended" verdict (with a note)

    def expert(self) -> gate.ExpertCorrection | None:
        if not (self.period and self.intersection and (self.action or self.splits)):
            return None
        return gate.ExpertCorrection(intersection_id=self.intersection, period=self.period,
                                         action=self.action, splits=dict(self.splits or {}))


def _deployment_flow_run_id() -> str | None:
    """This flow run's id when it runs from a deployment (only then can someone resume it)."""
    from prefect.context import FlowRunContext
    from prefect.runtime import deployment

    ctx = FlowRunContext.get()
    if ctx is None or ctx.flow_run is None or not deployment.id:
        return None
    return str(ctx.flow_run.id)


def wait_for_approval(run_dir: Path, timeout_s: int = APPROVAL_TIMEOUT_S) -> ApprovalInput | None:
    """Pause the deployment's flow run until a reviewer decides; None when standalone or timed out."""
    from prefect.exceptions import FlowPauseTimeout
    from prefect.flow_runs import pause_flow_run

    flow_run_id = _deployment_flow_run_id()
    if flow_run_id is None:
        return None
    inputs_path = Path(run_dir) / rf.INPUTS
    inputs = rf.read_json(inputs_path)
    if inputs.get("flow_run_id") != flow_run_id:
        # The command line finds the paused run through inputs.json.
        inputs["flow_run_id"] = flow_run_id
        rf.write_json(inputs_path, inputs)
    try:
        return pause_flow_run(wait_for_input=ApprovalInput, timeout=timeout_s,
                              key=f"approval-{inputs.get('run_id', Path(run_dir).name)}")
    except FlowPauseTimeout:
        log.warning("no decision on %s within %d s; the active plan stays as it is", run_dir, timeout_s)
        return None


def wait_and_record(run_dir: Path, timeout_s: int = APPROVAL_TIMEOUT_S) -> dict | None:
    """Pause for the decision and record it (approvals log, active plan); None when nothing came."""
    answer = wait_for_approval(run_dir, timeout_s)
    if answer is None:
        return None
    return gate.decide(run_dir, answer.decision, answer.reviewer, answer.note, expert=answer.expert(),
                           via="prefect", override=answer.override)


async def _resume(flow_run_id: str, run_input: dict) -> bool:
    from prefect.client.orchestration import get_client
    from prefect.flow_runs import aresume_flow_run

    async with get_client() as client:
        try:
            healthy = await asyncio.wait_for(client.api_healthcheck(), HEALTHCHECK_TIMEOUT_S)
        except (TimeoutError, OSError):
            return False
        if healthy is not None:      # api_healthcheck returns the exception when unreachable
            return False
        run = await client.read_flow_run(UUID(flow_run_id))
        if run.state is None or not run.state.is_paused():
            return False
    await aresume_flow_run(UUID(flow_run_id), run_input=run_input)
    return True


def resume_if_paused(run_dir: Path, decision: str, reviewer: str, note: str | None,
                     expert: gate.ExpertCorrection | None = None, override: bool = False) -> bool:
    """Resume the run's paused flow run with the decision; False when there is none to resume."""
    from prefect.settings import PREFECT_API_URL

    flow_run_id = gate.flow_run_id(run_dir)
    # Without a configured API URL Prefect would start a throwaway local API that knows no runs.
    if not flow_run_id or not PREFECT_API_URL.value():
        return False
    run_input: dict[str, Any] = {"decision": decision, "reviewer": reviewer, "note": note, "override": override}
    if expert is not None:
        run_input.update(period=expert.period, intersection=expert.intersection_id, action=expert.action,
                         splits=dict(expert.splits) or None)
    try:
        return asyncio.run(_resume(flow_run_id, run_input))
    except Exception as exc:  # noqa: BLE001 - any failure to resume falls back to recording here
        log.warning("could not resume flow run %s (%s); recording the decision directly", flow_run_id, exc)
        return False
