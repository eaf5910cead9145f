"""The deciding policy of an incident: the backend asked for, else the district's LLM, else the rule policy.

`rules` reads the incident's category from the text (planner.incident.rules) and needs no model;
`max-pressure` ignores the text and is kept as the baseline it is measured against.
"""

from __future__ import annotations

from pipeline.district import District
from pipeline.errors import UserError
from planner.policies.base import Policy
from planner.policies.registry import DEFAULT_SERVER

INCIDENT_BACKENDS = ("rules", "max-pressure", "transformers", "vllm", "openai")


def incident_policy(district: District, backend: str | None, model: str | None,
                    server: str = DEFAULT_SERVER, timeout_s: float = 60.0,
                    max_new_tokens: int = 512, require_usable: bool = True) -> Policy:
    """The deciding policy: the given backend, else the district's configured LLM, else the rule policy
    (`require_usable=False`: measuring a model whose card refuses it, never deciding with it)."""
    from planner.policies.llm import Sampling
    from planner.policies.registry import make_policy
    if backend is None:
        backend = district.planning.backend if district.planning.policy == "llm" else "rules"
        model = model or district.planning.model
        if district.planning.server and server == DEFAULT_SERVER:
            server = district.planning.server
    if backend not in INCIDENT_BACKENDS:
        raise UserError(f"--backend {backend!r}; expected one of {', '.join(INCIDENT_BACKENDS)}")
    if backend == "rules":
        from planner.incident.rules import IncidentRulePolicy
        return IncidentRulePolicy()
    if backend == "max-pressure":
        return make_policy("max-pressure")
    return make_policy("llm", backend, model, Sampling(max_new_tokens=max_new_tokens), server, timeout_s,
                       require_usable=require_usable)
