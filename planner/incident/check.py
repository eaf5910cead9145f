"""The SUMO check of the action: two runs from one seed, holding the proposed phase or keeping the plan.

The signal is any the policy drives (`planner.control.phases`): a four-phase cross on the paper's phases, a
T-junction or a cluster on its own; queues and delay are measured per approach side of every signal."""

from __future__ import annotations

from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any

from pipeline.network import APPROACHES, PHASE_MOVEMENTS, Network
from pipeline.sumo.live import libsumo
from pipeline.sumo.simulation import Simulation
from planner.control.phases import PhaseList, phase_list, phase_lists
from planner.control.rollout import ALL_RED_S, YELLOW_S
from planner.incident.scenario import Scenario, ScenarioRun
from planner.incident.state import CHECK_S, WARMUP_S, current_phase
from planner.incident.text import hhmm

SAMPLE_S = 5                     # queue and delay sampling step of the check
PHASE_APPROACHES = {p: apps for p, (apps, _) in PHASE_MOVEMENTS.items()}
_NO_SCENARIO = Scenario()            # the default: the road as it is


class _Meter:
    """Queue (halted vehicles) and delay (vehicle-seconds below the speed limit) on groups of lanes."""

    def __init__(self, groups: dict[str, list[str]]):
        self.groups = groups
        self.max_speed = {ln: libsumo.lane.getMaxSpeed(ln) for lanes in groups.values() for ln in lanes}
        self.queue_sum = {g: 0.0 for g in groups}
        self.queue_max = {g: 0.0 for g in groups}
        self.delay = {g: 0.0 for g in groups}
        self.samples = 0

    def sample(self, dt_s: float) -> None:
        self.samples += 1
        for g, lanes in self.groups.items():
            q = d = 0.0
            for ln in lanes:
                n = libsumo.lane.getLastStepVehicleNumber(ln)
                if n:
                    q += libsumo.lane.getLastStepHaltingNumber(ln)
                    d += n * max(0.0, 1.0 - libsumo.lane.getLastStepMeanSpeed(ln) / self.max_speed[ln])
            self.queue_sum[g] += q
            self.queue_max[g] = max(self.queue_max[g], q)
            self.delay[g] += d * dt_s

    def rows(self) -> dict[str, dict]:
        n = max(self.samples, 1)
        return {g: {"queue_mean_veh": round(self.queue_sum[g] / n, 2), "queue_max_veh": self.queue_max[g],
                    "delay_veh_s": round(self.delay[g], 1)} for g in self.groups}


def _approach_lanes(lists: dict[str, PhaseList]) -> dict[tuple[str, str], list[str]]:
    """Every lane of each signal's approach chains, by (signal, side)."""
    out: dict[tuple[str, str], list[str]] = {}
    for sid, pl in lists.items():
        for side in pl.sides:
            for edge in pl.edges_of(side):
                out.setdefault((sid, side), []).extend(
                    f"{e}_{k}" for e in pl.chains.get(edge, [edge]) for k in range(libsumo.edge.getLaneNumber(e)))
    return out


def _branch(network: Network, routes: Path, plan_file: Path, at_s: int, seed: int, intersection_id: str,
            phase: str | None, hold_s: int, scenario: Scenario = _NO_SCENARIO) -> dict[str, dict]:
    """One check run: identical to the other up to `at_s` (same seed), then the incident and the action or the plan."""
    lists = phase_lists(network)
    pl = lists.get(intersection_id) or phase_list(network, intersection_id)
    tls = pl.tls_id
    end = at_s + CHECK_S
    with Simulation(network, routes, [plan_file], max(0, at_s - WARMUP_S), end + 1, seed) as sim:
        sim.step(at_s)
        incident = ScenarioRun(scenario, pl)
        incident.apply(sim.time_s)
        lanes = _approach_lanes(lists)
        groups = {f"{intersection_id}:{app}": lanes[(intersection_id, app)] for app in APPROACHES
                  if (intersection_id, app) in lanes}
        groups["intersection"] = [ln for g in list(groups.values()) for ln in g]
        groups["network"] = sorted({ln for ls in lanes.values() for ln in ls})
        meter = _Meter(groups)
        timeline: list[tuple[float, str | None]] = []
        program = libsumo.trafficlight.getProgram(tls)
        if phase is not None:
            now_state = libsumo.trafficlight.getRedYellowGreenState(tls)
            green = pl.phase(phase).green_state
            if current_phase(network, intersection_id, pl) == phase:
                green_from = at_s
            else:   # the change the controller makes: yellow on what is green, all-red, then the phase
                libsumo.trafficlight.setRedYellowGreenState(tls, "".join("y" if c in "Gg" else c for c in now_state))
                timeline += [(at_s + YELLOW_S, pl.red_state)]
                green_from = at_s + YELLOW_S + ALL_RED_S
            timeline += [(green_from, green), (green_from + hold_s, None)]
            if green_from == at_s:
                libsumo.trafficlight.setRedYellowGreenState(tls, green)
                timeline.pop(0)
        t = float(at_s)
        while t < end:
            while timeline and timeline[0][0] <= t:
                _, state = timeline.pop(0)
                if state is not None:
                    libsumo.trafficlight.setRedYellowGreenState(tls, state)
                else:   # hold over: back to the plan, at the yellow that ends the held phase
                    libsumo.trafficlight.setProgram(tls, program)
                    names = _phase_names(tls, program)
                    if f"{phase}:y" in names:
                        libsumo.trafficlight.setPhase(tls, names.index(f"{phase}:y"))
            sim.step(t + SAMPLE_S)
            t = sim.time_s
            meter.sample(SAMPLE_S)
            incident.sample(t, SAMPLE_S)
        return {**meter.rows(), "incident": incident.result()}


def _served_sides(network: Network, intersection_id: str, phase: str) -> tuple[str, ...]:
    """The approaches a phase gives green: the paper phase's two, or those a signal's own phase serves."""
    if phase in PHASE_APPROACHES and intersection_id in network.intersections:
        return PHASE_APPROACHES[phase]
    return phase_list(network, intersection_id).phase(phase).sides


def _phase_names(tls: str, program: str) -> list[str]:
    for logic in libsumo.trafficlight.getAllProgramLogics(tls):
        if logic.programID == program:
            return [p.name for p in logic.phases]
    return []


def check_action(network: Network, routes: Path, plan_file: Path, at_s: int, intersection_id: str, phase: str,
                 hold_s: int, affected: Sequence[str], seed: int = 1,
                 scenario: Scenario = _NO_SCENARIO, clock: Callable[[int], str] = hhmm) -> dict[str, Any]:
    """The proposed action held against keeping the active plan, both under the incident's scenario:
    queue and delay over CHECK_S side by side, and the emergency vehicle's travel and waiting time
    (`clock` names seconds after midnight as the day's local HH:MM)."""
    keep = _branch(network, routes, plan_file, at_s, seed, intersection_id, None, 0, scenario)
    act = _branch(network, routes, plan_file, at_s, seed, intersection_id, phase, hold_s, scenario)
    served = _served_sides(network, intersection_id, phase)
    inc_keep, inc_act = keep.pop("incident"), act.pop("incident")
    rows = []
    for group in keep:
        label = group.split(":")[1] + " approach" if ":" in group else group
        approach = group.split(":")[1] if ":" in group else None
        rows.append({"scope": group, "label": label,
                     "affected": approach in affected if approach else False,
                     "served_by_action": approach in served if approach else False,
                     "plan": keep[group], "action": act[group],
                     "delay_change_veh_s": round(act[group]["delay_veh_s"] - keep[group]["delay_veh_s"], 1)})
    net = next(r for r in rows if r["scope"] == "network")
    return {"horizon_s": CHECK_S, "seed": seed, "from": clock(at_s), "to": clock(at_s + CHECK_S),
            "rows": rows, "network_delay_change_veh_s": net["delay_change_veh_s"],
            "action_better_network": net["action"]["delay_veh_s"] <= net["plan"]["delay_veh_s"],
            "scenario": {**scenario.to_dict(), "closed_lanes": inc_keep["closed_lanes"]},
            "emergency_vehicle": {"plan": inc_keep, "action": inc_act} if scenario.emergency_from else None}
