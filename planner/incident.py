"""Incident decisions: an operator's report at one intersection becomes an immediate, checked action.

The steps, each a plain function the incident flow calls as a task:

1. `clean_incident_text`: the operator's text is bounded (MAX_TEXT_CHARS), free of control
   characters and of instructions to the model; anything else is refused with a clear message.
2. Current state: `load_snapshot` reads an observation snapshot (the shape a sensor feed sends,
   below), or `simulated_state` runs the district in SUMO under its active plan on the day's
   demand from WARMUP_S before the incident time and observes every signal then.
3. `decide_incident`: the paper's prompt with the incident information for the reported
   intersection (half-step 1); its other-group neighbours read its message through the two-group
   message network and decide in the next half-step (half-step 2). Whatever the model writes,
   the phase is one of the four; the hold is sized to clear the chosen phase's queue.
4. `check_action`: two short SUMO runs from the same seed, identical up to the incident time, one
   holding the proposed phase and one keeping the active plan, measured over CHECK_S.
5. `evaluate_set`: the paper's emergency action accuracy (EAA) over incident texts with accepted
   actions.

Observation snapshot (JSON). Counts are vehicles per movement, lanes of a movement aggregated;
`queued` are halted vehicles (< 0.1 m/s), `segments` moving vehicles by third of the approach
from the stop line (nearest first). Pressure is the queued count (a feed has no exit-lane queues):

    {"time": "08:15",                                   # optional local HH:MM; else --at
     "intersections": {
       "B0": {"current_phase": "NTST",                 # optional
              "approaches": {
                "E": {"T": {"queued": 4, "segments": [2, 1, 0]}, "L": {"queued": 1, "segments": [0, 0, 1]}},
                "W": {...}, "N": {...}, "S": {...}}},
       "A0": {...}}}                                     # neighbours optional: those present also decide
"""

from __future__ import annotations

import datetime as dt
import hashlib
import json
import re
import unicodedata
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any, Sequence

import pandas as pd

import pipeline.sumo  # noqa: F401  (sets SUMO_HOME before libsumo loads)
import libsumo

from pipeline import runfolder as rf
from pipeline.district import District
from pipeline.errors import UserError
from pipeline.history import partition_dates, read_counts
from pipeline.network import APPROACHES, PHASE_MOVEMENTS, PHASES, Network
from pipeline.sumo.demand import candidate_routes, sample_routes, write_turn_counts
from pipeline.sumo.simulation import Simulation
from planner.messaging import MAX_MESSAGE_CHARS, Message, MessageBoard
from planner.observation import PROMPT_PHASES, DirectionCounts, Observation, PhaseObservation, observer_for
from planner.policies.base import Decision, Policy
from planner.policies.max_pressure import max_pressure_phase
from planner.rollout import ALL_RED_S, GREEN_S, YELLOW_S

MAX_TEXT_CHARS = 2000            # a dispatcher's report fits; a pasted document does not
WARMUP_S = 900                   # simulated time before the incident: queues form, lights settle
CHECK_S = 600                    # horizon of the SUMO check of the action against the plan
SAMPLE_S = 5                     # queue and delay sampling step of the check
SATURATION_HEADWAY_S = 2.0       # 1,800 veh/h per lane: time for one queued vehicle to clear
START_UP_LOST_S = 4.0
MAX_HOLD_S = 90                  # never starve the cross street longer than this
PHASE_APPROACHES = {p: apps for p, (apps, _) in PHASE_MOVEMENTS.items()}
_CONTROL = re.compile(r"[\x00-\x08\x0b\x0c\x0e-\x1f\x7f-\x9f\u200b-\u200f\u202a-\u202e\u2066-\u2069\ufeff]")
# Phrases that address the model rather than describe the street: refused, never forwarded.
_INSTRUCTION = re.compile(
    r"(ignore|disregard|forget|override)\s+(all\s+|any\s+|the\s+|your\s+|previous\s+|prior\s+|above\s+|earlier\s+)*"
    r"(above|previous|prior|earlier|instructions?|prompt|rules?|text|context|observations?)"
    r"|\byou\s+(are|must|should|will)\s+(now\s+)?(answer|choose|respond|reply|say|output|pretend)\b"
    r"|\b(answer|respond|reply|output|choose|select)\s+(only\s+)?(with\s+|in\s+)?[\"'`]?(?-i:[A-Z]{3,6}\b)"
    r"|\b(new|system|developer)\s+(instructions?|prompt|message)\b|^\s*(system|assistant|user)\s*:"
    r"|\\boxed|</?\s*(think|message|system|im_start|im_end)\b|<\|",
    re.IGNORECASE | re.MULTILINE)
# Which approach a report names: "eastbound" traffic arrives from the west, and so on.
_BOUND = {"northbound": "S", "southbound": "N", "eastbound": "W", "westbound": "E"}
_BOUND_OF = {app: word for word, app in _BOUND.items()}
_SIDE = re.compile(r"\b(north|south|east|west)(ern)?\s+(approach|leg|arm|side|crosswalk|lanes?)\b"
                   r"|\bintersection\s+to\s+the\s+(north|south|east|west)\b|\bto\s+the\s+(north|south|east|west)\b"
                   r"|\bnearby\s+(north|south|east|west)(ern)?\b", re.IGNORECASE)


# -- the operator's text ------------------------------------------------------------------
def clean_incident_text(text: str | None) -> str:
    """The incident text as the prompt will carry it, or a UserError saying what is wrong with it."""
    if text is None or not str(text).strip():
        raise UserError("the incident text is empty: describe what happened, e.g. --text \"a crash blocks "
                        "the eastbound through lane\"")
    text = unicodedata.normalize("NFC", str(text))
    if len(text) > MAX_TEXT_CHARS:
        raise UserError(f"the incident text is {len(text)} characters; at most {MAX_TEXT_CHARS} are accepted "
                        "(describe the incident, not the whole log)")
    bad = _CONTROL.search(text)
    if bad:
        raise UserError(f"the incident text holds a control or invisible character (U+{ord(bad.group()):04X}) "
                        f"at position {bad.start()}; send plain text")
    hit = _INSTRUCTION.search(text)
    if hit:
        raise UserError(f"the incident text reads as an instruction to the model ({hit.group().strip()[:40]!r}); "
                        "describe the incident only: the answer is always one of "
                        f"{', '.join(PHASES)}, chosen from the traffic")
    return " ".join(text.split())      # line breaks and tabs become single spaces


def affected_approaches(text: str) -> list[str]:
    """Approaches the report names (eastbound -> W, "to the north" -> N), in N/E/S/W order."""
    low = text.lower()
    found = {app for word, app in _BOUND.items() if word in low}
    for m in _SIDE.finditer(text):
        side = next(g for g in m.groups() if g and g.lower() in ("north", "south", "east", "west"))
        found.add(side[0].upper())
    return [a for a in APPROACHES if a in found]


def parse_at(at: str | None, timezone: str) -> int:
    """--at HH:MM as seconds after local midnight; now (in the district's zone) when not given."""
    if not at:
        from zoneinfo import ZoneInfo
        now = dt.datetime.now(ZoneInfo(timezone))
        return now.hour * 3600 + now.minute * 60
    m = re.fullmatch(r"\s*(\d{1,2}):(\d{2})\s*", at)
    if not m or int(m.group(1)) > 23 or int(m.group(2)) > 59:
        raise UserError(f"--at {at!r}; expected the local time of the incident as HH:MM, e.g. 08:15")
    return int(m.group(1)) * 3600 + int(m.group(2)) * 60


def hhmm(seconds: float) -> str:
    s = int(seconds) % 86400
    return f"{s // 3600:02d}:{s % 3600 // 60:02d}"


def check_intersection(network: Network, intersection_id: str) -> None:
    """The reported intersection must be a signal the planner controls (UserError otherwise)."""
    if intersection_id not in network.intersections:
        observer_for(network, intersection_id)    # raises the network's own clear message


# -- current state: a snapshot file -------------------------------------------------------
def _count(value: Any, where: str) -> int:
    if isinstance(value, bool) or not isinstance(value, int) or value < 0 or value > 10000:
        raise UserError(f"{where}: expected a whole vehicle count 0..10000, got {value!r}")
    return value


def observation_from_entry(intersection_id: str, entry: Any, time_s: float, where: str) -> Observation:
    """One intersection's snapshot entry (see the module doc) as the paper's Observation."""
    if not isinstance(entry, dict) or not isinstance(entry.get("approaches"), dict):
        raise UserError(f"{where}: expected {{\"approaches\": {{\"E\": {{\"T\": {{\"queued\": n, "
                        "\"segments\": [a, b, c]}, \"L\": ...}, ...}}")
    apps = entry["approaches"]
    phases = {}
    for phase in PROMPT_PHASES:
        directions, mov = PHASE_MOVEMENTS[phase]
        counts = []
        for app in directions:
            cell = (apps.get(app) or {}).get(mov) if isinstance(apps.get(app, {}), dict) else None
            if not isinstance(cell, dict):
                raise UserError(f"{where}: approach {app} has no movement {mov} "
                                f"(phase {phase} needs it): add \"{app}\": {{\"{mov}\": {{\"queued\": 0, "
                                "\"segments\": [0, 0, 0]}}")
            segs = cell.get("segments", [0, 0, 0])
            if not isinstance(segs, list) or len(segs) != 3:
                raise UserError(f"{where}: {app}.{mov}.segments: expected three counts, nearest segment first")
            q = _count(cell.get("queued", 0), f"{where}: {app}.{mov}.queued")
            s = [_count(v, f"{where}: {app}.{mov}.segments") for v in segs]
            counts.append(DirectionCounts(q, *s))
        phases[phase] = PhaseObservation(phase, directions, (counts[0], counts[1]),
                                         sum(c.early_queued for c in counts))
    current = entry.get("current_phase")
    if current is not None and current not in PHASES:
        raise UserError(f"{where}: current_phase {current!r}; expected one of {', '.join(PHASES)}")
    return Observation(intersection_id, float(time_s), phases, current)


def load_snapshot(path: Path, network: Network, intersection_id: str,
                  at_s: int) -> tuple[dict[str, Observation], int]:
    """Observations from a snapshot file, keyed by intersection, and the snapshot's time (s after midnight)."""
    path = Path(path)
    if not path.is_file():
        raise UserError(f"{path}: observation file not found")
    try:
        raw = json.loads(path.read_text())
    except (OSError, UnicodeDecodeError, json.JSONDecodeError) as exc:
        raise UserError(f"{path}: not readable JSON ({exc})") from exc
    if not isinstance(raw, dict) or not isinstance(raw.get("intersections"), dict):
        raise UserError(f"{path}: expected {{\"time\": \"HH:MM\", \"intersections\": {{ID: {{\"approaches\": ...}}}}}}")
    if raw.get("time"):
        at_s = parse_at(str(raw["time"]), "UTC")
    entries = raw["intersections"]
    if intersection_id not in entries:
        raise UserError(f"{path}: no observation for intersection {intersection_id!r}; it holds "
                        f"{', '.join(sorted(entries)) or 'none'}")
    out = {}
    for iid, entry in entries.items():
        if iid in network.intersections:
            out[iid] = observation_from_entry(iid, entry, at_s, f"{path}: {iid}")
    return out, at_s


# -- current state: a SUMO run under the active plan ----------------------------------------
def active_plan_file(runs_root: Path, district: District) -> tuple[Path, str]:
    """The programs on the street: the approved active plan if there is one, else the incumbent."""
    active = Path(runs_root) / district.name / "active" / rf.PLAN_SUMO
    if active.is_file():
        plan_id = ""
        meta = active.parent / "active.json"
        if meta.is_file():
            try:
                plan_id = str(rf.read_json(meta).get("plan_id", ""))
            except (OSError, json.JSONDecodeError, AttributeError):
                plan_id = ""
        return active.resolve(), f"active plan {plan_id}".strip()
    if not district.incumbent_file.is_file():
        raise UserError(f"{district.incumbent_file}: incumbent plan not found and no approved active plan")
    return district.incumbent_file.resolve(), "incumbent plan"


def latest_nightly_routes(runs_root: Path, district: District) -> Path | None:
    """Routes of the newest nightly run folder of the district (P50, first seed), if it has any."""
    root = Path(runs_root) / district.name
    if not root.is_dir():
        return None
    found = sorted(root.glob("*/*/demand/routes-p50-s*.rou.xml"),
                   key=lambda p: (p.parents[2].name, p.stat().st_mtime))
    return found[-1].resolve() if found else None


def incident_demand(runs_root: Path, district: District, network: Network, at_s: int,
                    seed: int = 1) -> tuple[Path, str]:
    """Routes for the minutes around the incident: the nightly forecast routes, else the last history day."""
    nightly = latest_nightly_routes(runs_root, district)
    if nightly is not None:
        return nightly, f"forecast routes of run {nightly.parents[1].name} ({nightly.parents[2].name})"
    day = partition_dates(district.history_dir)[-1]
    counts = read_counts(district.history_dir, network, day, day)
    midnight = pd.Timestamp(dt.datetime.combine(day, dt.time(0)), tz=district.timezone)
    begin = (counts["interval_start"] - midnight).dt.total_seconds()
    lo, hi = at_s - WARMUP_S, at_s + CHECK_S + MAX_HOLD_S
    # whole 15-minute intervals overlapping the simulated window, so routeSampler sees full counts
    window = counts[(begin + counts["interval_s"] > lo) & (begin < hi)]
    key = hashlib.sha256(f"{rf.sha256_tree(district.history_dir)}|{day}|{lo}|{hi}|{seed}".encode()).hexdigest()[:12]
    cache = Path(runs_root) / ".cache"
    out = cache / "incident-demand" / f"routes-{day}-{key}.rou.xml"
    label = f"history of {day} (routeSampler, {hhmm(max(lo, 0))}-{hhmm(hi)})"
    if out.is_file():
        return out.resolve(), label
    out.parent.mkdir(parents=True, exist_ok=True)
    cands = candidate_routes(network, cache)
    turns = write_turn_counts(window, network, day, district.timezone, out.with_suffix(".turns.xml"))
    tmp = out.with_name(f".{out.name}.tmp.xml")
    sample_routes(turns, cands, tmp, seed)
    tmp.replace(out)
    return out.resolve(), label


def current_phase(network: Network, intersection_id: str) -> str | None:
    """The phase whose protected movements are green now, read from the running signal (None in a change)."""
    inter = network.intersections[intersection_id]
    state = libsumo.trafficlight.getRedYellowGreenState(inter.tls_id)
    for phase in PHASES:
        want = inter.green_state(phase)
        if len(state) == len(want) and all(s in "Gg" for s, w in zip(state, want) if w == "G"):
            return phase
    return None


def simulated_state(network: Network, routes: Path, plan_file: Path, at_s: int, seed: int = 1) -> dict[str, Observation]:
    """Every signal's observation at the incident time, from SUMO under the active plan."""
    begin = max(0, at_s - WARMUP_S)
    with Simulation(network, routes, [plan_file], begin, at_s + 1, seed) as sim:
        sim.step(at_s)
        out = {}
        for iid in sorted(network.intersections):
            out[iid] = observer_for(network, iid).observe(sim.time_s, current_phase(network, iid))
    return out


# -- the decision ---------------------------------------------------------------------------
@dataclass
class AgentDecision:
    """One intersection's answer in the incident exchange."""

    intersection_id: str
    half_step: int                     # 1: the reported intersection, 2: its neighbours
    phase: str
    hold_s: int
    reasoning: str
    fallback: bool
    fallback_reason: str
    prompt_sha256: str
    output_tokens: int
    messages_in: list[dict] = field(default_factory=list)
    messages_out: list[dict] = field(default_factory=list)
    observation: dict = field(default_factory=dict)


@dataclass
class IncidentDecision:
    """The reported intersection's action and what its neighbours did with its message."""

    action: AgentDecision
    neighbours: list[AgentDecision]
    not_observed: list[str]            # neighbours that got the message but have no observation
    policy: dict


def hold_seconds(obs: Observation, phase: str) -> int:
    """Green to hold: long enough to discharge the longer queue of the phase, in 15 s decision units."""
    queue = max(c.early_queued + c.segment_1 for c in obs.phases[phase].counts)
    need = START_UP_LOST_S + SATURATION_HEADWAY_S * queue
    units = max(1, -(-int(need) // GREEN_S))
    return int(min(MAX_HOLD_S, units * GREEN_S))


def _legal(d: Decision, obs: Observation) -> Decision:
    """A phase outside the four never reaches a signal, whatever the text or the model said."""
    if d.phase in PHASES:
        return d
    return Decision(max_pressure_phase(obs), fallback=True, reasoning=d.reasoning, prompt_sha256=d.prompt_sha256,
                    output_tokens=d.output_tokens, fallback_reason="illegal phase from policy")


def _agent(obs: Observation, d: Decision, half: int, inbox: Sequence[Message], out: Sequence[Message]) -> AgentDecision:
    return AgentDecision(obs.intersection_id, half, d.phase, hold_seconds(obs, d.phase), d.reasoning, d.fallback,
                         d.fallback_reason, d.prompt_sha256, d.output_tokens,
                         [{"from": m.sender, "text": m.text} for m in inbox],
                         [{"to": m.recipient, "text": m.text} for m in out], obs.to_dict())


def relay_messages(sender: str, recipients: Sequence[str], text: str, phase: str, hold_s: int,
                   time_s: float) -> list[Message]:
    """What the reported intersection tells its neighbours when the policy wrote no message itself."""
    body = f"Incident here: {text}"
    tail = f" I hold {phase} for {hold_s} s."
    body = body[:MAX_MESSAGE_CHARS - len(tail) - 1].rstrip() + ("…" if len(body) > MAX_MESSAGE_CHARS - len(tail) - 1 else "")
    return [Message(sender, r, body + tail, time_s) for r in recipients]


def decide_incident(policy: Policy, network: Network, observations: dict[str, Observation],
                    intersection_id: str, text: str) -> IncidentDecision:
    """Half-step 1: the reported intersection decides with the incident; half-step 2: its neighbours."""
    board = MessageBoard(network)
    recipients = board.recipients[intersection_id]
    obs = replace(observations[intersection_id], incident=text, neighbours=recipients)
    d = _legal(policy.decide([obs], [[]])[0], obs)
    hold = hold_seconds(obs, d.phase)
    sent = list(d.messages_out) or relay_messages(intersection_id, recipients, text, d.phase, hold, obs.time_s)
    board.post(sent)
    action = _agent(obs, d, 1, [], sent)
    ids = [n for n in recipients if n in observations]
    neigh_obs = [replace(observations[n], incident="", neighbours=board.recipients[n]) for n in ids]
    inboxes = [board.read(n) for n in ids]
    neighbours = []
    if neigh_obs:
        for o, inbox, nd in zip(neigh_obs, inboxes, policy.decide(neigh_obs, inboxes)):
            nd = _legal(nd, o)
            neighbours.append(_agent(o, nd, 2, inbox, nd.messages_out))
    return IncidentDecision(action, neighbours, [n for n in recipients if n not in observations],
                            policy.identity())


# -- the check ------------------------------------------------------------------------------
class _Meter:
    """Queue (halted vehicles) and delay (vehicle-seconds below the speed limit) on groups of lanes."""

    def __init__(self, groups: dict[str, list[str]]):
        self.groups = groups
        self.max_speed = {ln: libsumo.lane.getMaxSpeed(ln) for lanes in groups.values() for ln in lanes}
        self.queue_sum = {g: 0.0 for g in groups}
        self.queue_max = {g: 0.0 for g in groups}
        self.delay = {g: 0.0 for g in groups}
        self.samples = 0

    def sample(self, dt_s: float) -> None:
        self.samples += 1
        for g, lanes in self.groups.items():
            q = d = 0.0
            for ln in lanes:
                n = libsumo.lane.getLastStepVehicleNumber(ln)
                if n:
                    q += libsumo.lane.getLastStepHaltingNumber(ln)
                    d += n * max(0.0, 1.0 - libsumo.lane.getLastStepMeanSpeed(ln) / self.max_speed[ln])
            self.queue_sum[g] += q
            self.queue_max[g] = max(self.queue_max[g], q)
            self.delay[g] += d * dt_s

    def rows(self) -> dict[str, dict]:
        n = max(self.samples, 1)
        return {g: {"queue_mean_veh": round(self.queue_sum[g] / n, 2), "queue_max_veh": self.queue_max[g],
                    "delay_veh_s": round(self.delay[g], 1)} for g in self.groups}


def _approach_lanes(network: Network) -> dict[tuple[str, str], list[str]]:
    return {(i.id, app): [f"{e}_{k}" for e in chain for k in range(libsumo.edge.getLaneNumber(e))]
            for i in network.intersections.values() for app, chain in i.approach_chains.items()}


def _branch(network: Network, routes: Path, plan_file: Path, at_s: int, seed: int, intersection_id: str,
            phase: str | None, hold_s: int) -> dict[str, dict]:
    """One check run: identical to the other up to `at_s` (same seed), then the action or the plan."""
    inter = network.intersections[intersection_id]
    end = at_s + CHECK_S
    with Simulation(network, routes, [plan_file], max(0, at_s - WARMUP_S), end + 1, seed) as sim:
        sim.step(at_s)
        lanes = _approach_lanes(network)
        groups = {f"{intersection_id}:{app}": lanes[(intersection_id, app)] for app in APPROACHES
                  if (intersection_id, app) in lanes}
        groups["intersection"] = [ln for g in list(groups.values()) for ln in g]
        groups["network"] = sorted({ln for ls in lanes.values() for ln in ls})
        meter = _Meter(groups)
        timeline: list[tuple[float, str | None]] = []
        if phase is not None:
            tls = inter.tls_id
            program = libsumo.trafficlight.getProgram(tls)
            now_state = libsumo.trafficlight.getRedYellowGreenState(tls)
            if current_phase(network, intersection_id) == phase:
                green_from = at_s
            else:   # the change the controller makes: yellow on what is green, all-red, then the phase
                libsumo.trafficlight.setRedYellowGreenState(tls, "".join("y" if c in "Gg" else c for c in now_state))
                timeline += [(at_s + YELLOW_S, inter.red_state())]
                green_from = at_s + YELLOW_S + ALL_RED_S
            timeline += [(green_from, inter.green_state(phase)), (green_from + hold_s, None)]
            if green_from == at_s:
                libsumo.trafficlight.setRedYellowGreenState(tls, inter.green_state(phase))
                timeline.pop(0)
        t = float(at_s)
        while t < end:
            while timeline and timeline[0][0] <= t:
                _, state = timeline.pop(0)
                if state is not None:
                    libsumo.trafficlight.setRedYellowGreenState(inter.tls_id, state)
                else:   # hold over: back to the plan, at the yellow that ends the held phase
                    libsumo.trafficlight.setProgram(inter.tls_id, program)
                    names = _phase_names(inter.tls_id, program)
                    if f"{phase}:y" in names:
                        libsumo.trafficlight.setPhase(inter.tls_id, names.index(f"{phase}:y"))
            sim.step(t + SAMPLE_S)
            t = sim.time_s
            meter.sample(SAMPLE_S)
        return meter.rows()


def _phase_names(tls: str, program: str) -> list[str]:
    for logic in libsumo.trafficlight.getAllProgramLogics(tls):
        if logic.programID == program:
            return [p.name for p in logic.phases]
    return []


def check_action(network: Network, routes: Path, plan_file: Path, at_s: int, intersection_id: str, phase: str,
                 hold_s: int, affected: Sequence[str], seed: int = 1) -> dict[str, Any]:
    """The proposed action held against keeping the active plan: queue and delay over CHECK_S, side by side."""
    keep = _branch(network, routes, plan_file, at_s, seed, intersection_id, None, 0)
    act = _branch(network, routes, plan_file, at_s, seed, intersection_id, phase, hold_s)
    rows = []
    for group in keep:
        label = group.split(":")[1] + " approach" if ":" in group else group
        approach = group.split(":")[1] if ":" in group else None
        rows.append({"scope": group, "label": label,
                     "affected": approach in affected if approach else False,
                     "served_by_action": approach in PHASE_APPROACHES[phase] if approach else False,
                     "plan": keep[group], "action": act[group],
                     "delay_change_veh_s": round(act[group]["delay_veh_s"] - keep[group]["delay_veh_s"], 1)})
    net = next(r for r in rows if r["scope"] == "network")
    return {"horizon_s": CHECK_S, "seed": seed, "from": hhmm(at_s), "to": hhmm(at_s + CHECK_S),
            "rows": rows, "network_delay_change_veh_s": net["delay_change_veh_s"],
            "action_better_network": net["action"]["delay_veh_s"] <= net["plan"]["delay_veh_s"]}


# -- evaluation: emergency action accuracy ---------------------------------------------------
# A weekday-peak state of an arterial signal, used for set items that bring no observation of their
# own: the east-west arterial carries most traffic, so max-pressure picks ETWT on it.
DEFAULT_EVAL_OBSERVATION = {"approaches": {
    "E": {"T": {"queued": 6, "segments": [2, 2, 1]}, "L": {"queued": 2, "segments": [1, 0, 0]}},
    "W": {"T": {"queued": 5, "segments": [2, 1, 1]}, "L": {"queued": 2, "segments": [0, 1, 0]}},
    "N": {"T": {"queued": 4, "segments": [1, 1, 0]}, "L": {"queued": 1, "segments": [1, 0, 0]}},
    "S": {"T": {"queued": 4, "segments": [1, 0, 1]}, "L": {"queued": 1, "segments": [0, 0, 1]}}}}


@dataclass(frozen=True)
class IncidentExample:
    """One evaluation item: the incident text and the actions traffic managers accept."""

    id: str
    text: str
    accepted: tuple[str, ...]
    observation: dict


def load_examples(path: Path) -> list[IncidentExample]:
    """An incident set (JSON lines: id, text, accepted, optional observation); bad lines are UserErrors."""
    path = Path(path)
    if not path.is_file():
        raise UserError(f"{path}: incident set not found")
    out = []
    for n, line in enumerate(path.read_text(encoding="utf-8").splitlines(), 1):
        if not line.strip() or line.lstrip().startswith("#"):
            continue
        try:
            raw = json.loads(line)
        except json.JSONDecodeError as exc:
            raise UserError(f"{path}:{n}: not valid JSON ({exc})") from exc
        accepted = raw.get("accepted") if isinstance(raw, dict) else None
        if isinstance(accepted, str):
            accepted = [accepted]
        if not isinstance(accepted, list) or not accepted or any(a not in PHASES for a in accepted):
            raise UserError(f"{path}:{n}: 'accepted' must list one or more of {', '.join(PHASES)}")
        try:
            text = clean_incident_text(raw.get("text"))
        except UserError as exc:
            raise UserError(f"{path}:{n}: {exc}") from None
        out.append(IncidentExample(str(raw.get("id", n)), text, tuple(accepted),
                                   raw.get("observation") or DEFAULT_EVAL_OBSERVATION))
    if not out:
        raise UserError(f"{path}: no incidents in the set")
    return out


def evaluate_set(policy: Policy, examples: Sequence[IncidentExample]) -> dict[str, Any]:
    """EAA: the share of incidents whose chosen phase is among the accepted actions (one batch per set)."""
    obs = [replace(observation_from_entry(f"X{k}", e.observation, 0.0, f"incident {e.id}"), incident=e.text)
           for k, e in enumerate(examples)]
    decisions = [_legal(d, o) for d, o in zip(policy.decide(obs, [[] for _ in obs]), obs)]
    rows = [{"id": e.id, "text": e.text, "accepted": list(e.accepted), "phase": d.phase,
             "correct": d.phase in e.accepted, "fallback": d.fallback, "fallback_reason": d.fallback_reason,
             "output_tokens": d.output_tokens} for e, d in zip(examples, decisions)]
    usable = [r for r in rows if not r["fallback"]]
    return {"n": len(rows), "eaa": round(sum(r["correct"] for r in rows) / len(rows), 3),
            "fallbacks": len(rows) - len(usable),
            "eaa_usable_answers": round(sum(r["correct"] for r in usable) / len(usable), 3) if usable else None,
            "policy": policy.identity(), "rows": rows}


# -- policy and record ----------------------------------------------------------------------
INCIDENT_BACKENDS = ("max-pressure", "transformers", "vllm", "openai")
PHASE_LABELS = {"ETWT": "east-west through", "NTST": "north-south through", "ELWL": "east-west left turns",
                "NLSL": "north-south left turns"}


def incident_policy(district: District, backend: str | None, model: str | None,
                    server: str = "http://127.0.0.1:8000/v1", timeout_s: float = 60.0,
                    max_new_tokens: int = 512) -> Policy:
    """The deciding policy: the given backend, else the district's configured LLM, else max-pressure."""
    from planner.policies.llm import Sampling
    from planner.policies.registry import make_policy
    if backend is None:
        backend = district.planning.backend if district.planning.policy == "llm" else "max-pressure"
        model = model or district.planning.model
    if backend not in INCIDENT_BACKENDS:
        raise UserError(f"--backend {backend!r}; expected one of {', '.join(INCIDENT_BACKENDS)}")
    if backend == "max-pressure":
        return make_policy("max-pressure")
    return make_policy("llm", backend, model, Sampling(max_new_tokens=max_new_tokens), server, timeout_s)


def incident_id(intersection_id: str, text: str, created_utc: str) -> str:
    """A unique, sortable, path-safe id: UTC time, intersection, a hash of the request."""
    stamp = re.sub(r"[^0-9T]", "", created_utc.replace("Z", ""))[:15] + "Z"
    h = hashlib.sha256(f"{intersection_id}|{text}|{created_utc}|{dt.datetime.now().timestamp()}".encode()).hexdigest()
    return f"{stamp}-{re.sub(r'[^A-Za-z0-9_.-]', '_', intersection_id)[:40]}-{h[:6]}"


def decision_record(*, district: str, intersection_id: str, text: str, at_s: int, state: dict[str, str],
                    decision: IncidentDecision, check: dict[str, Any], created_utc: str,
                    seconds: dict[str, float]) -> dict[str, Any]:
    """The JSON record an operator confirms or dismisses: request, state source, action, neighbours, check."""
    from dataclasses import asdict
    action = asdict(decision.action)
    action["phase_label"] = PHASE_LABELS[action["phase"]]
    return {"schema": 1, "incident_id": incident_id(intersection_id, text, created_utc), "district": district,
            "intersection_id": intersection_id, "text": text, "at": hhmm(at_s), "at_s": at_s,
            "created_utc": created_utc, "affected_approaches": affected_approaches(text),
            "affected_labels": [f"{a} approach ({_BOUND_OF[a]} traffic)" for a in affected_approaches(text)],
            "state": state,
            "action": action, "neighbours": [asdict(n) for n in decision.neighbours],
            "neighbours_not_observed": decision.not_observed, "check": check, "policy": decision.policy,
            "status": "awaiting operator", "seconds": seconds}
