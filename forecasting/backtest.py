"""Rolling-origin backtest: each of the last N days forecast from the days before it only.

The history of every origin is checked and repaired on its own (a repair never reads the day
it helps forecast) and each forecaster gets the same repaired window. Scores are against the
measured counts of the day that pass the same checks (run on the window with the day): a count
the checks call stuck, dead, an outlier or impossible is a fault, not traffic, and is left out
and counted; a day without any counts is never a target.
"""

from __future__ import annotations

import datetime as dt
import time
from collections.abc import Callable

import numpy as np
import pandas as pd

from forecasting.baselines import BASELINES
from forecasting.cube import PlainLocale, local_day_and_slot
from forecasting.fallback import UNUSABLE, excluded_keys, forecast_with_fallbacks
from forecasting.model import forecast_day
from forecasting.quality import check_and_repair
from pipeline.errors import UserError
from pipeline.schema import KEYS

Forecaster = Callable[..., pd.DataFrame]
AM_PEAK = (7, 9)    # local hours [from, to): the commuter peaks a plan is judged on
PM_PEAK = (17, 19)
ABSENCE_CHECKS = {"gap", "missing_day", "clock_change"}   # findings about counts that are not there


def metrics(scored: pd.DataFrame, timezone: str) -> dict[str, float]:
    """WAPE (headline), MAE, RMSE, peak-hour WAPE and P10-P90 coverage of scored rows."""
    y, p = scored["count"].to_numpy(float), scored["p50"].to_numpy(float)
    err = np.abs(y - p)
    hour = pd.DatetimeIndex(scored["interval_start"]).tz_convert(timezone).hour

    def wape(mask) -> float:
        return float(err[mask].sum() / max(y[mask].sum(), 1e-9)) if mask.any() else float("nan")
    return {"wape": wape(np.ones(len(y), bool)), "mae": float(err.mean()),
            "rmse": float(np.sqrt((err ** 2).mean())),
            "wape_am_peak": wape((hour >= AM_PEAK[0]) & (hour < AM_PEAK[1])),
            "wape_pm_peak": wape((hour >= PM_PEAK[0]) & (hour < PM_PEAK[1])),
            "coverage_p10_p90": float(((y >= scored["p10"]) & (y <= scored["p90"])).mean()),
            "rows": int(len(y))}


def backtest(counts: pd.DataFrame, district=None, network=None, days: int = 7, history_days: int = 30,
             forecasters: dict[str, Forecaster] | None = None,
             max_unusable_share: float | None = None) -> dict:
    """Score the model and the baselines on the last `days` local days that hold counts.

    A series the checks exclude at an origin is served by its fallback there for every
    forecaster; the headline metrics cover the usable series, the fallbacks are scored apart.
    """
    loc = district or PlainLocale()
    forecasters = forecasters or {"model": forecast_day, **BASELINES}
    interval_s = int(counts["interval_s"].iloc[0])
    local_day, _ = local_day_and_slot(counts["interval_start"], loc.timezone, interval_s)
    measured_days = set(local_day[(counts["quality"] == "ok").to_numpy()] if "quality" in counts else local_day)
    all_days = sorted(set(local_day))
    if days < 1:
        raise UserError(f"--days {days}: expected at least 1")
    if len(all_days) < days + 2:
        raise UserError(f"the table spans {len(all_days)} day(s); a {days}-day backtest needs at "
                        f"least {days + 2} (two days of history before the first)")
    span = [all_days[0] + dt.timedelta(days=n) for n in range((all_days[-1] - all_days[0]).days + 1)]
    # a day with no counts cannot be scored: it is named and the next earlier day scored instead
    candidates = [d for d in span[2:] if d in measured_days]
    targets = candidates[-days:]
    if len(targets) < days:
        raise UserError(f"only {len(targets)} day(s) with counts after the first two; a {days}-day "
                        "backtest needs more (use --days)")
    skipped = [str(d) for d in span if d not in measured_days and d >= targets[0]]
    all_keys = counts[KEYS].drop_duplicates()   # a detector silent for a whole window is still one
    scored: dict[str, list[pd.DataFrame]] = {n: [] for n in forecasters}
    fallback_scored: list[pd.DataFrame] = []
    excluded: dict[str, dict] = {}
    train_s, train_cpu_s, n_findings = [], [], 0
    unscored: dict = {"rows": 0, "checks": set()}
    for target in targets:
        start = target - dt.timedelta(days=history_days)
        in_window = ((local_day >= start) & (local_day < target)).to_numpy()
        history, findings = check_and_repair(counts[in_window], district, network,
                                             max_unusable_share=max_unusable_share, expected=all_keys)
        n_findings += len(findings)
        drop = excluded_keys(findings)
        for f in findings:
            if f["check"] == UNUSABLE:
                e = excluded.setdefault(" ".join(str(v) for v in (f["intersection_id"], f["approach"], f["movement"])
                                                 if v not in (None, "-")),
                                        {"fallback": f["fallback"], "origins": [], "bad_share_max": 0.0,
                                         "volume_share_max": 0.0})
                e["origins"].append(str(target))
                e["bad_share_max"] = max(e["bad_share_max"], f["bad_share"])
                if f["volume_share"] is None or e["volume_share_max"] is None:
                    e["volume_share_max"] = None      # no good count at some origin: unknown
                else:
                    e["volume_share_max"] = max(e["volume_share_max"], f["volume_share"])
        actual, n_faulty, checks = _checked_actual(counts, local_day, start, target, district, network, all_keys)
        unscored["rows"] += n_faulty
        unscored["checks"] |= checks
        for name, fn in forecasters.items():
            t0 = time.perf_counter()
            fc = forecast_with_fallbacks(history, findings, target, district, network, fn)
            if name == "model":
                train_s.append(fc.attrs.get("train_s", time.perf_counter() - t0))
                train_cpu_s.append(fc.attrs.get("train_cpu_s", float("nan")))
            both = fc.merge(actual, on=[*KEYS, "interval_start"], how="inner")
            out = pd.MultiIndex.from_frame(both[KEYS].astype(str)).isin(list(drop))
            scored[name].append(both[~out])
            if name == "model" and out.any():
                fallback_scored.append(both[out])
    result = {n: metrics(pd.concat(s, ignore_index=True), loc.timezone) for n, s in scored.items()}
    ratios = {n: {f"vs_{b}": _ratio(result[n]["wape"], result[b]["wape"]) for b in forecasters if b != n}
              for n in forecasters if n not in BASELINES}
    n_series = int(counts[KEYS].drop_duplicates().shape[0])
    covered = n_series - len({k for k, e in excluded.items() if len(e["origins"]) == len(targets)})
    return {"days": [str(d) for d in targets], "first_day": str(targets[0]), "last_day": str(targets[-1]),
            "skipped_days": skipped, "history_days": history_days, "interval_s": interval_s,
            "series": n_series, "findings": n_findings,
            "unscored": {"rows": unscored["rows"], "checks": sorted(unscored["checks"]),
                         "what": "measured intervals of the scored days that the data checks flag as faulty "
                         "(the history's checks, run with the day): no forecast is scored against them"},
            "metrics_cover": {"series": covered, "what": "usable series at each origin; excluded series "
                              "are scored under 'fallback'"},
            "excluded": excluded,
            "fallback": metrics(pd.concat(fallback_scored, ignore_index=True), loc.timezone)
            if fallback_scored else None,
            "train_s_max": max(train_s) if train_s else None,
            "train_cpu_s_max": max(train_cpu_s) if train_cpu_s else None, "models": result, "ratios": ratios}


def _ratio(a: float, b: float) -> float:
    return float(a / b) if b > 0 else float("nan")


def _checked_actual(counts: pd.DataFrame, local_day: pd.Series, start: dt.date, target: dt.date, district,
                    network, all_keys: pd.DataFrame) -> tuple[pd.DataFrame, int, set[str]]:
    """The target day's measured counts that pass the same checks as the history, the number left
    out and the checks that flagged the day: a detector stuck at 41 or dead at 0 is a fault, not
    the traffic to score against."""
    actual = _measured(counts[(local_day == target).to_numpy()])
    window = ((local_day >= start) & (local_day <= target)).to_numpy()
    checked, findings = check_and_repair(counts[window], district, network, max_unusable_share=1.0,
                                         expected=all_keys)
    good = checked.loc[checked["quality"] == "ok", [*KEYS, "interval_start"]]
    kept = actual.merge(good, on=[*KEYS, "interval_start"], how="inner")
    checks = {f["check"] for f in findings
              if f.get("day") == str(target) and f["rows"] and f["check"] not in ABSENCE_CHECKS}
    return kept, len(actual) - len(kept), checks if len(kept) < len(actual) else set()


def _measured(day: pd.DataFrame) -> pd.DataFrame:
    """The day's measured counts, one row per key and interval (duplicates averaged)."""
    ok = day[day["quality"] == "ok"] if "quality" in day else day
    return ok.groupby([*KEYS, "interval_start"], as_index=False)["count"].mean()
