"""Paired seeds: the plan and the incumbent run on the same seeds and routes, compared seed by seed.

SUMO's seed draws the drivers' behaviour and departures; one draw can hide a jam or invent a
gain. Each seed's difference (candidate minus incumbent, same seed and demand) removes what the
two runs share, and the differences' 95 % interval (Student t over the seeds) says how far the
mean difference can be trusted. The verdict and the report read the same figures from here.
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Mapping
from dataclasses import dataclass
from statistics import fmean, stdev
from typing import Any

CONFIDENCE = 0.95


@dataclass(frozen=True)
class SeedPair:
    """One seed's figure under the candidate and the incumbent."""

    seed: int
    candidate: float
    incumbent: float

    @property
    def diff(self) -> float:
        """Candidate minus incumbent: below zero is less of the metric under the candidate."""
        return self.candidate - self.incumbent


@dataclass(frozen=True)
class Paired:
    """A metric at one demand level over the seeds both variants ran."""

    metric: str
    demand: str
    pairs: tuple[SeedPair, ...]

    @property
    def n(self) -> int:
        return len(self.pairs)

    @property
    def mean_diff(self) -> float | None:
        return fmean(p.diff for p in self.pairs) if self.pairs else None

    @property
    def mean_incumbent(self) -> float | None:
        return fmean(p.incumbent for p in self.pairs) if self.pairs else None

    @property
    def mean_candidate(self) -> float | None:
        return fmean(p.candidate for p in self.pairs) if self.pairs else None

    @property
    def ci95(self) -> tuple[float, float] | None:
        """The mean difference's 95 % interval, Student t with n - 1 degrees of freedom; None on one seed
        (one difference says nothing of its spread)."""
        if self.n < 2:
            return None
        from scipy.stats import t
        half = float(t.ppf(0.5 + CONFIDENCE / 2, self.n - 1)) * stdev(p.diff for p in self.pairs) / math.sqrt(self.n)
        mean = self.mean_diff
        assert mean is not None
        return mean - half, mean + half

    def to_dict(self) -> dict[str, Any]:
        """As verdict.json and the report keep it."""
        return {"metric": self.metric, "demand": self.demand, "n": self.n,
                "seeds": [{"seed": p.seed, "candidate": p.candidate, "incumbent": p.incumbent, "diff": p.diff}
                          for p in self.pairs],
                "mean_diff": self.mean_diff, "ci95": list(self.ci95) if self.ci95 else None}


def _number(value: Any) -> float | None:
    return float(value) if isinstance(value, (int, float)) and not isinstance(value, bool) else None


def paired(rows: Iterable[Mapping[str, Any]], metric: str, demand: str, candidate: str = "candidate",
           baseline: str = "incumbent") -> Paired:
    """The metric's pairs at `demand`: the seeds on which both variants reported it, in seed order."""
    by: dict[str, dict[Any, float]] = {candidate: {}, baseline: {}}
    for r in rows:
        value = _number(r.get(metric))
        if r.get("demand") == demand and r.get("variant") in by and value is not None:
            by[str(r["variant"])][r.get("seed")] = value
    common = sorted(set(by[candidate]) & set(by[baseline]), key=lambda s: (str(type(s)), s))
    return Paired(metric, demand, tuple(SeedPair(s, by[candidate][s], by[baseline][s]) for s in common))
