"""Max-pressure (Varaiya 2013): give green to the phase with the largest pressure.

A phase's pressure is the number of vehicles queued on its movements' incoming lanes minus those
queued on their outgoing lanes, as the Observation carries it. It is also the fallback for any
LLM answer that cannot be used.
"""

from __future__ import annotations

from collections.abc import Sequence

from planner.messaging import Message
from planner.observation import PROMPT_PHASES, Observation
from planner.policies.base import Decision


def max_pressure_phase(obs: Observation) -> str:
    """The phase of largest pressure; ties keep the current phase, else the first in prompt order."""
    best = max(obs.phases[p].pressure for p in PROMPT_PHASES)
    if obs.current_phase and obs.phases[obs.current_phase].pressure == best:
        return obs.current_phase
    return next(p for p in PROMPT_PHASES if obs.phases[p].pressure == best)


class MaxPressurePolicy:
    """The rule policy that needs no model."""

    name = "max-pressure"

    def identity(self) -> dict:
        return {"policy": self.name, "backend": "max-pressure", "model": None}

    def decide(self, observations: Sequence[Observation],
               messages: Sequence[Sequence[Message]] = ()) -> list[Decision]:
        out = []
        for obs in observations:
            phase = max_pressure_phase(obs)
            out.append(Decision(phase, reasoning=f"max pressure {obs.phases[phase].pressure}"))
        return out
