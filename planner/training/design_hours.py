"""The demand the training rollouts run on: each period's design hour of the district's own day.

The newest nightly run's forecast and its P50 routes when the district has one (the demand the
policy will plan on); otherwise the busiest day of the history's last week (a policy has to learn
the peak's queues, and a quiet Sunday has few), its periods cut as the nightly cuts a forecast's, and
routes sampled by routeSampler for each design hour only.
"""

from __future__ import annotations

import datetime as dt
import hashlib
from dataclasses import dataclass
from pathlib import Path

import pandas as pd

from pipeline import runfolder as rf
from pipeline.detectors import district_detectors
from pipeline.district import District
from pipeline.history import partition_dates, read_counts
from pipeline.network import Network
from pipeline.sumo.demand import candidate_routes, routes_from_counts
from planner.design.distill import design_hour
from planner.design.periods import periods_from_forecast
from planner.incident.state import latest_nightly_routes

BUSIEST_OF_DAYS = 7


@dataclass(frozen=True)
class DesignHour:
    """One period's busiest hour and the routes that drive it, [begin_s, end_s) after local midnight."""

    period: str
    begin_s: int
    end_s: int
    routes: Path


def design_hours(district: District, network: Network, runs_root: Path, work_dir: Path,
                 seed: int = 1, limit: int = 0) -> tuple[list[DesignHour], str]:
    """Each period's design hour with its routes (only the `limit` busiest periods; 0: all), and where the
    demand came from (for the model card)."""
    routes = latest_nightly_routes(runs_root, district)
    if routes is not None:
        run = routes.parents[1]
        fc_file = run / rf.MOVEMENT_FORECAST if (run / rf.MOVEMENT_FORECAST).is_file() else run / rf.FORECAST
        fc = pd.read_parquet(fc_file)
        day = dt.date.fromisoformat(str(rf.read_json(run / rf.INPUTS)["target_date"]))
        hours = [DesignHour(name, b, e, routes) for name, b, e in _spans(district, fc, day, limit)]
        return hours, f"forecast of nightly run {run.name} ({day})"
    counting = district_detectors(district, network)
    day, counts = busiest_recent_day(district, network, set(counting[0].detectors) if counting is not None else None)
    cache = Path(runs_root) / ".cache"
    cands = candidate_routes(network, cache)
    begin = (counts["interval_start"] - district.local_day(day).midnight).dt.total_seconds()
    hours = []
    for name, b, e in _spans(district, counts.assign(p50=counts["count"]), day, limit):
        key = hashlib.sha256(f"{rf.sha256_tree(district.history_dir)}|{day}|{b}|{e}|{seed}".encode()).hexdigest()[:12]
        out = Path(work_dir) / f"routes-{day}-{key}.rou.xml"
        if not out.is_file():
            out.parent.mkdir(parents=True, exist_ok=True)
            window = counts[(begin + counts["interval_s"] > b) & (begin < e)]
            tmp = out.with_name(f".{out.name}.tmp.xml")
            routes_from_counts(window, network, counting, day, district.timezone, cands, tmp, seed)
            tmp.replace(out)
        hours.append(DesignHour(name, b, e, out.resolve()))
    return hours, f"history of {day} (routeSampler per design hour)"


def busiest_recent_day(district: District, network: Network,
                       detectors: set[str] | None = None) -> tuple[dt.date, pd.DataFrame]:
    """The day of the history's last BUSIEST_OF_DAYS with the most counted vehicles (the later on a tie),
    and its counts."""
    last_week = partition_dates(district.history_dir)[-BUSIEST_OF_DAYS:]
    week = read_counts(district.history_dir, network, last_week[0], last_week[-1], detectors=detectors)
    local_date = week["interval_start"].dt.tz_convert(district.timezone).dt.date
    day = max(last_week, key=lambda d: (float(week.loc[local_date == d, "count"].sum()), d))
    return day, week[local_date == day]


def _spans(district: District, fc: pd.DataFrame, day: dt.date, limit: int) -> list[tuple[str, int, int]]:
    """(period, begin_s, end_s) of each period's design hour, as the nightly plans them (seconds after local
    midnight, right on 23- and 25-hour days); busiest first when only `limit` are kept."""
    local = district.local_day(day)
    midnight = local.midnight
    out = []
    for start, end in periods_from_forecast(fc, district.planning.period_boundaries, timezone=district.timezone):
        b, e = design_hour(fc, start, end, local)
        out.append((f"{start}-{end}", int(b), int(e)))
    if limit:
        t = (fc["interval_start"] - midnight).dt.total_seconds()
        volume = {name: float(fc.loc[(t >= b) & (t < e), "p50"].sum()) for name, b, e in out}
        out = sorted(sorted(out, key=lambda s: -volume[s[0]])[:limit], key=lambda s: s[1])
    return out
