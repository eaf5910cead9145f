"""Incident latency: wall seconds from `signalplan incident` to its record on disk, per backend and state source.

    python benchmarks/incident_latency.py [--backends max-pressure,transformers,vllm] [--max-new-tokens 256]
                                          [--repeat 1]

Each row runs the command in this process on the bundled district at 08:15 into a fresh runs root:
with the state simulated in SUMO (15 min under the incumbent plan; demand from the last history
day, built once and cached) and with an observation snapshot file. The record's own breakdown
(state, decision, check) is printed beside the total. LLM rows use the small smoke model
(SmolLM2-135M-Instruct) on this machine's CPU, model loading included; they are not Traffic-R1.
"""

from __future__ import annotations

import argparse
import contextlib
import io
import json
import os
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
CACHE = Path(os.environ.get("SIGNALPLAN_MODEL_CACHE", ROOT / ".cache" / "models"))
HF = CACHE / "SmolLM2-135M-Instruct"
TEXT = "A traffic accident in the eastbound lane is causing significant congestion."


def snapshot(path: Path) -> Path:
    cell = lambda q: {"queued": q, "segments": [1, 1, 0]}  # noqa: E731
    entry = {"approaches": {a: {"T": cell(t), "L": cell(1)} for a, t in zip("EWNS", (3, 11, 4, 4))}}
    path.write_text(json.dumps({"time": "08:15", "intersections": {"B0": entry, "A0": entry, "C0": entry}}))
    return path


def one(backend: str, source: str, work: Path, cache: Path, max_new_tokens: int) -> dict:
    """Run the command once; wall seconds to the record and the record's stage seconds."""
    from flows.cli import main
    out = work / f"runs-{backend}-{source}-{time.monotonic_ns()}"
    out.mkdir(parents=True)
    (out / ".cache").symlink_to(cache, target_is_directory=True)   # demand built once, as in service
    args = ["incident", "--intersection", "B0", "--text", TEXT, "--at", "08:15", "--out", str(out),
            "--backend", backend, "--json", "--max-new-tokens", str(max_new_tokens)]
    if backend != "max-pressure":
        args += ["--model", str(HF)]
    if source == "snapshot":
        args += ["--observation", str(snapshot(work / "snapshot.json"))]
    buf = io.StringIO()
    t0 = time.perf_counter()
    with contextlib.redirect_stdout(buf):
        rc = main(args)
    wall = time.perf_counter() - t0
    if rc != 0:
        return {"backend": backend, "source": source, "error": f"exit {rc}"}
    rec = json.loads(buf.getvalue())
    return {"backend": backend, "source": source, "wall_s": round(wall, 2), **rec["seconds"],
            "phase": rec["action"]["phase"], "fallback": rec["action"]["fallback"],
            "tokens": rec["action"]["output_tokens"]}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--backends", default="max-pressure,transformers")
    ap.add_argument("--max-new-tokens", type=int, default=256)
    ap.add_argument("--repeat", type=int, default=1)
    args = ap.parse_args()
    rows = []
    with tempfile.TemporaryDirectory(prefix="incident-latency-") as tmp:
        work = Path(tmp)
        cache = work / "cache"
        cache.mkdir()
        for backend in [b.strip() for b in args.backends.split(",") if b.strip()]:
            for source in ("sumo", "snapshot"):
                for _ in range(args.repeat):
                    rows.append(one(backend, source, work, cache, args.max_new_tokens))
                    print(json.dumps(rows[-1]), file=sys.stderr)
    print(f"{'backend':<14}{'state':<10}{'total s':>9}{'load s':>8}{'state s':>9}{'decide s':>10}{'check s':>9}"
          f"{'tokens':>8}  phase")
    for r in rows:
        if "error" in r:
            print(f"{r['backend']:<14}{r['source']:<10}  {r['error']}")
            continue
        print(f"{r['backend']:<14}{r['source']:<10}{r['wall_s']:>9.2f}{r['policy_load']:>8.2f}{r['state']:>9.2f}{r['decision']:>10.2f}"
              f"{r['check']:>9.2f}{r['tokens']:>8}  {r['phase']}{' (fallback)' if r['fallback'] else ''}")
    print("LLM rows: SmolLM2-135M-Instruct on CPU (smoke model, not Traffic-R1), model load included; "
          "the first sumo row also builds the demand.")


if __name__ == "__main__":
    main()
