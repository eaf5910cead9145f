"""The `openai` backend: an OpenAI-compatible chat server (e.g. `vllm serve`), many requests at once.

This is how many rollout workers share one GPU server. Requests of a batch go out concurrently; a
server that does not answer within the timeout is a clear error, never a silent fallback. With a
vLLM server the answer format is enforced by a `structured_outputs` regex. Start one with
`vllm_backend.serve_command(model)` (vLLM's OpenAI server module, run from .venv-vllm, with
`SERVE_ENV`: its regex compilation timeout must allow for the bounded think text).
"""

from __future__ import annotations

from collections.abc import Sequence
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import httpx

from pipeline.errors import UserError
from planner.control.prompt import Prompt
from planner.policies.llm import DEFAULT_SAMPLING, Generation, Sampling, answer_regex, model_identity


class OpenAIGenerator:
    """Chat completions from `base_url` (…/v1); `model` defaults to the first model the server lists."""

    def __init__(self, base_url: str, model: str | None = None, sampling: Sampling = DEFAULT_SAMPLING,
                 timeout_s: float = 120.0, concurrency: int = 16, structured: bool = True,
                 api_key: str = "EMPTY"):
        self.base_url = base_url.rstrip("/")
        if not self.base_url.endswith("/v1"):
            self.base_url += "/v1"
        self.sampling, self.timeout_s, self.structured = sampling, timeout_s, structured
        self.concurrency = max(1, concurrency)
        self._client = httpx.Client(timeout=httpx.Timeout(timeout_s, connect=min(timeout_s, 10.0)),
                                    headers={"Authorization": f"Bearer {api_key}"},
                                    limits=httpx.Limits(max_connections=self.concurrency))
        models = self._get("/models").get("data", [])
        served = {m.get("id"): m for m in models}
        if model is None:
            if not served:
                raise UserError(f"{self.base_url}: the server lists no model")
            model = next(iter(served))
        elif model not in served:
            raise UserError(f"{self.base_url}: the server does not serve model {model!r}; it serves "
                            f"{', '.join(served) or 'none'}")
        self.model = model
        root = served[model].get("root") or model
        local = Path(root)
        ident = model_identity(local if local.exists() else Path(model), "openai", sampling,
                               base_url=self.base_url, served_model=model, structured=structured)
        if not local.exists():
            ident["model_sha256"] = ""     # weights live on the server; only their name is known
        self._identity = ident

    def identity(self) -> dict:
        return self._identity

    def _get(self, path: str) -> dict:
        try:
            r = self._client.get(self.base_url + path)
            r.raise_for_status()
            return r.json()
        except httpx.TimeoutException as exc:
            raise UserError(f"{self.base_url}: the LLM server did not answer within {self.timeout_s:g} s") from exc
        except httpx.HTTPError as exc:
            raise UserError(f"{self.base_url}: no OpenAI-compatible LLM server answers ({exc})") from exc

    def _one(self, prompt: Prompt) -> Generation:
        s = self.sampling
        body = {"model": self.model, "messages": prompt.chat(), "max_tokens": s.max_new_tokens,
                "temperature": s.temperature, "top_p": s.top_p, "seed": s.seed}
        if self.structured:
            body["structured_outputs"] = {
                "regex": answer_regex(s.max_new_tokens, bool(prompt.recipients), prompt.phases)}
        try:
            r = self._client.post(self.base_url + "/chat/completions", json=body)
        except httpx.TimeoutException as exc:
            raise UserError(f"{self.base_url}: the LLM server did not answer within {self.timeout_s:g} s") from exc
        except httpx.HTTPError as exc:
            raise UserError(f"{self.base_url}: the LLM server stopped answering ({exc})") from exc
        if r.status_code != 200:
            raise UserError(f"{self.base_url}: the LLM server refused the request ({r.status_code}: {r.text[:300]})")
        data = r.json()
        choice = data["choices"][0]
        return Generation(choice["message"].get("content") or "",
                          int(data.get("usage", {}).get("completion_tokens", 0)), choice.get("finish_reason") or "")

    def generate(self, prompts: Sequence[Prompt]) -> list[Generation]:
        if len(prompts) <= 1:
            return [self._one(p) for p in prompts]
        with ThreadPoolExecutor(min(self.concurrency, len(prompts))) as pool:
            return list(pool.map(self._one, prompts))

    def close(self) -> None:
        self._client.close()
