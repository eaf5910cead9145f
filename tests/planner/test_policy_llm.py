"""Real generation with SmolLM2-135M-Instruct through each backend (transformers, vLLM, `vllm serve`).

The model is fetched once by `python tools/fetch_smollm2.py`; without it, or without a backend's
packages, these tests skip with the reason. SmolLM2 is a smoke model for the loading code: its
answers are often unusable, which is what the fallback accounting is for.
"""

from __future__ import annotations

import importlib.util
import os
import socket
import subprocess
import threading
import time
from pathlib import Path

import httpx
import pytest

from pipeline.errors import UserError
from pipeline.network import PHASES
from planner.control.observation import DirectionCounts, Observation, PhaseObservation
from planner.policies.llm import LLMPolicy, Sampling, weights_sha256
from planner.policies.precision import cpu_dtype
from planner.policies.vllm_backend import vllm_python

ROOT = Path(__file__).resolve().parents[2]
CACHE = Path(os.environ.get("SIGNALPLAN_MODEL_CACHE", ROOT / ".cache" / "models"))
HF = CACHE / "SmolLM2-135M-Instruct"
GGUF = CACHE / "smollm2-135m-instruct-gguf" / "SmolLM2-135M-Instruct.Q4_1.gguf"

needs_hf = pytest.mark.skipif(not (HF / "config.json").is_file(),
                              reason=f"no converted SmolLM2 at {HF}: run tools/fetch_smollm2.py")
needs_gguf = pytest.mark.skipif(not GGUF.is_file(), reason=f"no SmolLM2 GGUF at {GGUF}: run tools/fetch_smollm2.py")
needs_torch = pytest.mark.skipif(importlib.util.find_spec("transformers") is None
                                 or importlib.util.find_spec("torch") is None,
                                 reason="transformers/torch not installed (pip install -e '.[llm]')")
needs_vllm = pytest.mark.skipif(vllm_python() is None,
                                reason="vLLM not installed (.venv-vllm or SIGNALPLAN_VLLM_PYTHON)")


def observations(n: int) -> list[Observation]:
    c = DirectionCounts
    out = []
    for k in range(n):
        phases = {"ETWT": PhaseObservation("ETWT", ("E", "W"), (c(2 + k, 0, 1, 1), c(1, 0, 0, 2)), 3 + k),
                  "ELWL": PhaseObservation("ELWL", ("E", "W"), (c(0, 0, 3, 1), c(1, 0, 0, 0)), 1),
                  "NTST": PhaseObservation("NTST", ("N", "S"), (c(0, 0, 1, 1), c(5, 0, 0, 1)), 5),
                  "NLSL": PhaseObservation("NLSL", ("N", "S"), (c(1, 0, 0, 1), c(0, 0, 0, 0)), 1)}
        out.append(Observation(f"X{k}", 60.0, phases, "ETWT", neighbours=("A0", "C0")))
    return out


def check_decisions(decisions, gens_expected: int) -> None:
    assert len(decisions) == gens_expected
    for d in decisions:
        assert d.phase in PHASES and len(d.prompt_sha256) == 64 and d.output_tokens > 0
        if d.fallback:
            assert d.fallback_reason


@pytest.mark.llm
@needs_torch
@needs_gguf
def test_transformers_generates_from_the_gguf_file():
    from planner.policies.transformers_backend import TransformersGenerator
    gen = TransformersGenerator(GGUF, Sampling(max_new_tokens=24), batch_size=2)
    texts = gen.generate(LLMPolicy(gen).prompts(observations(2)))
    assert all(t.text.strip() and 0 < t.output_tokens <= 24 for t in texts)
    ident = gen.identity()
    assert ident["model"] == "SmolLM2-135M-Instruct.Q4_1" and ident["is_traffic_r1"] is False
    assert ident["model_sha256"] == weights_sha256(GGUF) and ident["backend"] == "transformers" and ident["gguf"]
    check_decisions(LLMPolicy(gen).decide(observations(2), [[], []]), 2)


@pytest.mark.llm
@needs_torch
@needs_hf
def test_transformers_from_the_converted_folder_is_deterministic():
    from planner.policies.transformers_backend import TransformersGenerator
    gen = TransformersGenerator(HF, Sampling(max_new_tokens=16))
    p = LLMPolicy(gen).prompts(observations(1))
    assert gen.generate(p)[0].text == gen.generate(p)[0].text     # greedy decoding
    assert gen.identity()["dtype"] == cpu_dtype() == str(gen.model.dtype).removeprefix("torch.")


@pytest.mark.llm
@needs_vllm
@needs_hf
def test_vllm_engine_constrained_answers_always_parse():
    from planner.policies.vllm_backend import VllmGenerator
    gen = VllmGenerator(HF, Sampling(max_new_tokens=96), max_model_len=2048)
    try:
        policy = LLMPolicy(gen)
        decisions = policy.decide(observations(3), [[], [], []])
        check_decisions(decisions, 3)
        assert not any(d.fallback for d in decisions), [d.fallback_reason for d in decisions]
        assert gen.identity()["backend"] == "vllm" and gen.identity()["structured"]
        assert gen.identity()["dtype"] == cpu_dtype()      # the worker runs the CPU platform here
    finally:
        gen.close()


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


@pytest.mark.llm
@needs_vllm
@needs_hf
def test_vllm_serve_through_the_openai_backend():
    from planner.policies.openai_backend import OpenAIGenerator
    from planner.policies.vllm_backend import SERVE_ENV, serve_command
    port = _free_port()
    server = subprocess.Popen(serve_command(HF, port=port, max_model_len=2048, served_name="SmolLM2-135M-Instruct"),
                              env={**os.environ, **SERVE_ENV}, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    try:
        url = f"http://127.0.0.1:{port}/v1"
        deadline = time.time() + 600
        while time.time() < deadline:
            assert server.poll() is None, "the vLLM server exited"
            try:
                if httpx.get(url + "/models", timeout=2).status_code == 200:
                    break
            except httpx.HTTPError:
                time.sleep(2)
        gen = OpenAIGenerator(url, sampling=Sampling(max_new_tokens=96), timeout_s=300, concurrency=4)
        decisions = LLMPolicy(gen).decide(observations(4), [[]] * 4)
        check_decisions(decisions, 4)
        assert not any(d.fallback for d in decisions), [d.fallback_reason for d in decisions]
        ident = gen.identity()
        assert ident["served_model"] == "SmolLM2-135M-Instruct" and ident["backend"] == "openai"
        with pytest.raises(UserError, match="does not serve model"):
            OpenAIGenerator(url, model="Traffic-R1-3B", timeout_s=10)
    finally:
        server.terminate()
        try:
            server.wait(timeout=60)
        except subprocess.TimeoutExpired:
            server.kill()


def test_a_server_that_does_not_answer_is_a_clear_error():
    """A listening socket that never replies: the backend gives up after its timeout, with the reason."""
    from planner.policies.openai_backend import OpenAIGenerator
    sock = socket.socket()
    sock.bind(("127.0.0.1", 0))
    sock.listen(8)
    held: list[socket.socket] = []
    stop = threading.Event()

    def accept():
        sock.settimeout(0.2)
        while not stop.is_set():
            try:
                held.append(sock.accept()[0])
            except OSError:
                pass

    t = threading.Thread(target=accept, daemon=True)
    t.start()
    try:
        start = time.time()
        with pytest.raises(UserError, match="did not answer within 1 s"):
            OpenAIGenerator(f"http://127.0.0.1:{sock.getsockname()[1]}", timeout_s=1)
        assert time.time() - start < 10
    finally:
        stop.set()
        t.join()
        for c in held:
            c.close()
        sock.close()


def test_no_server_and_no_model_are_clear_errors():
    from planner.policies.openai_backend import OpenAIGenerator
    from planner.policies.registry import make_policy
    with pytest.raises(UserError, match="no OpenAI-compatible LLM server answers"):
        OpenAIGenerator(f"http://127.0.0.1:{_free_port()}/v1", timeout_s=2)
    with pytest.raises(UserError, match="model not found"):
        make_policy("llm", "transformers", "/no/such/model")
    with pytest.raises(UserError, match="needs --backend"):
        make_policy("llm")
