"""Engineer approval of a run's plan: the append-only approvals log and the exported active plan.

Layout, per district under the runs root (three levels above a run folder):

- `approvals.jsonl`      one JSON record per decision; only ever appended to, each write fsynced
- `active/`              the approved plan the controllers load: plan.json, plan.add.xml, its
                         timing sheets (phases.csv, patterns.csv, schedule.csv, actuation.csv),
                         active.json (plan_id, sha256, approved_by, time, run); it is written
                         only after its approval is in the log, so it never exists without one
- `expert_samples.jsonl` rejections that say what the engineer would have done instead: the
                         policy's observation for that intersection and period, and the expert's action

A decision is refused when the plan on disk is not the one the report showed (sha256 recorded in
report.json at render time), and a decision is final: an approved plan is never approved again or
rejected, and a rejected plan is never approved (a new run makes a new plan).

An approval publishes only what was checked: the run is `complete`; the conflict monitor passes
the exact bytes of plan.add.xml that are then written to `active/`; those bytes are what
plan.json exports to, byte for byte, and so are the timing sheets; validation.json and
verdict.json are for this plan id and carry the sha256 of both files as they are now; and the
verdict is "recommended", or the reviewer overrides it with `--override` and a note, which the
log records. Approving a second plan for the same district and date appends a `superseded`
record for the earlier one, and active.json names what it superseded.
"""

from __future__ import annotations

import datetime as dt
import fcntl
import hashlib
import json
import os
import re
import tempfile
from collections.abc import Iterator, Sequence
from contextlib import contextmanager
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Literal

from pipeline import runfolder as rf
from pipeline import runstate
from pipeline.district import District, load_district
from pipeline.errors import UserError
from pipeline.network import PHASES
from pipeline.plan import Plan, minutes
from pipeline.street import street_network

APPROVALS = "approvals.jsonl"
EXPERT_SAMPLES = "expert_samples.jsonl"
ACTIVE = "active"
ACTIVE_JSON = "active.json"
REPORT_JSON = "report.json"
LOCK = ".approvals.lock"
Decision = Literal["approved", "rejected"]
SUPERSEDED = "superseded"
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
    plan_bytes: bytes = b""     # plan.json as read, hashed and published: one read, no second look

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
    return dt.datetime.now(dt.UTC).replace(microsecond=0).isoformat().replace("+00:00", "Z")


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
    try:
        plan_bytes = (run_dir / rf.PLAN).read_bytes()
    except OSError as exc:
        raise UserError(f"{run_dir / rf.PLAN}: not readable ({exc})") from exc
    plan = Plan.parse(plan_bytes, run_dir / rf.PLAN)
    verdict = None
    if (run_dir / rf.VERDICT).is_file():
        try:
            verdict = rf.read_json(run_dir / rf.VERDICT).get("verdict")
        except (OSError, json.JSONDecodeError, AttributeError):
            verdict = None
    return RunUnderReview(run_dir=run_dir, district=district, target_date=str(inputs.get("target_date", "")),
                          run_id=str(inputs.get("run_id") or run_dir.name), plan=plan,
                          plan_sha256=hashlib.sha256(plan_bytes).hexdigest(), verdict=verdict, inputs=inputs,
                          plan_bytes=plan_bytes)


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


def _check_complete(run: RunUnderReview) -> None:
    """Only a run that finished can be approved: an interrupted one has no trustworthy verdict."""
    state = runstate.read_state(run.run_dir)
    if state is None:
        raise UserError(f"{run.run_dir}: no {runstate.STATE}, so nothing says the run finished; rerun it")
    if state.get("state") != "complete":
        at = f" in stage {state['stage']}" if state.get("stage") else ""
        why = f" ({state['detail']})" if state.get("detail") else ""
        raise UserError(f"{run.run_dir}: the run is {state.get('state')}{at}{why}; only a complete run can "
                        "be approved: rerun it")


def run_district(run: RunUnderReview) -> District:
    """The district the run planned, with its network as it was when the plan was made."""
    where = run.inputs.get("district_dir")
    if not where:
        raise UserError(f"{run.run_dir / rf.INPUTS}: names no district_dir, so the plan cannot be checked "
                        "against its network; rerun the nightly")
    district = load_district(where)
    expected = (run.inputs.get("inputs") or {}).get("network")
    actual = rf.sha256_file(district.network_file) if district.network_file.is_file() else None
    if expected != actual:
        raise UserError(f"{district.network_file}: not the network the plan was made on (sha256 "
                        f"{str(actual)[:12]}…, the run used {str(expected)[:12]}…)")
    return district


def programs_to_publish(run: RunUnderReview) -> bytes:
    """The bytes of plan.add.xml, once the conflict monitor passes them and they are exactly what
    plan.json exports to; the same bytes are then published."""
    from pipeline.sumo.programs import plan_to_additional
    from planner.judge import monitor
    path = run.run_dir / rf.PLAN_SUMO
    if not path.is_file():
        raise UserError(f"{run.run_dir}: no {rf.PLAN_SUMO}, so there is nothing to export to the controllers")
    data = path.read_bytes()
    district = run_district(run)
    with tempfile.TemporaryDirectory(prefix="approve-") as tmp:
        network = street_network(district.network_file, district.incumbent_additional, Path(tmp))
        faults = monitor.check_bytes(data, network.path, district.signal, network=network)
        if faults:
            more = f" (and {len(faults) - 1} more)" if len(faults) > 1 else ""
            raise UserError(f"{path}: conflict monitor: {faults[0]}{more}")
        regenerated = plan_to_additional(run.plan, network, Path(tmp) / rf.PLAN_SUMO,
                                         timezone=district.timezone).read_bytes()
    if regenerated != data:
        ours, theirs = regenerated.decode().splitlines(), data.decode(errors="replace").splitlines()
        line = next((k for k, (a, b) in enumerate(zip(ours, theirs)) if a != b), min(len(ours), len(theirs)))
        raise UserError(f"{path} is not the SUMO export of {rf.PLAN} (plan {run.plan.plan_id}): they differ "
                        f"from line {line + 1}")
    return data


def sheets_to_publish(run: RunUnderReview) -> dict[str, bytes]:
    """The bytes of each timing sheet, once they are exactly the sheets plan.json exports to
    (regenerated against the district's network and incumbent); the same bytes are then published."""
    from pipeline import timing_sheets
    folder = run.run_dir / rf.TIMING_SHEETS
    if not folder.is_dir():
        raise UserError(f"{run.run_dir}: no {rf.TIMING_SHEETS}/, so there are no timing sheets for the controllers; "
                        "rerun the nightly")
    district = run_district(run)
    with tempfile.TemporaryDirectory(prefix="approve-") as tmp:
        network = street_network(district.network_file, district.incumbent_additional, Path(tmp))
        expected = timing_sheets.district_sheets(run.plan, network, district).files()
    out: dict[str, bytes] = {}
    for name, ours in expected.items():
        path = folder / name
        try:
            data = path.read_bytes()
        except OSError as exc:
            raise UserError(f"{path}: not readable ({exc}); the timing sheets are incomplete") from exc
        if data != ours:
            mine, theirs = ours.decode().splitlines(), data.decode(errors="replace").splitlines()
            line = next((k for k, (a, b) in enumerate(zip(mine, theirs)) if a != b), min(len(mine), len(theirs)))
            raise UserError(f"{path} is not the timing sheet of {rf.PLAN} (plan {run.plan.plan_id}): they differ "
                            f"from line {line + 1}")
        out[name] = data
    return out


def _read_record(run: RunUnderReview, name: str) -> dict[str, Any]:
    path = run.run_dir / name
    if not path.is_file():
        raise UserError(f"{run.run_dir}: no {name}, so plan {run.plan.plan_id} was never validated; rerun the nightly")
    try:
        rec = rf.read_json(path)
    except (OSError, ValueError) as exc:
        raise UserError(f"{path}: not readable JSON ({exc})") from exc
    if not isinstance(rec, dict):
        raise UserError(f"{path}: expected a JSON object")
    return rec


def _check_validated(run: RunUnderReview, data: bytes, override: bool, note: str | None) -> None:
    """Validation and verdict are for this plan, as it is on disk, and complete; the verdict
    recommends it, or the reviewer overrides it with a note."""
    sumo_sha = hashlib.sha256(data).hexdigest()
    for name in (rf.VALIDATION, rf.VERDICT):
        rec = _read_record(run, name)
        if rec.get("plan_id") != run.plan.plan_id:
            raise UserError(f"{run.run_dir / name} is for plan {rec.get('plan_id')}, not plan {run.plan.plan_id} "
                            f"of {rf.PLAN}: this plan was never validated")
        for key, file, sha in (("plan_sha256", rf.PLAN, run.plan_sha256), ("sumo_sha256", rf.PLAN_SUMO, sumo_sha)):
            if rec.get(key) != sha:
                raise UserError(f"{run.run_dir / file} changed since it was validated ({name} records sha256 "
                                f"{str(rec.get(key))[:12]}…, the file is {sha[:12]}…)")
    rows = _read_record(run, rf.VALIDATION).get("network") or []
    have = {(r.get("variant"), r.get("demand"), r.get("seed")) for r in rows if isinstance(r, dict)}
    need = [(v, lvl, seed) for v in ("candidate", "incumbent") for lvl in run.inputs.get("demand_levels") or []
            for seed in run.inputs.get("seeds") or []]
    lacking = [f"{v} {lvl} seed {seed}" for v, lvl, seed in need if (v, lvl, seed) not in have]
    if not need or lacking:
        raise UserError(f"{run.run_dir / rf.VALIDATION}: validation is incomplete (no "
                        f"{', '.join(lacking) or 'demand levels or seeds in inputs.json'})")
    verdict = _read_record(run, rf.VERDICT)
    if verdict.get("verdict") == "recommended":
        return
    if verdict.get("verdict") != "not recommended":
        raise UserError(f"{run.run_dir / rf.VERDICT}: verdict {verdict.get('verdict')!r}; expected "
                        "'recommended' or 'not recommended'")
    first = (verdict.get("reasons") or ["no reason given"])[0]
    if not override:
        raise UserError(f"validation did not recommend plan {run.plan.plan_id} ({first}); approve it anyway "
                        "only with --override and a --note saying why")
    if not (note or "").strip():
        raise UserError("--override needs --note TEXT: why the plan is approved against its verdict")


def check_decision(run: RunUnderReview, decision: Decision, reviewer: str | None, note: str | None,
                   log: list[dict[str, Any]] | None = None, override: bool = False) -> bytes | None:
    """Every refusal, checked before anything is written or a paused flow is resumed; for an
    approval, the checked bytes of plan.add.xml to publish."""
    if decision not in ("approved", "rejected"):
        raise UserError(f"decision {decision!r}; expected 'approved' or 'rejected'")
    if not (reviewer or "").strip():
        raise UserError("a reviewer is required: --reviewer NAME (who takes responsibility for this decision)")
    if decision == "rejected" and not (note or "").strip():
        raise UserError("a rejection needs a reason: --note TEXT (it goes to the planners and the log)")
    if override and decision != "approved":
        raise UserError("--override applies to an approval only")
    _check_reviewed(run)
    _check_history(run, decision, read_log(run.district_dir) if log is None else log)
    if decision != "approved":
        return None
    _check_complete(run)
    data = programs_to_publish(run)
    _check_validated(run, data, override, note)
    sheets_to_publish(run)
    return data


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


def _atomic_write(data: bytes, dst: Path) -> None:
    tmp = dst.with_name(f".{dst.name}.tmp")
    with open(tmp, "wb") as f:
        f.write(data)
        f.flush()
        os.fsync(f.fileno())
    tmp.replace(dst)


def export_active(run: RunUnderReview, record: dict[str, Any], programs: bytes,
                  superseded: Sequence[dict[str, Any]] = (), sheets: dict[str, bytes] | None = None) -> Path:
    """Write the approved plan (the bytes that were checked) as the district's active plan, with its
    timing sheets; active.json goes last, names it and the earlier approvals for its date that it supersedes."""
    folder = run.district_dir / ACTIVE
    folder.mkdir(parents=True, exist_ok=True)
    _atomic_write(run.plan_bytes, folder / rf.PLAN)
    _atomic_write(programs, folder / rf.PLAN_SUMO)
    for name, data in (sheets or {}).items():   # beside plan.json, as the controllers' files
        _atomic_write(data, folder / name)
    rf.write_json(folder / ACTIVE_JSON, {
        "plan_id": run.plan.plan_id, "sha256": run.plan_sha256,
        "timing_sheets_sha256": {name: hashlib.sha256(data).hexdigest() for name, data in (sheets or {}).items()},
        "sumo_sha256": hashlib.sha256(programs).hexdigest(), "approved_by": record["reviewer"],
        "time": record["time"], "run": str(run.run_dir), "target_date": run.target_date,
        "override": record.get("override", False),
        "superseded": [{k: r.get(k) for k in ("plan_id", "run", "approved_by", "approved_at")} for r in superseded]})
    return folder


def _superseded_by(run: RunUnderReview, log: list[dict[str, Any]], time: str, reviewer: str) -> list[dict[str, Any]]:
    """A `superseded` record for each earlier approved plan of this district and date still in force."""
    gone = {r.get("plan_id") for r in log if r.get("decision") == SUPERSEDED}
    return [{"decision": SUPERSEDED, "plan_id": r.get("plan_id"), "run": r.get("run"), "run_id": r.get("run_id"),
             "district": run.district, "target_date": run.target_date, "superseded_by": run.plan.plan_id,
             "approved_by": r.get("reviewer"), "approved_at": r.get("time"), "reviewer": reviewer, "time": time}
            for r in log if r.get("decision") == "approved" and r.get("district") == run.district
            and r.get("target_date") == run.target_date and r.get("plan_id") != run.plan.plan_id
            and r.get("plan_id") not in gone]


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
    mine = [d for d in decisions if isinstance(d, dict) and d.get("intersection_id") == iid]
    # The period label names the planning period; a correction may also name a narrower window,
    # so decisions whose time falls inside it count as well.
    matching = [d for d in mine if _decision_period(d) == period]
    if not matching:
        # a decision's time is simulation seconds after local midnight: 23 or 25 h on a clock-change day
        start_s, end_s = run_district(run).local_day(dt.date.fromisoformat(run.target_date)).span_s(*period.split("-"))
        matching = [d for d in mine if isinstance(d.get("time_s"), (int, float)) and start_s <= d["time_s"] < end_s]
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
           expert: ExpertCorrection | None = None, via: str = "cli", override: bool = False) -> dict[str, Any]:
    """Record one decision on a run's plan (and export it when approved); return the log record."""
    run = load_run_for_review(run_dir)
    if expert is not None and decision != "rejected":
        raise UserError("an expert action is given with a rejection only")
    if expert is not None and not expert.action and not expert.splits:
        raise UserError("an expert correction needs --action PHASE or --split PHASE=SECONDS")
    folder = run.district_dir
    with _district_lock(folder):
        log = read_log(folder)
        # Again under the lock: a racing reviewer, or a file changed since the command's first check.
        programs = check_decision(run, decision, reviewer, note, log=log, override=override)
        sheets = sheets_to_publish(run) if programs is not None else None   # the bytes checked are published
        reviewer, note = str(reviewer).strip(), (note or "").strip() or None
        time = utc_now()
        sample = expert_sample(run, expert, reviewer, note or "", time) if expert else None
        record: dict[str, Any] = {"run": str(run.run_dir), "run_id": run.run_id, "district": run.district,
                  "target_date": run.target_date, "plan_id": run.plan.plan_id, "plan_sha256": run.plan_sha256,
                  "decision": decision, "reviewer": reviewer, "time": time, "note": note,
                  "verdict": run.verdict, "via": via, "expert_sample": sample is not None,
                  "override": override}
        if programs is not None:
            record["sumo_sha256"] = hashlib.sha256(programs).hexdigest()
        if sheets is not None:
            record["timing_sheets_sha256"] = {n: hashlib.sha256(d).hexdigest() for n, d in sheets.items()}
        _append(folder / APPROVALS, record)
        if sample is not None:
            _append(folder / EXPERT_SAMPLES, sample)
        if decision == "approved":
            superseded = _superseded_by(run, log, time, reviewer)
            for rec in superseded:
                _append(folder / APPROVALS, rec)
            assert programs is not None   # check_decision returns the checked bytes for an approval
            export_active(run, record, programs, superseded, sheets)
    return record


def approve(run_dir: Path | str, reviewer: str | None, note: str | None = None, via: str = "cli",
            override: bool = False) -> dict[str, Any]:
    """Approve a run's plan: log it, then publish it as the district's active plan."""
    return decide(run_dir, "approved", reviewer, note, via=via, override=override)


def reject(run_dir: Path | str, reviewer: str | None, note: str | None,
           expert: ExpertCorrection | None = None, via: str = "cli") -> dict[str, Any]:
    """Reject a run's plan with a reason; the active plan stays as it was."""
    return decide(run_dir, "rejected", reviewer, note, expert=expert, via=via)
