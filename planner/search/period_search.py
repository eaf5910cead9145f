"""One period's search on its design hour: the starts screened, the best start's greens actuated
where that measures better, a pattern search of cycles and greens, optuna's TPE sampler with the
runs the walk leaves, and each signal tried back on its street program.

Each step is a method of `PeriodSearch` over explicit state: the best programs so far and their
score (`Best`), and how programs are built from cycles and greens (`Form`: the offsets' source and
the actuation taken on). The rules a step keeps a move by are `planner.search.rules`.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass, replace
from itertools import count
from pathlib import Path
from typing import cast

from pipeline.district import District
from pipeline.network import Network
from pipeline.plan import PeriodProgram
from pipeline.signals import Signal
from planner.design.capacity import worst_saturation
from planner.design.corridors import Corridor, common_cycles, coordinate
from planner.design.retiming import (
    actuated,
    can_skip,
    greens,
    incumbent_program,
    lean_structures,
    program,
    resting,
    skipping,
    violations,
    walk_left_out,
)
from planner.search.probe import Probe, Programs, coordinated, program_key, whole_day
from planner.search.rules import Score, better, boldest, mean_of, no_worse, queue_guard, rank
from planner.search.tpe_search import Cycles, Splits, tpe_search

WEBSTER = "webster"
COORDINATED = "webster+tlsCoordinator"
POLICY_GREENS = "policy greens"        # the policy's rollout greens on Webster's cycle: a start of the search
BY_TOOL = "tlsCoordinator.py offsets"
BY_CORRIDOR = "a common cycle and green waves on each corridor"
BY_ACTUATION = "none: actuated greens, each signal running free"
CYCLE_FACTORS = (0.6, 0.8, 1.25)      # Webster's greens on other cycles, screened beside Webster's own
# a derived start (Webster's greens on another cycle or on fewer phases) over capacity at some lane by
# more than this and than Webster is not run (planner.design.capacity)
OVER_CAPACITY_X = 1.0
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
# the keep-back by approach delay runs the signals it puts back together once: the street and the
# plan it reads the approaches of are the screen's incumbent and a measured trial, memoised
APPROACH_KEEP_RUNS = 1


# a start made from Webster's: its name, each signal's cycle and each signal's greens by phase group
Derived = tuple[str, dict[str, int], dict[str, dict[str, float]]]


@dataclass
class Form:
    """How programs are built from cycles and greens: where the offsets come from, and the actuation
    the search has taken on (none: fixed time, coordinated)."""

    how: str = BY_TOOL
    max_factor: float = 0.0   # > 0: the greens are actuated up to this factor, and run free (no offsets)
    skip_mode: str = ""       # and greens may be passed over: IDLE those another phase also serves, EVERY all
    rest: bool = False        # and each green stays on while no other green's detectors call


@dataclass
class Best:
    """The best programs found so far, the trial that found them and their score."""

    name: str
    programs: Programs
    score: Score

    @property
    def cycles(self) -> dict[str, int]:
        return {s: p.cycle_s for s, p in self.programs.items()}

    @property
    def splits(self) -> dict[str, dict[str, float]]:
        return {s: {k: float(v) for k, v in greens(p).items()} for s, p in self.programs.items()}


class PeriodSearch:
    """The search of one period: its signals, corridors, design-hour vehicles and the probe that runs them."""

    def __init__(self, network: Network, district: District, signals: dict[str, Signal],
                 corridors: list[Corridor], vehicles: Path, flows: dict[str, float], probe: Probe,
                 work: Path, label: str, window: tuple[str, str] = ("00:00", "24:00")):
        self.network, self.district, self.signals, self.corridors = network, district, signals, corridors
        self.vehicles, self.flows, self.probe, self.work, self.label = vehicles, flows, probe, work, label
        self.settings = district.signal
        # the period's exclusive pedestrian intervals: left out where `walk_left_out` says, else always run
        self.walks = {s: (frozenset(g.name for g in sig.groups if g.is_walk),
                          walk_left_out(sig, self.settings, *window)) for s, sig in signals.items()}
        self.several = len(signals) > 1
        self.form = Form()
        self.guard = 0.0            # the max-queue guard, once the incumbent has run
        self._n = count()

    def build(self, cycles: dict[str, int], splits: dict[str, dict[str, float]], by: str | None = None,
              factor: float | None = None) -> Programs:
        """Programs from per-signal greens in the current form: a group without a green in `splits` is left out."""
        by = by or self.form.how
        factor = self.form.max_factor if factor is None else factor
        if by == BY_CORRIDOR:
            cycles = common_cycles(self.corridors, cycles)
        signals = self.signals
        progs = self.fixed_time(cycles, splits)
        if factor:
            progs = {s: actuated(signals[s], p, self.settings, factor, self.flows) for s, p in progs.items()}
            if self.form.skip_mode:
                every = self.form.skip_mode == EVERY
                progs = {s: skipping(signals[s], p, self.settings, every=every) for s, p in progs.items()}
            return {s: resting(signals[s], p) for s, p in progs.items()} if self.form.rest else progs
        if not self.several:
            return progs
        if by == BY_CORRIDOR:
            return coordinate(self.corridors, signals, progs)
        return coordinated(self.network, progs, self.vehicles, self.work / f"coord-{self.label}-{next(self._n)}",
                           self.district.timezone)

    def fixed_time(self, cycles: dict[str, int], splits: dict[str, dict[str, float]]) -> Programs:
        """Each signal's fixed-time program on its cycle and greens, before any offset is set."""
        signals = self.signals
        splits = {s: self._with_walks(s, sp) for s, sp in splits.items()}
        return {s: program(signals[s], "00:00", "24:00", splits[s], self.settings, cycle_s=cycles[s],
                           skip=frozenset(g.name for g in signals[s].groups) - set(splits[s])) for s in signals}

    def _with_walks(self, signal_id: str, split: dict[str, float]) -> dict[str, float]:
        """A signal's greens with its walk as the period needs it: no move or start decides that."""
        walks, left_out = self.walks[signal_id]
        return {**{g: v for g, v in split.items() if g not in left_out},
                **{w: split.get(w, 0.0) for w in walks - left_out}}

    def key(self, score: Score) -> tuple[float, float]:
        return rank(score, self.guard)

    def screen(self, web: Programs, coord: Programs, policy_splits: Mapping[str, dict[str, float]] | None,
               given: Mapping[str, Programs] | None = None) -> tuple[Score, Best]:
        """The incumbent and every start run once; the best start within the max-queue guard.

        Starts: Webster, Webster + tlsCoordinator, the corridors' green waves, the policy's greens on
        Webster's cycles (a signal without them keeps Webster's split), Webster's greens on other
        cycles and on the fewest phases that serve every movement, the `given` starts (the four-phase
        plans' programs with their own offsets, on a plain cross), and the street's own program."""
        signals = self.signals
        base_cycles = {s: p.cycle_s for s, p in web.items()}
        base_splits = {s: {k: float(v) for k, v in greens(p).items()} for s, p in web.items()}
        screen: list[tuple[str, Programs | None]] = [("incumbent", None), (WEBSTER, web)]
        if self.several:
            screen.append((COORDINATED, coord))
        if self.corridors:
            screen.append(("corridors", self.build(base_cycles, base_splits, BY_CORRIDOR)))
        if policy_splits:
            screen.append((POLICY_GREENS, self.build(base_cycles, {s: dict(policy_splits.get(s, sp))
                                                                   for s, sp in base_splits.items()})))
        derived: list[Derived] = [
            (f"cycle x{f}", {s: round(c * f) for s, c in base_cycles.items()}, base_splits) for f in CYCLE_FACTORS]
        # the fewest of the incumbent's phases that serve every movement, where that is fewer than all
        lean = {s: lean_structures(signals[s], sp, self.settings) for s, sp in base_splits.items()}
        for k in range(max((len(v) for v in lean.values()), default=0)):
            splits_k = {s: ({g: v for g, v in sp.items() if g not in lean[s][k]} if k < len(lean[s]) else sp)
                        for s, sp in base_splits.items()}
            need = {s: round(sum(sp.values()) + sum(signals[s].group(g).yellow_s + signals[s].group(g).all_red_s
                                                         for g in sp)) for s, sp in splits_k.items()}
            derived += [(f"fewer phases ({k + 1}), cycle x{f}",
                         {s: max(round(c * f), self.settings.min_cycle_s) for s, c in need.items()}, splits_k)
                        for f in (1.0, CYCLE_FACTORS[1])]
        screen += [(name, self.build(cyc, spl)) for name, cyc, spl in self.within_capacity(derived, web)]
        screen += [(name, progs) for name, progs in (given or {}).items()]
        scores = self.probe(screen)
        incumbent = scores[0]
        # only the first screen entry (the incumbent itself) has no programs
        starts = [Best(name, cast(Programs, progs), sc) for sc, (name, progs) in zip(scores[1:], screen[1:])]
        street = {s: street_program(sig) for s, sig in signals.items()}
        if not any(violations(p, signals[s], self.settings) for s, p in street.items()):
            starts.append(Best("incumbent", street, incumbent))   # a well-tuned street is searched around too
        # The verdict refuses a plan whose worst queue is over the incumbent's by more than the slack, so
        # the search keeps to that guard first and cuts delay second (on atlanta_1x5 Webster's -17 % came
        # with one approach's queue at 62 veh against the street's 38, and the plan was refused).
        self.guard = queue_guard(incumbent[1])
        best = min(starts, key=lambda b: self.key(b.score))
        if best.name == "corridors":   # the walk and the sampler go on from the corridors' coordination
            self.form.how = BY_CORRIDOR
        return incumbent, best

    def within_capacity(self, derived: list[Derived], web: Programs) -> list[Derived]:
        """The derived starts (name, cycles, greens) whose busiest lane is within its capacity in the
        design hour, or no more over it than under Webster's own programs: one that is not queues all
        hour, so it is not run, and the probe's log says why."""
        sat = self.settings.saturation_flow_vphpl
        webster = worst_saturation(self.signals, web, self.flows, sat)
        bar = max(OVER_CAPACITY_X, webster.x if webster else 0.0)
        kept = []
        for name, cycles, splits in derived:
            worst = worst_saturation(self.signals, self.fixed_time(cycles, splits), self.flows, sat)
            if worst is not None and worst.x > bar:
                self.probe.log.append({"period": self.label, "trial": name, "not_run": f"over capacity at {worst}"})
            else:
                kept.append((name, cycles, splits))
        return kept

    def actuate(self, start: Best) -> tuple[Best, list[tuple[str, Programs]]]:
        """The start's greens actuated (up to each factor, with phases skippable or not) where that
        measures better: the walk and the sampler then move the greens the controller starts from,
        and each maximum with them. Also the forms tried, which the walk need not run again."""
        signals, settings = self.signals, self.settings
        forms: list[tuple[str, Programs]] = []
        shapes: list[tuple[float, str]] = []
        for skip in ("", IDLE, EVERY):
            for f in MAX_GREEN_FACTORS:
                progs = {s: actuated(signals[s], replace(p, offset_s=0), settings, f, self.flows)
                         for s, p in start.programs.items()}
                if skip:
                    progs = {s: skipping(signals[s], p, settings, every=skip == EVERY) for s, p in progs.items()}
                if all(program_key(progs) != program_key(other) for _, other in forms):   # x3 is often x2
                    forms.append((f"{start.name}, {ACTUATED} up to x{f}" + (f", {skip}" if skip else ""), progs))
                    shapes.append((f, skip))
        scored = list(zip(self.probe(forms), shapes, forms))
        best = start
        improved = [(r, shape, form) for r, shape, form in scored if better(r, start.score, self.guard)]
        if improved:
            r, (self.form.max_factor, self.form.skip_mode), (name, progs) = min(improved, key=lambda x: self.key(x[0]))
            best = Best(name, progs, r)
            self.form.how = BY_ACTUATION
        # A form is a new controller, not a step: its worst queue may grow past a step's slack and stay
        # within the verdict's guard. One run's worst queue is a noisy count, so such a form is kept
        # when a second seed agrees (on RESCO's arterial4x4 every phase skippable measured 245 s with
        # a worst queue of 47 against the guard's 48, the form kept 269 s at 40).
        bold = boldest([r for r, _, _ in scored], best.score[0], self.guard)
        if bold is not None:
            r, shape, (name, progs) = scored[bold]
            r2, now2 = self.probe([(name, progs), (best.name, best.programs)], seed=self.probe.seed + 1)
            if boldest([mean_of(r, r2)], mean_of(best.score, now2)[0], self.guard) == 0:
                (self.form.max_factor, self.form.skip_mode), best = shape, Best(name, progs, r)
                self.form.how = BY_ACTUATION
        return best, forms

    def rest(self, best: Best, forms: list[tuple[str, Programs]], start_name: str) -> Best:
        """Resting in green, where that measures better: on random networks' 2- to 5-phase junctions
        with light traffic it cut the plan's time loss by 8-14 %."""
        rested = {s: resting(self.signals[s], p) for s, p in best.programs.items()}
        if program_key(rested) == program_key(best.programs):
            return best
        # judged on two seeds: resting moves every green's end, and one run's worst queue is a
        # noisy count (on random seed 11 it read 6 against 4 on the search's seed, 4.3 against
        # 4.3 over three, where resting cut the time loss from 31.3 s to 26.8 s)
        forms.append((f"{start_name}, {ACTUATED}, {RESTING}", rested))
        (r,) = self.probe([forms[-1]])
        r2, now2 = self.probe([forms[-1], (f"{start_name}, {ACTUATED}", best.programs)], seed=self.probe.seed + 1)
        if better(mean_of(r, r2), mean_of(best.score, now2), self.guard):
            self.form.rest = True
            return Best(forms[-1][0], rested, r)
        return best

    def walk(self, best: Best, seen: set, budget: int) -> tuple[Best, int]:
        """A pattern search from `best` within `budget` runs: network-wide moves first, then each busy
        signal's cycle, each green, and phases left out or brought back; its step sizes halve where no
        move helps. Returns the best and the runs it left."""
        signals = self.signals
        cycles, splits = best.cycles, best.splits
        cycle_step, green_step = 10, 4
        left = budget
        while left > 0:
            max_factor = self.form.max_factor
            # An actuated green that gaps out before its maximum runs as long whatever its nominal
            # length, so there the maximums' factor goes first
            specs: list[tuple[str, dict[str, int], dict[str, dict[str, float]], float]] = [
                (f"maximums x{r:g}", cycles, splits, max_factor * r) for r in MAX_FACTOR_STEPS if max_factor]
            for d in (cycle_step, -cycle_step):
                specs.append((f"all cycles {d:+d}", {s: c + d for s, c in cycles.items()}, splits, max_factor))
            if self.several:
                # the signals where the delay is: on RESCO's arterial4x4 (16 signals) a round moving every
                # signal spent the walk's budget at once, 8 of its 14 runs on signals whose actuated
                # greens never reached a maximum and measured what the unmoved plan did
                load, _ = signal_totals(self.probe.approaches(best.programs), self.network)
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
                    if g.name in sp and len(sp) > 1 and can_skip(signals[s], left_out | {g.name}, self.settings):
                        specs.append((f"{s} without {g.name}", cycles,
                                      {**splits, s: {k: v for k, v in sp.items() if k != g.name}}, max_factor))
                    elif g.name in left_out and can_skip(signals[s], left_out - {g.name}, self.settings):
                        specs.append((f"{s} with {g.name} again", cycles, {**splits, s: {**sp, g.name: 0.0}},
                                      max_factor))
            built: list[tuple[str, Programs, float]] = []
            for name, cyc, spl, fac in specs:
                if len(built) >= left:
                    break
                progs = self.build(cyc, spl, factor=fac)
                if program_key(progs) not in seen:   # a move the limits absorb would spend a run on nothing
                    seen.add(program_key(progs))
                    built.append((name, progs, fac))
            if not built:
                if cycle_step > 2 or green_step > 1:
                    cycle_step, green_step = max(2, cycle_step // 2), max(1, green_step // 2)
                    continue
                break
            results = self.probe([(name, progs) for name, progs, _ in built])
            left -= len(built)
            good = [(r, b) for r, b in zip(results, built) if better(r, best.score, self.guard)]
            if good:
                r, (name, progs, self.form.max_factor) = min(good, key=lambda x: self.key(x[0]))
                best = Best(name, progs, r)
                cycles, splits = best.cycles, best.splits
            elif cycle_step > 2 or green_step > 1:
                cycle_step, green_step = max(2, cycle_step // 2), max(1, green_step // 2)
            else:
                break
        return best, left

    def sample(self, best: Best, budget: int) -> Best:
        """The runs the walk did not need, on optuna's TPE sampler over the whole cycle range. A fixed
        third of them for it made the plan worse on 4 of the 6 shared networks at a budget of 24
        (benchmarks/plan_quality_networks.py): the walk's small steps are worth more than a few
        samples of the whole range."""
        tried: dict[str, Programs] = {}

        def evaluate(trials: Sequence[tuple[str, Cycles, Splits]]) -> list[Score]:
            for name, cyc, spl in trials:
                tried[name] = self.build(cyc, spl)
            return self.probe([(name, tried[name]) for name, _, _ in trials])

        found = tpe_search(self.signals, best.cycles, best.splits, best.score, evaluate, self.settings,
                           budget=budget, seed=self.district.planning.seeds[0], batch=2)
        return Best(found.name, tried[found.name], found.score) if found.name is not None else best


def search_period(network: Network, district: District, signals: dict[str, Signal], web: Programs,
                  coord: Programs, corridors: list[Corridor], vehicles: Path, flows: dict[str, float],
                  probe: Probe, budget: int, work: Path, label: str,
                  policy_splits: Mapping[str, dict[str, float]] | None = None,
                  window: tuple[str, str] = ("00:00", "24:00"), given: Mapping[str, Programs] | None = None
                  ) -> tuple[Programs, dict[str, str], str]:
    """The period's best programs found within `budget` design-hour runs, the signals kept, and how
    the offsets were set: by `tlsCoordinator.py`, or per corridor where the screen measured that better.
    `flows` are the design hour's vehicles per hour on each incoming lane; `policy_splits` a policy's
    greens per signal, screened on Webster's cycles; `window` the period, for its pedestrian interval;
    `given` more starts by name."""
    search = PeriodSearch(network, district, signals, corridors, vehicles, flows, probe, work, label, window)
    incumbent, start = search.screen(web, coord, policy_splits, given)
    best, forms = search.actuate(start)
    if search.form.how == BY_ACTUATION:
        best = search.rest(best, forms, start.name)
    # every program measured: the seed is fixed, so a second run tells nothing new
    seen = {program_key(best.programs), *(program_key(progs) for _, progs in forms)}
    per_signal_max, keep_runs = keep_back_runs(len(signals), budget - probe.runs)
    best, left = search.walk(best, seen, budget - probe.runs - keep_runs)
    if left > 0:
        best = search.sample(best, left)
    programs = dict(best.programs)
    kept = keep_where_better(signals, programs, best.score, incumbent, probe, network, per_signal_max)
    for s in kept:
        programs[s] = street_program(signals[s])
    return programs, kept, search.form.how


def keep_back_runs(n_signals: int, left: int) -> tuple[int, int]:
    """The keep-back's size limit for a run per signal and the runs it takes out of the period's budget.
    A run per signal (and one with the kept together) is spent only where the walk keeps at least
    as many runs beside it; else each signal's own approaches decide, in one run. On the sample
    district's 10 signals it took 10 runs a period more, after a screen that had spent a budget of 12."""
    if n_signals <= 1:
        return PER_SIGNAL_TRIALS_MAX, 0
    per_signal = n_signals + 1
    if n_signals <= PER_SIGNAL_TRIALS_MAX and left - per_signal >= per_signal:
        return PER_SIGNAL_TRIALS_MAX, per_signal
    return 0, APPROACH_KEEP_RUNS


def keep_where_better(signals: dict[str, Signal], best: Programs, score: Score,
                       incumbent: Score, probe: Probe, network: Network,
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
    trials = [(f"{s} on its incumbent", {**best, s: street_program(signals[s])}) for s in signals]
    results = probe(trials)
    kept_back = {s: r for s, r in zip(signals, results) if no_worse(r, score)}
    if not kept_back:
        return {}
    together = {**best, **{s: street_program(signals[s]) for s in kept_back}}
    (both,) = probe([("kept together", together)])
    if both[0] >= score[0] and len(kept_back) > 1:   # together they do not help: keep only the best one
        s = min(kept_back, key=lambda k: kept_back[k][0])
        kept_back = {s: kept_back[s]}
    return {s: f"with its current program the network measured {r[0]:.1f} s mean delay, with its "
               f"retiming {score[0]:.1f} s" for s, r in kept_back.items()}


def street_program(sig: Signal) -> PeriodProgram:
    """The street's program as the search runs it: one program all day."""
    return whole_day(incumbent_program(sig, "00:00", "24:00"))


def _kept_by_approach_delay(signals: dict[str, Signal], best: Programs, score: Score,
                            probe: Probe, network: Network) -> dict[str, str]:
    """The signals whose own approaches ran with less control delay on the street's programs than
    on the plan, put back together, where that run measures local than the plan: at most three
    runs whatever the size of the network (a run per signal made a 196-signal grid's search
    quadratic), one where the search has run the street and the plan on its seed already."""
    (_, on_street), (_, on_plan) = probe.run([("incumbent, per approach", None), ("plan, per approach", best)])
    street, plan = _delay_per_signal(on_street, network), _delay_per_signal(on_plan, network)
    local = {s for s in signals if s in street and s in plan and street[s] < plan[s] * (1 - LOCAL_GAIN)}
    if not local:
        return {}
    together = {**best, **{s: street_program(signals[s]) for s in local}}
    (both,) = probe([(f"{len(local)} signals kept together", together)])
    if not no_worse(both, score):
        return {}
    return {s: f"its approaches measured {street[s]:.1f} s mean control delay on its current program "
               f"against {plan[s]:.1f} s retimed, and the network {both[0]:.1f} s mean delay with the "
               f"{len(local)} such signals kept against {score[0]:.1f} s" for s in sorted(local)}


def signal_totals(approaches: list[dict], network: Network) -> tuple[dict[str, float], dict[str, int]]:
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
    delay, vehicles = signal_totals(approaches, network)
    return {s: delay[s] / n for s, n in vehicles.items() if n > 0}


def _shift(split: dict[str, float], group: str, d: float) -> dict[str, float]:
    """`d` seconds more green for one group, taken from (or given to) the others in proportion."""
    others = {k: v for k, v in split.items() if k != group}
    total = sum(others.values()) or 1.0
    out = {k: max(0.0, v - d * v / total) for k, v in others.items()}
    out[group] = max(0.0, split[group] + d)
    return out
