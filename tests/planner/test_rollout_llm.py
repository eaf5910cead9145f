"""A short closed-loop rollout of the bundled district driven by the real small model."""

from __future__ import annotations

import importlib.util
import os
from pathlib import Path

import pytest

from pipeline.network import PHASES, load_network
from pipeline.sumo import run_tool
from planner.control.rollout import run_rollout
from planner.policies.llm import LLMPolicy, Sampling

ROOT = Path(__file__).resolve().parents[2]
NET = ROOT / "districts" / "sample" / "network.net.xml"
HF = Path(os.environ.get("SIGNALPLAN_MODEL_CACHE", ROOT / ".cache" / "models")) / "SmolLM2-135M-Instruct"


@pytest.mark.llm
@pytest.mark.slow
@pytest.mark.skipif(importlib.util.find_spec("transformers") is None, reason="transformers not installed")
@pytest.mark.skipif(not (HF / "config.json").is_file(), reason=f"no SmolLM2 at {HF}: run tools/fetch_smollm2.py")
def test_smollm2_drives_the_district_and_fallbacks_are_counted(tmp_path):
    from planner.policies.transformers_backend import TransformersGenerator
    routes = tmp_path / "demand.rou.xml"
    run_tool("randomTrips.py", ["-n", str(NET), "-r", str(routes), "-o", str(tmp_path / "trips.xml"), "-b", "0",
                                "-e", "120", "-p", "1.0", "--fringe-factor", "max", "--validate", "--seed", "5"])
    network = load_network(NET)
    policy = LLMPolicy(TransformersGenerator(HF, Sampling(max_new_tokens=16), batch_size=5))
    r = run_rollout(network, routes, 0, 20, policy, seed=1, period="smoke")
    assert len(r.decisions) >= 2 * len(network.intersections)         # decisions at 0 s and 15 s
    assert r.fallbacks == sum(d["fallback"] for d in r.decisions) == sum(r.fallback_reasons.values())
    for d in r.decisions:
        assert d["phase"] in PHASES and len(d["prompt_sha256"]) == 64
        assert d["policy"]["model"] == "SmolLM2-135M-Instruct" and d["policy"]["is_traffic_r1"] is False
        assert d["output_tokens"] > 0 and d["observation"]["intersection_id"] == d["intersection_id"]
    assert r.metrics.network.vehicles_loaded > 0
