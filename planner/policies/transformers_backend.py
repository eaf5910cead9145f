"""The `transformers` backend: CPU generation from a local HF folder or a GGUF file, no server."""

from __future__ import annotations

import os
import threading
from collections.abc import Sequence
from pathlib import Path
from typing import Any, cast

from pipeline.errors import UserError
from planner.control.prompt import Prompt
from planner.policies.llm import DEFAULT_SAMPLING, Generation, Sampling, model_identity, offline_hub
from planner.policies.precision import cpu_dtype


class TransformersGenerator:
    """Batched generation with transformers; a `.gguf` path is loaded with `gguf_file=` (dequantised)."""

    def __init__(self, model: Path, sampling: Sampling = DEFAULT_SAMPLING, batch_size: int = 8,
                 dtype: str | None = None, gguf_file: str | None = None, threads: int | None = None):
        model = Path(model)
        if not model.exists():
            raise UserError(f"{model}: model not found (a local HF folder or a .gguf file is expected; "
                            "tools/fetch_smollm2.py fetches the small test model)")
        offline_hub()
        try:
            import torch
            from transformers import AutoModelForCausalLM, AutoTokenizer
        except ImportError as exc:
            raise UserError(f"the transformers backend needs the 'llm' extra (torch, transformers, gguf): "
                            f"{exc}") from exc
        if model.is_file():
            folder, gguf_file = model.parent, model.name
        else:
            folder = model
        # GGUF weights dequantise to float32; a plain folder in the CPU's fastest type (planner.policies.precision)
        dtype = dtype or ("float32" if gguf_file else cpu_dtype())
        torch.set_num_threads(threads or cpu_threads())
        kw = {"gguf_file": gguf_file} if gguf_file else {}
        self.path, self.sampling, self.batch_size = model, sampling, batch_size
        self._torch = torch
        self.tokenizer = AutoTokenizer.from_pretrained(folder, **kw)
        self.tokenizer.padding_side = "left"   # decoder-only batches pad on the left
        if self.tokenizer.pad_token is None:
            self.tokenizer.pad_token = self.tokenizer.eos_token
        self.model = AutoModelForCausalLM.from_pretrained(folder, dtype=getattr(torch, dtype), **kw)
        self.model.eval()
        self._lock = threading.Lock()
        self._identity = model_identity(model, "transformers", sampling, dtype=dtype, gguf=bool(gguf_file),
                                        transformers=__import__("transformers").__version__)

    def identity(self) -> dict:
        return self._identity

    def generate(self, prompts: Sequence[Prompt]) -> list[Generation]:
        out: list[Generation] = []
        for i in range(0, len(prompts), self.batch_size):
            out.extend(self._batch(prompts[i:i + self.batch_size]))
        return out

    def _batch(self, prompts: Sequence[Prompt]) -> list[Generation]:
        torch, tok, s = self._torch, self.tokenizer, self.sampling
        texts = [tok.apply_chat_template(p.chat(), tokenize=False, add_generation_prompt=True) for p in prompts]
        enc = tok(texts, return_tensors="pt", padding=True)
        kw: dict[str, Any] = {"do_sample": s.temperature > 0}
        if s.temperature > 0:
            kw.update(temperature=s.temperature, top_p=s.top_p)
            torch.manual_seed(s.seed)
        with self._lock, torch.inference_mode():
            ids = self.model.generate(**enc, max_new_tokens=s.max_new_tokens, pad_token_id=tok.pad_token_id, **kw)
        new = ids[:, enc["input_ids"].shape[1]:]
        gens = []
        for row in new:
            row = row.tolist()
            n = len(row)
            for k, t in enumerate(row):
                if t in (tok.eos_token_id, tok.pad_token_id):
                    n = k
                    break
            gens.append(Generation(cast(str, tok.decode(row[:n], skip_special_tokens=True)), n,   # one row: one str
                                   "stop" if n < len(row) else "length"))
        return gens


def cpu_threads() -> int:
    """Threads for torch: the idle cores. OpenMP threads that must share a busy core spin and
    collapse generation speed (measured: 0.3 tokens/s with 2 threads, 7 with 1, on 2 loaded cores)."""
    env = os.environ.get("SIGNALPLAN_TORCH_THREADS")
    if env:
        return max(1, int(env))
    cores = len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else (os.cpu_count() or 1)
    return max(1, min(cores, cores - int(os.getloadavg()[0])))
