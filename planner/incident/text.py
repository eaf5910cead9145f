"""The operator's request as typed: the incident text cleaned, the approaches it names, the time, the signal."""

from __future__ import annotations

import datetime as dt
import re
import unicodedata
from typing import TYPE_CHECKING

from pipeline.errors import UserError

if TYPE_CHECKING:
    from pipeline.network import Network

# The network model loads SUMO's tools (a second or more): the text is checked without it.
APPROACHES = ("N", "E", "S", "W")
PHASE_NAMES = ("NTST", "NLSL", "ETWT", "ELWL")

MAX_TEXT_CHARS = 2000            # a dispatcher's report fits; a pasted document does not
_UNDECODABLE = re.compile(r"[\ud800-\udfff]")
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
                   r"|\bnearby\s+(north|south|east|west)(ern)?\b"
                   r"|\b(north|south|east|west)\s+of\s+(the\s+|this\s+)?(junction|intersection|signal|lights?)\b",
                   re.IGNORECASE)
# A road named by its axis ("the north-south road", "east-west avenue"): both its approaches.
_AXIS = re.compile(r"\b(north|south|east|west)[\s-]*(south|north|west|east)\s+(road|street|avenue|artery|arterial|"
                   r"route|corridor|highway|boulevard)\b", re.IGNORECASE)
_AXIS_SIDES = {frozenset("ns"): ("N", "S"), frozenset("ew"): ("E", "W")}


def clean_incident_text(text: str | None) -> str:
    """The incident text as the prompt will carry it, or a UserError saying what is wrong with it."""
    if text is None or not str(text).strip():
        raise UserError("the incident text is empty: describe what happened, e.g. --text \"a crash blocks "
                        "the eastbound through lane\"")
    text = str(text)
    bad_byte = _UNDECODABLE.search(text)
    if bad_byte:   # bytes that were not UTF-8 reach Python as lone surrogates (surrogateescape)
        code = ord(bad_byte.group())
        byte = f"byte 0x{code - 0xDC00:02X}" if 0xDC80 <= code <= 0xDCFF else f"U+{code:04X}"
        raise UserError(f"the incident text is not valid UTF-8 ({byte} at position {bad_byte.start()}); "
                        "send plain UTF-8 text")
    text = unicodedata.normalize("NFC", text)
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
                        "describe the incident only: the answer is always one of the signal's own phases "
                        f"({', '.join(PHASE_NAMES)} on a four-phase cross), chosen from the traffic")
    return " ".join(text.split())      # line breaks and tabs become single spaces


def affected_approaches(text: str) -> list[str]:
    """Approaches the report names (eastbound -> W, "to the north" -> N, "north of the junction" -> N,
    "the east-west road" -> E and W), in N/E/S/W order."""
    low = text.lower()
    found = {app for word, app in _BOUND.items() if word in low}
    for m in _SIDE.finditer(text):
        side = next(g for g in m.groups() if g and g.lower() in ("north", "south", "east", "west"))
        found.add(side[0].upper())
    for m in _AXIS.finditer(text):
        found.update(_AXIS_SIDES.get(frozenset((m.group(1)[0].lower(), m.group(2)[0].lower())), ()))
    return [a for a in APPROACHES if a in found]


def parse_at(at: str | None, timezone: str) -> int:
    """--at HH:MM as seconds on the clock face (wall-clock, 0..86 340); now (in the district's zone) when not
    given. `incident_day(...).wall_to_elapsed` turns it into simulation time on 23- and 25-hour days."""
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
    """The reported intersection must be a signal a policy can drive, of any shape (UserError otherwise)."""
    if intersection_id not in network.intersections:
        from planner.control.phases import phase_list
        phase_list(network, intersection_id)      # raises the network's own clear message
