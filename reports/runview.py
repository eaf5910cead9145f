"""Read a run folder for the report, tolerating any missing or unreadable file.

An early or failed run leaves only some files; every loader here returns None with the reason,
so the report says "not available" for that section instead of failing.
"""

from __future__ import annotations

import datetime as dt
import json
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any
from zoneinfo import ZoneInfo, ZoneInfoNotFoundError

import pyarrow as pa
import pyarrow.dataset as pads
import pyarrow.parquet as pq

from pipeline import runfolder as rf
from pipeline.district import REPO_ROOT, load_district
from pipeline.errors import UserError
from pipeline.plan import Plan
from pipeline.schema import COUNTS, FORECAST

HISTORY_WEEKS = 4          # same-weekday days of history drawn under the forecast


@dataclass
class RunView:
    """Everything the report shows, read once; `missing` says why a file is absent."""

    run_dir: Path
    inputs: dict[str, Any] | None = None
    plan: Plan | None = None
    plan_sha256: str | None = None
    incumbent: Plan | None = None
    verdict: dict[str, Any] | None = None
    validation: dict[str, list[dict[str, Any]]] | None = None
    findings: list[dict[str, Any]] | None = None
    decisions: list[dict[str, Any]] | None = None
    forecast: pa.Table | None = None
    history: pa.Table | None = None           # counts of the same weekday, last HISTORY_WEEKS weeks
    imputed_by_intersection: dict[str, dict[str, int]] | None = None   # quality -> rows, all history
    timezone: str = "UTC"
    timezone_source: str = "no district timezone found; times in UTC"
    missing: dict[str, str] = field(default_factory=dict)

    @property
    def district(self) -> str:
        return str((self.inputs or {}).get("district") or (self.plan.district if self.plan else "unknown"))

    @property
    def target_date(self) -> str:
        return str((self.inputs or {}).get("target_date") or (self.plan.target_date if self.plan else "unknown"))

    @property
    def run_id(self) -> str:
        return str((self.inputs or {}).get("run_id") or self.run_dir.name)

    def tz(self) -> ZoneInfo:
        return ZoneInfo(self.timezone)


def _json(view: RunView, name: str) -> Any:
    path = view.run_dir / name
    if not path.is_file():
        view.missing[name] = f"{name} is not in the run folder"
        return None
    try:
        return json.loads(path.read_text())
    except (OSError, UnicodeDecodeError, json.JSONDecodeError) as exc:
        view.missing[name] = f"{name} could not be read ({exc})"
        return None


def _plan(view: RunView, name: str) -> Plan | None:
    path = view.run_dir / name
    if not path.is_file():
        view.missing[name] = f"{name} is not in the run folder"
        return None
    try:
        return Plan.read(path)
    except (UserError, ValueError) as exc:
        view.missing[name] = f"{name} is not a valid plan ({exc})"
        return None


def _decisions(view: RunView) -> list[dict[str, Any]] | None:
    path = view.run_dir / rf.DECISIONS
    if not path.is_file():
        view.missing[rf.DECISIONS] = f"{rf.DECISIONS} is not in the run folder"
        return None
    out, bad = [], 0
    for line in path.read_text(errors="replace").splitlines():
        if not line.strip():
            continue
        try:
            row = json.loads(line)
        except json.JSONDecodeError:
            bad += 1     # a run killed mid-line leaves a torn last line; the rest is still good
            continue
        if isinstance(row, dict):
            out.append(row)
    if bad:
        view.missing[rf.DECISIONS + ":torn"] = f"{bad} unreadable line(s) in {rf.DECISIONS} skipped"
    return out


def _forecast(view: RunView) -> pa.Table | None:
    path = view.run_dir / rf.FORECAST
    if not path.is_file():
        view.missing[rf.FORECAST] = f"{rf.FORECAST} is not in the run folder"
        return None
    try:
        table = pq.read_table(path)
        return table.select(FORECAST.names).cast(FORECAST)
    except (OSError, pa.ArrowException, KeyError) as exc:
        view.missing[rf.FORECAST] = f"{rf.FORECAST} does not match the Forecast schema ({exc})"
        return None


def _history_path(view: RunView) -> Path | None:
    raw = (view.inputs or {}).get("history")
    if not raw:
        view.missing["history"] = "inputs.json names no history dataset"
        return None
    path = Path(raw)
    candidates = [path] if path.is_absolute() else [view.run_dir / path, Path.cwd() / path, REPO_ROOT / path]
    for c in candidates:
        if c.is_dir():
            return c
    view.missing["history"] = f"history dataset {raw} is not on this machine"
    return None


def _history(view: RunView) -> None:
    """Same-weekday counts of the last weeks (for the forecast chart) and quality totals."""
    root = _history_path(view)
    if root is None:
        return
    try:
        target = dt.date.fromisoformat(view.target_date)
    except ValueError:
        view.missing["history"] = f"target date {view.target_date!r} is not an ISO date"
        return
    parts = {}
    for d in root.glob("date=*"):
        try:
            day = dt.date.fromisoformat(d.name.removeprefix("date="))
        except ValueError:
            continue
        files = sorted(str(f) for f in d.glob("*.parquet"))
        if files and day < target:
            parts[day] = files
    if not parts:
        view.missing["history"] = f"history dataset {root} has no partition before {target}"
        return
    try:
        all_files = [f for day in sorted(parts) for f in parts[day]]
        full = pads.dataset(all_files, schema=COUNTS, format="parquet")
        quality = full.to_table(columns=["intersection_id", "quality"]).group_by(
            ["intersection_id", "quality"]).aggregate([([], "count_all")])
        by: dict[str, dict[str, int]] = {}
        for row in quality.to_pylist():
            by.setdefault(row["intersection_id"], {})[row["quality"]] = row["count_all"]
        view.imputed_by_intersection = by
        same = [day for day in sorted(parts) if day.weekday() == target.weekday()][-HISTORY_WEEKS:]
        if same:
            files = [f for day in same for f in parts[day]]
            view.history = pads.dataset(files, schema=COUNTS, format="parquet").to_table()
    except (OSError, pa.ArrowException) as exc:
        view.missing["history"] = f"history dataset {root} could not be read ({exc})"


def _timezone(view: RunView) -> None:
    """Local time for charts: inputs.json's timezone, else the district's own settings."""
    tz = (view.inputs or {}).get("timezone")
    source = "inputs.json"
    if not tz:
        folder = REPO_ROOT / "districts" / view.district
        if (folder / "district.toml").is_file():
            try:
                tz, source = load_district(folder).timezone, f"districts/{view.district}/district.toml"
            except (UserError, OSError, ValueError):
                tz = None
    if tz:
        try:
            ZoneInfo(tz)
            view.timezone, view.timezone_source = tz, f"local time ({tz}, from {source})"
        except (ZoneInfoNotFoundError, ValueError):
            pass


def load_run(run_dir: Path) -> RunView:
    """Read every file the report uses from one run folder."""
    view = RunView(run_dir=Path(run_dir))
    view.inputs = _json(view, rf.INPUTS)
    if view.inputs is not None and not isinstance(view.inputs, dict):
        view.missing[rf.INPUTS] = f"{rf.INPUTS} is not a JSON object"
        view.inputs = None
    view.plan = _plan(view, rf.PLAN)
    if (view.run_dir / rf.PLAN).is_file():
        view.plan_sha256 = rf.sha256_file(view.run_dir / rf.PLAN)
    view.incumbent = _plan(view, rf.INCUMBENT)
    view.verdict = _json(view, rf.VERDICT)
    view.validation = _json(view, rf.VALIDATION)
    view.findings = _json(view, rf.FINDINGS)
    view.decisions = _decisions(view)
    view.forecast = _forecast(view)
    _timezone(view)
    _history(view)
    return view
