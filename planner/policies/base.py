"""What every policy returns and the one batched interface it implements."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Protocol

from planner.control.messaging import Message
from planner.control.observation import Observation


@dataclass
class Decision:
    """One phase choice for one intersection, with how it was reached."""

    phase: str
    fallback: bool = False            # the policy's answer was unusable; max-pressure chose
    reasoning: str = ""               # the model's <think> text, or the rule that chose
    prompt_sha256: str = ""           # empty for rule policies, which have no prompt
    messages_out: list[Message] = field(default_factory=list)
    output_tokens: int = 0
    fallback_reason: str = ""
    cached: bool = False              # the answer came from the decision cache, not a new generation


class Policy(Protocol):
    """Chooses phases for a batch of intersections at once (one model call per batch)."""

    name: str

    def identity(self) -> dict:
        """Policy and model identity recorded with every decision."""
        ...

    def decide(self, observations: Sequence[Observation],
               messages: Sequence[Sequence[Message]]) -> list[Decision]:
        """One decision per observation; `messages[i]` are those delivered to observation i."""
        ...
