"""Incident prompts for training, generated from templates by category, labelled by the incident rules.

Each template is written for one of the paper's incident classes (blocked lane or leg, emergency
vehicle and its path, surge on a movement, pedestrians, events) and names an approach; the rule
policy (`planner.incident.rules`) reads the text and picks the phase the category implies on the
observation it is paired with. A template whose text the rules do not read as its own category is
a bug and stops the build. None of these texts may be, or nearly be, an evaluation text
(`data/incidents/*.jsonl`): `evaluation_overlap` says which one it is close to.
"""

from __future__ import annotations

import difflib
import json
import random
import re
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, replace
from functools import lru_cache
from pathlib import Path

from planner.control.observation import Observation
from planner.incident.rules import read_incident, rule_decision
from planner.incident.snapshot import observation_from_entry
from planner.incident.text import clean_incident_text

EVAL_SETS = Path(__file__).resolve().parents[2] / "data" / "incidents"
NEAR_RATIO = 0.8                 # normalised texts this similar count as the same text

# {bound}: "eastbound" (traffic from the west); {side}: "east" (that approach); {heading}: "west" (from the east).
TEMPLATES: dict[str, tuple[str, ...]] = {
    "blocked lane": (
        "A delivery van has broken down in the {bound} through lane.",
        "Utility workers have a crew truck parked across the {bound} lanes.",
        "A minor collision left two cars stopped in the {bound} lane near the signal.",
        "A fallen tree is lying across the {bound} lanes.",
        "Road works close the {bound} approach until this evening.",
        "An overturned trailer obstructs the {bound} lanes at the stop line.",
    ),
    "emergency vehicle": (
        "An ambulance is coming {bound} with its lights flashing.",
        "Fire truck on an emergency call approaching from the {side}.",
        "A police car responding to a call is travelling {heading}.",
        "Emergency services convoy arriving {bound}, please give them the green.",
    ),
    "congestion": (
        "Long queue on the {bound} through lanes after the match ended.",
        "A surge of {bound} vehicles is arriving from the motorway exit.",
        "{Bound} traffic is stop-and-go all the way back to the previous signal.",
        "Extra {bound} traffic expected while the shopping centre closes.",
        "Long queue in the {bound} left-turn lane, cars waiting two cycles.",
    ),
    "pedestrians": (
        "Pedestrians are standing in the {side} crosswalk after the light changed.",
        "A wheelchair user is still on the {side}ern crosswalk.",
        "Several pedestrians walked into the {side} crosswalk against the signal.",
    ),
    "procession": (
        "A charity fun run is going {heading} through the junction.",
        "A cycle race is coming through {bound} for the next twenty minutes.",
        "Parade floats are moving {bound} along the avenue.",
    ),
}
_BOUND = {"N": "southbound", "S": "northbound", "E": "westbound", "W": "eastbound"}
_SIDE = {"N": "north", "S": "south", "E": "east", "W": "west"}
_HEADING = {"N": "south", "S": "north", "E": "west", "W": "east"}


@dataclass(frozen=True)
class IncidentPrompt:
    """A templated incident at one observation, the rule's phase and why."""

    category: str
    text: str
    observation: Observation
    phase: str
    reasoning: str


def render(template: str, approach: str) -> str:
    """A template's text for the incident on `approach` (N/E/S/W)."""
    bound = _BOUND[approach]
    return template.format(bound=bound, Bound=bound.capitalize(), side=_SIDE[approach],
                           heading=_HEADING[approach])


def random_observation(rng: random.Random, intersection_id: str = "T0") -> Observation:
    """A plausible peak state (queues 0-12 per movement, a few approaching) for prompts without a rollout."""
    def cell() -> dict:
        return {"queued": rng.randint(0, 12), "segments": [rng.randint(0, 4) for _ in range(3)]}
    entry = {"approaches": {a: {"T": cell(), "L": cell()} for a in "NESW"}}
    return observation_from_entry(intersection_id, entry, 0.0, "random observation")


def incident_prompts(n: int, seed: int = 0, pool: Sequence[Observation] = ()) -> list[IncidentPrompt]:
    """`n` incident prompts, the categories in turn, each on an observation of `pool` (else a random one)."""
    rng = random.Random(seed)
    cats = sorted(TEMPLATES)
    out = []
    for k in range(n):
        category = cats[k % len(cats)]
        template = rng.choice(TEMPLATES[category])
        text = clean_incident_text(render(template, rng.choice("NESW")))
        reading = read_incident(text)
        if reading.category != category or reading.road is None:
            raise RuntimeError(f"incident template {template!r} reads as {reading.category!r} "
                               f"({reading.because}), not {category!r}")
        base = rng.choice(list(pool)) if pool else random_observation(rng)
        obs = replace(base, incident=text)
        decision, _ = rule_decision(obs)
        out.append(IncidentPrompt(category, text, obs, decision.phase, decision.reasoning))
    return out


def normalise(text: str) -> str:
    """Lower case, letters and digits only, single spaces: how texts are compared."""
    return " ".join(re.sub(r"[^a-z0-9]+", " ", text.lower()).split())


@lru_cache(maxsize=1)
def evaluation_texts(folder: Path = EVAL_SETS) -> tuple[str, ...]:
    """Every incident text of the evaluation sets, normalised."""
    texts = []
    for path in sorted(Path(folder).glob("*.jsonl")):
        for line in path.read_text(encoding="utf-8").splitlines():
            if line.strip().startswith("{"):
                texts.append(normalise(json.loads(line)["text"]))
    return tuple(texts)


def evaluation_overlap(texts: Iterable[str], folder: Path = EVAL_SETS) -> list[tuple[str, str, float]]:
    """(training text, evaluation text, similarity) for every training text equal or near an evaluation one."""
    evals = evaluation_texts(folder)
    hits = []
    for text in set(texts):
        t = normalise(text)
        for e in evals:
            ratio = difflib.SequenceMatcher(None, t, e).ratio()
            if t == e or ratio >= NEAR_RATIO or (len(t) > 20 and (t in e or e in t)):
                hits.append((text, e, round(ratio, 3)))
    return hits
