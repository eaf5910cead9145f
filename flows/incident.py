"""The incident flow: an operator's report at one intersection -> state -> decision -> SUMO check -> record.

Thin: every task calls a plain function of `planner.incident` or `reports.incident_card`. The
command line (`signalplan incident`) runs the same steps without Prefect, since an operator waits
on it; `signalplan serve` serves this flow as a deployment triggered by hand:

    prefect deployment run 'incident/sample' -p intersection=B0 -p text='"crash in the eastbound lane"'

Nothing is applied: the record waits for `signalplan confirm` or `signalplan dismiss`.
"""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Any

from prefect import flow, task

from approval.gate import utc_now
from pipeline.district import District, load_district
from pipeline.errors import UserError
from pipeline.network import Network, load_network
from planner.control.phases import phase_list
from planner.incident.check import check_action
from planner.incident.decision import IncidentDecision, decide_incident
from planner.incident.policy import INCIDENT_BACKENDS, incident_policy
from planner.incident.record import decision_record
from planner.incident.rules import read_incident
from planner.incident.scenario import scenario_for
from planner.incident.snapshot import load_snapshot
from planner.incident.state import WARMUP_S, active_plan_file, incident_day, incident_demand, simulated_state
from planner.incident.text import affected_approaches, check_intersection, clean_incident_text, hhmm, parse_at
from reports import incident_card


@dataclass(frozen=True)
class IncidentRequest:
    """A checked request: every user mistake is found here, before SUMO or a model starts."""

    district_dir: str | None
    out: str
    intersection_id: str
    text: str
    at_s: int
    observation: str | None
    backend: str | None
    model: str | None
    server: str
    timeout_s: float
    max_new_tokens: int
    seed: int = 1


def prepare(district_dir: str | None, out: str, intersection: str, text: str | None, at: str | None,
            observation: str | None, backend: str | None, model: str | None,
            server: str = "http://127.0.0.1:8000/v1", timeout_s: float = 60.0,
            max_new_tokens: int = 512) -> IncidentRequest:
    """Validate the operator's input: text, district, intersection, time, snapshot file, backend name."""
    clean = clean_incident_text(text)        # first: it needs neither the network nor SUMO
    district = load_district(district_dir)
    network = load_network(district.network_file)
    check_intersection(network, intersection)
    at_s = parse_at(at, district.timezone)
    if observation is not None and not Path(observation).is_file():
        raise UserError(f"{observation}: observation file not found")
    if backend is not None and backend not in INCIDENT_BACKENDS:
        raise UserError(f"--backend {backend!r}; expected one of {', '.join(INCIDENT_BACKENDS)}")
    return IncidentRequest(district_dir, out, intersection, clean, at_s, observation, backend, model, server,
                           timeout_s, max_new_tokens)


def _context(req: IncidentRequest) -> tuple[District, Network]:
    district = load_district(req.district_dir)
    return district, load_network(district.network_file)


def _clock(req: IncidentRequest) -> Callable[[int], str]:
    """HH:MM on the local clock of the simulated day for seconds after its midnight (past its end: the next day's)."""
    district = load_district(req.district_dir)     # the network is not needed for a clock
    day = incident_day(Path(req.out), district)
    return lambda s: day.clock(int(s)) if s < day.length_s else hhmm(int(s) - day.length_s)


def current_state(req: IncidentRequest) -> tuple[dict[str, Any], dict[str, str], int, str, str]:
    """Observations at the incident time, their source, the time (seconds after the simulated day's local
    midnight), and the routes and programs for the check."""
    district, network = _context(req)
    plan_file, plan_label = active_plan_file(Path(req.out), district)
    day = incident_day(Path(req.out), district)
    snapshot = None
    wall_s = req.at_s                # a snapshot's own "time" wins over --at
    if req.observation:
        snapshot, wall_s = load_snapshot(Path(req.observation), network, req.intersection_id, req.at_s)
        source = f"observation file {Path(req.observation).name}"
    at_s = day.wall_to_elapsed(wall_s)
    routes, demand_label = incident_demand(Path(req.out), district, network, at_s, req.seed)
    if snapshot is not None:   # a snapshot is read at its wall-clock time; the simulated day runs in elapsed time
        obs = {i: replace(o, time_s=float(at_s)) for i, o in snapshot.items()}
    else:
        obs = simulated_state(network, routes, plan_file, at_s, req.seed)
        source = f"SUMO under the {plan_label}, {WARMUP_S // 60} min on {demand_label}"
    state = {"source": source, "plan": plan_label, "plan_file": str(plan_file), "demand": demand_label,
             "routes": str(routes), "day": day.date.isoformat()}
    return obs, state, at_s, str(routes), str(plan_file)


def policy_for(req: IncidentRequest) -> Any:
    """The deciding policy; a backend that is down fails here, before any simulation or record."""
    district, _ = _context(req)
    return incident_policy(district, req.backend, req.model, req.server, req.timeout_s, req.max_new_tokens)


def decide(req: IncidentRequest, observations: dict[str, Any], policy: Any = None) -> IncidentDecision:
    """The policy's decision for the reported intersection, then its neighbours'."""
    _, network = _context(req)
    policy = policy if policy is not None else policy_for(req)
    try:
        return decide_incident(policy, network, observations, req.intersection_id, req.text, _clock(req))
    finally:
        close = getattr(getattr(policy, "generator", None), "close", None)
        if close:
            close()


def check(req: IncidentRequest, routes: str, plan_file: str, at_s: int, decision: IncidentDecision) -> dict:
    """The SUMO check of the action against keeping the plan."""
    _, network = _context(req)
    reading = read_incident(req.text)
    scenario = scenario_for(phase_list(network, req.intersection_id), reading)
    result = check_action(network, Path(routes), Path(plan_file), at_s, req.intersection_id,
                          decision.action.phase, decision.action.hold_s, affected_approaches(req.text), req.seed,
                          scenario, clock=_clock(req))
    if req.observation:
        result["note"] = ("The decision used the observation file; the check starts from the simulated state "
                          "at the same time.")
    else:
        result["note"] = ""
    return result


def record(req: IncidentRequest, at_s: int, state: dict, decision: IncidentDecision, result: dict,
           created_utc: str, seconds: dict[str, float]) -> tuple[Path, dict]:
    """Write the decision record and its card atomically; return the folder and the record."""
    district, _ = _context(req)
    rec = decision_record(district=district.name, intersection_id=req.intersection_id, text=req.text,
                          at_s=at_s, at=_clock(req)(at_s), state=state, decision=decision, check=result,
                          created_utc=created_utc, seconds=seconds)
    rec.update(incident_card.confirm_window(utc_now(), district.planning.incident_confirm_within_min))
    return incident_card.write_record(Path(req.out), district.name, rec), rec


def run_incident(req: IncidentRequest) -> tuple[Path, dict]:
    """All steps in this process, timed: what `signalplan incident` runs."""
    created, t0, seconds = utc_now(), time.perf_counter(), {}
    policy = policy_for(req)
    seconds["policy_load"] = round(time.perf_counter() - t0, 2)
    t = time.perf_counter()
    obs, state, at_s, routes, plan_file = current_state(req)
    seconds["state"] = round(time.perf_counter() - t, 2)
    t = time.perf_counter()
    decision = decide(req, obs, policy)
    seconds["decision"] = round(time.perf_counter() - t, 2)
    t = time.perf_counter()
    result = check(req, routes, plan_file, at_s, decision)
    seconds["check"] = round(time.perf_counter() - t, 2)
    seconds["total_before_record"] = round(time.perf_counter() - t0, 2)
    return record(req, at_s, state, decision, result, created, seconds)


# -- the Prefect flow: the same steps as tasks -----------------------------------------------
state_task = task(name="incident-state")(current_state)
decide_task = task(name="incident-decision")(decide)
check_task = task(name="incident-check")(check)
record_task = task(name="incident-record")(record)


@flow(name="incident", log_prints=False)
def incident(intersection: str, text: str, district_dir: str | None = None, out: str = "runs",
             at: str | None = None, observation: str | None = None, backend: str | None = None,
             model: str | None = None, server: str = "http://127.0.0.1:8000/v1",
             timeout_s: float = 60.0) -> dict:
    """Decide, check and record an immediate action for an incident at one intersection (for operator review)."""
    req = prepare(district_dir, out, intersection, text, at, observation, backend, model, server, timeout_s)
    created, t0 = utc_now(), time.perf_counter()
    obs, state, at_s, routes, plan_file = state_task(req)
    decision = decide_task(req, obs)
    result = check_task(req, routes, plan_file, at_s, decision)
    folder, rec = record_task(req, at_s, state, decision, result, created,
                              {"total_before_record": round(time.perf_counter() - t0, 2)})
    return {"incident_id": rec["incident_id"], "record": str(folder / incident_card.RECORD),
            "phase": rec["action"]["phase"], "hold_s": rec["action"]["hold_s"], "status": rec["status"]}
