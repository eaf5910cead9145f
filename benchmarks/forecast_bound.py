"""How far the PeMS district's history can take a day-ahead forecast: profiles that see every day.

`benchmarks/forecast_accuracy.py` scores the model on the 15 weekdays of the PeMS test month,
each forecast from the 30 calendar days before it (13 to 16 days with data). This script scores,
on the same days with the same backtest (same exclusions, same fallbacks, same metric), profiles
that break that rule on purpose: each is built from every other day of the train and test files,
the days after the target included (41 days, about three times the history a forecast has). They
are bounds, not forecasters: what a 15-minute profile could reach with far more data, against
the goals' WAPE (0.90 x the same-weekday mean, 0.80 x seasonal naive).

    .venv/bin/python benchmarks/forecast_bound.py [--model]

Profiles (each 15-minute slot smoothed a quarter into its neighbours, as the model's are):
- `own_weekday`: the detector's own mean of the same weekday;
- `district_weekday`, `district_daytype`, `district_weekdays`: the district's mean of complete
  detectors (those with every day good) on the same weekday, on the same day type (Monday;
  Tuesday to Thursday; Friday) or on every weekday, times the detector's share of it;
- `district_daytype_day_total`: the day-type profile scaled to the target day's own measured total
  of the detector, the one thing about the day a profile cannot know: if it barely helps, the
  error left is the day's shape, not its level.
`--model` also runs the model (about 3 minutes) for its figure beside them.

`--data aarhus` does the same on the Aarhus Bluetooth segments (its last 14 days, each profile
from every other day of the 60, the future included). Those segments do not count one stream,
so the profiles are each segment's own (`own_weekday`, `own_daytype`, and `own_daytype_day_total`
told the day's own total); and a count there is a sample of the traffic (vehicles re-identified
at both ends), a few dozen a quarter hour, so `counting_noise` is the WAPE a forecaster would
still make if it knew each slot's expected count exactly (`own_daytype_day_total`'s), the
counts being Poisson about it: E|Y - m| / m. What the model misses beyond that is the model's,
or the days'; what the bounds reach at most is what the data allows.
"""

from __future__ import annotations

import argparse
import datetime as dt
import sys
from collections.abc import Callable

import numpy as np
import pandas as pd
from forecast_accuracy import BACKTEST_DAYS, GOALS, aarhus, pems_detectors
from scipy.special import gammaln

import forecasting  # noqa: F401  (sets the OpenMP wait policy before LightGBM loads)
from forecasting.backtest import backtest
from forecasting.baselines import BASELINES
from forecasting.cube import PlainLocale, day_intervals, local_day_and_slot
from forecasting.features import quarter_neighbours
from forecasting.quality import check_and_repair
from pipeline.schema import KEYS

PEMS_LOCALE = PlainLocale("UTC", "US")
DAY_TYPE = {0: "mon", 1: "midweek", 2: "midweek", 3: "midweek", 4: "fri", 5: "sat", 6: "sun"}
SAMES: dict[str, Callable[[dt.date, dt.date], bool]] = {
    "weekday": lambda a, b: a.weekday() == b.weekday(),
    "daytype": lambda a, b: DAY_TYPE[a.weekday()] == DAY_TYPE[b.weekday()],
    "weekdays": lambda a, b: a.weekday() < 5 and b.weekday() < 5,
}


def _profiles(counts: pd.DataFrame, locale: PlainLocale) -> tuple[pd.DataFrame, pd.DataFrame]:
    """Good counts per (series, local day) x slot, and the complete detectors' sum per day x slot."""
    repaired, _ = check_and_repair(counts, locale, max_unusable_share=1.0)
    good = repaired[repaired["quality"] == "ok"]
    t = good["interval_start"].dt.tz_convert(locale.timezone)
    good = good.assign(day=t.dt.date, slot=t.dt.hour * 4 + t.dt.minute // 15)
    wide = good.pivot_table(index=["intersection_id", "day"], columns="slot", values="count")
    days = sorted(good["day"].unique())
    per_series = wide.notna().all(axis=1).groupby(level=0).sum()
    complete = per_series[per_series == len(days)].index
    district = wide.loc[list(complete)].groupby(level="day").sum(min_count=1)
    return wide, district


def bound(counts: pd.DataFrame, same: str, shaped: bool, day_total: bool = False,
          locale: PlainLocale = PEMS_LOCALE):
    """A forecaster with the backtest's interface that reads every other day of the whole file;
    with `day_total`, its profile is also scaled to the target day's own measured total."""
    wide, district = _profiles(counts, locale)
    match = SAMES[same]

    def forecast(history: pd.DataFrame, target: dt.date, district_cfg=None, network=None) -> pd.DataFrame:
        days = [d for d in district.index if d != target and match(d, target)]
        rows = []
        for series in wide.index.get_level_values(0).unique():
            own = wide.loc[series].drop(index=target, errors="ignore")
            own = own[[match(d, target) for d in own.index]].dropna(how="all")
            if own.empty:
                continue
            if shaped:
                share = np.nansum(own.to_numpy()) / np.nansum(district.loc[own.index].to_numpy())
                plane = share * np.nanmean(quarter_neighbours(district.loc[days].to_numpy(float)), axis=0)
            else:
                plane = np.nanmean(quarter_neighbours(own.to_numpy(float)), axis=0)
            if day_total and (series, target) in wide.index:
                seen = wide.loc[(series, target)].to_numpy(float)
                plane = plane * np.nansum(seen) / np.nansum(np.where(np.isnan(seen), np.nan, plane))
            # a clock-change day has 92 or 100 intervals: each reads the slot of its local time
            plane = plane[_slots(target, locale.timezone)]
            rows.append(pd.DataFrame({"intersection_id": series, "approach": "-", "movement": "-",
                                      "interval_start": day_intervals(target, locale.timezone, 900),
                                      "interval_s": 900, "p10": plane, "p50": plane, "p90": plane}))
        return pd.concat(rows, ignore_index=True)[[*KEYS, "interval_start", "interval_s", "p10", "p50", "p90"]]
    return forecast


def _slots(day: dt.date, timezone: str) -> np.ndarray:
    return local_day_and_slot(pd.Series(day_intervals(day, timezone, 900)), timezone, 900)[1]


def counting_noise(m: np.ndarray) -> np.ndarray:
    """E|Y - m| for Y Poisson with mean m: 2 e^-m m^(k+1) / k!, k = floor(m) (0 where m is 0)."""
    m = np.asarray(m, dtype=float)
    k = np.floor(m)
    with np.errstate(divide="ignore"):
        return np.where(m > 0, 2 * np.exp(-m + (k + 1) * np.log(np.where(m > 0, m, 1.0)) - gammaln(k + 1)), 0.0)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--model", action="store_true", help="also run the model (about 3 minutes)")
    ap.add_argument("--data", choices=("pems_detectors", "aarhus"), default="pems_detectors")
    args = ap.parse_args(argv)
    if args.data == "aarhus":
        return aarhus_bound(args.model)
    loaded, why = pems_detectors()
    if loaded is None:
        print(f"skipped: {why}")
        return 0
    counts, locale, network = loaded
    forecasters = {**({"model": None} if args.model else {}),
                   "weekday_mean": BASELINES["weekday_mean"], "seasonal_naive": BASELINES["seasonal_naive"],
                   "own_weekday": bound(counts, "weekday", shaped=False),
                   **{f"district_{s}": bound(counts, s, shaped=True) for s in SAMES},
                   "district_daytype_day_total": bound(counts, "daytype", shaped=True, day_total=True)}
    if args.model:
        from forecasting.model import forecast_day
        forecasters["model"] = forecast_day
    r = backtest(counts, locale, network, days=BACKTEST_DAYS["pems_detectors"], history_days=30,
                 forecasters=forecasters)
    _print(r, "pems_detectors")
    return 0


def _print(r: dict, name: str, extra: dict[str, float] | None = None) -> None:
    wape = {n: m["wape"] for n, m in r["models"].items()} | (extra or {})
    goal = {"vs_weekday_mean": GOALS["vs_weekday_mean"] * wape["weekday_mean"],
            "vs_seasonal_naive": GOALS["vs_seasonal_naive"] * wape["seasonal_naive"]}
    print(f"{name}: {r['first_day']}..{r['last_day']} ({len(r['days'])} days), metrics cover "
          f"{r['metrics_cover']['series']} of {r['series']} series; not scored, flagged faulty: "
          f"{r['unscored']['rows']} intervals ({', '.join(r['unscored']['checks'])})")
    print(f"  goal WAPE: <= {goal['vs_weekday_mean']:.4f} (0.90 x weekday mean), "
          f"<= {goal['vs_seasonal_naive']:.4f} (0.80 x seasonal naive)")
    for name, w in wape.items():
        kind = ("30 days before" if name in ("model", *BASELINES) else "floor, the slot's mean known"
                if name in (extra or {}) else "bound, every other day")
        print(f"  {name:26s} WAPE {w:.4f}  x weekday mean {w / wape['weekday_mean']:.3f}  "
              f"x seasonal naive {w / wape['seasonal_naive']:.3f}  ({kind})")


def aarhus_bound(with_model: bool) -> int:
    """The Aarhus segments' bounds and counting-noise floor on the benchmark's test fortnight."""
    loaded, why = aarhus()
    if loaded is None:
        print(f"skipped: {why}")
        return 0
    counts, locale, network = loaded
    oracle = bound(counts, "daytype", shaped=False, day_total=True, locale=locale)
    forecasters = {**({"model": None} if with_model else {}),
                   "weekday_mean": BASELINES["weekday_mean"], "seasonal_naive": BASELINES["seasonal_naive"],
                   "own_weekday": bound(counts, "weekday", shaped=False, locale=locale),
                   "own_daytype": bound(counts, "daytype", shaped=False, locale=locale),
                   "own_daytype_day_total": oracle}
    if with_model:
        from forecasting.model import forecast_day
        forecasters["model"] = forecast_day
    days = BACKTEST_DAYS["aarhus"]
    r = backtest(counts, locale, network, days=days, history_days=30, forecasters=forecasters)
    # the floor on the same scored cells: the oracle's expected count against Poisson noise about it
    noise, mean = 0.0, 0.0
    scored = set(r["days"])
    wide, _ = _profiles(counts, locale)
    for target in sorted(scored):
        day = dt.date.fromisoformat(target)
        fc = oracle(counts, day)
        _, slot = local_day_and_slot(fc["interval_start"], locale.timezone, 900)
        for series, g in fc.groupby("intersection_id"):
            if (series, day) not in wide.index:
                continue
            seen = wide.loc[(series, day)].to_numpy(float)[slot[g.index]]
            m = g["p50"].to_numpy(float)[~np.isnan(seen)]
            noise += float(counting_noise(m).sum())
            mean += float(m.sum())
    _print(r, "aarhus", {"counting_noise": noise / max(mean, 1e-9)})
    return 0


if __name__ == "__main__":
    sys.exit(main())
