"""Seeded synthetic movement counts for a grid district, with the whole model stated here.

The model, in the order it is computed (every number is a named constant below):

1. Entries. A boundary approach (one with no upstream signal) is where traffic enters the
   district. Rows of a grid are the east-west arterials, so E/W boundary approaches are arterial
   entries (ARTERIAL_ENTRY_VPD on a weekday) and N/S ones cross-street entries (CROSS_ENTRY_VPD),
   each scaled by a seeded lognormal factor (ENTRY_SPREAD). The sample's 4 arterial and 10
   cross-street entries take about 55,000 vehicles into the district on a weekday.
2. Time of day. Each day type has a shape over the local wall clock: a daytime plateau plus an
   AM and a PM peak on weekdays, one flatter midday hump on weekends and flatter still on
   holidays (PROFILES), plus a night floor. Arterial demand is tidal: eastbound entries (from the
   W) have their AM peak raised by TIDE and their PM peak lowered by it, westbound the reverse.
   The shape is taken at each 15-minute interval's midpoint and scaled to sum to 1 over the day.
3. Day level. DAY_FACTOR by day type (weekday by day of week, weekend, holiday). Holidays come
   from the `holidays` library for the country; a weekend day between two holidays is a holiday
   (the Golden Week Sunday), and a weekend day the calendar makes a working day is a weekday.
   A weather-like multiplier exp(w) with w an AR(1) series (WEATHER_PHI, WEATHER_SIGMA).
4. Turning. Every approach splits into L/T/R with seeded ratios: ARTERIAL_TURN on E/W
   approaches, CROSS_TURN on N/S ones (cross streets feed the arterials a little more than the
   arterials shed, so cross streets stay minor on large grids too). A missing R goes to T.
5. Propagation. Per interval the approach inflows x solve (I - P) x = e: e the entry volumes, and
   P[(v, a), (u, b)] the turning ratio of the movement of approach b at u that leaves u towards
   v, where u is the upstream signal of v's approach a. So every internal approach receives
   exactly the movements that feed it (flow conservation) and neighbouring counts agree.
6. Counts. A movement's mean is its approach inflow times its ratio; the count is negative
   binomial with that mean and dispersion NB_DISPERSION (variance mu + mu^2 / k).
7. Faults, in the history only (never in the held-out actual days), seeded and listed in
   `faults.json`: drop-outs (a movement's rows absent for DROPOUT_HOURS) and stuck detectors
   (a through movement repeating one value for STUCK_HOURS in the daytime). Every row written
   says quality "ok": a detector does not know it is stuck.
"""

from __future__ import annotations

import datetime as dt
import json
import shutil
from dataclasses import dataclass
from pathlib import Path
from zoneinfo import ZoneInfo

import holidays
import numpy as np
import pandas as pd

from pipeline.history import write_counts
from pipeline.network import Network
from pipeline.schema import INTERVAL_S

# 1. entries: vehicles a weekday per boundary approach
ARTERIAL_ENTRY_VPD = 8500.0
CROSS_ENTRY_VPD = 2100.0
ENTRY_SPREAD = 0.12                      # lognormal sigma of the per-entry scale

# 2. time-of-day shapes: (centre hour, spread hours, weight) of Gaussian bumps over a floor
PROFILES: dict[str, dict[str, tuple[float, float, float] | float]] = {
    "weekday": {"floor": 0.06, "plateau": (13.0, 4.0, 0.9), "am": (8.0, 0.9, 1.2), "pm": (17.75, 1.1, 1.3)},
    "weekend": {"floor": 0.07, "plateau": (14.0, 4.0, 1.0), "am": (10.5, 1.6, 0.35), "pm": (17.0, 1.6, 0.35)},
    "holiday": {"floor": 0.08, "plateau": (14.0, 4.5, 1.0), "am": (10.5, 2.0, 0.15), "pm": (16.5, 2.0, 0.15)},
}
TIDE = {"weekday": 0.40, "weekend": 0.10, "holiday": 0.0}

# 3. day level
DAY_FACTOR_WEEKDAY = (0.98, 1.0, 1.0, 1.01, 1.05, 0.97, 0.97)   # Mon..Sun; Sat/Sun: working weekend days
DAY_FACTOR_WEEKEND = (0.78, 0.70)                                # Sat, Sun
DAY_FACTOR_HOLIDAY = 0.58
WEATHER_PHI = 0.7
WEATHER_SIGMA = 0.05

# 4. turning ratios (left, right), each drawn uniformly in its range per approach
ARTERIAL_TURN = ((0.10, 0.12), (0.10, 0.12))
CROSS_TURN = ((0.13, 0.15), (0.13, 0.15))

# 6. count noise
NB_DISPERSION = 40.0

# 7. faults: how many per signal of the district, and how long
DROPOUTS_PER_SIGNAL = 0.3
STUCK_PER_SIGNAL = 0.2
DROPOUT_HOURS = (2, 8)
STUCK_HOURS = (3, 6)
STUCK_DAYTIME = (7, 19)                  # local hours a stuck fault lies within

# the sample district
SAMPLE_START = dt.date(2026, 9, 7)
SAMPLE_DAYS = 42
SAMPLE_TIMEZONE = "Asia/Shanghai"
SAMPLE_COUNTRY = "CN"

_OPPOSITE = {"N": "S", "S": "N", "E": "W", "W": "E"}
# side of the junction a movement leaves by (driving on the right)
_EXIT_SIDE = {
    ("W", "T"): "E", ("W", "L"): "N", ("W", "R"): "S",
    ("E", "T"): "W", ("E", "L"): "S", ("E", "R"): "N",
    ("S", "T"): "N", ("S", "L"): "W", ("S", "R"): "E",
    ("N", "T"): "S", ("N", "L"): "E", ("N", "R"): "W",
}


@dataclass(frozen=True)
class Fault:
    """One injected detector fault: a movement's rows dropped, or stuck at one value."""

    kind: str                 # "dropout" or "stuck"
    intersection_id: str
    approach: str
    movement: str
    local_date: dt.date
    start: dt.datetime        # UTC, first affected interval
    end: dt.datetime          # UTC, exclusive
    intervals: int
    value: int | None = None  # the repeated count of a stuck fault

    def to_json(self) -> dict:
        return {"kind": self.kind, "intersection_id": self.intersection_id,
                "approach": self.approach, "movement": self.movement,
                "local_date": self.local_date.isoformat(), "start": self.start.isoformat(),
                "end": self.end.isoformat(), "intervals": self.intervals, "value": self.value}


@dataclass(frozen=True)
class GeneratedHistory:
    """Where a generated district history went, and what was injected into it."""

    history_dir: Path
    actual_dir: Path
    faults_file: Path
    faults: tuple[Fault, ...]
    day_types: dict[dt.date, str]


def write_sample_history(network: Network, out_dir: Path, seed: int) -> GeneratedHistory:
    """The bundled sample: 42 days of history from 2026-09-07, actual 2026-10-19, Shanghai."""
    return write_history(network, out_dir, SAMPLE_START, SAMPLE_DAYS, seed,
                         SAMPLE_TIMEZONE, SAMPLE_COUNTRY, actual_days=1)


@dataclass(frozen=True)
class _Flows:
    """Steps 1-5 of the model over a run of days: every approach's inflow and movement's mean."""

    keys: list[tuple[str, str, str]]
    starts: np.ndarray
    day_of: np.ndarray
    day_types: dict[dt.date, str]
    inflow: np.ndarray           # (approach, interval) vehicles
    mean: np.ndarray             # (movement, interval) vehicles

    def peak_load_vph(self, signals: int) -> float:
        """The district's busiest interval of summed approach inflows, per signal, as vehicles an hour."""
        return _peak_vph(self.inflow, signals)


def _peak_vph(inflow: np.ndarray, signals: int) -> float:
    return float(inflow.sum(axis=0).max()) * 3600 / INTERVAL_S / signals


def _flows(network: Network, all_days: list[dt.date], rngs: list[np.random.Generator], timezone: str,
           country: str, load_per_signal_vph: float | None) -> _Flows:
    rng_turn, rng_entry, rng_weather = rngs
    day_types = _day_types(all_days, country)
    keys = [(r["intersection_id"], r["approach"], r["movement"]) for r in network.movement_table]
    approaches = sorted({(i, a) for i, a, _ in keys})
    ratios = _turning_ratios(keys, rng_turn)
    feed = _feed_matrix(network, approaches, keys, ratios)

    starts, day_of, hours = _interval_grid(all_days, ZoneInfo(timezone))
    entry = _entry_volumes(network, approaches, all_days, day_types, day_of, hours, rng_entry, rng_weather)
    inflow = np.linalg.solve(np.eye(len(approaches)) - feed, entry)  # (approach, interval)
    if load_per_signal_vph is not None:
        # the propagation is linear in the entries, so one factor on the inflows scales them exactly
        inflow *= load_per_signal_vph / _peak_vph(inflow, len(network.intersections))
    app_index = {ap: k for k, ap in enumerate(approaches)}
    mean = inflow[[app_index[(i, a)] for i, a, _ in keys]] * np.array([ratios[k] for k in keys])[:, None]
    mean = np.maximum(mean, 0.0)  # the solve leaves -1e-13 where a movement has no demand
    return _Flows(keys, starts, day_of, day_types, inflow, mean)


def peak_load_per_signal(network: Network, start: dt.date, days: int, seed: int, timezone: str,
                         country: str) -> float:
    """The peak load per signal (vph) that write_history with the same arguments gives `network`."""
    rngs = [np.random.default_rng(s) for s in np.random.SeedSequence(seed).spawn(5)][:3]
    all_days = [start + dt.timedelta(days=i) for i in range(days)]
    return _flows(network, all_days, rngs, timezone, country, None).peak_load_vph(len(network.intersections))


def write_history(network: Network, out_dir: Path, start: dt.date, days: int, seed: int,
                  timezone: str, country: str, actual_days: int = 1,
                  load_per_signal_vph: float | None = None) -> GeneratedHistory:
    """Write `days` local days from `start` to out_dir/history and the next `actual_days` to
    out_dir/actual (same format, no faults), and the injected faults to out_dir/faults.json.

    `load_per_signal_vph` scales every entry by one factor so the peak load per signal is that
    (see peak_load_per_signal): a large grid's trips cross more signals than the sample's, and at
    the sample's entry volumes its junctions would carry more each than the sample's do."""
    out_dir = Path(out_dir)
    rngs = [np.random.default_rng(s) for s in np.random.SeedSequence(seed).spawn(5)]
    rng_noise, rng_fault = rngs[3:]
    all_days = [start + dt.timedelta(days=i) for i in range(days + actual_days)]
    flows = _flows(network, all_days, rngs[:3], timezone, country, load_per_signal_vph)
    keys, starts, day_of, day_types, mean = flows.keys, flows.starts, flows.day_of, flows.day_types, flows.mean
    counts = np.empty(mean.shape, dtype=np.int32)
    for k in range(len(all_days)):  # day by day, so a longer run keeps the earlier days' counts
        cols = day_of == k
        counts[:, cols] = rng_noise.negative_binomial(NB_DISPERSION, NB_DISPERSION / (NB_DISPERSION + mean[:, cols]))

    n_hist = int(np.sum(day_of < days))
    keep = np.ones(counts.shape, dtype=bool)
    faults = _inject_faults(network, keys, counts, keep, starts, day_of, all_days[:days], rng_fault)

    history_dir, actual_dir = out_dir / "history", out_dir / "actual"
    for d in (history_dir, actual_dir):
        _clear_partitions(d)
    write_counts(_frame(keys, starts[:n_hist], counts[:, :n_hist], keep[:, :n_hist]), history_dir, timezone)
    if actual_days:
        write_counts(_frame(keys, starts[n_hist:], counts[:, n_hist:], keep[:, n_hist:]), actual_dir, timezone)
    faults_file = out_dir / "faults.json"
    faults_file.write_text(json.dumps({
        "seed": seed, "timezone": timezone,
        "history": {"start": all_days[0].isoformat(), "end": all_days[days - 1].isoformat()},
        "faults": [f.to_json() for f in faults]}, indent=1) + "\n")
    return GeneratedHistory(history_dir, actual_dir, faults_file, tuple(faults), day_types)


def day_type(day: dt.date, calendar: holidays.HolidayBase) -> str:
    """'holiday', 'weekend' or 'weekday' for one local date under a country's calendar."""
    def off(d: dt.date) -> bool:
        return d in calendar or (d.weekday() >= 5 and d not in calendar.weekend_workdays)
    if day in calendar:
        return "holiday"
    if off(day):
        before, after = day - dt.timedelta(days=1), day + dt.timedelta(days=1)
        return "holiday" if before in calendar and after in calendar else "weekend"
    return "weekday"


def _day_types(days: list[dt.date], country: str) -> dict[dt.date, str]:
    years = sorted({d.year for d in days} | {days[0].year - 1, days[-1].year + 1})
    calendar = holidays.country_holidays(country, years=years)
    return {d: day_type(d, calendar) for d in days}


def _turning_ratios(keys: list[tuple[str, str, str]], rng: np.random.Generator) -> dict:
    """Seeded L/T/R split per approach; a missing right turn leaves its share to the through."""
    present: dict[tuple[str, str], set[str]] = {}
    for i, a, m in keys:
        present.setdefault((i, a), set()).add(m)
    ratios = {}
    for (i, a), movs in sorted(present.items()):
        (l_lo, l_hi), (r_lo, r_hi) = ARTERIAL_TURN if a in ("E", "W") else CROSS_TURN
        left, right = rng.uniform(l_lo, l_hi), rng.uniform(r_lo, r_hi)
        share = {"L": left if "L" in movs else 0.0, "R": right if "R" in movs else 0.0}
        share["T"] = 1.0 - share["L"] - share["R"]
        for m in movs:
            ratios[(i, a, m)] = share[m]
    return ratios


def _feed_matrix(network: Network, approaches: list[tuple[str, str]],
                 keys: list[tuple[str, str, str]], ratios: dict) -> np.ndarray:
    """P[(v, a), (u, b)]: share of approach b's inflow at u that arrives on approach a of v."""
    index = {ap: k for k, ap in enumerate(approaches)}
    by_inter: dict[str, list[tuple[str, str]]] = {}
    for i, a, m in keys:
        by_inter.setdefault(i, []).append((a, m))
    feed = np.zeros((len(approaches), len(approaches)))
    for v, a in approaches:
        u = network.upstream(v, a)
        if u is None:
            continue
        towards_v = _OPPOSITE[a]
        for b, m in by_inter.get(u, []):
            if _EXIT_SIDE[(b, m)] == towards_v:
                feed[index[(v, a)], index[(u, b)]] += ratios[(u, b, m)]
    return feed


def _interval_grid(days: list[dt.date], tz: ZoneInfo) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """UTC start (s), day index and local midpoint hour of every 15-min interval of each local
    day; stepping in UTC between local midnights keeps DST days at 92 or 100 intervals."""
    starts, day_of, hours = [], [], []
    for k, day in enumerate(days):
        t0 = int(dt.datetime.combine(day, dt.time(0), tz).timestamp())
        t1 = int(dt.datetime.combine(day + dt.timedelta(days=1), dt.time(0), tz).timestamp())
        for t in range(t0, t1, INTERVAL_S):
            mid = dt.datetime.fromtimestamp(t + INTERVAL_S / 2, tz)
            starts.append(t)
            day_of.append(k)
            hours.append(mid.hour + mid.minute / 60 + mid.second / 3600)
    return np.array(starts, dtype=np.int64), np.array(day_of), np.array(hours)


def _shape(kind: str, hours: np.ndarray, tidal_sign: float) -> np.ndarray:
    """Unnormalised demand rate over the local hour for a day type and tidal direction."""
    p = PROFILES[kind]

    def bump(spec) -> np.ndarray:
        centre, spread, weight = spec
        return weight * np.exp(-0.5 * ((hours - centre) / spread) ** 2)

    tide = TIDE[kind] * tidal_sign
    return p["floor"] + bump(p["plateau"]) + (1 + tide) * bump(p["am"]) + (1 - tide) * bump(p["pm"])


def _entry_volumes(network: Network, approaches: list[tuple[str, str]], days: list[dt.date],
                   day_types: dict[dt.date, str], day_of: np.ndarray, hours: np.ndarray,
                   rng_entry: np.random.Generator, rng_weather: np.random.Generator) -> np.ndarray:
    """Vehicles entering on each boundary approach per interval (zero rows for internal ones)."""
    weather = np.zeros(len(days))
    w = rng_weather.normal(0, WEATHER_SIGMA / np.sqrt(1 - WEATHER_PHI ** 2))  # start stationary
    for k in range(len(days)):
        weather[k] = w
        w = WEATHER_PHI * w + rng_weather.normal(0, WEATHER_SIGMA)
    day_level = np.array([_day_factor(d, day_types[d]) for d in days]) * np.exp(weather)

    entry = np.zeros((len(approaches), len(hours)))
    for row, (i, a) in enumerate(approaches):
        if network.upstream(i, a) is not None:
            continue
        arterial = a in ("E", "W")
        base = ARTERIAL_ENTRY_VPD if arterial else CROSS_ENTRY_VPD
        scale = rng_entry.lognormal(-ENTRY_SPREAD ** 2 / 2, ENTRY_SPREAD)
        sign = {"W": 1.0, "E": -1.0}.get(a, 0.0)  # from the W = eastbound
        for k, d in enumerate(days):
            sel = day_of == k
            shape = _shape(day_types[d], hours[sel], sign)
            entry[row, sel] = base * scale * day_level[k] * shape / shape.sum()
    return entry


def _day_factor(day: dt.date, kind: str) -> float:
    if kind == "holiday":
        return DAY_FACTOR_HOLIDAY
    if kind == "weekend":
        return DAY_FACTOR_WEEKEND[0 if day.weekday() == 5 else 1]
    return DAY_FACTOR_WEEKDAY[day.weekday()]


def _inject_faults(network: Network, keys: list[tuple[str, str, str]], counts: np.ndarray,
                   keep: np.ndarray, starts: np.ndarray, day_of: np.ndarray,
                   history_days: list[dt.date], rng: np.random.Generator) -> list[Fault]:
    """Drop rows (keep=False) or freeze counts in place; at most one fault per movement-day."""
    n_signals = len(network.intersections)
    plan = (["dropout"] * max(1, round(DROPOUTS_PER_SIGNAL * n_signals))
            + ["stuck"] * max(1, round(STUCK_PER_SIGNAL * n_signals)))
    through = [k for k, key in enumerate(keys) if key[2] == "T"]
    used: set[tuple[int, int]] = set()
    faults = []
    for kind in plan:
        while True:
            key = int(rng.choice(through if kind == "stuck" else len(keys)))
            day = int(rng.integers(len(history_days)))
            if (key, day) not in used:
                break
        used.add((key, day))
        cols = np.flatnonzero(day_of == day)
        lo, hi = DROPOUT_HOURS if kind == "dropout" else STUCK_HOURS
        n = 4 * int(rng.integers(lo, hi + 1))
        if kind == "dropout":
            first = 4 * int(rng.integers(0, len(cols) // 4 - n // 4 + 1))
        else:
            first = 4 * int(rng.integers(STUCK_DAYTIME[0], STUCK_DAYTIME[1] - n // 4 + 1))
        span = cols[first:first + n]
        value = None
        if kind == "dropout":
            keep[key, span] = False
        else:
            # a frozen detector repeats a plausible reading, never a tell-tale zero
            value = int(max(counts[key, span[0]], 1))
            counts[key, span] = value
        i, a, m = keys[key]
        faults.append(Fault(kind, i, a, m, history_days[day],
                            dt.datetime.fromtimestamp(int(starts[span[0]]), dt.UTC),
                            dt.datetime.fromtimestamp(int(starts[span[-1]]) + INTERVAL_S, dt.UTC),
                            len(span), value))
    return faults


def _frame(keys: list[tuple[str, str, str]], starts: np.ndarray, counts: np.ndarray,
           keep: np.ndarray) -> pd.DataFrame:
    """Counts table in key-major order, without the dropped rows."""
    n_keys, n_t = counts.shape
    mask = keep.ravel()
    key_idx = np.repeat(np.arange(n_keys), n_t)[mask]
    cols = {}
    for j, name in enumerate(("intersection_id", "approach", "movement")):
        labels = sorted({k[j] for k in keys})
        codes = np.array([labels.index(k[j]) for k in keys])[key_idx]
        cols[name] = pd.Categorical.from_codes(codes, categories=labels)
    return pd.DataFrame({
        **cols,
        "interval_start": pd.to_datetime(np.tile(starts, n_keys)[mask], unit="s", utc=True),
        "interval_s": np.int32(INTERVAL_S),
        "count": counts.ravel()[mask],
        "quality": pd.Categorical.from_codes(np.zeros(len(key_idx), dtype=np.int8), categories=["ok"]),
    })


def _clear_partitions(dataset_dir: Path) -> None:
    """Remove earlier generated partitions so a rebuild leaves no stale dates behind."""
    if dataset_dir.is_dir():
        for sub in dataset_dir.glob("date=*"):
            if sub.is_dir():
                shutil.rmtree(sub)


__all__ = ["write_history", "write_sample_history", "day_type", "Fault", "GeneratedHistory"]
