"""Stage-2 rewards, each in [0, 1], read from the answer text and the columns stored with each prompt.

- `legal_answer`: the answer parses (planner.control.answer) to one of the four phases;
- `traffic_outcome` (rollout prompts): where the chosen phase's queue over the next step lies between
  the worst and the best phase of the teacher's lookahead (1: the best, 0: the worst), so no SUMO run
  is needed inside the reward;
- `accepted_action` (incident and expert prompts): the phase is an accepted action.

A reward that does not apply to a prompt returns None (TRL then leaves it out of that prompt's sum).
"""

from __future__ import annotations

import json
from collections.abc import Sequence
from typing import Any

from planner.control.answer import parse_answer


def _text(completion: Any) -> str:
    """A completion as text: TRL passes conversational completions as a list of messages."""
    if isinstance(completion, list):
        return "".join(str(m.get("content", "")) for m in completion if isinstance(m, dict))
    return str(completion)


def _phase(completion: Any) -> str | None:
    return parse_answer(_text(completion)).phase


def legal_answer(completions: Sequence[Any], **_: Any) -> list[float | None]:
    """1 for an answer that parses to a legal phase, else 0."""
    return [1.0 if _phase(c) else 0.0 for c in completions]


def outcome_score(outcomes: dict[str, float], phase: str | None) -> float:
    """(worst - chosen) / (worst - best) of the lookahead queues; 0 for an unusable answer, 1 when all tie."""
    if phase is None or phase not in outcomes:
        return 0.0
    best, worst = min(outcomes.values()), max(outcomes.values())
    if worst == best:
        return 1.0
    return (worst - outcomes[phase]) / (worst - best)


def traffic_outcome(completions: Sequence[Any], outcomes: Sequence[str], **_: Any) -> list[float | None]:
    """The lookahead outcome of the chosen phase, for prompts that carry one (rollout prompts)."""
    return [outcome_score(json.loads(o), _phase(c)) if o else None for c, o in zip(completions, outcomes)]


def accepted_action(completions: Sequence[Any], accepted: Sequence[Sequence[str]], **_: Any) -> list[float | None]:
    """1 when the phase is an accepted action, for prompts that list them (incident and expert prompts)."""
    return [(1.0 if _phase(c) in a else 0.0) if a else None for c, a in zip(completions, accepted)]


REWARDS = (legal_answer, traffic_outcome, accepted_action)
