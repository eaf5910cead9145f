"""The Plan contract: a day's time-of-day signal timings for a district, as versioned JSON.

A plan holds, per intersection, a list of periods covering the day; each period is one program:
cycle, offset and ordered phases (green, yellow, all-red). A period is fixed-time, or actuated
when its phases carry a minimum and a maximum green: the controller then ends each green between
them when its approaches' detectors see a gap (SUMO's `actuated` type), and the cycle is the
nominal one, from the greens it starts with. An actuated period may say where its detectors sit:
`detector_gap_s`, seconds of travel at the lane's speed ahead of the stop line, and which greens
are `skippable`: passed over, straight to the next green with a vehicle waiting, while their
detectors see none; and whether its greens `rest`: stay on, past their maximum, while no other
green's detectors call (a controller's rest in green); and `max_gap_s`, the gap between vehicles
at the detectors that ends an actuated green (a controller's passage time; SUMO's 3 s where the
plan does not say). The plan id is a hash of the content, so
the same inputs give the same id.
"""

from __future__ import annotations

import hashlib
import json
from dataclasses import asdict, dataclass, field, replace
from pathlib import Path
from typing import cast

from pipeline.errors import UserError

SCHEMA_VERSION = 1
_ACTUATED = ("min_green_s", "max_green_s")
_DETECTORS = "detector_gap_s"
_RESTS = "rests"
_PASSING = "passing_all_red_s"
_GAP = "max_gap_s"
SUMO_DETECTOR_GAP_S = 2.0   # where SUMO places an actuated program's detectors when the plan does not say
SUMO_MAX_GAP_S = 3.0        # the gap that ends an actuated green when the plan does not say (SUMO's default)


def own_gap(gap_s: float | None) -> float | None:
    """A gap ending greens as a plan holds it: SUMO's default, written out in files and sheets, is
    no gap of the program's own (so plans read back keep their ids)."""
    return None if gap_s is None or gap_s == SUMO_MAX_GAP_S else gap_s


@dataclass(frozen=True)
class PhaseTiming:
    name: str          # one of NTST, NLSL, ETWT, ELWL (or PED for a pedestrian phase)
    green_s: int
    yellow_s: int
    all_red_s: int
    min_green_s: int | None = None   # both set: an actuated green, ended by a detector gap in between
    max_green_s: int | None = None
    skippable: bool = False          # an actuated green the controller may pass over (planner.design.actuation)

    def __post_init__(self):
        if (self.min_green_s is None) != (self.max_green_s is None):
            raise ValueError(f"phase {self.name}: an actuated green needs both min_green_s and max_green_s")
        if self.skippable and self.max_green_s is None:
            raise ValueError(f"phase {self.name}: only an actuated green can be skipped (it has no detectors)")
        if self.min_green_s is not None and not self.min_green_s <= self.green_s <= cast(int, self.max_green_s):
            raise ValueError(f"phase {self.name}: green {self.green_s} s outside its actuated range "
                             f"{self.min_green_s}-{self.max_green_s} s")

    @property
    def duration_s(self) -> int:
        return self.green_s + self.yellow_s + self.all_red_s

    @property
    def actuated(self) -> bool:
        return self.max_green_s is not None


@dataclass(frozen=True)
class PeriodProgram:
    start: str         # "HH:MM" local time, inclusive
    end: str           # "HH:MM" local time, exclusive; "24:00" for the end of the day
    cycle_s: int
    offset_s: int
    phases: tuple[PhaseTiming, ...]
    # an actuated period's detectors, in seconds of travel ahead of the stop line (None: SUMO's 2 s)
    detector_gap_s: float | None = None
    rests: bool = False   # an actuated green stays on while no other green's detectors call
    # the least red a change passing over skipped greens holds before a foe of a link it ends turns
    # green (the district's all-red: a street whose changes are yellow only has none to stand for it)
    passing_all_red_s: int = 0
    # the gap at the detectors that ends an actuated green (None: SUMO's default, SUMO_MAX_GAP_S)
    max_gap_s: float | None = None

    def __post_init__(self):
        total = sum(p.duration_s for p in self.phases)
        if total != self.cycle_s:
            raise ValueError(f"period {self.start}-{self.end}: phases sum to {total} s, cycle is {self.cycle_s} s")
        if self.detector_gap_s is not None and not (self.actuated and self.detector_gap_s > 0):
            raise ValueError(f"period {self.start}-{self.end}: a detector gap ({self.detector_gap_s} s) needs "
                             "actuated greens and a positive distance")
        if self.max_gap_s is not None and not (self.actuated and self.max_gap_s > 0):
            raise ValueError(f"period {self.start}-{self.end}: a gap ending greens ({self.max_gap_s} s) needs "
                             "actuated greens and a positive gap")
        if self.rests and not self.actuated:
            raise ValueError(f"period {self.start}-{self.end}: only actuated greens can rest (no detector calls)")
        if self.passing_all_red_s and not any(p.skippable for p in self.phases):
            raise ValueError(f"period {self.start}-{self.end}: an all-red for passing changes "
                             f"({self.passing_all_red_s} s) needs skippable greens")

    @property
    def actuated(self) -> bool:
        """Whether any green of the period is ended by its detectors (else the period is fixed-time)."""
        return any(p.actuated for p in self.phases)

    @property
    def detectors_ahead_s(self) -> float | None:
        """An actuated period's detectors, seconds of travel ahead of the stop line (None: fixed time)."""
        if not self.actuated:
            return None
        return SUMO_DETECTOR_GAP_S if self.detector_gap_s is None else self.detector_gap_s

    def with_phases(self, phases: tuple[PhaseTiming, ...], passing_all_red_s: int | None = None,
                    **changes) -> PeriodProgram:
        """The period with these phases, its passing all-red (this one's unless given) kept only
        while a green is skippable, its gap only while a green is actuated."""
        passing = self.passing_all_red_s if passing_all_red_s is None else passing_all_red_s
        gap = changes.pop("max_gap_s", self.max_gap_s)
        return replace(self, phases=phases, passing_all_red_s=passing if any(p.skippable for p in phases) else 0,
                       max_gap_s=gap if any(p.actuated for p in phases) else None, **changes)

    @property
    def longest_cycle_s(self) -> int:
        """The cycle with every actuated green at its maximum (the cycle itself for fixed time)."""
        return sum((p.max_green_s or p.green_s) + p.yellow_s + p.all_red_s for p in self.phases)


@dataclass(frozen=True)
class IntersectionPlan:
    intersection_id: str
    periods: tuple[PeriodProgram, ...]


@dataclass(frozen=True)
class Plan:
    district: str
    target_date: str                     # ISO date the plan is for
    name: str                            # what produced it: "incumbent", "webster", "policy-distilled"...
    inputs: dict[str, str]               # input name -> sha256
    policy: dict[str, str]               # policy / backend / model identity that drove the plan
    intersections: tuple[IntersectionPlan, ...]
    notes: tuple[str, ...] = field(default=())
    schema_version: int = SCHEMA_VERSION

    @property
    def plan_id(self) -> str:
        body = json.dumps(self._body(), sort_keys=True, separators=(",", ":"))
        return hashlib.sha256(body.encode()).hexdigest()[:16]

    def _body(self) -> dict:
        body = asdict(self)
        for ip in body["intersections"]:   # a fixed-time phase reads, and hashes, as it always has
            for period in ip["periods"]:
                if period[_DETECTORS] is None:
                    del period[_DETECTORS]
                if not period[_RESTS]:
                    del period[_RESTS]
                if not period[_PASSING]:
                    del period[_PASSING]
                if period[_GAP] is None:
                    del period[_GAP]
                period["phases"] = [{k: v for k, v in ph.items()
                                     if not (k in _ACTUATED and v is None or k == "skippable" and not v)}
                                    for ph in period["phases"]]
        return body

    def to_dict(self) -> dict:
        return {"plan_id": self.plan_id, **self._body()}

    def to_json(self) -> str:
        return json.dumps(self.to_dict(), indent=2, sort_keys=True)

    def write(self, path: Path) -> Path:
        path.write_text(self.to_json() + "\n")
        return path

    def intersection(self, intersection_id: str) -> IntersectionPlan:
        for ip in self.intersections:
            if ip.intersection_id == intersection_id:
                return ip
        raise KeyError(intersection_id)

    @classmethod
    def from_dict(cls, d: dict) -> Plan:
        if d.get("schema_version") != SCHEMA_VERSION:
            raise UserError(f"plan schema_version {d.get('schema_version')!r}; this version reads {SCHEMA_VERSION}")
        inters = tuple(
            IntersectionPlan(ip["intersection_id"], tuple(
                PeriodProgram(p["start"], p["end"], p["cycle_s"], p["offset_s"],
                              tuple(PhaseTiming(**ph) for ph in p["phases"]), p.get(_DETECTORS),
                              bool(p.get(_RESTS, False)), int(p.get(_PASSING, 0)), p.get(_GAP))
                for p in ip["periods"]))
            for ip in d["intersections"])
        plan = cls(district=d["district"], target_date=d["target_date"], name=d["name"],
                   inputs=dict(d["inputs"]), policy=dict(d["policy"]), intersections=inters,
                   notes=tuple(d.get("notes", ())))
        if "plan_id" in d and d["plan_id"] != plan.plan_id:
            raise UserError(f"plan {d['plan_id']}: content does not match its id (it was edited)")
        return plan

    @classmethod
    def read(cls, path: Path) -> Plan:
        try:
            data = Path(path).read_bytes()
        except OSError as exc:
            raise UserError(f"{path}: not a readable plan ({exc})") from exc
        return cls.parse(data, path)

    @classmethod
    def parse(cls, data: bytes, source: Path | str) -> Plan:
        """A plan from the bytes of its JSON; any defect is one UserError naming `source`."""
        try:
            return cls.from_dict(json.loads(data))
        except UserError as exc:
            raise UserError(f"{source}: {exc}") from None
        except (UnicodeDecodeError, json.JSONDecodeError, KeyError, TypeError, ValueError, AttributeError) as exc:
            raise UserError(f"{source}: not a readable plan ({type(exc).__name__}: {exc})") from None


def minutes(hhmm: str) -> int:
    """Minutes after local midnight of an "HH:MM" string ("24:00" allowed)."""
    h, m = hhmm.split(":")
    return int(h) * 60 + int(m)
