"""Candidate plans for a day: Webster, Webster with green-wave offsets, Webster on a progression
cycle, Webster with actuated greens, and the policy-distilled plan.

Webster is SUMO's `tlsCycleAdaptation.py` run on the P50 routes of each period's design hour. Its
output follows the network's own program (unnamed phases, permissive lefts, its own yellows),
so each of its greens is matched to the product's phase whose protected links it serves, and the
result is rebuilt within the district's constraints (minimum and pedestrian greens, yellow,
all-red, the mandatory pedestrian phase, the maximum cycle).
"""

from __future__ import annotations

import datetime as dt
import tempfile
import xml.etree.ElementTree as ET
from collections.abc import Set as AbstractSet
from dataclasses import replace
from pathlib import Path
from typing import cast

import pandas as pd

from pipeline.detectors import read_detectors
from pipeline.district import District
from pipeline.network import PHASES, Intersection, Network
from pipeline.plan import IntersectionPlan, PeriodProgram, Plan
from pipeline.sumo import run_tool
from planner.design.actuation import with_ranges
from planner.design.distill import design_hour, distill_plan
from planner.design.offsets import coordinate_period
from planner.design.progression import progress_period, through_flows
from planner.design.synthesis import design_flows, program_from_greens
from planner.judge.constraints import plan_violations, program_minimum_greens

WEBSTER = "webster"
WEBSTER_OFFSETS = "webster+offsets"
DISTILLED = "policy-distilled"
DISTILLED_OFFSETS = "policy-distilled+offsets"
FLOW_RATIO = "flow-ratio"
WEBSTER_PROGRESSION = "webster+progression"
WEBSTER_ACTUATED = "webster+actuated"
ACTUATED_FACTOR = 2.0       # each green up to twice its Webster length (planner/design/actuation.py)


def design_vehicles(routes: Path, begin_s: int, end_s: int, out: Path) -> Path:
    """The vehicles departing in [begin, end) with embedded routes: what tlsCycleAdaptation reads.

    routeSampler writes `flow`s with a `number`; SUMO spaces their departures evenly, and so
    does this expansion.
    """
    from pipeline.sumo.user_demand import departures as departures_of
    departures: list[tuple[float, str]] = []
    named: dict[str, str] = {}
    for _, el in ET.iterparse(routes):
        if el.tag == "route" and el.get("id") and el.get("edges"):
            named[cast(str, el.get("id"))] = cast(str, el.get("edges"))   # a route defined once, named by its vehicles
        if el.tag not in ("vehicle", "flow"):
            continue
        route = el.find("route")
        edges = route.get("edges") if route is not None else named.get(el.get("route", ""))
        if not edges:
            el.clear()
            continue
        departures += [(t, edges) for t in departures_of(el) if begin_s <= t < end_s]
        el.clear()
    departures.sort()
    root = ET.Element("routes")
    for k, (t, edges) in enumerate(departures):
        veh = ET.SubElement(root, "vehicle", id=f"v{k}", depart=f"{t:.2f}")
        ET.SubElement(veh, "route", edges=edges)
    out.write_text(ET.tostring(root, encoding="unicode") + "\n")
    return out


def run_cycle_adaptation(network: Network, district: District, vehicles: Path, begin_s: int,
                         out: Path) -> dict[str, list[tuple[str, int]]]:
    """tlsCycleAdaptation.py for one design hour: per signal its (state, duration) phases."""
    sig = district.signal
    run_tool("tlsCycleAdaptation.py", [
        "-n", str(network.path), "-r", str(vehicles), "-o", str(out), "-b", str(begin_s),
        "-y", str(sig.yellow_s), "-a", str(len(PHASES) * sig.all_red_s),
        "-l", str(sig.yellow_s + sig.all_red_s), "-g", str(sig.min_green_s),
        "--min-cycle", str(sig.min_cycle_s), "--max-cycle", str(sig.max_cycle_s), "-R",
        "-H", f"{3600 / sig.saturation_flow_vphpl:.3f}", "-p", WEBSTER,
        # junctions the planner cannot handle keep their programs; the tool may even fail on them
        "--skip", ",".join(sorted(network.skipped)) or "none"])
    phases: dict[str, list[tuple[str, int]]] = {}
    for tl in ET.parse(out).getroot().iter("tlLogic"):
        phases[cast(str, tl.get("id"))] = [(cast(str, ph.get("state")), int(float(cast(str, ph.get("duration")))))
                                for ph in tl.iter("phase")]
    return phases


def name_greens(inter: Intersection, phases: list[tuple[str, int]]) -> dict[str, int]:
    """Green seconds per product phase from a foreign program's (state, duration) phases.

    A foreign green phase counts for the product phase whose protected (non-right) links best
    match its major-green links; yellow and all-red phases carry no green.
    """
    protected = {p: {k for k, c in enumerate(inter.green_state(p)) if c == "G"} for p in PHASES}
    greens = {p: 0 for p in PHASES}
    for state, dur in phases:
        if "y" in state.lower() or "G" not in state:
            continue
        major = {k for k, c in enumerate(state) if c == "G" and inter.links[k].movement != "R"}
        if not major:
            continue
        best = max(PHASES, key=lambda p: len(major & protected[p]) / len(major | protected[p]))
        if major & protected[best]:
            greens[best] += dur
    return greens


def webster_plan(network: Network, district: District, forecast: pd.DataFrame, target_date: dt.date,
                 periods: list[tuple[str, str]], routes_p50: Path, *, inputs: dict[str, str],
                 policy: dict[str, str], work_dir: Path | None = None) -> Plan:
    """The Webster baseline: tlsCycleAdaptation on each period's design hour, made constraint-safe."""
    day = district.local_day(target_date)
    programs: dict[str, list[PeriodProgram]] = {i: [] for i in network.intersections}
    if work_dir is not None:   # the nightly asks for the four-phase starts before it writes any candidate
        work_dir.mkdir(parents=True, exist_ok=True)
    with tempfile.TemporaryDirectory(prefix="signalplan-webster-", dir=work_dir) as tmp:
        for start, end in periods:
            begin, finish = design_hour(forecast, start, end, day)
            veh = design_vehicles(routes_p50, begin, finish, Path(tmp) / f"veh-{begin}.rou.xml")
            tool = run_cycle_adaptation(network, district, veh, begin, Path(tmp) / f"webster-{begin}.add.xml")
            for iid, inter in network.intersections.items():
                greens = name_greens(inter, tool.get(inter.tls_id, []))
                if not any(greens.values()):  # no traffic in the hour: the tool writes no program
                    greens = {p: district.signal.min_green_s for p in PHASES}
                programs[iid].append(program_from_greens(inter, start, end, greens, district.signal))
    return _plan(district, target_date, WEBSTER, programs, inputs, policy,
                 notes=("greens from SUMO tlsCycleAdaptation.py on each period's P50 design hour",))


def _per_period(plan: Plan, district: District, forecast: pd.DataFrame, target_date: dt.date,
                coordinate) -> dict[str, list[PeriodProgram]]:
    """Every period's programs passed through `coordinate(programs, design flows per intersection)`."""
    day = district.local_day(target_date)
    by_iid = {ip.intersection_id: list(ip.periods) for ip in plan.intersections}
    for k in range(len(next(iter(by_iid.values())))):
        period = {i: ps[k] for i, ps in by_iid.items()}
        start, end = next(iter(period.values())).start, next(iter(period.values())).end
        design = {i: design_flows(forecast, i, *day.span_s(start, end), day.midnight) for i in period}
        for iid, prog in coordinate(period, design).items():
            by_iid[iid][k] = prog
    return by_iid


def with_offsets(plan: Plan, network: Network, district: District, forecast: pd.DataFrame,
                 target_date: dt.date, name: str) -> Plan:
    """The same plan with a common cycle per arterial and green-wave offsets in every period."""
    by_iid = _per_period(plan, district, forecast, target_date, lambda period, design: coordinate_period(
        network, period, district.signal, through_flows(design)))
    return _plan(district, target_date, name, by_iid, plan.inputs, plan.policy,
                 notes=(*plan.notes, "common cycle per arterial, two-way green-wave offsets on ETWT"))


def with_progression(plan: Plan, network: Network, district: District, forecast: pd.DataFrame,
                     target_date: dt.date, name: str) -> Plan:
    """The same splits on the arterials' least-delay common cycle (slack to the arterial), with offsets."""
    by_iid = _per_period(plan, district, forecast, target_date, lambda period, design: progress_period(
        network, period, district.signal, design))
    return _plan(district, target_date, name, by_iid, plan.inputs, plan.policy,
                 notes=(*plan.notes, "one common cycle for the arterials chosen by HCM delay with their green "
                                     "waves (slack to the arterial), two-way green-wave offsets on ETWT, "
                                     "arterials aligned along their cross streets"))


def with_actuation(plan: Plan, network: Network, district: District, name: str,
                   factor: float = ACTUATED_FACTOR, detected: AbstractSet[str] | None = None) -> Plan:
    """The same greens actuated: each from its minimum to `factor` times its length, ended by a
    detector gap; every signal runs free (its offsets mean nothing to a green that gaps out).
    Given the lanes the district's detectors count (`detected`), a junction with an incoming lane
    none counts keeps its fixed greens: a green with no detector to end it would always run to
    its maximum."""
    by_iid: dict[str, list[PeriodProgram]] = {}
    blind: list[str] = []
    for ip in plan.intersections:
        inter = network.intersections[ip.intersection_id]
        missing = sorted({lk.from_lane for lk in inter.links} - detected) if detected is not None else []
        if missing:
            blind.append(f"{ip.intersection_id} (no detector on {', '.join(missing[:3])}"
                         f"{f' and {len(missing) - 3} more' if len(missing) > 3 else ''})")
            by_iid[ip.intersection_id] = list(ip.periods)
            continue
        by_iid[ip.intersection_id] = [
            with_ranges(replace(p, offset_s=0), program_minimum_greens(p, inter, district.signal),
                        district.signal.max_cycle_s, factor) for p in ip.periods]
    notes = [f"greens actuated up to {factor:g}x, each actuated signal running free: it needs stop-line "
             "detectors on every approach lane"]
    if blind:
        notes.append(f"kept fixed-time, for want of detectors in {Path(str(district.detectors_file)).name}: "
                     + "; ".join(blind))
    return _plan(district, dt.date.fromisoformat(plan.target_date), name, by_iid,
                 plan.inputs, plan.policy, notes=(*plan.notes, *notes))


def detected_lanes(network: Network, district: District) -> frozenset[str] | None:
    """The lanes the district's detectors count (`detectors.csv`); None where it counts movements."""
    if district.detectors_file is None:
        return None
    return frozenset(ln for d in read_detectors(district.detectors_file, network).detectors.values()
                     for ln in d.lanes)


def build_candidates(network: Network, district: District, forecast: pd.DataFrame, target_date: dt.date,
                     periods: list[tuple[str, str]], routes_p50: Path,
                     green_by_period: dict[str, dict[str, dict[str, float]]], inputs: dict[str, str],
                     policy: dict[str, str], work_dir: Path | None = None) -> dict[str, Plan]:
    """Every candidate plan of the day, each checked against every constraint."""
    web = webster_plan(network, district, forecast, target_date, periods, routes_p50,
                       inputs=inputs, policy=policy, work_dir=work_dir)
    out = {WEBSTER: web, WEBSTER_OFFSETS: with_offsets(web, network, district, forecast, target_date,
                                                       WEBSTER_OFFSETS),
           WEBSTER_PROGRESSION: with_progression(web, network, district, forecast, target_date,
                                                 WEBSTER_PROGRESSION),
           WEBSTER_ACTUATED: with_actuation(web, network, district, WEBSTER_ACTUATED,
                                            detected=detected_lanes(network, district))}
    # without policy greens the synthesis splits by critical flow ratios alone: say so in the name
    name = DISTILLED if green_by_period else FLOW_RATIO
    distilled = distill_plan(network, district, forecast, target_date, periods, green_by_period,
                             inputs=inputs, policy=policy, name=name)
    out[name] = distilled
    out[f"{name}+offsets"] = with_offsets(distilled, network, district, forecast, target_date,
                                          f"{name}+offsets")
    for plan in out.values():
        assert_safe(plan, network, district)
    return out


def four_phase_starts(network: Network, district: District, forecast: pd.DataFrame, target_date: dt.date,
                      periods: list[tuple[str, str]], routes_p50: Path, work_dir: Path | None = None
                      ) -> dict[str, Plan]:
    """The four-phase plans the own-phase search also starts from on a network's plain crosses:
    Webster on the arterials' progression cycle with its green waves, the four-phase screen's winner
    at the sample district's peaks (the own-phase starts lost there by up to 1.25 x without it)."""
    if not network.intersections:
        return {}
    web = webster_plan(network, district, forecast, target_date, periods, routes_p50, inputs={}, policy={},
                       work_dir=work_dir)
    return {WEBSTER_PROGRESSION: with_progression(web, network, district, forecast, target_date,
                                                  WEBSTER_PROGRESSION)}


def assert_safe(plan: Plan, network: Network, district: District) -> None:
    """No plan that breaks a constraint leaves the planner."""
    broken = plan_violations(plan, network, district.signal)
    if broken:
        raise AssertionError(f"plan {plan.name} breaks constraints: " + "; ".join(broken[:5]))


def _plan(district: District, target_date: dt.date, name: str, programs: dict[str, list[PeriodProgram]],
          inputs: dict[str, str], policy: dict[str, str], notes: tuple[str, ...] = ()) -> Plan:
    return Plan(district=district.name, target_date=target_date.isoformat(), name=name, inputs=inputs,
                policy=policy, notes=notes, intersections=tuple(
                    IntersectionPlan(i, tuple(ps)) for i, ps in sorted(programs.items())))
