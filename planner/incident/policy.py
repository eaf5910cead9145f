"""The deciding policy of an incident: the backend asked for, else the district's LLM, else max-pressure."""

from __future__ import annotations

from pipeline.district import District
from pipeline.errors import UserError
from planner.policies.base import Policy

INCIDENT_BACKENDS = ("max-pressure", "transformers", "vllm", "openai")


def incident_policy(district: District, backend: str | None, model: str | None,
                    server: str = "http://127.0.0.1:8000/v1", timeout_s: float = 60.0,
                    max_new_tokens: int = 512) -> Policy:
    """The deciding policy: the given backend, else the district's configured LLM, else max-pressure."""
    from planner.policies.llm import Sampling
    from planner.policies.registry import make_policy
    if backend is None:
        backend = district.planning.backend if district.planning.policy == "llm" else "max-pressure"
        model = model or district.planning.model
    if backend not in INCIDENT_BACKENDS:
        raise UserError(f"--backend {backend!r}; expected one of {', '.join(INCIDENT_BACKENDS)}")
    if backend == "max-pressure":
        return make_policy("max-pressure")
    return make_policy("llm", backend, model, Sampling(max_new_tokens=max_new_tokens), server, timeout_s)
