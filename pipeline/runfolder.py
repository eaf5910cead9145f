"""The run folder: `runs/<district>/<target-date>/<run-id>/`, where every stage leaves its output.

Files (each written by one stage, read by the later ones and by the report):

- `inputs.json`      run id, district, target date, input hashes, versions, policy identity,
                     seeds and demand levels
- `findings.json`    data-quality findings: list of {check, intersection_id, approach, movement,
                     day, rows, detail, action}
- `forecast.parquet` the Forecast contract for the target day, per series the district counts
                     (movements, or detectors)
- `forecast-movements.parquet`  a detector district's forecast as movement volumes (turns.csv
                     ratios or the lanes' split), what the planner designs for
- `plan.json`        the candidate plan (Plan contract); `plan.add.xml` the same as SUMO programs
- `timing-sheets/`   the candidate as timing sheets (phases.csv, patterns.csv, schedule.csv,
                     actuation.csv; pipeline/timing_sheets.py): what an engineer keys into a controller
- `incumbent.json`   the plan on the street today, as a Plan
- `rollouts.json`    green time the policy gave each phase, per period and intersection
- `decisions.jsonl`  one policy decision per line: {period, time_s, intersection_id, phase,
                     fallback, reasoning, prompt_sha256, observation}
- `validation.json`  {"network": [per (variant, demand, seed) metrics], "approaches": [per
                     (variant, demand, seed, intersection, approach) delay, queue, LOS]}
- `demand/fit-<level>-s<seed>.json`  how closely routeSampler's routes meet the forecast counts
                     (turn counts, or a detector district's edge counts and turning ratios):
                     counts_kind, vehicles short and extra, share of counts within GEH 5
- `monitor.json`     the conflict monitor on plan.add.xml when the plan was made: {plan_id,
                     sumo_sha256, faults: [...]}
- `verdict.json`     {plan_id, plan_sha256, sumo_sha256, verdict: "recommended" | "not recommended",
                     reasons: [...], notes: [...], monitor: [faults]}; validation.json carries the same
                     plan_id and hashes: what was simulated and judged, checked again by `approve`
- `state.json`       running | interrupted | complete (pipeline/runstate.py)
- `summary.json`     stage wall seconds and headline figures
- `report.html`, `run.log`
"""

from __future__ import annotations

import hashlib
import json
from pathlib import Path
from typing import Any

INPUTS = "inputs.json"
FINDINGS = "findings.json"
FORECAST = "forecast.parquet"
MOVEMENT_FORECAST = "forecast-movements.parquet"
PLAN = "plan.json"
PLAN_SUMO = "plan.add.xml"
TIMING_SHEETS = "timing-sheets"
INCUMBENT = "incumbent.json"
ROLLOUTS = "rollouts.json"
DECISIONS = "decisions.jsonl"
VALIDATION = "validation.json"
VERDICT = "verdict.json"
SUMMARY = "summary.json"
MONITOR = "monitor.json"
SCREENING = "candidates/screening.json"
DEMAND_FIT = "demand/fit-{level}-s{seed}.json"
REPORT = "report.html"
LOG = "run.log"


def sha256_file(path: Path) -> str:
    h = hashlib.sha256()
    with open(path, "rb") as f:
        for chunk in iter(lambda: f.read(1 << 20), b""):
            h.update(chunk)
    return h.hexdigest()


def sha256_tree(path: Path) -> str:
    """Hash of a file, or of every file under a folder (names and contents, in sorted order)."""
    path = Path(path)
    if path.is_file():
        return sha256_file(path)
    h = hashlib.sha256()
    for f in sorted(p for p in path.rglob("*") if p.is_file()):
        h.update(str(f.relative_to(path)).encode())
        h.update(sha256_file(f).encode())
    return h.hexdigest()


def plan_seal(run: Path, plan_id: str) -> dict[str, str]:
    """The plan id and the sha256 of both plan files: sealed into what validation wrote."""
    return {"plan_id": plan_id, "plan_sha256": sha256_file(Path(run) / PLAN),
            "sumo_sha256": sha256_file(Path(run) / PLAN_SUMO)}


def run_id_for(inputs: dict[str, str], settings: dict[str, Any]) -> str:
    """Same inputs and settings give the same run id, so a rerun lands in the same folder."""
    body = json.dumps({"inputs": inputs, "settings": settings}, sort_keys=True, default=str)
    return hashlib.sha256(body.encode()).hexdigest()[:12]


def run_dir(out_root: Path, district: str, target_date: str, run_id: str) -> Path:
    d = Path(out_root) / district / target_date / run_id
    d.mkdir(parents=True, exist_ok=True)
    return d


def write_json(path: Path, obj: Any) -> Path:
    """Write JSON atomically: a run killed mid-write never leaves half a file."""
    tmp = path.with_suffix(path.suffix + ".tmp")
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp.write_text(json.dumps(obj, indent=2, sort_keys=True, default=str) + "\n")
    tmp.replace(path)
    return path


def read_json(path: Path) -> Any:
    return json.loads(Path(path).read_text())
