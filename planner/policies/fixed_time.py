"""Fixed-time control: phases in a fixed order, one 15 s green each, whatever the traffic."""

from __future__ import annotations

from collections.abc import Sequence

from planner.control.messaging import Message
from planner.control.observation import PROMPT_PHASES, Observation
from planner.policies.base import Decision


class FixedTimePolicy:
    """The paper's FixedTime baseline: cycle ETWT, ELWL, NTST, NLSL."""

    name = "fixed-time"

    def __init__(self, order: Sequence[str] = PROMPT_PHASES):
        self.order = tuple(order)      # on a signal that is no four-phase cross: its own phases in order

    def identity(self) -> dict:
        return {"policy": self.name, "backend": "fixed-time", "model": None, "order": list(self.order)}

    def decide(self, observations: Sequence[Observation],
               messages: Sequence[Sequence[Message]] = ()) -> list[Decision]:
        out = []
        for obs in observations:
            order = self.order if obs.paper else obs.phase_names
            if obs.current_phase in order:
                phase = order[(order.index(obs.current_phase) + 1) % len(order)]
            else:
                phase = order[0]
            out.append(Decision(phase, reasoning="next phase of the fixed cycle"))
        return out
