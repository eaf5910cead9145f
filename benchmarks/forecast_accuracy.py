"""Forecast accuracy benchmark: the model against its baselines on the bundled and real data.

Prints, per data set, the WAPE of the model and of each baseline, the model's WAPE ratios to
them, P10-P90 coverage, the longest training time and the process's peak memory, and checks
the product goals: WAPE <= 0.80 x seasonal naive and <= 0.90 x same-weekday mean, coverage
75-85 %, training <= 20 s. Real data is read from ../shared/data/real when it is there.

    .venv/bin/python benchmarks/forecast_accuracy.py [--days N] [--only NAME ...]

`i94_hourly_year` backtests the last 365 days of I-94 (about 5 minutes); `--days` sets the others.
`pems_detectors` is a district of 12 detectors made from the real PeMS lane (train and test
months, 5-minute flow summed to 15 minutes): detector k counts each real vehicle with its own
probability (binomial thinning, so every detector is a real sub-stream with its own noise),
and five carry the faults real estates have: one with two days of data in the month, one
missing its last 10 days, one stuck for 6 hours on 3 days, one dead for a day, one missing 3
days. `pems_detectors_val` is the same district cut before the test month (its last 10 days,
February 2016): the model's spatial features and level candidates were chosen on it, on the
sample district and on I-94 before the reported year, never on `pems_detectors`' March days.
What limits it there: the 12 detectors share one lane, so pooling them removes the noise of
their thinning only, not the lane's own day-to-day variation. `benchmarks/forecast_bound.py`
measures it: on the test month a day-type profile built from every other day of both files (the
future included) reads 0.921 x the same-weekday mean, where the model reads 0.915; told each
day's own total, the same profile reads 0.859. What is left is the day itself (its level and
shape), which the counts before it do not tell. A scored day's stuck and dead intervals are
faults and are not scored.
`aarhus` is the real Aarhus district of 92 Bluetooth road segments (19 % of the slots lost),
read as exported with its adjacency list, scored on its last 14 days (2014-09-17..30);
`aarhus_val` is the same district cut before them (origins 2014-09-03..16), where its
neighbour features were chosen. `benchmarks/forecast_bound.py --data aarhus` says how far its
counts (a sample of the traffic, a few dozen a quarter hour) can take any forecast.
"""

from __future__ import annotations

import argparse
import os
import resource
import sys
import time
from pathlib import Path

import forecasting  # noqa: F401  (sets the OpenMP wait policy before LightGBM loads)
from forecasting.backtest import backtest
from forecasting.cube import PlainLocale
from forecasting.tables import read_table
from pipeline.district import load_district
from pipeline.history import read_counts
from pipeline.network import load_network

REAL = (Path(os.environ.get("SIGNALPLAN_SHARED", Path(__file__).resolve().parents[1].parent / "shared"))
        / "data" / "real")
GOALS = {"vs_seasonal_naive": 0.80, "vs_weekday_mean": 0.90}
COVERAGE = (0.75, 0.85)
TRAIN_S = 20.0


def sample_district():
    """The bundled 10-signal district: network, CN holidays, injected detector faults."""
    district = load_district()
    if not any(district.history_dir.glob("date=*")):
        return None, "no bundled history yet (districts/sample/history)"
    network = load_network(district.network_file)
    return (read_counts(district.history_dir, network), district, network), None


def i94():
    """I-94 westbound hourly volume: missing hours, and hours repeated once per weather row."""
    path = REAL / "metro_interstate_i94_hourly.csv"
    if not path.is_file():
        return None, f"{path} absent"
    return (read_table(path, [], "date_time", "traffic_volume"), PlainLocale("UTC", "US"), None), None


def pems():
    """One PeMS freeway lane, 5-minute flow, BOM-prefixed CSV, weekdays only, day-first dates."""
    path = REAL / "pems_detector_5min_train.csv"
    if not path.is_file():
        return None, f"{path} absent"
    return (read_table(path, [], "5 Minutes", "Lane 1 Flow (Veh/5 Minutes)"), PlainLocale("UTC", "US"), None), None


def pems_detectors_val():
    """The twelve detectors up to the end of February: origins inside the training months."""
    import pandas as pd
    loaded, why = pems_detectors()
    if loaded is None:
        return None, why
    c, locale, network = loaded
    return (c[c["interval_start"] < pd.Timestamp("2016-03-01", tz="UTC")].reset_index(drop=True), locale,
            network), None


def pems_detectors():
    """Twelve detectors thinned from the real PeMS lane, five of them with realistic faults."""
    import numpy as np
    import pandas as pd
    paths = [REAL / f"pems_detector_5min_{part}.csv" for part in ("train", "test")]
    if not all(p.is_file() for p in paths):
        return None, f"{paths[0]} absent"
    lane = pd.concat([read_table(p, [], "5 Minutes", "Lane 1 Flow (Veh/5 Minutes)") for p in paths])
    lane = lane.assign(interval_start=lane["interval_start"].dt.floor("15min")).groupby(
        "interval_start", as_index=False)["count"].sum()
    rng = np.random.default_rng(12)
    share = rng.uniform(0.3, 0.9, 12)
    frames = []
    for k, p in enumerate(share):
        frames.append(pd.DataFrame({"intersection_id": f"D{k:02d}", "approach": "-", "movement": "-",
                                    "interval_start": lane["interval_start"], "interval_s": np.int32(900),
                                    "count": rng.binomial(lane["count"].to_numpy(int), p).astype(np.int32),
                                    "quality": "ok"}))
    c = pd.concat(frames, ignore_index=True)
    day = c["interval_start"].dt.date
    days = sorted(day.unique())
    month = days[-30:]
    det = c["intersection_id"]
    drop = ((det == "D00") & day.isin(month) & ~day.isin(month[3:5])      # two days of data in the month
            | (det == "D01") & day.isin(days[-10:])                         # missing its last 10 days
            | (det == "D04") & day.isin([month[6], month[13], month[20]]))  # three lost days
    hours = c["interval_start"].dt.hour
    stuck = (det == "D02") & day.isin([month[8], month[15], month[22]]) & hours.between(9, 14)
    c.loc[stuck, "count"] = 41
    c.loc[(det == "D03") & (day == month[18]), "count"] = 0              # dead for a day
    return (c[~drop].reset_index(drop=True), PlainLocale("UTC", "US"), None), None


AARHUS = REAL / "aarhus_bluetooth_2014"
AARHUS_TEST_DAYS = 14        # the backtest's last two weeks: 2014-09-17..30


def aarhus():
    """92 Bluetooth road segments of Aarhus, 19 % of their slots lost, with their adjacency list."""
    from forecasting.tables import read_neighbours
    path = AARHUS / "counts.parquet"
    if not path.is_file():
        return None, f"{path} absent"
    counts = read_table(path, ["detector"], "ts", "count", timezone="Europe/Copenhagen")
    neighbours = read_neighbours(AARHUS / "adjacency.csv", set(counts["intersection_id"]))
    return (counts, PlainLocale("Europe/Copenhagen", "DK", neighbours), None), None


def aarhus_val():
    """Aarhus cut before its test fortnight: origins 2014-09-03..16, where its features were chosen."""
    import pandas as pd
    loaded, why = aarhus()
    if loaded is None:
        return None, why
    c, locale, network = loaded
    cut = pd.Timestamp("2014-09-17", tz="Europe/Copenhagen")
    return (c[c["interval_start"] < cut].reset_index(drop=True), locale, network), None


DATASETS = {"sample": sample_district, "i94_hourly": i94, "pems_5min": pems, "i94_hourly_year": i94,
            "pems_detectors": pems_detectors, "pems_detectors_val": pems_detectors_val,
            "aarhus": aarhus, "aarhus_val": aarhus_val}
# One week is 168 hours of I-94: a single weekend event moves its ratio by a few points. The
# last year, each day forecast from its own 30 days, says what the model is worth there. The
# PeMS district is scored on every day of its test file (15 weekdays of March 2016), the month
# the goal speaks of: its last 7 days alone read 0.906 x the weekday mean where the month read
# 0.92 (both before faulty counts were left out of the score), so a week there is luck.
BACKTEST_DAYS = {"i94_hourly_year": 365, "pems_detectors_val": 10, "pems_detectors": 15,
                 "aarhus": AARHUS_TEST_DAYS, "aarhus_val": AARHUS_TEST_DAYS}


def peak_mib() -> float:
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024


def _share(x: float | None) -> str:
    return "unknown share" if x is None else f"{x:.1%}"


def report(name: str, r: dict, wall_s: float) -> list[str]:
    """Print one data set's figures; return the goals it misses."""
    m = r["models"]
    print(f"\n== {name}: {r['series']} series, {r['interval_s']} s, days {r['days'][0]}..{r['days'][-1]}, "
          f"{r['history_days']} days of history, {r['findings']} data findings")
    for model, x in m.items():
        print(f"  {model:<15} WAPE {x['wape']:.3f}  MAE {x['mae']:8.2f}  RMSE {x['rmse']:8.2f}  "
              f"AM {x['wape_am_peak']:.3f}  PM {x['wape_pm_peak']:.3f}")
    ratios = r["ratios"]["model"]
    print("  model WAPE ratio: " + ", ".join(f"{k} {v:.3f}" for k, v in ratios.items()))
    print(f"  series: {r['series'] - len(r['excluded'])} of {r['series']} forecast by the model at every origin, "
          f"{len(r['excluded'])} served by a fallback at one or more")
    if r["unscored"]["rows"]:
        print(f"  not scored, flagged faulty: {r['unscored']['rows']} measured intervals "
              f"({', '.join(r['unscored']['checks'])})")
    if r.get("excluded"):
        print(f"  metrics cover {r['metrics_cover']['series']} of {r['series']} series; excluded:")
        for key, e in r["excluded"].items():
            print(f"    {key}: fallback {e['fallback']}, up to {e['bad_share_max']:.0%} bad, "
                  f"{_share(e['volume_share_max'])} of the volume, on {len(e['origins'])} of {len(r['days'])} days")
        if r.get("fallback"):
            print(f"  fallbacks' WAPE where they served and the day was measured: {r['fallback']['wape']:.3f}")
    cov = m["model"]["coverage_p10_p90"]
    print(f"  model P10-P90 coverage {cov:.1%}; training at most {r['train_s_max']:.1f} s wall, "
          f"{r['train_cpu_s_max']:.1f} s CPU (load average {os.getloadavg()[0]:.1f} on "
          f"{os.cpu_count()} cores); backtest {wall_s:.0f} s; peak memory {peak_mib():.0f} MiB")
    missed = [f"{name}: WAPE {k} {ratios[k]:.3f} > {g}" for k, g in GOALS.items() if ratios[k] > g]
    if not COVERAGE[0] <= cov <= COVERAGE[1]:
        missed.append(f"{name}: coverage {cov:.1%} outside 75-85 %")
    # CPU seconds over the two threads bound the wall time on an idle 2-core machine; wall time
    # on a shared machine measures the neighbours as much as the model
    if r["train_cpu_s_max"] / 2 > TRAIN_S:
        missed.append(f"{name}: training {r['train_cpu_s_max']:.1f} CPU s > 2 x {TRAIN_S:g} s")
    return missed


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--days", type=int, default=7)
    ap.add_argument("--history-days", type=int, default=30)
    ap.add_argument("--only", nargs="+", choices=list(DATASETS))
    args = ap.parse_args(argv)
    if not REAL.is_dir():
        print(f"real data folder {REAL} absent: real data sets skipped")
    missed: list[str] = []
    for name in args.only or DATASETS:
        loaded, why = DATASETS[name]()
        if loaded is None:
            print(f"\n== {name}: skipped ({why})")
            continue
        counts, locale, network = loaded
        t0 = time.perf_counter()
        days = BACKTEST_DAYS.get(name, args.days)
        r = backtest(counts, locale, network, days=days, history_days=args.history_days)
        missed += report(name, r, time.perf_counter() - t0)
    print("\ngoals: " + ("all met" if not missed else "MISSED: " + "; ".join(missed)))
    return 0 if not missed else 1


if __name__ == "__main__":
    sys.exit(main())
