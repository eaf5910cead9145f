"""An LLM as a signal-control policy: the paper's prompt in, a parsed phase out, max-pressure as fallback.

Backends (transformers, vllm, openai) only turn a batch of prompts into texts; this module owns
the prompt, the parsing, the fallback accounting and the identity recorded with each decision.
"""

from __future__ import annotations

import hashlib
import os
from collections import OrderedDict
from collections.abc import Sequence
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Protocol

from pipeline.network import PHASES
from planner.control.answer import parse_answer
from planner.control.messaging import MAX_MESSAGE_CHARS, Message
from planner.control.observation import Observation
from planner.control.prompt import Prompt, build_prompt
from planner.policies.base import Decision
from planner.policies.max_pressure import max_pressure_phase
from planner.training.card import card_summary, read_card

TRAFFIC_R1_NAMES = ("traffic-r1",)


@dataclass(frozen=True)
class Sampling:
    """Decoding settings; recorded with every decision so a plan can be reproduced."""

    max_new_tokens: int = 512          # the paper's answers average 437 output tokens
    temperature: float = 0.0           # greedy: the same observation gives the same phase
    top_p: float = 1.0
    seed: int = 0


DEFAULT_SAMPLING = Sampling()


@dataclass
class Generation:
    """One backend output: the text and how many tokens it took."""

    text: str
    output_tokens: int
    finish_reason: str = ""


class Generator(Protocol):
    """A backend: many prompts in, one generation each out, in order."""

    def generate(self, prompts: Sequence[Prompt]) -> list[Generation]: ...

    def identity(self) -> dict: ...


MAX_THINK_CHARS = 800   # a bounded repetition is compiled into states: longer costs seconds per engine


def answer_regex(max_new_tokens: int, with_message: bool = True, phases: Sequence[str] = PHASES) -> str:
    """The answer format as a regex, for constrained decoding: think text, one legal phase, an optional message.

    The think text is bounded in characters so that the answer closes within the token budget. The
    pattern is the same for every signal with the same phases (a message's address is checked when it
    is parsed), so the engine compiles it once per phase list: the paper's four on a four-phase cross.
    """
    think = min(MAX_THINK_CHARS, max(16, 2 * (max_new_tokens - 48)))
    rx = r"<think>[^<>\\]{1," + str(think) + r"}</think>\n?\\boxed\{(" + "|".join(phases) + r")\}"
    if with_message:
        rx += (r'(\n<message to="[A-Za-z0-9_.:#-]{1,64}">[^<>\\\n]{1,' + str(min(MAX_MESSAGE_CHARS, 200))
               + r'}</message>)?')
    return rx


def model_identity(path: Path, backend: str, sampling: Sampling, **extra) -> dict:
    """Who answered: model name, path, weights' sha256, backend and sampling; for a model trained
    here, the figures of its card."""
    path = Path(path)
    name = path.stem if path.is_file() else path.name
    card = read_card(path) if path.is_dir() else None
    return {"policy": "llm", "backend": backend, "model": name, "model_path": str(path),
            "model_sha256": weights_sha256(path), "is_traffic_r1": is_traffic_r1(name),
            "sampling": asdict(sampling), **({"card": card_summary(card)} if card else {}), **extra}


def is_traffic_r1(model_name: str) -> bool:
    """Only weights named Traffic-R1 are reported as Traffic-R1; any other model by its own name."""
    return any(n in model_name.lower() for n in TRAFFIC_R1_NAMES)


_SHA_CACHE: dict[tuple[str, int, float], str] = {}


def weights_sha256(path: Path) -> str:
    """sha256 of a weights file, or of a model folder's weight files in name order."""
    path = Path(path)
    files = [path] if path.is_file() else sorted(
        p for p in path.iterdir() if p.suffix in (".safetensors", ".bin", ".gguf", ".pt")) if path.is_dir() else []
    if not files:
        return ""
    key = (str(path), sum(f.stat().st_size for f in files), max(f.stat().st_mtime for f in files))
    if key not in _SHA_CACHE:
        h = hashlib.sha256()
        for f in files:
            with open(f, "rb") as fh:
                for chunk in iter(lambda: fh.read(1 << 20), b""):
                    h.update(chunk)
        _SHA_CACHE[key] = h.hexdigest()
    return _SHA_CACHE[key]


class DecisionCache:
    """Generations by prompt hash: under greedy decoding an identical prompt gives the identical answer,
    so it is generated once (the least recently used entries go first when it is full)."""

    def __init__(self, max_entries: int = 20_000):
        self.max_entries = max_entries
        self._gens: OrderedDict[str, Generation] = OrderedDict()
        self.hits = 0
        self.lookups = 0

    def get(self, key: str) -> Generation | None:
        self.lookups += 1
        gen = self._gens.get(key)
        if gen is not None:
            self.hits += 1
            self._gens.move_to_end(key)
        return gen

    def put(self, key: str, gen: Generation) -> None:
        self._gens[key] = gen
        self._gens.move_to_end(key)
        while len(self._gens) > self.max_entries:
            self._gens.popitem(last=False)

    def stats(self) -> dict:
        return {"lookups": self.lookups, "hits": self.hits,
                "hit_rate": round(self.hits / self.lookups, 4) if self.lookups else 0.0}


def is_greedy(sampling: dict | Sampling | None) -> bool:
    """Greedy decoding (temperature 0) is deterministic, the condition for caching answers."""
    if isinstance(sampling, Sampling):
        return sampling.temperature == 0
    if not sampling:
        return False
    return float(sampling.get("temperature", 1.0)) == 0.0


class LLMPolicy:
    """The Traffic-R1 control policy with any model behind any backend."""

    name = "llm"

    def __init__(self, generator: Generator, allow_messages: bool = True, cache: bool = True):
        self.generator = generator
        self.allow_messages = allow_messages
        self._identity = generator.identity()
        # Sampled answers differ by design; only greedy ones are cached.
        self.cache = DecisionCache() if cache and is_greedy(self._identity.get("sampling")) else None

    def cache_stats(self) -> dict:
        """Lookups, hits and hit rate of the decision cache (all zero when it is off)."""
        return {"enabled": self.cache is not None,
                **(self.cache.stats() if self.cache else {"lookups": 0, "hits": 0, "hit_rate": 0.0})}

    def _generate(self, prompts: Sequence[Prompt]) -> tuple[list[Generation], list[bool]]:
        """One generation per prompt; cached prompts and repeats within the batch are not generated again."""
        if self.cache is None:
            return list(self.generator.generate(prompts)), [False] * len(prompts)
        found = [self.cache.get(p.sha256) for p in prompts]
        todo: dict[str, Prompt] = {}
        for p, g in zip(prompts, found):
            if g is None and p.sha256 not in todo:
                todo[p.sha256] = p
        fresh = dict(zip(todo, self.generator.generate(list(todo.values())))) if todo else {}
        for key, gen in fresh.items():
            self.cache.put(key, gen)
        gens, cached, seen = [], [], set()
        for p, g in zip(prompts, found):
            if g is not None:
                gens.append(g)
                cached.append(True)
            else:
                gens.append(fresh[p.sha256])
                cached.append(p.sha256 in seen)      # a repeat within the batch reused the first
                if p.sha256 in seen:
                    self.cache.hits += 1
                seen.add(p.sha256)
        return gens, cached

    def identity(self) -> dict:
        return self._identity

    def prompts(self, observations: Sequence[Observation],
                messages: Sequence[Sequence[Message]] = ()) -> list[Prompt]:
        msgs = list(messages) or [[] for _ in observations]
        return [build_prompt(o, m, self.allow_messages) for o, m in zip(observations, msgs)]

    def decide(self, observations: Sequence[Observation],
               messages: Sequence[Sequence[Message]] = ()) -> list[Decision]:
        if not observations:
            return []
        prompts = self.prompts(observations, messages)
        gens, cached = self._generate(prompts)
        out = []
        for obs, prompt, gen, hit in zip(observations, prompts, gens, cached):
            parsed = parse_answer(gen.text, obs.intersection_id, prompt.recipients, obs.time_s, obs.phase_names)
            if parsed.phase is None:
                reason = parsed.error if gen.finish_reason != "length" else f"{parsed.error} (token budget reached)"
                out.append(Decision(max_pressure_phase(obs), fallback=True, reasoning=parsed.reasoning,
                                    prompt_sha256=prompt.sha256, output_tokens=gen.output_tokens,
                                    fallback_reason=reason, cached=hit))
            else:
                out.append(Decision(parsed.phase, reasoning=parsed.reasoning, prompt_sha256=prompt.sha256,
                                    messages_out=parsed.messages, output_tokens=gen.output_tokens, cached=hit))
        return out


def offline_hub() -> None:
    """No model hub is reachable from the planning machines: never try."""
    os.environ.setdefault("HF_HUB_OFFLINE", "1")
    os.environ.setdefault("TRANSFORMERS_OFFLINE", "1")
    os.environ.setdefault("HF_HUB_DISABLE_TELEMETRY", "1")
