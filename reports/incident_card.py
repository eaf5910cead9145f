"""Incident decision records: written whole or not at all, shown as a card, confirmed or dismissed by an operator.

Layout under the runs root, per district:

- `incidents/<id>/decision.json`  the decision record (request, state source, action, neighbours,
                                  check, policy, timings); never changed after it is written
- `incidents/<id>/card.html`      the same for the operator, rendered with autoescaping
- `incidents/<id>/override.json`  written only on confirmation: the action for the controller
- `approvals.jsonl`               the district's audit trail, shared with plan approvals; one record
                                  of kind "incident" per confirmation or dismissal

A record folder is assembled under a hidden temporary name and renamed into place, so a failure
at any step (a backend that is down, SUMO) leaves no half-written record. A decision on an
incident is final: it is confirmed or dismissed once.
"""

from __future__ import annotations

import datetime as dt
import json
import os
import re
import shutil
import tempfile
from pathlib import Path
from typing import Any, Literal

from approval.gate import APPROVALS, _append, _district_lock, read_log, utc_now
from pipeline import runfolder as rf
from pipeline.errors import UserError

INCIDENTS = "incidents"
RECORD = "decision.json"
CARD = "card.html"
OVERRIDE = "override.json"
KIND = "incident"
DEFAULT_CONFIRM_WITHIN_MIN = 10   # traffic moves on: an action proposed longer ago describes a past state
OperatorDecision = Literal["confirmed", "dismissed"]
_ID = re.compile(r"^[A-Za-z0-9][A-Za-z0-9_.-]{0,120}$")


def safe_name(text: str) -> str:
    """An id fragment safe in a path: letters, digits, '-', '_' and '.' only."""
    return re.sub(r"[^A-Za-z0-9_.-]", "_", text)[:40] or "x"


def render_card(record: dict[str, Any]) -> str:
    """The operator's card: decision, reasoning, messages and the SUMO check side by side (autoescaped)."""
    from reports.render import environment
    return environment().get_template("incident_card.html.j2").render(r=record)


def write_record(runs_root: Path, district: str, record: dict[str, Any]) -> Path:
    """Write decision.json and card.html into incidents/<id>/ in one rename; return the folder."""
    incident_id = record["incident_id"]
    if not _ID.match(incident_id):
        raise UserError(f"incident id {incident_id!r} is not a safe folder name")
    parent = Path(runs_root) / district / INCIDENTS
    parent.mkdir(parents=True, exist_ok=True)
    final = parent / incident_id
    if final.exists():
        raise UserError(f"{final}: an incident record with this id exists already")
    card = render_card(record)           # rendered before anything lands on disk
    tmp = Path(tempfile.mkdtemp(prefix=f".{incident_id}.", dir=parent))
    try:
        rf.write_json(tmp / RECORD, record)
        (tmp / CARD).write_text(card, encoding="utf-8")
        for f in (tmp / RECORD, tmp / CARD):
            with open(f, "rb+") as fh:
                os.fsync(fh.fileno())
        tmp.chmod(0o755)
        tmp.rename(final)
    except BaseException:
        shutil.rmtree(tmp, ignore_errors=True)
        raise
    return final


def confirm_window(proposed_utc: str, within_min: int = DEFAULT_CONFIRM_WITHIN_MIN) -> dict[str, Any]:
    """When the proposal was written and until when it may be confirmed."""
    proposed = _utc(proposed_utc)
    return {"proposed_utc": proposed_utc, "confirm_within_min": within_min,
            "confirm_by_utc": (proposed + dt.timedelta(minutes=within_min)).isoformat().replace("+00:00", "Z")}


def _utc(stamp: str) -> dt.datetime:
    return dt.datetime.fromisoformat(stamp.replace("Z", "+00:00"))


def check_not_stale(record: dict[str, Any], now_utc: str) -> None:
    """A confirmation after the record's window is refused: the state it was decided on has passed."""
    proposed = record.get("proposed_utc") or record.get("created_utc")
    if not proposed:
        return
    within = int(record.get("confirm_within_min") or DEFAULT_CONFIRM_WITHIN_MIN)
    deadline = _utc(record.get("confirm_by_utc") or confirm_window(proposed, within)["confirm_by_utc"])
    now = _utc(now_utc)
    if now > deadline:
        age = int((now - _utc(proposed)).total_seconds() // 60)
        raise UserError(f"incident {record.get('incident_id')} was proposed {age} min ago ({proposed}); it is stale "
                        f"after {within} min ([planning] incident_confirm_within_min): propose it again with "
                        "signalplan incident, or dismiss it")


def find_incident(runs_root: Path, incident_id: str) -> tuple[Path, dict[str, Any]]:
    """The record folder of an incident id under any district of the runs root, and its record."""
    if not _ID.match(incident_id or ""):
        raise UserError(f"incident id {incident_id!r}: expected the id `signalplan incident` printed")
    root = Path(runs_root)
    hits = sorted(root.glob(f"*/{INCIDENTS}/{incident_id}/{RECORD}"))
    if not hits:
        raise UserError(f"no incident {incident_id} under {root} (looked in <runs>/<district>/{INCIDENTS}/)")
    try:
        record = rf.read_json(hits[0])
    except (OSError, json.JSONDecodeError) as exc:
        raise UserError(f"{hits[0]}: not readable ({exc})") from exc
    return hits[0].parent, record


def incident_status(district_dir: Path, incident_id: str) -> dict[str, Any] | None:
    """The confirmation or dismissal already logged for an incident, if any."""
    for rec in read_log(district_dir):
        if rec.get("kind") == KIND and rec.get("incident_id") == incident_id:
            return rec
    return None


def decide_incident_record(runs_root: Path, incident_id: str, decision: OperatorDecision, operator: str | None,
                           note: str | None = None, via: str = "cli") -> dict[str, Any]:
    """Confirm or dismiss an incident decision: log it in approvals.jsonl; a confirmation writes the override."""
    if not (operator or "").strip():
        raise UserError("an operator is required: --operator NAME (who takes responsibility for this decision)")
    if decision == "dismissed" and not (note or "").strip():
        raise UserError("a dismissal needs a reason: --note TEXT (it goes to the log)")
    folder, record = find_incident(runs_root, incident_id)
    district_dir = folder.parents[1]
    sha = rf.sha256_file(folder / RECORD)
    with _district_lock(district_dir):
        prior = incident_status(district_dir, incident_id)
        if prior is not None:
            raise UserError(f"incident {incident_id} was already {prior.get('decision')} by {prior.get('operator')} "
                            f"at {prior.get('time')}; a decision on an incident is final")
        if decision == "confirmed":
            check_not_stale(record, utc_now())
        action = record.get("action", {})
        assert operator is not None   # refused above when missing or blank
        entry = {"kind": KIND, "incident_id": incident_id, "district": record.get("district"),
                 "intersection_id": record.get("intersection_id"), "decision": decision,
                 "operator": operator.strip(), "note": (note or "").strip() or None, "time": utc_now(),
                 "phase": action.get("phase"), "hold_s": action.get("hold_s"), "record_sha256": sha,
                 "record": str(folder / RECORD), "policy": (record.get("policy") or {}).get("model")
                 or (record.get("policy") or {}).get("policy"), "via": via}
        _append(district_dir / APPROVALS, entry)
        if decision == "confirmed":   # written only after the log holds the confirmation
            rf.write_json(folder / OVERRIDE, {
                "incident_id": incident_id, "intersection_id": record.get("intersection_id"),
                "phase": action.get("phase"), "hold_s": action.get("hold_s"), "confirmed_by": entry["operator"],
                "time": entry["time"], "record_sha256": sha})
    return entry
