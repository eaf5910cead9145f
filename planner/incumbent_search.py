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
over the whole allowed cycle range, from where the walk ended (`planner/tpe_search.py`).
Finally each signal is tried on its incumbent program: where the street's own program measures
better, it is kept, and why.
"""

from __future__ import annotations

import datetime as dt
from collections.abc import Mapping, Sequence
from collections.abc import Set as AbstractSet
from dataclasses import dataclass, field, replace
from pathlib import Path
from statistics import mean
from typing import cast

import pandas as pd

from pipeline.district import District
from pipeline.network import Network
from pipeline.plan import PeriodProgram, PhaseTiming, Plan
from pipeline.signals import Signal
from pipeline.sumo.programs import MAX_GAP_S, plan_to_additional
from planner.actuation import lane_flows
from planner.candidates import design_vehicles
from planner.corridors import Corridor, common_cycles, coordinate, corridor_links, count_vehicles, find_corridors
from planner.distill import design_hour
from planner.retiming import (
    actuated,
    can_skip,
    coordinator_offsets,
    greens,
    incumbent_program,
    lean_structures,
    plan_of,
    program,
    resting,
    skipping,
    sole_greens,
    violations,
    webster_greens,
)
from planner.rules import WARMUP_S, Score, better, boldest, mean_of, no_worse, queue_guard, rank
from planner.selection import MapFn, SimJob, loads, parallel_map, simulate_job
from planner.tpe_search import Cycles, Splits, tpe_search

WEBSTER = "webster"
COORDINATED = "webster+tlsCoordinator"
CANDIDATE = "candidate"
POLICY_GREENS = "policy greens"        # the policy's rollout greens on Webster's cycle: a start of the search
BY_TOOL = "tlsCoordinator.py offsets"
BY_CORRIDOR = "a common cycle and green waves on each corridor"
BY_ACTUATION = "none: actuated greens, each signal running free"
CYCLE_FACTORS = (0.6, 0.8, 1.25)      # Webster's greens on other cycles, screened beside Webster's own
# The start's greens actuated up to this many times their fixed length, tried before the walk. On atlanta_1x5 the
# street's phases actuated up to 2x and 3x measured 123 and 117 s mean time loss against 210 s
# fixed, and on kn-hz 29 s against 116 s; on cologne1's joined cluster they lost (57-60 s
# against 39 s), so fixed time stays a start beside them.
MAX_GREEN_FACTORS = (2.0, 3.0)
MAX_FACTOR_STEPS = (1.25, 0.8)   # the walk's moves of an actuated start's maximums
ACTUATED = "actuated"
IDLE = "idle phases skipped"           # a green whose links all keep a green in another phase may be passed over
EVERY = "every phase skippable"        # any actuated green may be, a road's only green too
RESTING = "resting in green"           # a green stays on while no other green's detectors call
MOVED_SIGNALS_MAX = 4                  # a walk round moves the cycles of the signals with most delay, at most this many
PER_SIGNAL_TRIALS_MAX = 12             # networks up to this size try each signal's incumbent in a run of its own
# Above it a signal's own approaches decide, and they also feel the neighbours' programs: on the
# sample district an unchanged signal's approach delay moved by up to 5 % with one neighbour retimed.
LOCAL_GAIN = 0.10

Programs = dict[str, PeriodProgram]


@dataclass
class Search:
    """The plans of a network and the evidence: every trial of every period, the signals kept."""

    plans: dict[str, Plan]
    trials: list[dict] = field(default_factory=list)
    kept: dict[str, str] = field(default_factory=dict)      # signal -> why its incumbent program stays
    notes: list[str] = field(default_factory=list)          # what the tools could not do, and for whom


class _Probe:
    """Runs one period's trial programs on its design hour: (mean delay, max queue) per trial."""

    def __init__(self, network: Network, routes: Path, window: tuple[int, int], seed: int, work: Path,
                 map_fn: MapFn | None, log: list[dict], label: str, timezone: str):
        self.network, self.routes, self.window, self.seed = network, routes, window, seed
        self.timezone = timezone
        self.work, self.map_fn, self.log, self.label = work, map_fn, log, label
        self.runs = 0
        self.rows: dict[tuple, tuple[dict, list[dict]]] = {}   # (programs' key, seed) -> that run's rows

    def __call__(self, trials: Sequence[tuple[str, Programs | None]], seed: int | None = None
                 ) -> list[Score]:
        return [Score(r["mean_delay_s"], r["queue_max_veh"]) for r, _ in self.run(trials, seed)]

    def run(self, trials: Sequence[tuple[str, Programs | None]], seed: int | None = None
            ) -> list[tuple[dict, list[dict]]]:
        """Each trial's network row and approach rows, on the probe's seed unless `seed` is given.
        SUMO runs a program on a seed the same way every time, so a trial already run is not run
        again (nor counted, nor logged twice)."""
        seed = self.seed if seed is None else seed
        keys = [(("incumbent",) if progs is None else _key(progs), seed) for _, progs in trials]
        todo = [k for k, key in enumerate(keys) if key not in self.rows and key not in keys[:k]]
        jobs = []
        for n, k in enumerate(todo):
            progs = trials[k][1]
            adds: tuple[str, ...] = ()
            if progs is not None:
                plan = plan_of({s: [p] for s, p in progs.items()}, district="probe", target_date="", name="probe")
                add_file = self.work / f"{self.label}-{self.runs + n}.add.xml"
                adds = (str(plan_to_additional(plan, self.network, add_file, timezone=self.timezone)),)
            jobs.append(SimJob(str(self.network.path), str(self.routes), loads(self.network, adds),
                               *self.window, seed, {}))
        self.runs += len(jobs)
        for k, row in zip(todo, parallel_map(simulate_job, jobs, self.map_fn)):
            self.rows[keys[k]] = row
            r = row[0]
            self.log.append({"period": self.label, "trial": trials[k][0], "mean_delay_s": r["mean_delay_s"],
                             "queue_max_veh": r["queue_max_veh"], "teleports": r["teleports"], "seed": seed})
        return [self.rows[key] for key in keys]

    def approaches(self, progs: Programs) -> list[dict]:
        """The approach rows of a program already run on the probe's seed (none when it was not)."""
        row = self.rows.get((_key(progs), self.seed))
        return row[1] if row else []


def _whole_day(prog: PeriodProgram) -> PeriodProgram:
    return replace(prog, start="00:00", end="24:00")


def search_network(network: Network, district: District, demand: pd.DataFrame, day: dt.date,
                   periods: list[tuple[str, str]], routes: Path, work: Path, *, budget_runs: int,
                   map_fn: MapFn | None = None, frozen: AbstractSet[str] = frozenset(),
                   policy_greens: Mapping[str, Mapping[str, Mapping[str, float]]] | None = None) -> Search:
    """Webster, Webster + tlsCoordinator and the searched plan, each over all periods.

    Signals in `frozen` run their incumbent program in every plan (in trials: the network's own).
    `policy_greens` ("HH:MM-HH:MM" period -> signal -> phase group -> green seconds a policy gave it
    in its rollout of the period's design hour) adds the policy's split as a start of the search.
    """
    work.mkdir(parents=True, exist_ok=True)
    signals = {s: sig for s, sig in network.signals.items() if s not in frozen}
    settings = district.signal
    local = district.local_day(day)
    seed = district.planning.seeds[0]
    chosen: dict[str, dict[str, list[PeriodProgram]]] = {n: {s: [] for s in signals}
                                                         for n in (WEBSTER, COORDINATED, CANDIDATE)}
    out = Search(plans={})
    how_by_period = []
    per_period_budget = max(0, budget_runs // max(1, len(periods)))
    for start, end in periods:
        b, e = design_hour(demand, start, end, local)
        label = f"{start.replace(':', '')}"
        veh = design_vehicles(routes, b, e, work / f"veh-{label}.rou.xml")
        probe = _Probe(network, routes, (max(0, b - WARMUP_S), e), seed, work, map_fn, out.trials, label,
                       district.timezone)
        tool, failed = webster_greens(network.path, signals, veh, b, settings, work / f"webster-{label}.add.xml")
        for s, why in failed.items():   # Webster from the incumbent's own greens there, and said so
            out.notes.append(f"{s} {start}-{end}: {why}; its Webster greens are the incumbent's own")
        web = {s: _whole_day(program(sig, start, end, tool.get(s, greens(incumbent_program(sig, start, end))),
                                     settings)) for s, sig in signals.items()}
        coord = _coordinate(network, web, veh, work / f"coord-{label}", district.timezone)
        corridors = (find_corridors(count_vehicles(corridor_links(network.path, signals), veh), signals)
                     if len(signals) > 1 else [])
        flows = {ln: n * 3600 / max(1, e - b) for ln, n in lane_flows(signals, veh).items()}
        distilled = _own_phase_greens((policy_greens or {}).get(f"{start}-{end}", {}), signals)
        best, kept, how = _search_period(network, district, signals, web, coord, corridors, veh, flows, probe,
                                         per_period_budget, work, label, distilled)
        how_by_period.append(f"{start}-{end}: {how}" + (
            f" ({'; '.join(' - '.join(c.signals) for c in corridors)})" if how == BY_CORRIDOR else ""))
        for s in frozen:
            for programs in chosen.values():
                programs.setdefault(s, []).append(incumbent_program(network.signals[s], start, end))
        for s in signals:
            chosen[WEBSTER][s].append(_in_period(web[s], start, end))
            chosen[COORDINATED][s].append(_in_period(coord[s], start, end))
            chosen[CANDIDATE][s].append(_in_period(best[s], start, end))
        for s, why in kept.items():
            out.kept[s] = f"{start}-{end}: {why}"
    args = {"district": district.name, "target_date": day.isoformat()}
    out.plans = {
        WEBSTER: plan_of(chosen[WEBSTER], name=WEBSTER, notes=(
            "greens from SUMO tlsCycleAdaptation.py on each period's design hour, the incumbent's phases",), **args),
        COORDINATED: plan_of(chosen[COORDINATED], name=COORDINATED, notes=(
            "Webster's programs with SUMO tlsCoordinator.py offsets",), **args),
        CANDIDATE: plan_of(chosen[CANDIDATE], name=CANDIDATE, notes=(
            ("the incumbent's phases retimed: cycle, splits and offsets searched in SUMO from Webster and "
             f"tlsCoordinator ({len(out.trials)} design-hour runs)"),
            *(f"coordination {h}" for h in how_by_period if len(signals) > 1),
            *_actuation_note(chosen[CANDIDATE], network.signals)), **args)}
    return out


def _actuation_note(programs: dict[str, list[PeriodProgram]], signals: dict[str, Signal]) -> tuple[str, ...]:
    """What an actuated program needs on the street, named in the plan where it has one."""
    gaps: dict[float, list[str]] = {}
    for s, progs in sorted(programs.items()):
        for gap in sorted({p.detectors_ahead_s for p in progs if p.detectors_ahead_s is not None}):
            gaps.setdefault(gap, []).append(s)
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
              f"its approaches' detectors see a {MAX_GAP_S:g} s gap; SUMO measured it with a detector on every "
              f"incoming lane {gap:g} s of travel ahead of the stop line, so the street needs working "
              "detectors there" for gap, on in sorted(gaps.items())),
            *((f"phases passed over when no vehicle waits for them or fewer wait than for a later phase "
               f"(a detector kept waiting 180 s is served first): {'; '.join(skipped)}",) if skipped else ()),
            *((f"of these, the only green of some movement, whose vehicles may wait up to that 180 s when "
               f"busier phases keep calling: {'; '.join(sole)}",) if sole else ()),
            *((f"greens that rest, staying on past their maximum while no other phase is called: "
               f"{', '.join(rests_at)}",) if rests_at else ()))


def _own_phase_greens(green_s: Mapping[str, Mapping[str, float]], signals: dict[str, Signal]
                      ) -> dict[str, dict[str, float]]:
    """A rollout's green seconds where they are a signal's own phase groups (a four-leg cross inside
    the network is driven on the paper's four phases, which name no group), with some green."""
    out = {}
    for s, by_phase in green_s.items():
        names = {g.name for g in signals[s].groups} if s in signals else set()
        if names and set(by_phase) <= names and sum(by_phase.values()) > 0:
            out[s] = {g: float(by_phase.get(g, 0.0)) for g in names}
    return out


def _in_period(prog: PeriodProgram, start: str, end: str) -> PeriodProgram:
    return replace(prog, start=start, end=end)


def _coordinate(network: Network, progs: Programs, vehicles: Path, stem: Path, timezone: str) -> Programs:
    """The programs with tlsCoordinator.py offsets (unchanged on a network of one signal)."""
    if len(progs) < 2:
        return dict(progs)
    plan = plan_of({s: [p] for s, p in progs.items()}, district="probe", target_date="", name="probe")
    add = plan_to_additional(plan, network, stem.with_suffix(".programs.add.xml"), timezone=timezone)
    offsets = coordinator_offsets(network.path, add, vehicles, stem.with_suffix(".offsets.add.xml"))
    return {s: replace(p, offset_s=offsets.get(s, p.offset_s) % p.cycle_s) for s, p in progs.items()}


def _search_period(network: Network, district: District, signals: dict[str, Signal], web: Programs,
                   coord: Programs, corridors: list[Corridor], vehicles: Path, flows: dict[str, float],
                   probe: _Probe, budget: int, work: Path, label: str,
                   policy_splits: Mapping[str, dict[str, float]] | None = None
                   ) -> tuple[Programs, dict[str, str], str]:
    """The period's best programs found within `budget` design-hour runs, the signals kept, and how
    the offsets were set: by `tlsCoordinator.py`, or per corridor where the screen measured that better.
    `flows` are the design hour's vehicles per hour on each incoming lane; `policy_splits` a policy's
    greens per signal, screened on Webster's cycles (a signal without them keeps Webster's split)."""
    settings = district.signal
    several = len(signals) > 1
    n = iter(range(10 ** 6))
    how = BY_TOOL
    max_factor = 0.0   # > 0: the greens are actuated up to this factor, and run free (no offsets)
    skip_mode = ""     # and greens may be passed over: IDLE those another phase also serves, EVERY all
    rest = False       # and each green stays on while no other green's detectors call

    def build(cycles: dict[str, int], splits: dict[str, dict[str, float]], by: str | None = None,
              factor: float | None = None) -> Programs:
        """Programs from per-signal greens: a group without a green in `splits` is left out."""
        by = by or how
        factor = max_factor if factor is None else factor
        if by == BY_CORRIDOR:
            cycles = common_cycles(corridors, cycles)
        progs = {s: program(signals[s], "00:00", "24:00", splits[s], settings, cycle_s=cycles[s],
                            skip=frozenset(g.name for g in signals[s].groups) - set(splits[s])) for s in signals}
        if factor:
            progs = {s: actuated(signals[s], p, settings, factor, flows) for s, p in progs.items()}
            if skip_mode:
                progs = {s: skipping(signals[s], p, every=skip_mode == EVERY) for s, p in progs.items()}
            return {s: resting(signals[s], p) for s, p in progs.items()} if rest else progs
        if not several:
            return progs
        if by == BY_CORRIDOR:
            return coordinate(corridors, signals, progs)
        return _coordinate(network, progs, vehicles, work / f"coord-{label}-{next(n)}", district.timezone)

    base_cycles = {s: p.cycle_s for s, p in web.items()}
    base_splits = {s: {k: float(v) for k, v in greens(p).items()} for s, p in web.items()}
    screen: list[tuple[str, Programs | None]] = [("incumbent", None), (WEBSTER, web)]
    if several:
        screen.append((COORDINATED, coord))
    if corridors:
        screen.append(("corridors", build(base_cycles, base_splits, BY_CORRIDOR)))
    if policy_splits:
        screen.append((POLICY_GREENS, build(base_cycles, {s: dict(policy_splits.get(s, sp))
                                                          for s, sp in base_splits.items()})))
    for f in CYCLE_FACTORS:
        cyc = {s: round(c * f) for s, c in base_cycles.items()}
        screen.append((f"cycle x{f}", build(cyc, base_splits)))
    # the fewest of the incumbent's phases that serve every movement, where that is fewer than all
    lean = {s: lean_structures(signals[s], sp) for s, sp in base_splits.items()}
    for k in range(max((len(v) for v in lean.values()), default=0)):
        splits_k = {s: ({g: v for g, v in sp.items() if g not in lean[s][k]} if k < len(lean[s]) else sp)
                    for s, sp in base_splits.items()}
        need = {s: round(sum(sp.values()) + sum(signals[s].group(g).yellow_s + signals[s].group(g).all_red_s
                                                     for g in sp)) for s, sp in splits_k.items()}
        for f in (1.0, CYCLE_FACTORS[1]):
            screen.append((f"fewer phases ({k + 1}), cycle x{f}",
                           build({s: max(round(c * f), district.signal.min_cycle_s) for s, c in need.items()},
                                 splits_k)))
    scores = probe(screen)
    incumbent_score = scores[0]
    # only the first screen entry (the incumbent itself) has no programs
    starts = [(sc, name, cast(Programs, progs)) for sc, (name, progs) in zip(scores[1:], screen[1:])]
    street = {s: _whole_day(incumbent_program(sig, "00:00", "24:00")) for s, sig in signals.items()}
    if not any(violations(p, signals[s], settings) for s, p in street.items()):
        starts.append((incumbent_score, "incumbent", street))   # a well-tuned street is searched around too
    # The verdict refuses a plan whose worst queue is over the incumbent's by more than the slack, so
    # the search keeps to that guard first and cuts delay second (on atlanta_1x5 Webster's -17 % came
    # with one approach's queue at 62 veh against the street's 38, and the plan was refused).
    guard = queue_guard(incumbent_score[1])

    def key(score: Score) -> tuple[float, float]:
        return rank(score, guard)

    (delay, queue), start_name, best = min(starts, key=lambda x: key(x[0]))
    if start_name == "corridors":   # the walk and the sampler go on from the corridors' coordination
        how = BY_CORRIDOR
    # the start's greens actuated, where that measures better: the walk and the sampler then move
    # the greens the controller starts from, and each maximum with them
    forms: list[tuple[str, Programs]] = []
    shapes: list[tuple[float, str]] = []
    for skip in ("", IDLE, EVERY):
        for f in MAX_GREEN_FACTORS:
            progs = {s: actuated(signals[s], replace(p, offset_s=0), settings, f, flows) for s, p in best.items()}
            if skip:
                progs = {s: skipping(signals[s], p, every=skip == EVERY) for s, p in progs.items()}
            if all(_key(progs) != _key(other) for _, other in forms):   # x3 is often x2, cut to the longest cycle
                forms.append((f"{start_name}, {ACTUATED} up to x{f}" + (f", {skip}" if skip else ""), progs))
                shapes.append((f, skip))
    scored = list(zip(probe(forms), shapes, forms))
    improved = [(r, shape, form) for r, shape, form in scored if better(r, (delay, queue), guard)]
    so_far = start_name
    if improved:
        (delay, queue), (max_factor, skip_mode), (so_far, best) = min(improved, key=lambda x: key(x[0]))
        how = BY_ACTUATION
    # A form is a new controller, not a step: its worst queue may grow past a step's slack and stay
    # within the verdict's guard. One run's worst queue is a noisy count, so such a form is kept
    # when a second seed agrees (on RESCO's arterial4x4 every phase skippable measured 245 s with
    # a worst queue of 47 against the guard's 48, the form kept 269 s at 40).
    bold = boldest([r for r, _, _ in scored], delay, guard)
    if bold is not None:
        r, shape, (name, progs) = scored[bold]
        r2, now2 = probe([(name, progs), (so_far, best)], seed=probe.seed + 1)
        if boldest([mean_of(r, r2)], mean_of((delay, queue), now2)[0], guard) == 0:
            (delay, queue), (max_factor, skip_mode), best = r, shape, progs
            how = BY_ACTUATION
    if how == BY_ACTUATION:
        # resting in green, where that measures better: on random networks' 2- to 5-phase
        # junctions with light traffic it cut the plan's time loss by 8-14 %
        rested = {s: resting(signals[s], p) for s, p in best.items()}
        if _key(rested) != _key(best):
            # judged on two seeds: resting moves every green's end, and one run's worst queue is a
            # noisy count (on random seed 11 it read 6 against 4 on the search's seed, 4.3 against
            # 4.3 over three, where resting cut the time loss from 31.3 s to 26.8 s)
            forms.append((f"{start_name}, {ACTUATED}, {RESTING}", rested))
            (r,) = probe([forms[-1]])
            r2, now2 = probe([forms[-1], (f"{start_name}, {ACTUATED}", best)], seed=probe.seed + 1)
            if better(mean_of(r, r2), mean_of((delay, queue), now2), guard):
                (delay, queue), best, rest = r, rested, True
    cycles = {s: p.cycle_s for s, p in best.items()}
    splits = {s: {k: float(v) for k, v in greens(p).items()} for s, p in best.items()}
    cycle_step, green_step = 10, 4
    left = budget - probe.runs
    # every program measured: the seed is fixed, so a second run tells nothing new
    seen = {_key(best), *(_key(progs) for _, progs in forms)}
    while left > 0:
        # network-wide moves first: they are what a small budget should try. An actuated green that
        # gaps out before its maximum runs as long whatever its nominal length, so there the
        # maximums' factor goes first
        specs: list[tuple[str, dict[str, int], dict[str, dict[str, float]], float]] = [
            (f"maximums x{r:g}", cycles, splits, max_factor * r) for r in MAX_FACTOR_STEPS if max_factor]
        for d in (cycle_step, -cycle_step):
            specs.append((f"all cycles {d:+d}", {s: c + d for s, c in cycles.items()}, splits, max_factor))
        if several:
            # the signals where the delay is: on RESCO's arterial4x4 (16 signals) a round moving every
            # signal spent the walk's budget at once, 8 of its 14 runs on signals whose actuated
            # greens never reached a maximum and measured what the unmoved plan did
            load, _ = _signal_totals(probe.approaches(best), network)
            moved = sorted(signals, key=lambda s: -load.get(s, 0.0))[:MOVED_SIGNALS_MAX]
            specs += [(f"{s} cycle {d:+d}", {**cycles, s: cycles[s] + d}, splits, max_factor)
                      for s in moved for d in (cycle_step, -cycle_step)]
        # an actuated green's nominal length matters only through its maximum, which the factor and
        # the cycles already move: on atlanta_1x5 14 of 20 such moves measured exactly what the unmoved
        # programs did (124.23 s)
        specs += [(f"{s} {g} {d:+d} s", cycles, {**splits, s: _shift(sp, g, d)}, max_factor)
                  for s, sp in splits.items() for g in sp for d in (green_step, -green_step) if not max_factor]
        for s, sp in splits.items() if not max_factor else ():   # leave a phase out, or bring one back
            left_out = frozenset(g.name for g in signals[s].groups) - set(sp)
            for g in signals[s].groups:
                if g.name in sp and len(sp) > 1 and can_skip(signals[s], left_out | {g.name}):
                    specs.append((f"{s} without {g.name}", cycles, {**splits, s: {k: v for k, v in sp.items()
                                                                                   if k != g.name}}, max_factor))
                elif g.name in left_out and can_skip(signals[s], left_out - {g.name}):
                    specs.append((f"{s} with {g.name} again", cycles, {**splits, s: {**sp, g.name: 0.0}},
                                  max_factor))
        built: list[tuple[str, Programs, float]] = []
        for name, cyc, spl, fac in specs:
            if len(built) >= left:
                break
            progs = build(cyc, spl, factor=fac)
            if _key(progs) not in seen:   # a move the limits absorb would spend a run on nothing
                seen.add(_key(progs))
                built.append((name, progs, fac))
        if not built:
            if cycle_step > 2 or green_step > 1:
                cycle_step, green_step = max(2, cycle_step // 2), max(1, green_step // 2)
                continue
            break
        results = probe([(name, progs) for name, progs, _ in built])
        left -= len(built)
        good = [(r, b) for r, b in zip(results, built) if better(r, (delay, queue), guard)]
        if good:
            (delay, queue), (_, best, max_factor) = min(good, key=lambda x: key(x[0]))
            cycles = {s: p.cycle_s for s, p in best.items()}
            splits = {s: {k: float(v) for k, v in greens(p).items()} for s, p in best.items()}
        elif cycle_step > 2 or green_step > 1:
            cycle_step, green_step = max(2, cycle_step // 2), max(1, green_step // 2)
        else:
            break
    # Runs the walk did not need go to the sampler. A fixed third of them for it made the plan worse on
    # 4 of the 6 shared networks at a budget of 24 (benchmarks/plan_quality_networks.py): the walk's
    # small steps are worth more than a few samples of the whole range.
    if left > 0:
        tried: dict[str, Programs] = {}

        def evaluate(trials: Sequence[tuple[str, Cycles, Splits]]) -> list[Score]:
            for name, cyc, spl in trials:
                tried[name] = build(cyc, spl)
            return probe([(name, tried[name]) for name, _, _ in trials])

        found = tpe_search(signals, cycles, splits, Score(delay, queue), evaluate, settings, budget=left,
                           seed=district.planning.seeds[0], batch=2)
        if found.name is not None:
            (delay, queue), best = found.score, tried[found.name]
    kept = _keep_where_better(signals, best, Score(delay, queue), incumbent_score, probe, network)
    for s in kept:
        best[s] = _street(signals[s])
    return best, kept, how


def _keep_where_better(signals: dict[str, Signal], best: Programs, score: Score,
                       incumbent: Score, probe: _Probe, network: Network,
                       per_signal_max: int = PER_SIGNAL_TRIALS_MAX) -> dict[str, str]:
    """Signals whose incumbent program, put back into the plan, measures better than its retiming:
    one run per signal on networks of up to `per_signal_max` signals, else from each signal's own
    approaches in one run of each (`_kept_by_approach_delay`)."""
    if len(signals) == 1:
        s = next(iter(signals))
        if incumbent[0] <= score[0]:
            return {s: f"its current program measured {incumbent[0]:.1f} s mean delay, its best retiming "
                       f"{score[0]:.1f} s"}
        return {}
    if len(signals) > per_signal_max:
        return _kept_by_approach_delay(signals, best, score, probe, network)
    trials = [(f"{s} on its incumbent", {**best, s: _street(signals[s])}) for s in signals]
    results = probe(trials)
    kept_back = {s: r for s, r in zip(signals, results) if no_worse(r, score)}
    if not kept_back:
        return {}
    together = {**best, **{s: _street(signals[s]) for s in kept_back}}
    (both,) = probe([("kept together", together)])
    if both[0] >= score[0] and len(kept_back) > 1:   # together they do not help: keep only the best one
        s = min(kept_back, key=lambda k: kept_back[k][0])
        kept_back = {s: kept_back[s]}
    return {s: f"with its current program the network measured {r[0]:.1f} s mean delay, with its "
               f"retiming {score[0]:.1f} s" for s, r in kept_back.items()}


def _street(sig: Signal) -> PeriodProgram:
    return _whole_day(incumbent_program(sig, "00:00", "24:00"))


def _kept_by_approach_delay(signals: dict[str, Signal], best: Programs, score: Score,
                            probe: _Probe, network: Network) -> dict[str, str]:
    """The signals whose own approaches ran with less control delay on the street's programs than
    on the plan, put back together, where that run measures better than the plan: at most three
    runs whatever the size of the network (a run per signal made a 196-signal grid's search
    quadratic), one where the search has run the street and the plan on its seed already."""
    (_, on_street), (_, on_plan) = probe.run([("incumbent, per approach", None), ("plan, per approach", best)])
    street, plan = _delay_per_signal(on_street, network), _delay_per_signal(on_plan, network)
    better = {s for s in signals if s in street and s in plan and street[s] < plan[s] * (1 - LOCAL_GAIN)}
    if not better:
        return {}
    (both,) = probe([(f"{len(better)} signals kept together", {**best, **{s: _street(signals[s]) for s in better}})])
    if not no_worse(both, score):
        return {}
    return {s: f"its approaches measured {street[s]:.1f} s mean control delay on its current program "
               f"against {plan[s]:.1f} s retimed, and the network {both[0]:.1f} s mean delay with the "
               f"{len(better)} such signals kept against {score[0]:.1f} s" for s in sorted(better)}


def _signal_totals(approaches: list[dict], network: Network) -> tuple[dict[str, float], dict[str, int]]:
    """Each signal's total control delay (vehicle-seconds) and vehicles over its approaches in one run."""
    delay: dict[str, float] = {}
    vehicles: dict[str, int] = {}
    for a in approaches:
        i = network.intersections.get(a["intersection_id"])
        s = i.tls_id if i is not None else a["intersection_id"]
        delay[s] = delay.get(s, 0.0) + a["control_delay_s"] * a["vehicles"]
        vehicles[s] = vehicles.get(s, 0) + a["vehicles"]
    return delay, vehicles


def _delay_per_signal(approaches: list[dict], network: Network) -> dict[str, float]:
    """Vehicle-weighted mean control delay of each signal's approaches in one run."""
    delay, vehicles = _signal_totals(approaches, network)
    return {s: delay[s] / n for s, n in vehicles.items() if n > 0}


def _shift(split: dict[str, float], group: str, d: float) -> dict[str, float]:
    """`d` seconds more green for one group, taken from (or given to) the others in proportion."""
    others = {k: v for k, v in split.items() if k != group}
    total = sum(others.values()) or 1.0
    out = {k: max(0.0, v - d * v / total) for k, v in others.items()}
    out[group] = max(0.0, split[group] + d)
    return out


def _key(progs: Programs) -> tuple:
    """What SUMO runs of each program. An actuated green's nominal length, and so its period's cycle,
    is left out: SUMO's controller runs it from its minimum and maximum alone (on a random 18-signal
    netgenerate network, the plan's programs with every nominal green moved within its range measured
    101.41 and 94.15 s on two seeds, exactly as unmoved), so a move that only shifts it is no move.
    There 28 of the walk's 31 runs had gone on per-signal cycle moves, 24 of them measuring exactly what
    the unmoved programs did."""
    return tuple(sorted((s, p.offset_s, p.detector_gap_s or 0.0, p.rests, tuple(_phase_key(ph) for ph in p.phases))
                        for s, p in progs.items()))


def _phase_key(ph: PhaseTiming) -> tuple:
    timing = (ph.min_green_s, ph.max_green_s, ph.skippable) if ph.actuated else (ph.green_s,)
    return (ph.name, *timing, ph.yellow_s, ph.all_red_s)


def mean_by_variant(rows: list[dict], metric: str) -> dict[str, float]:
    """Mean of one network metric per variant over its runs."""
    out: dict[str, list[float]] = {}
    for r in rows:
        out.setdefault(r["variant"], []).append(r[metric])
    return {v: mean(xs) for v, xs in out.items()}
