"""Cycle and splits searched with optuna's TPE sampler over the whole allowed cycle range.

The pattern search of `incumbent_search` walks from the best candidate in small steps and stops
where no step helps; a run budget left then goes here, to a sampler that also tries cycles and
splits far from where the walk ended. The first trial is the walk's result, so the search only
replaces it with a trial that measured better under the same queue guard.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass

from pipeline.district import SignalSettings
from pipeline.signals import Signal
from planner.design.retiming import min_greens
from planner.search.rules import MIN_GAIN, QUEUE_SLACK, Score

Cycles = dict[str, int]
Splits = dict[str, dict[str, float]]
SPREAD_S = 100.0                       # a green's weight 1.0 asks for this much above its minimum


@dataclass(frozen=True)
class Found:
    """The best trial (None: the start stays): its score, cycles and greens, and the runs spent."""

    name: str | None
    score: Score
    cycles: Cycles
    splits: Splits
    runs: int


def _start_weights(sig: Signal, greens: Mapping[str, float], settings: SignalSettings) -> dict[str, float]:
    """Weights that give back `greens` on their own cycle: each green's share above its minimum."""
    mins = min_greens(sig, settings)
    extra = {g: max(0.0, float(v) - mins[g]) for g, v in greens.items()}
    top = max(extra.values(), default=0.0) or 1.0
    return {g: round(v / top, 4) for g, v in extra.items()}


def tpe_search(signals: Mapping[str, Signal], cycles: Cycles, splits: Splits, score: Score,
               evaluate: Callable[[Sequence[tuple[str, Cycles, Splits]]], list[Score]],
               settings: SignalSettings, *, budget: int, seed: int, batch: int = 2) -> Found:
    """Spend up to `budget` runs on TPE trials around and beyond (`cycles`, `splits`), measured `score`.

    `evaluate` runs a batch of named trials and returns their scores in order (a batch is what the
    workers run at once). A trial replaces the start only if it cuts mean delay by `rules.MIN_GAIN` and
    keeps the worst queue within `rules.QUEUE_SLACK` of the start's.
    """
    import optuna

    optuna.logging.set_verbosity(optuna.logging.WARNING)
    lo, hi = settings.min_cycle_s, settings.max_cycle_s
    sampler = optuna.samplers.TPESampler(seed=seed, n_startup_trials=max(2, min(8, budget // 3)),
                                         constant_liar=True, multivariate=True)
    study = optuna.create_study(direction="minimize", sampler=sampler)
    start: dict[str, float] = {}
    for s, sig in signals.items():
        start[f"cycle:{s}"] = min(hi, max(lo, cycles[s]))
        for g, w in _start_weights(sig, splits[s], settings).items():
            start[f"green:{s}:{g}"] = w
    study.enqueue_trial(start)
    best_name, best_score, best_cycles, best_splits = None, score, cycles, splits
    runs = 0
    while runs < budget:
        asked = [study.ask() for _ in range(min(batch, budget - runs))]
        trials = [(f"tpe {t.number}", *_suggest(t, signals, splits, settings, lo, hi)) for t in asked]
        results = evaluate(trials)
        runs += len(trials)
        for t, (name, cyc, spl), (delay, queue) in zip(asked, trials, results):
            guarded = queue <= score[1] * (1 + QUEUE_SLACK)
            study.tell(t, delay if guarded else delay * 2)   # a queue over the guard is a poor trial
            if guarded and delay < best_score[0] * (1 - MIN_GAIN):
                best_name, best_score, best_cycles, best_splits = name, Score(delay, queue), cyc, spl
    return Found(best_name, best_score, best_cycles, best_splits, runs)


def _suggest(trial, signals: Mapping[str, Signal], splits: Splits, settings: SignalSettings,
             lo: int, hi: int) -> tuple[Cycles, Splits]:
    """One trial's cycles and greens: each signal keeps its groups (phases left out stay out)."""
    cycles: Cycles = {}
    greens: Splits = {}
    for s, sig in signals.items():
        cycles[s] = trial.suggest_int(f"cycle:{s}", lo, hi)
        mins = min_greens(sig, settings)
        greens[s] = {g: mins[g] + SPREAD_S * trial.suggest_float(f"green:{s}:{g}", 0.0, 1.0) for g in splits[s]}
    return cycles, greens
