"""Policy throughput: decisions per second and output tokens per decision for each backend,
one at a time and batched, the small model's fallback rate, the cost of one observation, and the
decision cache (the same observations asked again: hit rate and decisions per second).

    python benchmarks/policy_throughput.py
        [--backends max-pressure,fixed-time,transformers,transformers-bf16,transformers-gguf,vllm,vllm-bf16,openai]
                                           [--server URL] [--max-new-tokens 128] [--batch 10] [--rounds 1]

Observations come from a real libsumo run of the bundled district. LLM figures are for the small
smoke model (SmolLM2-135M-Instruct) on this machine's CPU, not for Traffic-R1.
"""

from __future__ import annotations

import argparse
import os
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
NET = ROOT / "districts" / "sample" / "network.net.xml"
CACHE = Path(os.environ.get("SIGNALPLAN_MODEL_CACHE", ROOT / ".cache" / "models"))
HF = CACHE / "SmolLM2-135M-Instruct"
GGUF = CACHE / "smollm2-135m-instruct-gguf" / "SmolLM2-135M-Instruct.Q4_1.gguf"


def district_observations(tmp: Path) -> tuple[list, float]:
    """Observations of all ten signals after 10 simulated minutes, and ms per observation."""
    import libsumo

    import pipeline.sumo  # noqa: F401
    from pipeline.network import load_network
    from pipeline.sumo import run_tool
    from pipeline.sumo.simulation import Simulation
    from planner.control.messaging import MessageBoard
    from planner.control.observation import Observer

    routes = tmp / "demand.rou.xml"
    run_tool("randomTrips.py", ["-n", str(NET), "-r", str(routes), "-o", str(tmp / "t.xml"), "-b", "0", "-e", "900",
                                "-p", "0.8", "--fringe-factor", "max", "--validate", "--seed", "11"])
    net = load_network(NET)
    board = MessageBoard(net)
    observers = {i: Observer(x) for i, x in net.intersections.items()}
    with Simulation(net, routes, None, 0, 900, 1) as sim:
        for x in net.intersections.values():   # all red: queues build, so the prompt has numbers
            libsumo.trafficlight.setRedYellowGreenState(x.tls_id, x.red_state())
        sim.step(240)
        obs = [o.observe(sim.time_s, None, "", board.recipients[i]) for i, o in observers.items()]
        n, t = 0, time.perf_counter()
        while time.perf_counter() - t < 1.0:
            for i, o in observers.items():
                o.observe(sim.time_s, None, "", board.recipients[i])
                n += 1
        ms = (time.perf_counter() - t) * 1000 / n
        sim.result()
    return obs, ms


def make(backend: str, args):
    from planner.policies.fixed_time import FixedTimePolicy
    from planner.policies.llm import LLMPolicy, Sampling
    from planner.policies.max_pressure import MaxPressurePolicy
    s = Sampling(max_new_tokens=args.max_new_tokens)
    if backend == "max-pressure":
        return MaxPressurePolicy()
    if backend == "fixed-time":
        return FixedTimePolicy()
    # generation itself is measured with the decision cache off; `cached_pass` measures the cache
    if backend in ("transformers", "transformers-bf16", "transformers-gguf"):
        from planner.policies.transformers_backend import TransformersGenerator
        # transformers-bf16: the folder forced to bfloat16, beside the dtype the backend picks for this CPU
        return LLMPolicy(TransformersGenerator(GGUF if backend.endswith("gguf") else HF, s, batch_size=args.batch,
                                               dtype="bfloat16" if backend.endswith("bf16") else None),
                         cache=False)
    if backend in ("vllm", "vllm-bf16"):
        from planner.policies.vllm_backend import VllmGenerator
        return LLMPolicy(VllmGenerator(HF, s, max_model_len=2048,
                                       cpu_dtype_override="bfloat16" if backend.endswith("bf16") else None),
                         cache=False)
    if backend == "openai":
        from planner.policies.openai_backend import OpenAIGenerator
        return LLMPolicy(OpenAIGenerator(args.server, sampling=s, timeout_s=600), cache=False)
    raise SystemExit(f"unknown backend {backend}")


def measure(policy, obs: list, batch: int, rounds: int) -> dict:
    """Decisions/s and tokens/decision for batches of `batch` observations."""
    n = dec = toks = fb = 0
    t = time.perf_counter()
    for _ in range(rounds):
        for k in range(0, len(obs), batch):
            part = obs[k:k + batch]
            out = policy.decide(part, [[] for _ in part])
            dec += len(out)
            toks += sum(d.output_tokens for d in out)
            fb += sum(d.fallback for d in out)
            n += 1
    dt = time.perf_counter() - t
    return {"decisions": dec, "seconds": dt, "decisions_per_s": dec / dt, "tokens_per_decision": toks / dec,
            "fallback_rate": fb / dec, "calls": n}


def cached_pass(policy, obs: list, batch: int) -> dict:
    """The observations decided twice with the decision cache on: the second pass is all hits."""
    from planner.policies.llm import DecisionCache
    policy.cache = DecisionCache()
    first = measure(policy, obs, batch, 1)
    second = measure(policy, obs, batch, 1)
    stats = policy.cache_stats()
    policy.cache = None
    return {**second, "hit_rate": stats["hit_rate"], "first_decisions_per_s": first["decisions_per_s"]}


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--backends", default="max-pressure,fixed-time,transformers,transformers-bf16,transformers-gguf,"
                                          "vllm,vllm-bf16")
    ap.add_argument("--server", default="http://127.0.0.1:8000/v1")
    ap.add_argument("--max-new-tokens", type=int, default=128)
    ap.add_argument("--batch", type=int, default=10)
    ap.add_argument("--rounds", type=int, default=1)
    args = ap.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        obs, ms = district_observations(Path(tmp))
    print(f"observation: {ms:.3f} ms per intersection (10 signals, libsumo, {os.cpu_count()} cores, "
          f"load {os.getloadavg()[0]:.1f})")
    measured: dict[str, float] = {}
    print(f"{'backend':<18}{'mode':<10}{'decisions':>10}{'s':>9}{'dec/s':>12}{'tok/dec':>9}{'fallback':>10}")
    for backend in [b.strip() for b in args.backends.split(",") if b.strip()]:
        try:
            t = time.perf_counter()
            policy = make(backend, args)
            load_s = time.perf_counter() - t
        except Exception as exc:  # a missing backend is reported, the others still run
            print(f"{backend:<18}unavailable: {exc}")
            continue
        rounds = args.rounds if backend not in ("max-pressure", "fixed-time") else 200
        single = measure(policy, obs[:3] if rounds == args.rounds else obs, 1, rounds)
        batched = measure(policy, obs, args.batch, rounds)
        measured[backend] = batched["decisions_per_s"]
        for mode, r in (("single", single), (f"batch{args.batch}", batched)):
            print(f"{backend:<18}{mode:<10}{r['decisions']:>10}{r['seconds']:>9.2f}{r['decisions_per_s']:>12.2f}"
                  f"{r['tokens_per_decision']:>9.1f}{r['fallback_rate']:>10.0%}")
        ident = policy.identity()
        if getattr(policy, "cache_stats", None):
            c = cached_pass(policy, obs, args.batch)
            print(f"{backend:<18}{'cached':<10}{c['decisions']:>10}{c['seconds']:>9.2f}{c['decisions_per_s']:>12.2f}"
                  f"{c['tokens_per_decision']:>9.1f}{c['fallback_rate']:>10.0%}   decision cache: hit rate "
                  f"{c['hit_rate']:.0%} over two passes (first pass {c['first_decisions_per_s']:.2f} dec/s)")
        if ident.get("model"):
            print(f"  {backend}: model {ident['model']} (not Traffic-R1), dtype {ident.get('dtype', '-')}, "
                  f"load {load_s:.1f} s, "
                  f"max_new_tokens {args.max_new_tokens}")
        close = getattr(getattr(policy, "generator", None), "close", None)
        if close:
            close()
    for name in ("transformers", "vllm"):
        if name in measured and f"{name}-bf16" in measured:
            print(f"{name} in the dtype picked for this CPU vs forced bfloat16: "
                  f"{measured[name] / measured[f'{name}-bf16']:.2f}x decisions/s (batch{args.batch})")
    return 0


if __name__ == "__main__":
    sys.exit(main())
