"""The intersection state at the incident time from SUMO: the active plan, the demand to simulate, the signals then."""

from __future__ import annotations

import datetime as dt
import hashlib
import json
from pathlib import Path

from pipeline import runfolder as rf
from pipeline.daytime import LocalDay
from pipeline.detectors import district_detectors
from pipeline.district import District
from pipeline.errors import UserError
from pipeline.history import partition_dates, read_counts
from pipeline.network import Network
from pipeline.sumo.demand import candidate_routes, routes_from_counts
from pipeline.sumo.live import libsumo
from pipeline.sumo.simulation import Simulation
from planner.control.observation import Observation, Observer
from planner.control.phases import PhaseList, phase_list, phase_lists
from planner.incident.decision import MAX_HOLD_S

# The simulated window around the incident: the state and the check both start WARMUP_S before it,
# and the demand must cover the check's horizon after it.
WARMUP_S = 900                   # simulated time before the incident: queues form, lights settle
CHECK_S = 600                    # horizon of the SUMO check of the action against the plan


def active_plan_file(runs_root: Path, district: District) -> tuple[Path, str]:
    """The programs on the street: the approved active plan if there is one, else the incumbent."""
    active = Path(runs_root) / district.name / "active" / rf.PLAN_SUMO
    if active.is_file():
        plan_id = ""
        meta = active.parent / "active.json"
        if meta.is_file():
            try:
                plan_id = str(rf.read_json(meta).get("plan_id", ""))
            except (OSError, json.JSONDecodeError, AttributeError):
                plan_id = ""
        return active.resolve(), f"active plan {plan_id}".strip()
    if not district.incumbent_file.is_file():
        raise UserError(f"{district.incumbent_file}: incumbent plan not found and no approved active plan")
    return district.incumbent_file.resolve(), "incumbent plan"


def latest_nightly_routes(runs_root: Path, district: District) -> Path | None:
    """Routes of the newest nightly run folder of the district (P50, first seed), if it has any."""
    root = Path(runs_root) / district.name
    if not root.is_dir():
        return None
    found = sorted(root.glob("*/*/demand/routes-p50-s*.rou.xml"),
                   key=lambda p: (p.parents[2].name, p.stat().st_mtime))
    return found[-1].resolve() if found else None


def incident_day(runs_root: Path, district: District) -> LocalDay:
    """The day the incident is simulated on: the newest nightly run's target day, else the last history day.
    An operator's HH:MM is a clock time on this day (seconds after its midnight differ on 23- and 25-hour days)."""
    nightly = latest_nightly_routes(runs_root, district)
    day = dt.date.fromisoformat(nightly.parents[2].name) if nightly is not None \
        else partition_dates(district.history_dir)[-1]
    return district.local_day(day)


def incident_demand(runs_root: Path, district: District, network: Network, at_s: int,
                    seed: int = 1) -> tuple[Path, str]:
    """Routes for the minutes around the incident (`at_s`: seconds after midnight of `incident_day`): the
    nightly forecast routes, else the last history day."""
    nightly = latest_nightly_routes(runs_root, district)
    if nightly is not None:
        return nightly, f"forecast routes of run {nightly.parents[1].name} ({nightly.parents[2].name})"
    local = incident_day(runs_root, district)
    day = local.date
    counting = district_detectors(district, network)
    counts = read_counts(district.history_dir, network, day, day,
                         detectors=set(counting[0].detectors) if counting is not None else None)
    begin = (counts["interval_start"] - local.midnight).dt.total_seconds()
    lo, hi = at_s - WARMUP_S, min(at_s + CHECK_S + MAX_HOLD_S, local.length_s)
    # whole 15-minute intervals overlapping the simulated window, so routeSampler sees full counts
    window = counts[(begin + counts["interval_s"] > lo) & (begin < hi)]
    key = hashlib.sha256(f"{rf.sha256_tree(district.history_dir)}|{day}|{lo}|{hi}|{seed}".encode()).hexdigest()[:12]
    cache = Path(runs_root) / ".cache"
    out = cache / "incident-demand" / f"routes-{day}-{key}.rou.xml"
    label = f"history of {day} (routeSampler, {local.clock(max(lo, 0))}-{local.clock(hi)})"
    if out.is_file():
        return out.resolve(), label
    out.parent.mkdir(parents=True, exist_ok=True)
    cands = candidate_routes(network, cache)
    tmp = out.with_name(f".{out.name}.tmp.xml")
    routes_from_counts(window, network, counting, day, district.timezone, cands, tmp, seed)
    tmp.replace(out)
    return out.resolve(), label


def current_phase(network: Network, intersection_id: str, phases: PhaseList | None = None) -> str | None:
    """The phase whose protected movements are green now, read from the running signal (None in a change):
    one of the paper's four on a four-phase cross, one of the signal's own elsewhere."""
    pl = phases or phase_list(network, intersection_id)
    return pl.current(libsumo.trafficlight.getRedYellowGreenState(pl.tls_id))


def simulated_state(network: Network, routes: Path, plan_file: Path, at_s: int,
                    seed: int = 1) -> dict[str, Observation]:
    """Every signal's observation at the incident time, from SUMO under the active plan."""
    begin = max(0, at_s - WARMUP_S)
    lists = phase_lists(network)
    with Simulation(network, routes, [plan_file], begin, at_s + 1, seed) as sim:
        sim.step(at_s)
        out = {}
        for iid in sorted(lists):
            out[iid] = Observer(lists[iid]).observe(sim.time_s, current_phase(network, iid, lists[iid]))
    return out
