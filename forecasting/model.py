"""The day-ahead forecast: one global LightGBM model per quantile over every series of a district.

Training rows are the history's own days, each built from the days before it only, exactly as
the target day is built from the whole history: what the model learns is what it will see.
P10/P50/P90 come from quantile objectives; they are sorted per row so P10 <= P50 <= P90.
"""

from __future__ import annotations

import datetime as dt
import time
from dataclasses import asdict, dataclass, field
from typing import cast

import lightgbm as lgb
import numpy as np
import pandas as pd

from forecasting.cube import Cube, PlainLocale, from_cube, local_day_and_slot, to_cube
from forecasting.features import FEATURES, Calendar, Graph, day_features, holiday_calendar
from pipeline.errors import UserError
from pipeline.schema import KEYS

QUANTILES = {"p10": 0.1, "p50": 0.5, "p90": 0.9}
MIN_PAST_DAYS = 7           # training days need a week behind them for the weekly lag
NUM_THREADS = 2


def lgb_params(alpha: float, n_rows: int) -> dict:
    """Quantile-regression settings; leaves shrink on small tables so a single series still fits."""
    # at least 40 rows a leaf: a single hourly series has ~550 training rows, and smaller
    # leaves fit its day-to-day noise rather than its profile
    return {"objective": "quantile", "alpha": alpha, "learning_rate": 0.08, "num_leaves": 31,
            "min_data_in_leaf": int(np.clip(n_rows // 100, 40, 200)), "feature_fraction": 0.9,
            "bagging_fraction": 0.8, "bagging_freq": 1, "max_bin": 127, "lambda_l2": 1.0,
            "num_threads": NUM_THREADS, "verbose": -1, "seed": 7, "deterministic": True}


ROUNDS = 150
MAX_TRAIN_ROWS = 45_000
CAL_DAYS = 7                # at most this many last training days held out to calibrate the band and blend
CAL_ROWS = 22_500
BLENDS = (0.0, 0.25, 0.5, 0.75, 1.0)   # candidate weights of the trees' P50 against the level


@dataclass
class History:
    """The history laid out for forecasting one target day: the cube up to the day before."""

    cube: Cube
    graph: Graph
    holidays: Calendar
    categories: dict[str, list[str]]
    target: dt.date

    @classmethod
    def build(cls, history: pd.DataFrame, target: dt.date, district=None, network=None) -> History:
        """Keep only local days before `target` (day-ahead honesty), up to the day before it."""
        loc = district or PlainLocale()
        if history.empty:
            raise UserError(f"no history before {target} to forecast from")
        interval_s = int(history["interval_s"].iloc[0])
        day, _ = local_day_and_slot(history["interval_start"], loc.timezone, interval_s)
        history = history[(day < target).to_numpy()]
        if history.empty:
            raise UserError(f"no history before {target} to forecast from")
        first = min(local_day_and_slot(history["interval_start"], loc.timezone, interval_s)[0])
        days = [first + dt.timedelta(days=i) for i in range((target - first).days)]
        cube = to_cube(history, loc.timezone, days=days)
        categories = {k: sorted(cube.keys[k].astype(str).unique()) for k in KEYS}
        graph = Graph.of(cube.keys, network, getattr(loc, "neighbours", ()))
        return cls(cube, graph, holiday_calendar(loc.country, days + [target]), categories, target)

    def features(self, day_pos: int) -> pd.DataFrame:
        day = self.cube.days[day_pos] if day_pos < len(self.cube.days) else self.target
        return day_features(self.cube, day_pos, day, self.holidays, self.graph, self.categories)

    def training_rows(self) -> tuple[pd.DataFrame, np.ndarray, np.ndarray]:
        """Feature rows, measured targets and day positions for every day with days before it."""
        n = len(self.cube.days)
        first = MIN_PAST_DAYS if n > MIN_PAST_DAYS + 2 else 1
        xs, ys, ds = [], [], []
        for d in range(first, n):
            y = self.cube.values[:, d].reshape(-1)
            keep = ~np.isnan(y) & ~self.cube.imputed[:, d].reshape(-1)   # learn from measurements only
            if keep.any():
                xs.append(self.features(d)[keep])
                ys.append(y[keep])
                ds.append(np.full(int(keep.sum()), d))
        if not xs:
            raise UserError("history too short to train on: need at least two days of counts")
        return pd.concat(xs, ignore_index=True), np.concatenate(ys), np.concatenate(ds)


LEVEL_FEATURES = ("daytype_weekday_smooth", "daytype_weekday_mean", "weekday_mean", "daytype_mean", "slot_mean_7d",
                  "lag_1d")
LEVEL_CANDIDATES = ("daytype_weekday_smooth", "daytype_weekday_median", "daytype_smooth",
                    "daytype_midweek_median", "median_mix", "district_profile",
                    "district_daytype_profile", "district_mix")
PERSISTENCE = (0.0, 0.2, 0.4, 0.6)   # candidate exponents of yesterday's busy-or-slow factor
# the series' own, the district's (less noisy) and the neighbouring roads' (without the series'
# own count noise): yesterday's, or the last week's drift from the usual
FACTORS = ("yesterday_vs_usual", "district_yesterday_vs_usual", "near_yesterday_vs_usual", "near_recent_vs_profile")
ANOMALY_CLIP = (0.75, 1.35)          # a day far off its usual (an outage, a storm) moves the level no further


@dataclass(frozen=True)
class Level:
    """Which profile a row's level is read from, and how much of yesterday's deviation from its
    usual total carries into today (weather spells, school terms and roadworks last days)."""

    base: str = LEVEL_FEATURES[0]
    persistence: float = 0.0
    factor: str = "yesterday_vs_usual"   # one of FACTORS


def level(x: pd.DataFrame, how: Level = Level()) -> np.ndarray:
    """Each row's usual level: the `how.base` profile where known, else the first known of the
    day-type/weekday profiles, scaled by yesterday's factor to the power `how.persistence`,
    plus one vehicle.

    The model predicts quantiles of count / level with weight level: by homogeneity of the
    pinball loss that is the same loss on counts, but one tree then fits every movement's
    volume at once, and a short history degrades towards the profile instead of noise.
    """
    base = np.full(len(x), np.nan)
    for name in (how.base, *LEVEL_FEATURES):
        base = np.where(np.isnan(base), x[name].to_numpy(dtype=float), base)
    if how.persistence:
        factor = np.clip(np.nan_to_num(x[how.factor].to_numpy(dtype=float), nan=1.0), *ANOMALY_CLIP)
        base = base * factor ** how.persistence
    return np.nan_to_num(base) + 1.0


def pick_level(x: pd.DataFrame, y: np.ndarray) -> Level:
    """The candidate profile and persistence with the lowest absolute error on the training days
    themselves: which is best (the weekday mean, its median against odd days, the whole day type
    pooling more days; whether yesterday's deviation lasts) depends on the data, and every
    training row is built from the days before it only."""
    errors = {how: np.abs(level(x, how) - 1.0 - y).sum()
              for how in (Level(b, p, f) for b in LEVEL_CANDIDATES for p in PERSISTENCE for f in FACTORS
                          if p or f == FACTORS[0])}
    return min(errors, key=lambda k: errors[k])


def _subsample(n: int, cap: int) -> np.ndarray:
    """At most `cap` row positions, drawn once and reproducibly (a sixth of 30 days x 120 series
    already pins down every leaf: on the sample district 45k rows forecast as well as 60k, and
    the quantile trees' cost grows with rows)."""
    if n <= cap:
        return np.arange(n)
    return np.sort(np.random.default_rng(7).choice(n, cap, replace=False))


# counts the trees also read relative to the row's level: the target is count / level, so "last
# week ran 10 % over the level" is one split for every movement instead of one per volume
RELATIVE = ("lag_1d", "lag_7d", "lag_14d", "weekday_last3", "weekday_median", "daytype_weekday_smooth",
            "daytype_smooth", "district_profile", "district_daytype_profile")


def _inputs(x: pd.DataFrame, scale: np.ndarray) -> pd.DataFrame:
    """The model's input table: the declared features and the RELATIVE ones over the level."""
    rel = {f"{n}_vs_level": x[n].to_numpy(dtype=float) / scale for n in RELATIVE}
    return pd.concat([x[FEATURES], pd.DataFrame(rel, index=x.index)], axis=1)


def _boost(x: pd.DataFrame, y: np.ndarray, quantiles: dict[str, float], base: Level) -> dict[str, lgb.Booster]:
    scale = level(x, base)
    data = lgb.Dataset(_inputs(x, scale), y / scale, weight=scale, init_score=np.ones(len(y)),
                       categorical_feature=KEYS, free_raw_data=False, params={"max_bin": 127, "verbose": -1})
    return {name: lgb.train(lgb_params(alpha, len(y)), data, num_boost_round=ROUNDS)   # one binned dataset
            for name, alpha in quantiles.items()}


def _raw_quantiles(boosters: dict[str, lgb.Booster], x: pd.DataFrame, base: Level) -> dict[str, np.ndarray]:
    scale = level(x, base)
    # Booster.predict on a frame gives an array (its annotation also allows sparse-matrix lists)
    return {n: (1.0 + cast(np.ndarray, b.predict(_inputs(x, scale), num_threads=NUM_THREADS))) * scale
            for n, b in boosters.items()}


@dataclass
class QuantileModel:
    """Three LightGBM boosters (P10, P50, P90) over the same global feature table, with the
    P10/P90 band conformally calibrated on the last training days (conformalised quantile
    regression): in-sample quantile trees are too sure of themselves on short histories."""

    boosters: dict[str, lgb.Booster] = field(default_factory=dict)
    widen: dict[str, float] = field(default_factory=lambda: {"p10": 0.0, "p90": 0.0})
    train_s: float = 0.0         # wall seconds
    train_cpu_s: float = 0.0     # CPU seconds of this process: comparable on a busy machine
    n_rows: int = 0
    blend: float = 0.5           # P50 = blend x trees + (1 - blend) x level, picked on the calibration days
    base: Level = field(default_factory=Level)   # the level's profile and persistence, picked on the training days

    def fit(self, x: pd.DataFrame, y: np.ndarray, day: np.ndarray) -> QuantileModel:
        t0, c0 = time.perf_counter(), time.process_time()
        keep = _subsample(len(y), MAX_TRAIN_ROWS)
        x, y, day = x.iloc[keep], y[keep], day[keep]
        self.base = pick_level(x, y)
        self.boosters = _boost(x, y, QUANTILES, self.base)
        days = np.unique(day)
        n_cal = min(CAL_DAYS, len(days) // 3)   # a third of short histories, so they are calibrated too
        if n_cal >= 2:
            cal = day >= days[-n_cal]
            early = np.flatnonzero(~cal)[_subsample(int((~cal).sum()), CAL_ROWS)]
            aux = _boost(x.iloc[early], y[early], QUANTILES, self.base)
            q, scale = _raw_quantiles(aux, x[cal], self.base), level(x[cal], self.base)
            # how far to trust the trees' P50 over the level: on a single series they mostly add noise
            err = {w: np.abs(w * q["p50"] + (1 - w) * (scale - 1.0) - y[cal]).sum() for w in BLENDS}
            self.blend = min(err, key=lambda k: err[k])
            # symmetric split-conformal score for the two-sided 80 % band, relative to the level so
            # busy and quiet rows share it (one-sided 90 % scores each undercover their union)
            score = np.maximum(q["p10"] - y[cal], y[cal] - q["p90"]) / scale
            width = float(np.quantile(score, min(1.0, 0.8 * (1 + 1 / len(score)))))
            self.widen = {"p10": width, "p90": width}
        self.train_s, self.train_cpu_s = time.perf_counter() - t0, time.process_time() - c0
        self.n_rows = len(y)
        return self

    def predict(self, x: pd.DataFrame) -> dict[str, np.ndarray]:
        """Quantiles per row, non-negative and sorted so P10 <= P50 <= P90."""
        q, scale = _raw_quantiles(self.boosters, x, self.base), level(x, self.base)
        q["p50"] = self.blend * q["p50"] + (1 - self.blend) * (scale - 1.0)
        q["p10"] = q["p10"] - self.widen["p10"] * scale
        q["p90"] = q["p90"] + self.widen["p90"] * scale
        out = np.sort(np.maximum(np.stack([q[n] for n in QUANTILES]), 0.0), axis=0)
        return dict(zip(QUANTILES, out))


def forecast_frame(hist: History, planes: dict[str, np.ndarray]) -> pd.DataFrame:
    """The Forecast contract for the target day from [S, T] quantile planes."""
    day_cube = Cube(hist.cube.keys, [hist.target], hist.cube.interval_s, hist.cube.timezone,
                    np.empty((len(hist.cube.keys), 1, hist.cube.slots)),
                    np.zeros((len(hist.cube.keys), 1, hist.cube.slots), dtype=bool))
    out = from_cube(day_cube, planes, day_index=0)
    return out[[*KEYS, "interval_start", "interval_s", *QUANTILES]]


def forecast_day(history: pd.DataFrame, target_date: dt.date, district=None, network=None) -> pd.DataFrame:
    """Forecast P10/P50/P90 for every key and interval of the local target day from days before it."""
    hist = History.build(history, target_date, district, network)
    x, y, day = hist.training_rows()
    model = QuantileModel().fit(x, y, day)
    q = model.predict(hist.features(len(hist.cube.days)))
    S, T = len(hist.cube.keys), hist.cube.slots
    out = forecast_frame(hist, {k: v.reshape(S, T) for k, v in q.items()})
    out.attrs.update(train_s=model.train_s, train_cpu_s=model.train_cpu_s, train_rows=model.n_rows,
                     level=asdict(model.base), blend=model.blend)   # plain values: parquet keeps attrs as JSON
    return out
