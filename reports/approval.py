"""Engineer approval of a run's plan: the append-only approvals log and the exported active plan.

Layout, per district under the runs root (three levels above a run folder):

- `approvals.jsonl`      one JSON record per decision; only ever appended to, each write fsynced
- `active/`              the approved plan the controllers load: plan.json, plan.add.xml,
                         active.json (plan_id, sha256, approved_by, time, run); it is written only
                         after its approval is in the log, so it never exists without one
- `expert_samples.jsonl` rejections that say what the engineer would have done instead: the
                         policy's observation for that intersection and period, and the expert's action

A decision is refused when the plan on disk is not the one the report showed (sha256 recorded in
report.json at render time), and a decision is final: an approved plan is never approved again or
rejected, and a rejected plan is never approved (a new run makes a new plan).
"""

from __future__ import annotations

import datetime as dt
import fcntl
import json
import os
import re
import shutil
import xml.etree.ElementTree as ET
from contextlib import contextmanager
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Iterator, Literal

from pipeline import runfolder as rf
from pipeline.errors import UserError
from pipeline.network import PHASES
from pipeline.plan import Plan, minutes

APPROVALS = "approvals.jsonl"
EXPERT_SAMPLES = "expert_samples.jsonl"
ACTIVE = "active"
ACTIVE_JSON = "active.json"
REPORT_JSON = "report.json"
LOCK = ".approvals.lock"
Decision = Literal["approved", "rejected"]
_PERIOD = re.compile(r"^\s*(\d{1,2}:\d{2})\s*[-–]\s*(\d{1,2}:\d{2})\s*$")


@dataclass(frozen=True)
class RunUnderReview:
    """A run folder that passed the checks: its plan, the plan's hash and where its district lives."""

    run_dir: Path
    district: str
    target_date: str
    run_id: str
    plan: Plan
    plan_sha256: str
    verdict: str | None
    inputs: dict[str, Any]

    @property
    def district_dir(self) -> Path:
        return district_dir(self.run_dir, self.district)


@dataclass(frozen=True)
class ExpertCorrection:
    """What the engineer would have done: one phase for a moment, or green splits for a period."""

    intersection_id: str
    period: str                                  # "HH:MM-HH:MM"
    action: str | None = None                    # a phase name
    splits: dict[str, int] = field(default_factory=dict)   # phase -> green seconds


def district_dir(run_dir: Path, district: str) -> Path:
    """`<runs root>/<district>/`, the runs root being three levels above the run folder."""
    return Path(run_dir).resolve().parents[2] / district


def utc_now() -> str:
    return dt.datetime.now(dt.timezone.utc).replace(microsecond=0).isoformat().replace("+00:00", "Z")


def read_log(folder: Path) -> list[dict[str, Any]]:
    """Every record of a district's approvals log, oldest first (a torn last line is skipped)."""
    path = Path(folder) / APPROVALS
    if not path.is_file():
        return []
    out = []
    for line in path.read_text().splitlines():
        try:
            rec = json.loads(line)
        except json.JSONDecodeError:
            continue
        if isinstance(rec, dict):
            out.append(rec)
    return out


def flow_run_id(run_dir: Path) -> str | None:
    """The Prefect flow run that produced this run folder, if the nightly flow recorded one."""
    try:
        value = rf.read_json(Path(run_dir) / rf.INPUTS).get("flow_run_id")
    except (OSError, json.JSONDecodeError, AttributeError):
        return None
    return str(value) if value else None


def load_run_for_review(run: Path | str) -> RunUnderReview:
    """Check that `run` is a run folder with a readable plan, and return it; else a UserError."""
    run_dir = Path(run).expanduser()
    if not run_dir.exists():
        raise UserError(f"{run_dir}: no such run folder")
    if not run_dir.is_dir():
        raise UserError(f"{run_dir}: not a run folder (a run folder is runs/<district>/<date>/<run-id>/)")
    run_dir = run_dir.resolve()
    lacking = [n for n in (rf.INPUTS, rf.PLAN) if not (run_dir / n).is_file()]
    if lacking:
        raise UserError(f"{run_dir}: not a run folder (no {' or '.join(lacking)}); expected the folder "
                        "runs/<district>/<date>/<run-id>/ that the nightly run wrote")
    try:
        inputs = rf.read_json(run_dir / rf.INPUTS)
    except (OSError, json.JSONDecodeError) as exc:
        raise UserError(f"{run_dir / rf.INPUTS}: not readable JSON ({exc})") from exc
    district = str(inputs.get("district") or "") if isinstance(inputs, dict) else ""
    if not district:
        raise UserError(f"{run_dir / rf.INPUTS}: names no district")
    if len(run_dir.parents) < 3 or run_dir.parents[1].name != district:
        raise UserError(f"{run_dir}: a run of district {district!r} must sit at runs/{district}/<date>/<run-id>/")
    plan = Plan.read(run_dir / rf.PLAN)
    verdict = None
    if (run_dir / rf.VERDICT).is_file():
        try:
            verdict = rf.read_json(run_dir / rf.VERDICT).get("verdict")
        except (OSError, json.JSONDecodeError, AttributeError):
            verdict = None
    return RunUnderReview(run_dir=run_dir, district=district, target_date=str(inputs.get("target_date", "")),
                          run_id=str(inputs.get("run_id") or run_dir.name), plan=plan,
                          plan_sha256=rf.sha256_file(run_dir / rf.PLAN), verdict=verdict, inputs=inputs)


def _check_reviewed(run: RunUnderReview) -> None:
    """The plan on disk must be the one the report showed the reviewer."""
    path = run.run_dir / REPORT_JSON
    if not path.is_file() or not (run.run_dir / rf.REPORT).is_file():
        raise UserError(f"{run.run_dir}: no report has been rendered for this run, so the plan was not "
                        "reviewed; render report.html and read it before deciding")
    try:
        shown = rf.read_json(path).get("plan_sha256")
    except (OSError, json.JSONDecodeError, AttributeError) as exc:
        raise UserError(f"{path}: not readable ({exc})") from exc
    if shown != run.plan_sha256:
        raise UserError(f"{run.run_dir / rf.PLAN} changed since the report was made (report shows sha256 "
                        f"{str(shown)[:12]}…, the file is now {run.plan_sha256[:12]}…); re-render the report "
                        "and review it again")


def _check_history(run: RunUnderReview, decision: Decision, log: list[dict[str, Any]]) -> None:
    """A decision is final: refuse approving twice, rejecting after approval, approving a rejection."""
    for rec in log:
        if rec.get("plan_id") != run.plan.plan_id:
            continue
        who, when = rec.get("reviewer"), rec.get("time")
        if rec.get("decision") == "approved":
            if decision == "approved":
                raise UserError(f"plan {run.plan.plan_id} was already approved by {who} at {when}")
            raise UserError(f"plan {run.plan.plan_id} was approved by {who} at {when} and is the active plan; "
                            "an approval is not undone by a rejection: approve another run's plan to replace it")
        if rec.get("decision") == "rejected" and decision == "approved":
            raise UserError(f"plan {run.plan.plan_id} was rejected by {who} at {when} ({rec.get('note')!r}); "
                            "a rejected plan is not approved later: start a new run")


def _check_export(run: RunUnderReview) -> Path:
    """The SUMO file to export must exist and be the same plan, before anything is logged."""
    path = run.run_dir / rf.PLAN_SUMO
    if not path.is_file():
        raise UserError(f"{run.run_dir}: no {rf.PLAN_SUMO}, so there is nothing to export to the controllers")
    try:
        pid = ET.parse(path).getroot().get("plan_id")
    except (OSError, ET.ParseError) as exc:
        raise UserError(f"{path}: not a readable SUMO additional file ({exc})") from exc
    if pid is not None and pid != run.plan.plan_id:
        raise UserError(f"{path} holds plan {pid}, but plan.json is plan {run.plan.plan_id}")
    return path


def check_decision(run: RunUnderReview, decision: Decision, reviewer: str | None, note: str | None,
                   log: list[dict[str, Any]] | None = None) -> None:
    """Every refusal, checked before anything is written or a paused flow is resumed."""
    if decision not in ("approved", "rejected"):
        raise UserError(f"decision {decision!r}; expected 'approved' or 'rejected'")
    if not (reviewer or "").strip():
        raise UserError("a reviewer is required: --reviewer NAME (who takes responsibility for this decision)")
    if decision == "rejected" and not (note or "").strip():
        raise UserError("a rejection needs a reason: --note TEXT (it goes to the planners and the log)")
    _check_reviewed(run)
    _check_history(run, decision, read_log(run.district_dir) if log is None else log)
    if decision == "approved":
        _check_export(run)


@contextmanager
def _district_lock(folder: Path) -> Iterator[None]:
    """One decision at a time per district, so two reviewers cannot both approve."""
    folder.mkdir(parents=True, exist_ok=True)
    with open(folder / LOCK, "a") as lock:
        fcntl.flock(lock, fcntl.LOCK_EX)
        try:
            yield
        finally:
            fcntl.flock(lock, fcntl.LOCK_UN)


def _append(path: Path, record: dict[str, Any]) -> None:
    """Append one line and fsync it: the log is the record of who published what."""
    new = not path.exists()
    with open(path, "a", encoding="utf-8") as f:
        f.write(json.dumps(record, sort_keys=True, ensure_ascii=False) + "\n")
        f.flush()
        os.fsync(f.fileno())
    if new:   # the file's directory entry must survive a crash too
        fd = os.open(path.parent, os.O_RDONLY)
        try:
            os.fsync(fd)
        finally:
            os.close(fd)


def _atomic_copy(src: Path, dst: Path) -> None:
    tmp = dst.with_name(f".{dst.name}.tmp")
    shutil.copyfile(src, tmp)
    with open(tmp, "rb+") as f:
        os.fsync(f.fileno())
    tmp.replace(dst)


def export_active(run: RunUnderReview, record: dict[str, Any]) -> Path:
    """Write the approved plan as the district's active plan; active.json goes last and names it."""
    folder = run.district_dir / ACTIVE
    folder.mkdir(parents=True, exist_ok=True)
    _atomic_copy(run.run_dir / rf.PLAN, folder / rf.PLAN)
    _atomic_copy(run.run_dir / rf.PLAN_SUMO, folder / rf.PLAN_SUMO)
    rf.write_json(folder / ACTIVE_JSON, {
        "plan_id": run.plan.plan_id, "sha256": run.plan_sha256,
        "sumo_sha256": rf.sha256_file(folder / rf.PLAN_SUMO), "approved_by": record["reviewer"],
        "time": record["time"], "run": str(run.run_dir), "target_date": run.target_date})
    return folder


def parse_period(text: str) -> str:
    """"HH:MM-HH:MM" normalised to zero-padded hours, or a UserError."""
    m = _PERIOD.match(text or "")
    if not m:
        raise UserError(f"--period {text!r}; expected HH:MM-HH:MM, e.g. 07:00-09:30")
    start, end = (f"{int(t.split(':')[0]):02d}:{t.split(':')[1]}" for t in m.groups())
    if not (0 <= minutes(start) < minutes(end) <= 24 * 60):
        raise UserError(f"--period {text!r}: the start must come before the end, within 00:00-24:00")
    return f"{start}-{end}"


def parse_splits(items: list[str]) -> dict[str, int]:
    """["NTST=30", "ETWT=42"] as {phase: green seconds}, or a UserError."""
    out: dict[str, int] = {}
    for item in items:
        name, sep, secs = item.partition("=")
        if not sep or not secs.strip().isdigit() or int(secs) <= 0:
            raise UserError(f"--split {item!r}; expected PHASE=SECONDS with whole seconds, e.g. NTST=30")
        out[name.strip()] = int(secs)
    return out


def _decision_period(d: dict[str, Any]) -> str | None:
    p = d.get("period")
    if isinstance(p, dict):
        p = f"{p.get('start')}-{p.get('end')}"
    try:
        return parse_period(str(p))
    except UserError:
        return None


def expert_sample(run: RunUnderReview, correction: ExpertCorrection, reviewer: str, note: str,
                  time: str) -> dict[str, Any]:
    """The observation the policy decided on for that intersection and period, with the expert's action."""
    period = parse_period(correction.period)
    iid = correction.intersection_id
    try:
        periods = {f"{p.start}-{p.end}": p for p in run.plan.intersection(iid).periods}
    except KeyError:
        raise UserError(f"--intersection {iid!r} is not in plan {run.plan.plan_id}; it has "
                        f"{', '.join(ip.intersection_id for ip in run.plan.intersections)}") from None
    if correction.action is not None and correction.action not in PHASES:
        raise UserError(f"--action {correction.action!r}; expected one of {', '.join(PHASES)}")
    if correction.splits:
        if period not in periods:
            raise UserError(f"--split needs a period of the plan; {iid} has {', '.join(periods)}")
        known = {ph.name for ph in periods[period].phases}
        unknown = sorted(set(correction.splits) - known)
        if unknown:
            raise UserError(f"--split names phase(s) {unknown} that {iid} {period} does not have "
                            f"({', '.join(sorted(known))})")
    decisions = []
    if (run.run_dir / rf.DECISIONS).is_file():
        for line in (run.run_dir / rf.DECISIONS).read_text().splitlines():
            try:
                decisions.append(json.loads(line))
            except json.JSONDecodeError:
                continue
    start_s, end_s = (minutes(t) * 60 for t in period.split("-"))
    mine = [d for d in decisions if isinstance(d, dict) and d.get("intersection_id") == iid]
    # The period label names the planning period; a correction may also name a narrower window,
    # so decisions whose time falls inside it count as well.
    matching = [d for d in mine if _decision_period(d) == period] or \
               [d for d in mine if isinstance(d.get("time_s"), (int, float)) and start_s <= d["time_s"] < end_s]
    if not matching:
        seen = sorted({_decision_period(d) or str(d.get("period")) for d in mine})
        raise UserError(f"no policy decision for {iid} in {period} in {rf.DECISIONS}; "
                        f"its periods are {', '.join(seen) or 'none'}")
    first = min(matching, key=lambda d: d.get("time_s") or 0)
    expert: dict[str, Any] = {}
    if correction.action:
        expert["action"] = correction.action
    if correction.splits:
        expert["splits"] = dict(correction.splits)
    return {
        "time": time, "reviewer": reviewer, "note": note, "district": run.district, "run": str(run.run_dir),
        "run_id": run.run_id, "plan_id": run.plan.plan_id, "target_date": run.target_date,
        "intersection_id": iid, "period": period, "policy": run.inputs.get("policy") or run.plan.policy,
        "decision_time_s": first.get("time_s"), "prompt_sha256": first.get("prompt_sha256"),
        "prompt": first.get("prompt"), "observation": first.get("observation"),
        "model_phase": first.get("phase"), "model_reasoning": first.get("reasoning"),
        "model_fallback": bool(first.get("fallback")), "decisions_in_period": len(matching),
        "expert": expert}


def decide(run_dir: Path | str, decision: Decision, reviewer: str | None, note: str | None = None,
           expert: ExpertCorrection | None = None, via: str = "cli") -> dict[str, Any]:
    """Record one decision on a run's plan (and export it when approved); return the log record."""
    run = load_run_for_review(run_dir)
    if expert is not None and decision != "rejected":
        raise UserError("an expert action is given with a rejection only")
    if expert is not None and not expert.action and not expert.splits:
        raise UserError("an expert correction needs --action PHASE or --split PHASE=SECONDS")
    folder = run.district_dir
    with _district_lock(folder):
        check_decision(run, decision, reviewer, note)     # again under the lock: a racing reviewer
        reviewer, note = str(reviewer).strip(), (note or "").strip() or None
        time = utc_now()
        sample = expert_sample(run, expert, reviewer, note or "", time) if expert else None
        record = {"run": str(run.run_dir), "run_id": run.run_id, "district": run.district,
                  "target_date": run.target_date, "plan_id": run.plan.plan_id, "plan_sha256": run.plan_sha256,
                  "decision": decision, "reviewer": reviewer, "time": time, "note": note,
                  "verdict": run.verdict, "via": via, "expert_sample": sample is not None}
        _append(folder / APPROVALS, record)
        if sample is not None:
            _append(folder / EXPERT_SAMPLES, sample)
        if decision == "approved":
            export_active(run, record)
    return record


def approve(run_dir: Path | str, reviewer: str | None, note: str | None = None, via: str = "cli") -> dict[str, Any]:
    """Approve a run's plan: log it, then publish it as the district's active plan."""
    return decide(run_dir, "approved", reviewer, note, via=via)


def reject(run_dir: Path | str, reviewer: str | None, note: str | None,
           expert: ExpertCorrection | None = None, via: str = "cli") -> dict[str, Any]:
    """Reject a run's plan with a reason; the active plan stays as it was."""
    return decide(run_dir, "rejected", reviewer, note, expert=expert, via=via)
