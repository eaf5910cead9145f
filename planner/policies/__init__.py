"""Signal-control policies behind one batched interface: `decide(observations, messages)`."""

from planner.policies.base import Decision, Policy

__all__ = ["Decision", "Policy"]
