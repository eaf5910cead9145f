"""Incident categories read from the operator's text, and the rule policy that serves what each implies.

The categories are the paper's classes of out-of-distribution incidents (vehicle accidents and
blocked lanes, pedestrians on the road, school times and events, emergency-vehicle priority) with
the responses its traffic managers recorded:

- *emergency vehicle*: serve its path: the road it arrives on, so it passes without stopping;
- *procession* (a marathon, a parade) along a road: serve that road, the event's path;
- *road closed* in both directions (a leg or a road shut to all traffic): serve the other road, the
  only one that can move;
- *congestion or a surge* on a movement (a jam, a queue backing up or stretching back, a spill-back
  out of a turn pocket, heavy traffic approaching, more traffic from a school letting out): serve that
  movement, to discharge it;
- *pedestrians* in or blocking a crosswalk, or struck: serve the crossing road, so no traffic turns
  into them; pedestrians waiting to cross along a road: serve that road (they walk with it);
- *blocked lane or leg* (a crash, a stalled or stopped vehicle, a crew, debris): its traffic cannot
  move, so serve the crossing road.

The first category that matches, in that order, decides; a crash that has traffic backed up is a
congestion to discharge, as in the paper's first example. The text gives the road (and the movement
when it names a left or right turn); the observation chooses among the phases that serve it (or, for a
blocked or closed road, among the phases that stop it and serve the other road) by pressure. The
phases are the signal's own (`planner.control.phases`): the paper's four on a four-phase cross, a T-junction's
or a cluster's own elsewhere, each with the approaches and movements it serves. With no category, no
approach named, or no phase of the signal that does what the text implies, the observation alone
decides (max-pressure), and the reasoning says why.
"""

from __future__ import annotations

import re
from collections.abc import Sequence
from dataclasses import dataclass

from pipeline.network import APPROACHES
from planner.control.messaging import Message
from planner.control.observation import Observation
from planner.incident.text import affected_approaches
from planner.policies.base import Decision
from planner.policies.max_pressure import max_pressure_phase

ROAD_OF = {"N": "NS", "S": "NS", "E": "EW", "W": "EW"}
CROSSING = {"NS": "EW", "EW": "NS"}
ROAD_LABEL = {"NS": "north-south", "EW": "east-west"}


def _words(*alternatives: str) -> re.Pattern:
    return re.compile(r"\b(" + "|".join(alternatives) + r")", re.IGNORECASE)


# Each category: its name, the words that mark it, and what it serves ("path"/"movement": the named
# road; "crossing": the other road).
EMERGENCY = _words(r"ambulance", r"fire\s*(truck|engine|brigade)", r"police\s+(car|vehicle|cruiser|motorcycle)",
                   r"emergency\s+(vehicle|services?|responders?|response)", r"paramedics?", r"sirens?")
PROCESSION = _words(r"marathon", r"parade", r"procession", r"motorcade", r"funeral", r"(bike|cycle|road)\s+race",
                    r"fun\s*run", r"convoy", r"(protest\s+)?march\b")
CONGESTION = _words(r"congest", r"jam", r"backed\s+up", r"backing\s+up", r"back(ed)?[\s-]*up\b", r"backlog",
                    r"queues?\s+(is\s+|are\s+)?(building|growing|spilling|long|extend)", r"long\s+queues?",
                    r"queue[sd]?\b", r"queu(e)?ing", r"tail[\s-]*backs?", r"stretch(es|ed|ing)?\s+back",
                    r"lines?\s+of\s+(cars|vehicles|traffic|trucks)",
                    r"(spill(s|ing|ed)?|overflow(s|ing|ed)?)\s+(out\s+of|from)\s+(the\s+|its\s+)?([\w-]+\s+){0,3}"
                    r"(pocket|bay|turn\s+lane)",
                    r"spill(s|ing|ed)?[\s-]*back", r"gridlock", r"heavy\s+(\w+\s+){0,2}(traffic|flow|volume)",
                    r"surge", r"platoon", r"(increased|more|extra|additional)\s+(\w+\s+){0,2}(traffic|vehicles|cars)",
                    r"influx", r"letting\s+out", r"dismiss", r"rush\s+of", r"bumper[\s-]to[\s-]bumper",
                    r"stop[\s-]and[\s-]go")
PEDESTRIAN = _words(r"pedestrians?", r"crosswalk", r"zebra\s+crossing", r"walkers?", r"crowd", r"students?\s+(are\s+)?"
                    r"(crossing|waiting)", r"children", r"kids", r"people\s+(on|in|crossing|blocking)", r"wheelchair")
BLOCKED = _words(r"accident", r"crash", r"collision", r"collided", r"rear[\s-]end", r"wreck", r"stall",
                 r"broken[\s-]down", r"broke\s+down", r"breakdown", r"disabled\s+(vehicle|truck|car|bus)",
                 r"spun\s+out", r"overturn",
                 r"stopped", r"parked", r"double[\s-]parked", r"loading", r"unloading", r"crew", r"road\s*works?",
                 r"construction", r"work\s+zone", r"maintenance", r"repair", r"debris", r"(oil|fuel|load)\s+spill",
                 r"spilled", r"pothole", r"sinkhole", r"flood", r"water\s+main", r"fallen\s+tree", r"tree\s+down",
                 r"closed", r"closure", r"block", r"obstruct", r"hydrant", r"fire\b", r"animal", r"livestock",
                 r"downed", r"cable", r"jackknif", r"tow\s+truck", r"incident")
CLOSED = re.compile(r"\b(closed|shut|blocked|impassable)\s+(off\s+)?(to\s+(all\s+)?traffic\s+)?"
                    r"(in\s+|to\s+|for\s+)?(both|each)\s+(directions?|ways)\b"
                    r"|\b(both|each)\s+directions?\s+(are\s+|is\s+)?(closed|shut|blocked)\b"
                    r"|\b(fully|completely|entirely)\s+(closed|shut)\b", re.IGNORECASE)
CATEGORIES: tuple[tuple[str, re.Pattern, str], ...] = (
    ("emergency vehicle", EMERGENCY, "path"),
    ("procession", PROCESSION, "path"),
    ("road closed", CLOSED, "crossing"),
    ("congestion", CONGESTION, "movement"),
    ("pedestrians", PEDESTRIAN, "crossing"),
    ("blocked lane", BLOCKED, "crossing"),
)
# Pedestrians waiting to cross along a road walk with that road's green.
_PED_ALONG = re.compile(r"\b(waiting\s+to\s+cross|crossing)\b.{0,40}\bfrom\s+(the\s+)?(north|south|east|west)"
                        r"(ern)?\b.{0,20}\bto\s+(the\s+)?(north|south|east|west)", re.IGNORECASE)
_PED_IN_WAY = re.compile(r"\b(block|struck|hit|injur|fallen|lying|stuck|in\s+the\s+crosswalk|on\s+the\s+road|"
                         r"running|ran|onto)", re.IGNORECASE)
_LEFT = re.compile(r"\bleft[\s-]*(turn(ers?|ing)?|lane|arrow|pocket|bay)s?\b|\bturning\s+left\b", re.IGNORECASE)
_RIGHT = re.compile(r"\bright[\s-]*(turn(ers?|ing)?|lane|arrow|pocket|bay)s?\b|\bturning\s+right\b", re.IGNORECASE)
# Where an emergency vehicle comes from: "from the east", "heading west" (so from the east).
_FROM = re.compile(r"\bfrom\s+the\s+(north|south|east|west)(ern)?\b", re.IGNORECASE)
_HEADING = re.compile(r"\b(heading|travell?ing|driving|going|moving|running)\s+(north|south|east|west)"
                      r"(ward|wards)?\b", re.IGNORECASE)
_OPPOSITE = {"N": "S", "S": "N", "E": "W", "W": "E"}
SIDES_OF = {"NS": ("N", "S"), "EW": ("E", "W")}


@dataclass(frozen=True)
class IncidentReading:
    """What the text says: the category, the approaches it names, the road to serve and why."""

    category: str | None
    approaches: tuple[str, ...]
    road: str | None                   # "NS" or "EW": the road whose phases are served
    movement: str | None               # "L"/"R" when the text names a turn, "T" for through, None: any
    because: str
    stopped: tuple[str, ...] = ()      # approaches whose traffic cannot move (blocked, closed): not served

    def to_dict(self) -> dict:
        return {"category": self.category, "approaches": list(self.approaches), "road": self.road,
                "movement": self.movement, "because": self.because, "stopped": list(self.stopped)}


def _path_approaches(text: str) -> list[str]:
    """The approaches an emergency vehicle or a procession uses: where it comes from or where it heads."""
    found = set(affected_approaches(text))
    for m in _FROM.finditer(text):
        found.add(m.group(1)[0].upper())
    for m in _HEADING.finditer(text):
        found.add(_OPPOSITE[m.group(2)[0].upper()])
    return [a for a in APPROACHES if a in found]


def read_incident(text: str) -> IncidentReading:
    """The incident's category and the road it implies serving (None where the text does not say)."""
    if not text or not text.strip():
        return IncidentReading(None, (), None, None, "no incident text")
    category, serves = None, None
    for name, pattern, what in CATEGORIES:
        if pattern.search(text):
            category, serves = name, what
            break
    approaches = _path_approaches(text) if serves == "path" else affected_approaches(text)
    movement = "L" if _LEFT.search(text) else "R" if _RIGHT.search(text) else None
    if category is None:
        return IncidentReading(None, tuple(approaches), None, movement, "the text names no incident category")
    roads = {ROAD_OF[a] for a in approaches}
    if len(roads) != 1:
        why = "names no approach" if not roads else "names approaches on both roads"
        return IncidentReading(category, tuple(approaches), None, movement, f"{category}, but the text {why}")
    road = roads.pop()
    if category == "pedestrians" and _PED_ALONG.search(text) and not _PED_IN_WAY.search(text):
        serves = "path"
    if category == "road closed":
        served = CROSSING[road]
        approaches = list(SIDES_OF[road])          # closed both ways: the whole road
        because = f"the {ROAD_LABEL[road]} road is closed in both directions: no traffic can use its green, " \
                  f"so the other ({ROAD_LABEL[served]}) road is served"
        movement = None
    elif serves == "crossing":
        served = CROSSING[road]
        because = f"{category} on the {'/'.join(approaches)} approach: its traffic cannot use the green, " \
                  f"so the crossing {ROAD_LABEL[served]} road is served"
        movement = None                  # which of the crossing road's phases: the observation says
    elif serves == "path":
        served = road
        because = f"{category} on the {ROAD_LABEL[road]} road ({'/'.join(approaches)}): its path is served"
        movement = movement or "T"
    else:
        served = road
        because = f"{category} on the {'/'.join(approaches)} approach: that movement is served to discharge it"
        movement = movement or "T"
    stopped = tuple(approaches) if serves == "crossing" else ()
    return IncidentReading(category, tuple(approaches), served, movement, because, stopped)


def phase_options(obs: Observation, reading: IncidentReading) -> list[str]:
    """The signal's phases that do what the reading implies, the preferred one first (a through movement
    before a turn): those serving the named movement on the named approaches, or, where those approaches
    are stopped, those that serve none of them and serve the other road."""
    names = obs.phase_names
    served = {p: set(obs.phases[p].served) for p in names}
    if reading.road is None:
        return []
    if reading.stopped:
        other = SIDES_OF[reading.road]
        free = [p for p in names if served[p] and not any(a in reading.stopped for a, _ in served[p])]
        crossing = [p for p in free if any(a in other for a, _ in served[p])]
        return sorted(crossing, key=lambda p: not any(a in other and m == "T" for a, m in served[p]))
    want = [(a, reading.movement or "T") for a in reading.approaches]
    exact = [p for p in names if any(w in served[p] for w in want)]
    if exact:
        return sorted(exact, key=lambda p: -sum(w in served[p] for w in want))
    # the approach has no such movement here (a T-junction's stem has no through): any it serves
    return sorted([p for p in names if any(a in reading.approaches for a, _ in served[p])],
                  key=lambda p: not any(a in reading.approaches and m == "T" for a, m in served[p]))


def rule_decision(obs: Observation) -> tuple[Decision, IncidentReading]:
    """The phase the incident text implies, chosen by pressure among the signal's phases that do it;
    max-pressure otherwise."""
    reading = read_incident(obs.incident)
    options = phase_options(obs, reading)
    if not options:
        phase = max_pressure_phase(obs)
        because = reading.because if reading.road is None else (
            f"{reading.because}, but no phase of this signal does that ({', '.join(obs.phase_names)})")
        why = f"{because}; max pressure {obs.phases[phase].pressure} chooses {phase}" if obs.incident \
            else f"max pressure {obs.phases[phase].pressure}"
        return Decision(phase, reasoning=why), reading
    # the preferred (through) first on a tie: it carries most of a road's traffic
    phase = max(options, key=lambda p: (obs.phases[p].pressure, p == options[0]))
    if len(options) > 1:
        why = (f"{reading.because}; of {'/'.join(options)} {phase} has the larger pressure "
               f"({obs.phases[phase].pressure})")
    else:
        why = f"{reading.because}: {phase}"
    return Decision(phase, reasoning=why), reading


class IncidentRulePolicy:
    """The rule policy with no model: the incident text's category picks the road, the observation the phase."""

    name = "rules"

    def identity(self) -> dict:
        return {"policy": self.name, "backend": "rules", "model": None}

    def decide(self, observations: Sequence[Observation],
               messages: Sequence[Sequence[Message]] = ()) -> list[Decision]:
        return [rule_decision(o)[0] for o in observations]
