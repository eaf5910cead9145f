"""Policies by name, as the command line and the district config name them."""

from __future__ import annotations

from pathlib import Path

from pipeline.errors import UserError
from planner.policies.base import Policy
from planner.policies.fixed_time import FixedTimePolicy
from planner.policies.llm import LLMPolicy, Sampling
from planner.policies.max_pressure import MaxPressurePolicy

POLICIES = ("fixed-time", "max-pressure", "llm")
BACKENDS = ("transformers", "vllm", "openai")
DEFAULT_SERVER = "http://127.0.0.1:8000/v1"


def make_policy(name: str, backend: str | None = None, model: str | None = None,
                sampling: Sampling = Sampling(), server: str = DEFAULT_SERVER, timeout_s: float = 120.0,
                allow_messages: bool = True) -> Policy:
    """A policy from its name; `llm` needs a backend and (except for `openai`) a local model path."""
    if name == "fixed-time":
        return FixedTimePolicy()
    if name == "max-pressure":
        return MaxPressurePolicy()
    if name != "llm":
        raise UserError(f"unknown policy {name!r}; expected one of {', '.join(POLICIES)}")
    if backend not in BACKENDS:
        raise UserError(f"policy llm needs --backend, one of {', '.join(BACKENDS)}")
    if backend == "openai":
        from planner.policies.openai_backend import OpenAIGenerator
        return LLMPolicy(OpenAIGenerator(server, model, sampling, timeout_s=timeout_s), allow_messages)
    if not model:
        raise UserError(f"backend {backend} needs --model (a local HF folder or, for transformers, a .gguf file)")
    path = Path(model)
    if not path.exists():
        raise UserError(f"{path}: model not found")
    if backend == "transformers":
        from planner.policies.transformers_backend import TransformersGenerator
        return LLMPolicy(TransformersGenerator(path, sampling), allow_messages)
    from planner.policies.vllm_backend import VllmGenerator
    return LLMPolicy(VllmGenerator(path, sampling), allow_messages)
