"""The never-worse choice for a network planned on its incumbent's phases.

The incumbent, Webster, Webster + tlsCoordinator and the searched plan are simulated on the same
demand and seeds over the whole span; the plan recommended is the one with the least mean delay
within the max-queue guard, the incumbent included: when nothing beats the street, the answer is
"keep the current plan" and why, with the signals the search kept on their own programs named.
"""

from __future__ import annotations

import datetime as dt
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path
from statistics import mean

import pandas as pd

from pipeline.district import District
from pipeline.network import Network
from pipeline.plan import Plan
from pipeline.street import Street
from pipeline.sumo.programs import plan_to_additional
from planner.design.retiming import incumbent_program, plan_of
from planner.judge.constraints import plan_violations
from planner.judge.verdict import judge
from planner.search.incumbent_search import (
    CANDIDATE,
    COORDINATED,
    WEBSTER,
    Search,
    search_network,
)
from planner.search.rules import QUEUE_SLACK
from planner.search.selection import INCUMBENT, MapFn, by_variant, evaluate, select_plan, stranded

KEEP = "keep the current plan"


@dataclass
class Decision:
    """The plans, their validation and what is recommended (a plan, or the incumbent kept)."""

    plans: dict[str, Plan]
    network_rows: list[dict]
    approach_rows: list[dict]
    chosen: str
    reasons: list[str]
    verdict: dict
    search: Search


def kept_as_is(network: Network) -> dict[str, str]:
    """The signals no plan may retime, each with why: a program that gives crossing through movements
    green together, or one with nothing to time (`Signal.untimable`)."""
    import sumolib
    net = sumolib.net.readNet(str(network.path), withPrograms=True)
    out = {}
    for sid, sig in network.signals.items():
        why = sig.untimable()
        conflicts = [] if why else sig.conflicts(net)
        if why or conflicts:
            out[sid] = why or f"its current program has a conflict: {conflicts[0]}"
    return out


def incumbent_plan(network: Network, district: District, day: dt.date,
                   periods: list[tuple[str, str]], street: Street | None = None) -> Plan:
    """The programs on the street as a plan: what "keep the current plan" exports. Where the street
    switches patterns by time of day, each period holds the one it runs longest then (`street`)."""
    if street is None or not street.switches:
        return plan_of({s: [incumbent_program(sig, a, b) for a, b in periods] for s, sig in network.signals.items()},
                       district=district.name, target_date=day.isoformat(), name=INCUMBENT,
                       notes=(_incumbent_source(network),))
    by_period = [street.in_period(a, b) for a, b in periods]
    return plan_of({s: [incumbent_program(net.signals[s], a, b) for net, (a, b) in zip(by_period, periods)]
                    for s in network.signals},
                   district=district.name, target_date=day.isoformat(), name=INCUMBENT,
                   notes=("the incumbent file's patterns, each period holding the one the street runs longest in "
                          "it (the validation runs the street's own switch times)",))


def _incumbent_source(network: Network) -> str:
    """Where the street's programs come from: the scenario's additional files, else the network."""
    from pipeline.signals import loaded_programs
    if network.additional and loaded_programs(network.additional):
        return f"the programs {', '.join(a.name for a in network.additional)} load, unchanged"
    return "the network's own programs, unchanged"


def decide(network: Network, district: District, demand: pd.DataFrame, day: dt.date,
           periods: list[tuple[str, str]], routes: Path, window: tuple[int, int], work: Path, *,
           budget_runs: int, frozen: dict[str, str], map_fn: MapFn | None = None,
           four_phase: Mapping[str, Plan] | None = None) -> Decision:
    """Search, validate every plan and the incumbent on all seeds, and choose without ever losing;
    `four_phase` plans are starts of the search on the plain crosses (`search_network`)."""
    search = search_network(network, district, demand, day, periods, routes, work / "search",
                            budget_runs=budget_runs, map_fn=map_fn, frozen=set(frozen), four_phase=four_phase)
    plans = dict(search.plans)
    if len(network.signals) - len(frozen) < 2:
        plans.pop(COORDINATED, None)   # one signal: no offsets to coordinate, the same as Webster
    for name, plan in plans.items():
        broken = plan_violations(plan, network, district.signal, skip=set(frozen))
        if broken:
            raise AssertionError(f"plan {name} breaks its limits: " + "; ".join(broken[:5]))
    net_rows, app_rows = evaluate({INCUMBENT: None, **plans}, network, {"p50": routes},
                                  list(district.planning.seeds), *window, work / "eval", map_fn,
                                  timezone=district.timezone)
    chosen, reasons = select_plan(by_variant(net_rows), exclude=())
    delay = {v: mean(r["mean_delay_s"] for r in rows) for v, rows in by_variant(net_rows).items()}
    base = delay[INCUMBENT]
    if chosen != INCUMBENT and delay[chosen] >= base:   # the incumbent is always within its own queue guard
        chosen = INCUMBENT   # no less delay than the street (often the street's own programs): keep them
        reasons.insert(0, f"{INCUMBENT}: no plan has less mean delay than the current programs")
    notes = [f"{v}: mean delay {d:.1f} s ({(d - base) / base:+.1%} against the incumbent)" if base else
             f"{v}: mean delay {d:.1f} s" for v, d in sorted(delay.items())]
    notes += stranded(net_rows)
    notes += [f"{s}: kept on its current program ({why})" for s, why in sorted(frozen.items())]
    notes += search.notes
    notes += [f"{s}: keep the current program ({why})" for s, why in sorted(search.kept.items())]
    judged, judged_name = None, chosen
    if chosen != INCUMBENT:   # the one judge: the margin on every seed, P90, LOS, gridlock, the conflict monitor
        judged = judge(plans[chosen], network, district, net_rows, app_rows, candidate=chosen,
                       programs=plan_to_additional(plans[chosen], network, work / f"{chosen}.add.xml",
                                                   timezone=district.timezone))
        notes += [n for n in judged["notes"] if n not in notes]
        if judged["verdict"] != "recommended":
            reasons.insert(0, f"{INCUMBENT}: {chosen} measured less delay but the verdict does not recommend it")
            chosen = INCUMBENT
    if chosen == INCUMBENT:
        plans[INCUMBENT] = incumbent_plan(network, district, day, periods)
        best = min((v for v in delay if v != INCUMBENT), key=lambda v: delay[v], default=None)
        if judged is not None:
            why = f"{judged_name} is not recommended: " + "; ".join(judged["reasons"])
        elif best is None:
            why = "no plan to compare"
        elif delay[best] < base:   # less delay, but a longer worst queue than the guard allows
            queue = {v: mean(r["queue_max_veh"] for r in rows) for v, rows in by_variant(net_rows).items()}
            why = (f"{best} measured {delay[best]:.1f} s mean delay against the incumbent's {base:.1f} s, but "
                   f"its worst queue ({queue[best]:.0f} veh) is above the max-queue guard (the incumbent's "
                   f"{queue[INCUMBENT]:.0f} veh + {QUEUE_SLACK:.0%})")
        else:
            why = (f"no plan beats the current programs: the best, {best}, measured {delay[best]:.1f} s mean "
                   f"delay against the incumbent's {base:.1f} s")
        verdict: dict[str, object] = {"verdict": KEEP, "reasons": [why], "notes": notes}
    else:
        verdict = {"verdict": "recommended", "reasons": [
            f"{chosen}: {delay[chosen]:.1f} s mean delay against the incumbent's {base:.1f} s and "
            + ", ".join(f"{v} {delay[v]:.1f} s" for v in (WEBSTER, COORDINATED, CANDIDATE)
                        if v in delay and v != chosen)], "notes": notes}
    verdict["plan_id"] = plans[chosen].plan_id
    verdict["monitor"] = judged["monitor"] if judged is not None else None
    return Decision(plans, net_rows, app_rows, chosen, reasons, verdict, search)
