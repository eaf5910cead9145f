"""A vLLM engine, in this process or as a child process speaking JSON lines (stdlib and vllm only).

vLLM lives in its own virtualenv (`.venv-vllm`) because its pins would change packages the
pipeline's Prefect needs. The `vllm` backend then starts this file with that interpreter:

    .venv-vllm/bin/python planner/policies/vllm_worker.py
    <- {"model": ..., "max_model_len": ..., "seed": ..., "cpu_dtype": ...}   one line of engine settings
    -> {"ready": true, "vllm": "0.32.0", "dtype": "float32"}
    <- {"requests": [{"messages": [...], "regex": "...", "max_tokens": n, "temperature": t, "top_p": p, "seed": s}]}
    -> {"outputs": [{"text": ..., "tokens": n, "finish_reason": ...}]}

vLLM's own logging goes to stderr; stdout carries only the protocol.
"""

from __future__ import annotations

import json
import os
import sys


class VllmEngine:
    """`vllm.LLM` with regex-constrained chat generation."""

    def __init__(self, model: str, max_model_len: int = 4096, seed: int = 0, cpu_dtype: str = "bfloat16"):
        """`cpu_dtype` is what the model computes in on a CPU platform (the parent reads the CPU's
        flags); an accelerator always runs bfloat16."""
        os.environ.setdefault("VLLM_CPU_KVCACHE_SPACE", "1")   # GiB; a 135M model needs little
        os.environ.setdefault("HF_HUB_OFFLINE", "1")
        os.environ.setdefault("VLLM_NO_USAGE_STATS", "1")
        os.environ.setdefault("DO_NOT_TRACK", "1")
        # The answer regex (bounded think text) takes seconds to compile on a busy CPU; once per engine.
        os.environ.setdefault("VLLM_REGEX_COMPILATION_TIMEOUT_S", "300")
        import vllm
        from vllm.platforms import current_platform
        self.version = vllm.__version__
        self.dtype = cpu_dtype if current_platform.is_cpu() else "bfloat16"
        self.llm = vllm.LLM(model=model, dtype=self.dtype, max_model_len=max_model_len, seed=seed,
                            enforce_eager=True)

    def generate(self, requests: list[dict]) -> list[dict]:
        from vllm import SamplingParams
        from vllm.sampling_params import StructuredOutputsParams
        params = []
        for r in requests:
            so = StructuredOutputsParams(regex=r["regex"]) if r.get("regex") else None
            params.append(SamplingParams(max_tokens=r["max_tokens"], temperature=r["temperature"],
                                         top_p=r["top_p"], seed=r.get("seed"), structured_outputs=so))
        outs = self.llm.chat([r["messages"] for r in requests], params, use_tqdm=False)
        return [{"text": o.outputs[0].text, "tokens": len(o.outputs[0].token_ids),
                 "finish_reason": o.outputs[0].finish_reason or ""} for o in outs]


def main() -> int:
    proto = os.fdopen(os.dup(1), "w", buffering=1)
    os.dup2(2, 1)   # anything vLLM prints goes to stderr
    sys.stdout = sys.stderr
    cfg = json.loads(sys.stdin.readline())
    try:
        engine = VllmEngine(**cfg)
    except Exception as exc:  # reported to the parent as one line, not a hung pipe
        proto.write(json.dumps({"ready": False, "error": f"{type(exc).__name__}: {exc}"}) + "\n")
        return 1
    proto.write(json.dumps({"ready": True, "vllm": engine.version, "dtype": engine.dtype}) + "\n")
    for line in sys.stdin:
        req = json.loads(line)
        try:
            proto.write(json.dumps({"outputs": engine.generate(req["requests"])}) + "\n")
        except Exception as exc:
            proto.write(json.dumps({"error": f"{type(exc).__name__}: {exc}"}) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
