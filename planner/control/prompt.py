"""The Traffic-R1 input template (paper, appendix "Input Template for Traffic-R1").

System line, task description, one block per signal in the paper's order (ETWT, ELWL, NTST,
NLSL), the optional incident information, the messages received from neighbours, and the format
instruction. A junction that is no four-phase cross (a T-junction, a cluster, five legs) keeps the
template with its own phases (P0, P1, ...), each block naming the movements the phase serves
(`planner.control.phases`), and a task description that says so. The paper elides the end of the task
description ("..."); it is completed with the segment definitions of LLMLight, on which the paper's
observation is built. When the agent has
neighbours to write to, one line after the format instruction says how (planner.control.messaging).
"""

from __future__ import annotations

import hashlib
import json
from collections.abc import Sequence
from dataclasses import dataclass

from pipeline.network import PHASES
from planner.control.messaging import Message
from planner.control.observation import Observation
from planner.control.phases import PAPER_LABELS, SIDE_WORDS

SYSTEM = "You are a helpful traffic control agent."
TASK = (
    "The crossroad connects two roads: north-south and east-west, with the traffic light at their "
    "intersection. Each road is divided into two sections (e.g., north and south for the north-south "
    "road) and each section has two lanes: a through lane and a left-turn lane. Each lane is divided "
    "into three segments: segment 1 is the closest to the intersection, segment 2 is in the middle and "
    "segment 3 is the farthest. Early queued vehicles have arrived at the intersection and wait for "
    "passage permission; approaching vehicles travel in the segments and will arrive later. The "
    "traffic light has 4 signal phases, each giving green to the vehicles of two lanes. Which signal "
    "will most significantly improve the traffic condition during the next phase?"
)
FORMAT = (
    "You can only choose one of the signals listed above. You FIRST think about the reasoning process "
    "for your choice as an internal monologue and then provide the final answer. Your think process "
    "MUST BE put in <think>...</think> tags. The final choice MUST BE put in \\boxed{}."
)
ALLOWED_LANES = PAPER_LABELS
DIRECTION_NAMES = SIDE_WORDS
_ROWS = (("Early queued", "early_queued"), ("Segment 1", "segment_1"), ("Segment 2", "segment_2"),
         ("Segment 3", "segment_3"))


@dataclass(frozen=True)
class Prompt:
    """A chat prompt for one decision, hashed for the decision record."""

    system: str
    user: str
    intersection_id: str = ""
    recipients: tuple[str, ...] = ()      # neighbours the answer may write to
    phases: tuple[str, ...] = PHASES      # the phases the answer may choose

    def chat(self) -> list[dict]:
        return [{"role": "system", "content": self.system}, {"role": "user", "content": self.user}]

    @property
    def sha256(self) -> str:
        return hashlib.sha256(json.dumps(self.chat(), ensure_ascii=False).encode()).hexdigest()


def signal_task(obs: Observation) -> str:
    """The task description for a junction that is no four-phase cross: its approaches and its own phases."""
    sides = [DIRECTION_NAMES[a].lower() for a in ("N", "E", "S", "W")
             if any(a in po.directions for po in obs.phases.values())]
    legs = ", ".join(sides[:-1]) + f" and {sides[-1]}" if len(sides) > 1 else "".join(sides)
    n = len(obs.phases)
    return (
        f"The traffic light controls a junction whose approaches come from the {legs}. Vehicles on each "
        "approach are counted per movement they make (through, left, right or U-turn). Each approach is "
        "divided into three segments: segment 1 is the closest to the intersection, segment 2 is in the "
        "middle and segment 3 is the farthest. Early queued vehicles have arrived at the intersection and "
        "wait for passage permission; approaching vehicles travel in the segments and will arrive later. "
        f"The traffic light has {n} signal phase{'s' if n != 1 else ''}, each giving green to the movements "
        "listed with it. Which signal will most significantly improve the traffic condition during the next "
        "phase?"
    )


def observation_text(obs: Observation) -> str:
    """The "Structured Traffic Observation" blocks, one per signal (phase)."""
    blocks = []
    for phase in obs.phase_names:
        po = obs.phases[phase]
        names = [DIRECTION_NAMES[a] for a in po.directions]
        allowed = ALLOWED_LANES[phase] if obs.paper else po.label
        lines = [f"Signal: {phase}", f"Allowed lanes: {allowed}"]
        for label, attr in _ROWS:
            values = [getattr(c, attr) for c in po.counts]
            cells = "".join(f"{v} ({name}), " for v, name in zip(values, names))
            lines.append(f"- {label}: {cells}{sum(values)} (Total)")
        blocks.append("\n".join(lines))
    return "\n\n".join(blocks)


def build_prompt(obs: Observation, messages: Sequence[Message] = (), allow_messages: bool = True) -> Prompt:
    """The paper's prompt for one observation, with incident text and neighbours' messages if any."""
    task = TASK if obs.paper else signal_task(obs)
    parts = [f"Task Description: {task}", f"Structured Traffic Observation:\n{observation_text(obs)}"]
    if obs.incident:
        parts.append(f"Incident Information: {obs.incident.strip()}")
    if messages:
        parts.append("Messages from Neighbours:\n" + "\n".join(f"- From {m.sender}: {m.text}" for m in messages))
    parts.append(f"Format Instruction: {FORMAT}")
    recipients = tuple(obs.neighbours) if allow_messages else ()
    if recipients:
        parts.append("After the final choice you may send one short message to neighbouring "
                     f"intersections ({', '.join(recipients)}) as <message to=\"ID\">text</message>, "
                     "with ID one of them or all.")
    return Prompt(SYSTEM, "\n\n".join(parts), obs.intersection_id, recipients, obs.phase_names)
