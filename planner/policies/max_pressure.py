"""Max-pressure (Varaiya 2013): give green to the phase with the largest pressure.

A phase's pressure is the number of vehicles queued on its movements' incoming lanes minus those
queued on their outgoing lanes, as the Observation carries it, over the signal's own phases (the
paper's four on a four-phase cross). It is also the fallback for any
LLM answer that cannot be used.
"""

from __future__ import annotations

from collections.abc import Sequence

from planner.control.messaging import Message
from planner.control.observation import Observation
from planner.policies.base import Decision


def max_pressure_phase(obs: Observation) -> str:
    """The phase of largest pressure among the signal's own; ties keep the current phase, else the first
    in prompt order."""
    names = obs.phase_names
    best = max(obs.phases[p].pressure for p in names)
    if obs.current_phase in obs.phases and obs.phases[obs.current_phase].pressure == best:
        return obs.current_phase
    return next(p for p in names if obs.phases[p].pressure == best)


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
