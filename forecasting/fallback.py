"""Forecasts for series too broken to learn from, from the best evidence that is left.

A series (a movement or detector) with too much bad data is excluded from training and from
the model's inputs. Its forecast then comes, in this order, from:
  own_profile  its own same-day-type profile over the days it counted well;
  neighbours   flow conservation: what the upstream signal sends into its approach, less
               what the approach's other (working) movements carry;
  design       the incumbent's capacity for the movement (lanes x saturation flow x green
               share) at the degree of saturation the working movements show slot by slot;
  none         no estimate: the series is not forecast, and the report says so.
"""

from __future__ import annotations

import datetime as dt
import warnings
import xml.etree.ElementTree as ET
from pathlib import Path
from typing import cast

import numpy as np
import pandas as pd

from forecasting.cube import Cube, from_cube, local_day_and_slot, to_cube
from pipeline.schema import KEYS

UNUSABLE = "unusable_series"    # the finding that names an excluded series
MIN_GOOD_DAYS = 3               # fewer well-counted days than this is no profile
GOOD_DAY_SHARE = 0.75           # a day counts as well counted with this share of its slots measured
BAND = (0.75, 1.3)              # the own-profile band is at least this wide around its P50
QUANTILES = ("p10", "p50", "p90")


def _day_type(day: dt.date) -> bool:
    return day.weekday() >= 5


def _profile_days(cube: Cube, s: int, target: dt.date) -> np.ndarray | None:
    """The [D', T] counts an own profile is read from: well-counted days, of the target's day type
    where there are two; None with fewer than MIN_GOOD_DAYS well-counted days."""
    v = cube.values[s]                                           # [D, T], NaN where bad or absent
    good = np.mean(~np.isnan(v), axis=1) >= GOOD_DAY_SHARE
    if good.sum() < MIN_GOOD_DAYS:
        return None
    same = good & np.array([_day_type(d) == _day_type(target) for d in cube.days])
    return v[same] if same.sum() >= 2 else v[good]


def unseen_slots(cube: Cube, s: int, target: dt.date) -> int:
    """Slots of the day an own profile never saw counted (read from the slots beside them)."""
    rows = _profile_days(cube, s, target)
    return 0 if rows is None else int(np.isnan(rows).all(axis=0).sum())


def own_profile(cube: Cube, s: int, target: dt.date) -> dict[str, np.ndarray] | None:
    """P10/P50/P90 [T] of one series from its well-counted days of the target's day type; a slot
    lost on every one of them is read from the nearest counted slots, not taken as empty."""
    rows = _profile_days(cube, s, target)
    if rows is None:
        return None
    seen = ~np.isnan(rows).all(axis=0)
    with warnings.catch_warnings():   # unseen slots are all-NaN columns: filled just below
        warnings.simplefilter("ignore", RuntimeWarning)
        p50 = np.nanmedian(rows, axis=0)
        lo, hi = np.nanquantile(rows, [0.1, 0.9], axis=0)
    p50, lo, hi = (_across_day(x, seen) for x in (p50, lo, hi))
    return {"p10": np.minimum(lo, BAND[0] * p50), "p50": p50, "p90": np.maximum(hi, BAND[1] * p50)}


def _across_day(x: np.ndarray, seen: np.ndarray) -> np.ndarray:
    """Unseen slots linearly between the counted slots around them, midnight wrapping round."""
    T = x.size
    at = np.flatnonzero(seen)
    return np.interp(np.arange(T), np.concatenate([at - T, at, at + T]), np.tile(x[at], 3))


def green_shares(network, incumbent: Path | None) -> dict[str, np.ndarray]:
    """Per signal (tls id): share of the cycle each link index is green in the incumbent programs
    (the network's own tlLogic when there is no separate incumbent file); averaged over programs."""
    path = Path(incumbent) if incumbent else Path(network.path)
    shares: dict[str, list[np.ndarray]] = {}
    for _, el in ET.iterparse(path):
        if el.tag != "tlLogic":
            continue
        phases = [(float(p.get("duration", 0)), p.get("state", "")) for p in el.findall("phase")]
        total = sum(d for d, _ in phases)
        n = max((len(st) for _, st in phases), default=0)
        if total <= 0 or n == 0:
            continue
        green = np.zeros(n)
        for d, st in phases:
            green[:len(st)] += d * np.array([c in "Gg" for c in st])
        shares.setdefault(cast(str, el.get("id")), []).append(green / total)
        el.clear()
    return {k: np.mean(v, axis=0) for k, v in shares.items()}


def design_capacity(keys: pd.DataFrame, network, incumbent: Path | None,
                    saturation_vphpl: float, interval_s: int) -> np.ndarray:
    """Vehicles per interval each series' lanes pass at the incumbent's green share ([S], 0 unknown)."""
    cap = np.zeros(len(keys))
    if network is None:
        return cap
    green = green_shares(network, incumbent)
    for s, (i, a, m) in enumerate(zip(*(keys[k] for k in KEYS))):
        inter = network.intersections.get(i)
        if inter is None:
            continue
        links = [lk for lk in inter.links if lk.approach == a and lk.movement == m]
        g = green.get(inter.tls_id)
        if not links or g is None:
            continue
        share = float(np.mean([g[lk.index] for lk in links if lk.index < len(g)] or [0.0]))
        lanes = len({lk.from_lane for lk in links})
        cap[s] = lanes * saturation_vphpl * share * interval_s / 3600
    return cap


def _feeders(network, keys: pd.DataFrame, s: int) -> list[int] | None:
    """Series of the upstream signal whose exits enter this series' approach; None if unknown."""
    i, a = keys["intersection_id"].iat[s], keys["approach"].iat[s]
    inter = network.intersections.get(i)
    if inter is None:
        return None
    u = network.upstream(i, a)
    if u is None:
        return None
    entry = set(inter.approach_chains.get(a, [])) | {inter.approach_edges.get(a)}
    up = network.intersections[u]
    feeding = {(u, app, mov) for (app, mov), edge in up.exit_edges.items() if edge in entry}
    if not feeding:
        return None
    index = {tuple(r): n for n, r in enumerate(keys[KEYS].itertuples(index=False))}
    found = [index[k] for k in feeding if k in index]
    return found if len(found) == len(feeding) else None


def fill(keys: pd.DataFrame, excluded: np.ndarray, planes: dict[str, np.ndarray], cube: Cube,
         target: dt.date, network=None, incumbent: Path | None = None,
         saturation_vphpl: float = 1800) -> dict[int, str]:
    """Fill the excluded series' rows of the [S, T] quantile planes in place; which fallback served
    each (series position -> name). `cube` holds each series' measured history, bad cells NaN."""
    served: dict[int, str] = {}
    todo = [int(s) for s in np.flatnonzero(excluded)]
    for s in todo:
        prof = own_profile(cube, s, target)
        if prof is not None:
            for q in QUANTILES:
                planes[q][s] = prof[q]
            served[s] = "own_profile"
    if network is None:
        for s in todo:
            served.setdefault(s, "none")
        return served
    cap = design_capacity(keys, network, incumbent, saturation_vphpl, cube.interval_s)
    shares = np.where(cap > 0, cap, 1.0)
    usable = ~excluded
    approach = keys["intersection_id"].astype(str) + "/" + keys["approach"].astype(str)
    for s in todo:
        if s in served:
            continue
        feeders = _feeders(network, keys, s)
        if feeders is None or excluded[feeders].any():
            continue
        same = np.flatnonzero((approach == approach.iat[s]).to_numpy())
        dead = [n for n in same if excluded[n] and n not in served]
        live = [n for n in same if not excluded[n] or n in served]
        for q in QUANTILES:
            rest = np.maximum(planes[q][feeders].sum(axis=0) - planes[q][live].sum(axis=0), 0.0)
            planes[q][s] = rest * shares[s] / shares[dead].sum()
        served[s] = "neighbours"
    with np.errstate(all="ignore"):
        ref = usable & (cap > 0)
        saturation = {q: planes[q][ref].sum(axis=0) / cap[ref].sum() if ref.any() else None for q in QUANTILES}
    for s in todo:
        if s in served:
            continue
        if cap[s] > 0 and saturation["p50"] is not None:
            for q in QUANTILES:
                # every level is None or none is: the P50 check covers them all
                planes[q][s] = cap[s] * np.nan_to_num(cast(np.ndarray, saturation[q]))
            served[s] = "design"
        else:
            served[s] = "none"
    return served


def excluded_keys(findings: list[dict]) -> set[tuple[str, str, str]]:
    """The series the data checks excluded from the model."""
    return {(f["intersection_id"], f["approach"], f["movement"]) for f in findings if f.get("check") == UNUSABLE}


def forecast_with_fallbacks(history: pd.DataFrame, findings: list[dict], target: dt.date,
                            district=None, network=None, forecaster=None) -> pd.DataFrame:
    """The forecaster on the usable series, and each excluded series from its best fallback.

    The result's `attrs["fallbacks"]` maps "intersection approach movement" to the fallback used.
    """
    from forecasting.model import forecast_day
    forecaster = forecaster or forecast_day
    drop = excluded_keys(findings)
    is_excluded = pd.MultiIndex.from_frame(history[KEYS].astype(str)).isin(list(drop))
    fc = forecaster(history[~is_excluded], target, district, network)
    if not drop:
        fc.attrs["fallbacks"] = {}
        return fc
    tz = getattr(district, "timezone", "UTC") or "UTC"
    keys = pd.concat([fc[KEYS].drop_duplicates(), pd.DataFrame(sorted(drop), columns=KEYS)],
                     ignore_index=True).drop_duplicates(ignore_index=True)
    interval_s = int(history["interval_s"].iloc[0])
    day, _ = local_day_and_slot(history["interval_start"], tz, interval_s)
    past = history[(day < target).to_numpy()]
    first = min(day)
    cube = to_cube(past, tz, keys=keys, days=[first + dt.timedelta(days=n) for n in range((target - first).days)])
    planes = {q: np.zeros((len(keys), cube.slots)) for q in QUANTILES}
    kidx = pd.MultiIndex.from_frame(keys).get_indexer(pd.MultiIndex.from_frame(fc[KEYS]))
    _, slot = local_day_and_slot(fc["interval_start"], tz, interval_s)
    for q in QUANTILES:
        planes[q][kidx, slot] = fc[q].to_numpy(float)
    excluded = pd.MultiIndex.from_frame(keys.astype(str)).isin(list(drop))
    served = fill(keys, excluded, planes, cube, target, network, getattr(district, "incumbent_additional", None),
                  getattr(getattr(district, "signal", None), "saturation_flow_vphpl", 1800))
    keep = np.array([s for s, how in served.items() if how != "none"], dtype=int)
    extra = pd.DataFrame()
    if keep.size:
        sub = Cube(keys.iloc[keep].reset_index(drop=True), [target], interval_s, tz,
                   np.empty((keep.size, 1, cube.slots)), np.zeros((keep.size, 1, cube.slots), bool))
        extra = from_cube(sub, {q: np.maximum(planes[q][keep], 0.0) for q in QUANTILES}, day_index=0)
        sorted_q = np.sort(extra[list(QUANTILES)].to_numpy(), axis=1)
        extra[list(QUANTILES)] = sorted_q
    out = pd.concat([fc, extra[fc.columns]] if keep.size else [fc], ignore_index=True)
    out.attrs = {**fc.attrs, "fallbacks": {" ".join(map(str, keys.iloc[s])): how for s, how in served.items()}}
    return out
