"""Plans for any network on the incumbent's own phases, searched in SUMO from SUMO's own tools.

Per period, on its design hour: Webster (`tlsCycleAdaptation.py`) and Webster with
`tlsCoordinator.py` offsets are the baselines; the product's plan starts from the better of them
and of Webster's greens on a range of cycles and on the fewest of the incumbent's phases that
serve every movement. That start is tried with its greens actuated (each ended by a detector gap
between its minimum and a multiple of its fixed length, SUMO's `actuated` controller), and goes
on actuated where that measures better. Then a pattern search in SUMO moves the cycle (network-wide and per
signal) and green between each signal's phases, and leaves phases out or brings them back, with
the coordinator's offsets recomputed for every trial on a network of several signals; from an
actuated start it moves the maximums and the cycles instead. Runs the
walk does not need (it stops where no step of the smallest size helps) go to optuna's TPE sampler
over the whole allowed cycle range, from where the walk ended (`planner/search/tpe_search.py`).
Finally each signal is tried on its incumbent program: where the street's own program measures
better, it is kept, and why.
"""

from __future__ import annotations

import datetime as dt
from collections.abc import Mapping
from collections.abc import Set as AbstractSet
from dataclasses import dataclass, field, replace
from pathlib import Path
from statistics import mean

import pandas as pd

from pipeline.district import District, SignalSettings
from pipeline.network import Network
from pipeline.plan import PeriodProgram, Plan
from pipeline.signals import Signal
from pipeline.street import Street
from pipeline.sumo.programs import MAX_GAP_S
from planner.control.phases import paper_groups
from planner.design.actuation import lane_flows
from planner.design.candidates import design_vehicles
from planner.design.capacity import Saturation, near_capacity
from planner.design.corridors import corridor_links, count_vehicles, find_corridors
from planner.design.distill import design_hour
from planner.design.retiming import (
    from_four_phases,
    greens,
    incumbent_program,
    plan_of,
    program,
    sole_greens,
    walk_left_out,
    webster_greens,
)
from planner.search.period_search import (
    BY_CORRIDOR,
    COORDINATED,
    POLICY_GREENS,
    WEBSTER,
    search_period,
    street_program,
)
from planner.search.probe import Probe, coordinated, design_hour_runs, whole_day
from planner.search.rules import design_window
from planner.search.selection import MapFn, side_by_side

CAPPED_X_MAX = 1.0   # counts up to the street's capacity may be held to it; beyond it they are the demand
__all__ = ["CANDIDATE", "COORDINATED", "POLICY_GREENS", "WEBSTER", "Search", "search_network"]

CANDIDATE = "candidate"


@dataclass
class Search:
    """The plans of a network and the evidence: every trial of every period, the signals kept."""

    plans: dict[str, Plan]
    trials: list[dict] = field(default_factory=list)
    kept: dict[str, str] = field(default_factory=dict)      # signal -> why its incumbent program stays
    notes: list[str] = field(default_factory=list)          # what the tools could not do, and for whom


@dataclass
class _PeriodFound:
    """One period's search: the plans' programs of each searched signal, and its evidence."""

    network: Network
    web: dict[str, PeriodProgram]
    coord: dict[str, PeriodProgram]
    best: dict[str, PeriodProgram]
    kept: dict[str, str]
    how: str
    trials: list[dict] = field(default_factory=list)
    notes: list[str] = field(default_factory=list)


def search_network(network: Network, district: District, demand: pd.DataFrame, day: dt.date,
                   periods: list[tuple[str, str]], routes: Path, work: Path, *, budget_runs: int,
                   map_fn: MapFn | None = None, frozen: AbstractSet[str] = frozenset(),
                   policy_greens: Mapping[str, Mapping[str, Mapping[str, float]]] | None = None,
                   four_phase: Mapping[str, Plan] | None = None, counted: bool = False,
                   high: Path | None = None, street: Street | None = None, periods_at_once: int = 1) -> Search:
    """Webster, Webster + tlsCoordinator and the searched plan, each over all periods.

    Signals in `frozen` run their incumbent program in every plan (in trials: the network's own).
    `policy_greens` ("HH:MM-HH:MM" period -> signal -> phase group -> green seconds a policy gave it
    in its rollout of the period's design hour) adds the policy's split as a start of the search;
    `four_phase` (name -> a plan on the paper's four phases) adds each plan's programs on the plain
    crosses, as the street's groups with the plan's own cycle and offsets (`from_four_phases`; the
    other signals on Webster), as a start. `counted`: the routes were sampled from counts, and a
    period whose counts load the street near its capacity is named in the notes; it is searched on
    `high`, the routes of the forecast's P90, where they are given. `street`: the street's patterns by
    time of day, where a WAUT switches them; each period is searched against its own (`pipeline.street`).
    `periods_at_once` periods are searched side by side, each independent of the others, so the
    workers run one period's trials while another waits on its tools; only through a `map_fn`, which
    sends every run out of this process (here a run would share the process's libsumo).
    """
    if periods_at_once > 1 and map_fn is None:
        raise ValueError("periods are searched side by side only through a map_fn that runs SUMO elsewhere")
    work.mkdir(parents=True, exist_ok=True)
    planned = [s for s in network.signals if s not in frozen]
    chosen: dict[str, dict[str, list[PeriodProgram]]] = {n: {s: [] for s in planned}
                                                         for n in (WEBSTER, COORDINATED, CANDIDATE)}
    out = Search(plans={})
    out.notes += street.notes if street is not None else []
    # the period as the street runs it: its own pattern where a WAUT switches them (built here, in
    # order, as each pattern network is written once)
    nets = [street.in_period(start, end) if street is not None else network for start, end in periods]

    def one(k: int) -> _PeriodFound:
        return _search_one_period(nets[k], planned, district, demand, day, periods[k], routes, work,
                                  max(0, budget_runs // max(1, len(periods))), map_fn, policy_greens,
                                  four_phase, counted, high)

    found = side_by_side(one, range(len(periods)), periods_at_once)
    how_by_period = []
    for (start, end), f in zip(periods, found):
        out.trials += f.trials
        out.notes += f.notes
        how_by_period.append(f"{start}-{end}: {f.how}")
        for s in frozen:
            for programs in chosen.values():
                programs.setdefault(s, []).append(incumbent_program(f.network.signals[s], start, end))
        for s in planned:
            chosen[WEBSTER][s].append(_in_period(f.web[s], start, end))
            chosen[COORDINATED][s].append(_in_period(f.coord[s], start, end))
            chosen[CANDIDATE][s].append(_in_period(f.best[s], start, end))
        for s, why in f.kept.items():
            out.kept[s] = f"{start}-{end}: {why}"
    args = {"district": district.name, "target_date": day.isoformat()}
    out.plans = {
        WEBSTER: plan_of(chosen[WEBSTER], name=WEBSTER, notes=(
            "greens from SUMO tlsCycleAdaptation.py on each period's design hour, the incumbent's phases",), **args),
        COORDINATED: plan_of(chosen[COORDINATED], name=COORDINATED, notes=(
            "Webster's programs with SUMO tlsCoordinator.py offsets",), **args),
        CANDIDATE: plan_of(chosen[CANDIDATE], name=CANDIDATE, notes=(
            ("the incumbent's phases retimed: cycle, splits and offsets searched in SUMO from Webster and "
             f"tlsCoordinator ({design_hour_runs(out.trials)} design-hour runs)"),
            *(f"coordination {h}" for h in how_by_period if len(planned) > 1),
            *_actuation_note(chosen[CANDIDATE], network.signals)), **args)}
    return out


def _search_one_period(net: Network, planned: list[str], district: District, demand: pd.DataFrame,
                       day: dt.date, period: tuple[str, str], routes: Path, work: Path, budget: int,
                       map_fn: MapFn | None,
                       policy_greens: Mapping[str, Mapping[str, Mapping[str, float]]] | None,
                       four_phase: Mapping[str, Plan] | None, counted: bool, high: Path | None) -> _PeriodFound:
    """One period on its design hour: Webster, the coordinator's offsets and the searched programs."""
    start, end = period
    settings = district.signal
    signals = {s: net.signals[s] for s in planned}
    b, e = design_hour(demand, start, end, district.local_day(day))
    label = f"{start.replace(':', '')}"
    veh = design_vehicles(routes, b, e, work / f"veh-{label}.rou.xml")
    flows = {ln: n * 3600 / max(1, e - b) for ln, n in lane_flows(signals, veh).items()}
    window = design_window(b, e)
    design, notes = design_routes(signals, flows, settings, start, end, routes, high, counted)
    if design != routes:
        veh = design_vehicles(design, b, e, work / f"veh-{label}-p90.rou.xml")
        flows = {ln: n * 3600 / max(1, e - b) for ln, n in lane_flows(signals, veh).items()}
    trials: list[dict] = []
    probe = Probe(net, design, window, district.planning.seeds[0], work, map_fn, trials, label, district.timezone)
    tool, failed = webster_greens(net.path, signals, veh, b, settings, work / f"webster-{label}.add.xml")
    for s, why in failed.items():   # Webster from the incumbent's own greens there, and said so
        notes.append(f"{s} {start}-{end}: {why}; its Webster greens are the incumbent's own")
    web = {s: whole_day(program(sig, start, end, tool.get(s, greens(incumbent_program(sig, start, end))),
                                 settings, skip=walk_left_out(sig, settings, start, end)))
           for s, sig in signals.items()}
    coord = coordinated(net, web, veh, work / f"coord-{label}", district.timezone)
    corridors = (find_corridors(count_vehicles(corridor_links(net.path, signals), veh), signals)
                 if len(signals) > 1 else [])
    distilled = _own_phase_greens((policy_greens or {}).get(f"{start}-{end}", {}), signals, net)
    given = {}
    for name, plan in (four_phase or {}).items():
        if (progs := _on_groups(plan, net, signals, web, settings, start, end)) is not None:
            given[f"four-phase {name}"] = progs
    best, kept, how = search_period(net, district, signals, web, coord, corridors, veh, flows, probe,
                                     budget, work, label, distilled, (start, end), given)
    if how == BY_CORRIDOR:
        how += f" ({'; '.join(' - '.join(c.signals) for c in corridors)})"
    return _PeriodFound(net, web, coord, best, kept, how, trials, list(notes))


def design_routes(signals: dict[str, Signal], flows: Mapping[str, float], settings: SignalSettings, start: str,
                  end: str, routes: Path, high: Path | None, counted: bool) -> tuple[Path, list[str]]:
    """The routes a period is searched on, and why. Counts that load the street's busiest lane near
    its capacity, and no further, may be what it served rather than what arrived: the period is
    searched on `high` (the forecast's P90). On hangzhou bc-tyc (lanes at 0.83-0.88) that took the
    nightly's plan from 205 s to 46 s mean time loss on the scenario's own routes, where max-pressure
    measures 98 s. Counts beyond the capacity cannot have been held to it: they are the demand."""
    if not counted:
        return routes, []
    near = near_capacity(signals, {s: street_program(sig) for s, sig in signals.items()}, flows,
                         settings.saturation_flow_vphpl)
    beyond = high is not None and bool(near) and near[0].x > CAPPED_X_MAX
    notes = counted_near_capacity(signals, flows, settings, start, end,
                                  on_p90=high is not None and not beyond, beyond=beyond, full=near)
    return (high if notes and high is not None and not beyond else routes), notes


def counted_near_capacity(signals: dict[str, Signal], flows: Mapping[str, float], settings: SignalSettings,
                          start: str, end: str, on_p90: bool = False, beyond: bool = False,
                          full: list[Saturation] | None = None) -> list[str]:
    """One note for a period whose design-hour counts load some signal's busiest lane near or past
    what the street's program serves (`planner.design.capacity`; `full`: those lanes, where the caller
    has them), and what the search does about it."""
    if full is None:
        full = near_capacity(signals, {s: street_program(sig) for s, sig in signals.items()}, flows,
                             settings.saturation_flow_vphpl)
    if not full:
        return []
    share = f"{full[-1].x:.0%}-{full[0].x:.0%}" if len(full) > 1 else f"{full[0].x:.0%}"
    said = (f"{start}-{end}: the design hour's counts load {len(full)} signal(s) to {share} of what the "
            f"street's program serves at the busiest lane ({full[0]})")
    if beyond:
        return [f"{said}; counts beyond what the street serves are the demand, not held to its capacity, so "
                "the period is searched on them"]
    then = ("so the period is searched on the routes of the forecast's P90" if on_p90 else
            "and the plan may meet more traffic than it was designed for")
    return [f"{said}; detectors count the vehicles a signal serves, so where it runs at capacity the demand "
            f"queued behind it is unseen, {then}"]


def _actuation_note(programs: dict[str, list[PeriodProgram]], signals: dict[str, Signal]) -> tuple[str, ...]:
    """What an actuated program needs on the street, named in the plan where it has one."""
    gaps: dict[tuple[float, float], list[str]] = {}   # (detectors ahead, gap ending a green) -> signals
    for s, progs in sorted(programs.items()):
        for where in sorted({(p.detectors_ahead_s, p.max_gap_s or MAX_GAP_S) for p in progs
                             if p.detectors_ahead_s is not None}):
            gaps.setdefault(where, []).append(s)
    rests_at = [s for s, progs in sorted(programs.items()) if any(p.rests for p in progs)]
    skipped, sole = [], []
    for s, progs in sorted(programs.items()):
        names = {ph.name for p in progs for ph in p.phases if ph.skippable}
        only = {n for p in progs for n in sole_greens(signals[s], [ph.name for ph in p.phases])} & names
        if names:
            skipped.append(f"{s} ({', '.join(sorted(names))})")
        if only:
            sole.append(f"{s} ({', '.join(sorted(only))})")
    return (*(f"actuated greens at {', '.join(on)}: each green ends between its minimum and maximum when "
              f"its approaches' detectors see a {ends:g} s gap; SUMO measured it with a detector on every "
              f"incoming lane {ahead:g} s of travel ahead of the stop line, so the street needs working "
              "detectors there" for (ahead, ends), on in sorted(gaps.items())),
            *((f"phases passed over when no vehicle waits for them or fewer wait than for a later phase "
               f"(a detector kept waiting 180 s is served first): {'; '.join(skipped)}",) if skipped else ()),
            *((f"of these, the only green of some movement, whose vehicles may wait up to that 180 s when "
               f"busier phases keep calling: {'; '.join(sole)}",) if sole else ()),
            *((f"greens that rest, staying on past their maximum while no other phase is called: "
               f"{', '.join(rests_at)}",) if rests_at else ()))


def _own_phase_greens(green_s: Mapping[str, Mapping[str, float]], signals: dict[str, Signal],
                      network: Network) -> dict[str, dict[str, float]]:
    """A rollout's green seconds as each signal's own phase groups, with some green: a plain cross is
    driven on the paper's four phases, read as the groups that serve the same movements
    (`planner.control.phases.paper_groups`); elsewhere the rollout's phases are the groups."""
    out = {}
    for sid, by_phase in green_s.items():
        inter = network.intersections.get(sid)
        s = inter.tls_id if inter is not None else sid
        if s not in signals or sum(by_phase.values()) <= 0:
            continue
        names = {g.name for g in signals[s].groups}
        if inter is not None and not set(by_phase) <= names:
            as_group = paper_groups(inter, signals[s])
            by_phase = {as_group[p]: v for p, v in by_phase.items() if p in as_group}
        if by_phase and set(by_phase) <= names:
            out[s] = {g: float(by_phase.get(g, 0.0)) for g in names}
    return out


def _on_groups(plan: Plan, network: Network, signals: dict[str, Signal], web: dict[str, PeriodProgram],
               settings: SignalSettings, start: str, end: str) -> dict[str, PeriodProgram] | None:
    """A four-phase plan's programs for one period on the signals' own groups, Webster's where a signal
    has none that maps; None where no signal's does."""
    out, mapped = dict(web), 0
    for ip in plan.intersections:
        inter = network.intersections.get(ip.intersection_id)
        prog = next((p for p in ip.periods if p.start <= start < p.end), None)
        if inter is None or inter.tls_id not in signals or prog is None:
            continue
        on_groups = from_four_phases(signals[inter.tls_id], inter, prog, settings, start, end)
        if on_groups is not None:
            out[inter.tls_id], mapped = whole_day(on_groups), mapped + 1
    return out if mapped else None


def _in_period(prog: PeriodProgram, start: str, end: str) -> PeriodProgram:
    return replace(prog, start=start, end=end)


def mean_by_variant(rows: list[dict], metric: str) -> dict[str, float]:
    """Mean of one network metric per variant over its runs."""
    out: dict[str, list[float]] = {}
    for r in rows:
        out.setdefault(r["variant"], []).append(r[metric])
    return {v: mean(xs) for v, xs in out.items()}
