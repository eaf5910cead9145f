"""Policies by name, as the command line and the district config name them."""

from __future__ import annotations

from pathlib import Path

from pipeline.errors import UserError
from planner.policies.base import Policy
from planner.policies.fixed_time import FixedTimePolicy
from planner.policies.llm import DEFAULT_SAMPLING, LLMPolicy, Sampling
from planner.policies.max_pressure import MaxPressurePolicy
from planner.training.card import check_usable

POLICIES = ("fixed-time", "max-pressure", "llm")
BACKENDS = ("transformers", "vllm", "openai")
DEFAULT_SERVER = "http://127.0.0.1:8000/v1"


def check_policy(name: str, backend: str | None = None, model: str | None = None,
                 require_usable: bool = True) -> None:
    """The policy settings a run needs, checked without loading a model (UserError naming what is wrong).

    `require_usable=False` is for measuring a model (`signalplan evaluate`), never for planning with it."""
    if name not in POLICIES:
        raise UserError(f"unknown policy {name!r}; expected one of {', '.join(POLICIES)}")
    if name != "llm":
        return
    if backend not in BACKENDS:
        raise UserError(f"policy llm needs --backend ([planning] backend in district.toml), one of "
                        f"{', '.join(BACKENDS)}; got {backend!r}")
    if backend == "openai":
        return
    if not model:
        raise UserError(f"backend {backend} needs --model ([planning] model): a local HF folder or, for "
                        "transformers, a .gguf file")
    if not Path(model).exists():
        raise UserError(f"{model}: model not found")
    if require_usable:
        check_usable(Path(model))     # a district-trained model whose card says it does not control well


def make_policy(name: str, backend: str | None = None, model: str | None = None,
                sampling: Sampling = DEFAULT_SAMPLING, server: str = DEFAULT_SERVER, timeout_s: float = 120.0,
                allow_messages: bool = True, require_usable: bool = True) -> Policy:
    """A policy from its name; `llm` needs a backend and (except for `openai`) a local model path."""
    check_policy(name, backend, model, require_usable)
    if name == "fixed-time":
        return FixedTimePolicy()
    if name == "max-pressure":
        return MaxPressurePolicy()
    if backend == "openai":
        from planner.policies.openai_backend import OpenAIGenerator
        return LLMPolicy(OpenAIGenerator(server or DEFAULT_SERVER, model, sampling, timeout_s=timeout_s),
                         allow_messages)
    assert model is not None   # check_policy refuses a local backend without a model
    path = Path(model)
    if backend == "transformers":
        from planner.policies.transformers_backend import TransformersGenerator
        return LLMPolicy(TransformersGenerator(path, sampling), allow_messages)
    from planner.policies.vllm_backend import VllmGenerator
    return LLMPolicy(VllmGenerator(path, sampling), allow_messages)
