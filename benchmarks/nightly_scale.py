"""The whole nightly at district scale: generated grids of 10 to 100 signals on a local Dask cluster.

    .venv/bin/python benchmarks/nightly_scale.py [--shapes 5x2 5x5 7x7 10x10] [--seeds 1] [--workers 2]
                                                  [--no-sample] [--reuse] [--work DIR]

Each grid comes from tools/build_large_district.py (35 days of synthetic counts, the sample's
approach layout and incumbent) with the sample district's planning settings (its refinement
budget; `--seeds` in both). The real command, `signalplan nightly --runner dask --workers N`,
runs in a subprocess, the bundled sample district first as the baseline. Printed per district:
the stages' wall seconds, the command's CPU seconds (its Dask workers and tools included) in all
and by stage, the CPU seconds of other work on the machine meanwhile (which inflates the
nightly's own), CPU per signal and its ratio to the sample's, the verdict; then each stage's growth
exponent in CPU from the smallest grid to the largest (1.0 is linear in signals) and a projection
to 1,000 signals on 32 workers: once with every stage's work spread over the workers, once with
each of the demand's two-hour pieces and the validation's whole-day runs one task that no worker
splits. Each district's figures are kept in `WORK/results.jsonl` as it ends; `--reuse` takes a
district's figures from there instead of running it again, so a run can be extended by a larger
grid (or resumed after a stop) and the growth still read across every district. A nightly that a
stop of this benchmark ended is resumed by the next run from the nightly's own task cache; the
figures of each attempt (kept every 30 s) are summed and printed with the attempts.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import re
import shutil
import subprocess
import sys
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO / "tools"))
SAMPLE = REPO / "districts" / "sample"
PARALLEL_STAGES = ("demand", "plan", "validate")   # their tasks go to the Dask workers
POLL_S = 0.5
PROGRESS_S = 30.0
ATTEMPT, ATTEMPTS = "attempt.json", "attempts.jsonl"   # under a district's runs folder


def like_sample(cfg: Path, seeds: list[int]) -> None:
    """A district.toml given the sample's refinement budget and `seeds`, so CPU per signal compares."""
    from nightly_speed import set_seeds
    budget = re.search(r"^refine_budget_runs = (\d+)", (SAMPLE / "district.toml").read_text(), flags=re.M)
    text = re.sub(r"^refine_budget_runs = .*\n", "", cfg.read_text(), flags=re.M)
    if budget:
        text = text.replace("[planning]\n", f"[planning]\nrefine_budget_runs = {budget.group(1)}\n", 1)
    cfg.write_text(text)
    set_seeds(cfg, seeds)


class SessionCpu:
    """CPU seconds of every process in one session, read from /proc: the Dask workers, the fresh child
    of each simulation and the tools are not all reaped by a waiting parent, so rusage misses them.
    Sampled every POLL_S; a process's last interval before it ends is not seen."""

    def __init__(self, session: int):
        self.session = session
        self.tick = os.sysconf("SC_CLK_TCK")
        self.seen: dict[tuple[int, int], float] = {}   # (pid, start time) -> its own CPU seconds

    def sample(self) -> float:
        for entry in os.listdir("/proc"):
            if not entry.isdigit():
                continue
            try:
                stat = Path(f"/proc/{entry}/stat").read_text()
            except OSError:   # ended between listing and reading
                continue
            fields = stat[stat.rindex(")") + 2:].split()
            if int(fields[3]) != self.session:
                continue
            self.seen[(int(entry), int(fields[19]))] = (int(fields[11]) + int(fields[12])) / self.tick
        return sum(self.seen.values())


def machine_busy_s() -> float:
    """CPU seconds every core of the machine has been busy since boot (/proc/stat: user, nice, system,
    irq, softirq), to tell the nightly's own CPU from other work beside it."""
    user, nice, system, _idle, _iowait, irq, softirq = (
        int(v) for v in Path("/proc/stat").read_text().split("\n", 1)[0].split()[1:8])
    return (user + nice + system + irq + softirq) / os.sysconf("SC_CLK_TCK")


def _stage(out: Path) -> str | None:
    """The stage the run under `out` is in, from its state.json."""
    for state in out.glob("*/*/*/state.json"):
        try:
            return json.loads(state.read_text()).get("stage")
        except (OSError, ValueError):   # being rewritten
            return None
    return None


def run_nightly(district: Path, out: Path, workers: int) -> dict:
    """The command on `district` in a session of its own: its summary, wall seconds, CPU seconds in all
    and per stage, and those of earlier attempts a stop ended (the rerun resumed from their cache)."""
    cmd = [sys.executable, "-m", "flows.cli", "nightly", "--district", str(district), "--out", str(out),
           "--runner", "dask", "--workers", str(workers), "--json"]
    earlier = _earlier_attempts(out)
    t0 = time.perf_counter()
    proc = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, cwd=REPO,
                            start_new_session=True)
    cpu, last, busy0 = SessionCpu(proc.pid), 0.0, machine_busy_s()
    by_stage: dict[str, float] = {}
    wall_by_stage: dict[str, float] = {}
    tick, saved = t0, t0
    while proc.poll() is None:
        now, stage = cpu.sample(), _stage(out) or "start"
        by_stage[stage] = by_stage.get(stage, 0.0) + now - last
        wall_by_stage[stage] = wall_by_stage.get(stage, 0.0) + time.perf_counter() - tick
        last, tick = now, time.perf_counter()
        if tick - saved > PROGRESS_S:   # what a stop of this benchmark would otherwise lose
            _save_attempt(out, tick - t0, last, by_stage, wall_by_stage, machine_busy_s() - busy0 - last)
            saved = tick
        time.sleep(POLL_S)
    stdout, stderr = proc.communicate()
    wall = time.perf_counter() - t0
    if proc.returncode != 0:
        raise SystemExit(f"the nightly failed on {district} (rc {proc.returncode}):\n{stderr[-3000:]}")
    summary = json.loads(stdout.strip().splitlines()[-1])
    # other work on the machine inflates the nightly's own CPU seconds (1.46x on the sample beside the tests)
    beside = max(0.0, machine_busy_s() - busy0 - last)
    this = {"wall_s": wall, "cpu_s": last, "stage_cpu_s": by_stage, "stage_wall_s": wall_by_stage,
            "beside_cpu_s": beside}
    (out / ATTEMPT).unlink(missing_ok=True)
    (out / ATTEMPTS).unlink(missing_ok=True)
    if not earlier:
        return {"summary": summary, **this}
    every = [*earlier, this]
    return {"summary": summary, "wall_s": sum(a["wall_s"] for a in every), "cpu_s": sum(a["cpu_s"] for a in every),
            "stage_cpu_s": _summed(a["stage_cpu_s"] for a in every),
            "stage_wall_s": _summed(a.get("stage_wall_s", {}) for a in every),
            "beside_cpu_s": sum(a["beside_cpu_s"] for a in every), "attempts": every}


def _save_attempt(out: Path, wall: float, cpu: float, by_stage: dict, wall_by_stage: dict, beside: float) -> None:
    tmp = out / (ATTEMPT + ".tmp")
    tmp.write_text(json.dumps({"wall_s": wall, "cpu_s": cpu, "stage_cpu_s": by_stage, "stage_wall_s": wall_by_stage,
                               "beside_cpu_s": max(0.0, beside), "stopped": True}))
    tmp.replace(out / ATTEMPT)


def _earlier_attempts(out: Path) -> list[dict]:
    """The figures of attempts on `out` a stop ended before the nightly did, the last one's included."""
    out.mkdir(parents=True, exist_ok=True)
    if (out / ATTEMPT).is_file():
        with (out / ATTEMPTS).open("a") as fh:
            fh.write((out / ATTEMPT).read_text() + "\n")
        (out / ATTEMPT).unlink()
    if not (out / ATTEMPTS).is_file():
        return []
    return [json.loads(line) for line in (out / ATTEMPTS).read_text().splitlines() if line.strip()]


def _summed(dicts) -> dict[str, float]:
    total: dict[str, float] = {}
    for d in dicts:
        for k, v in d.items():
            total[k] = total.get(k, 0.0) + v
    return total


def grid(shape: str, work: Path, seeds: list[int]) -> tuple[Path, int]:
    """The generated grid district of `shape` (COLSxROWS), built once under `work`, and its signals."""
    from build_large_district import build_large_district

    from pipeline.network import load_network
    cols, rows = (int(v) for v in shape.lower().split("x"))
    district = work / f"grid-{cols}x{rows}"
    if not (district / "district.toml").is_file():
        build_large_district(cols * rows, district, seed=7, days=35, shape=(cols, rows))
    like_sample(district / "district.toml", seeds)
    return district, len(load_network(district / "network.net.xml").intersections)


def exponent(small: tuple[int, float], large: tuple[int, float]) -> float:
    """k in seconds ~ signals^k between two districts."""
    (n0, s0), (n1, s1) = small, large
    return math.log(max(s1, 1e-6) / max(s0, 1e-6)) / math.log(n1 / n0)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--shapes", nargs="+", default=["5x2", "5x5", "7x7", "10x10"],
                    help="grid shapes COLSxROWS, smallest first (default: 10, 25, 49, 100 signals)")
    ap.add_argument("--seeds", type=int, nargs="+", default=[1], help="SUMO seeds of every district (default 1)")
    ap.add_argument("--workers", type=int, default=2, help="local Dask workers (default 2)")
    ap.add_argument("--no-sample", action="store_true", help="leave out the sample district's baseline run")
    ap.add_argument("--reuse", action="store_true",
                    help="take a district's figures from WORK/results.jsonl where an earlier run kept them")
    ap.add_argument("--work", type=Path, default=Path("/tmp/signalplan-nightly-scale"))
    args = ap.parse_args()
    args.work.mkdir(parents=True, exist_ok=True)
    kept = _kept(args.work / "results.jsonl") if args.reuse else {}
    base = None
    growth: list[tuple[str, int, dict]] = []   # every district, the sample (10 signals) first
    if not args.no_sample:
        sample = args.work / "sample"
        if "sample" not in kept:
            if not sample.is_dir():
                shutil.copytree(SAMPLE, sample)
            like_sample(sample / "district.toml", args.seeds)
        n, r = kept.get("sample") or _keep(args.work, "sample", 10,
                                           run_nightly(sample, args.work / "runs-sample", args.workers))
        _print("sample", n, r, base=None)
        base = r["cpu_s"] / n
        growth.append(("sample", n, r))
    grids: list[tuple[str, int, dict]] = []
    for shape in args.shapes:
        if shape in kept:
            n, r = kept[shape]
        else:
            district, n = grid(shape, args.work, args.seeds)
            n, r = _keep(args.work, shape, n, run_nightly(district, args.work / f"runs-{shape}", args.workers))
        grids.append((shape, n, r))
        first = grids[0][2]["cpu_s"] / grids[0][1]
        _print(shape, n, r, base=base or (first if len(grids) > 1 else None),
               base_name="sample" if base else f"{grids[0][0]} grid")
    growth += grids
    if len(growth) < 2:
        return
    _growth(growth)
    _projection(growth[-2], growth[-1], len(args.seeds))


def _keep(work: Path, name: str, n: int, r: dict) -> tuple[int, dict]:
    """One district's figures appended to WORK/results.jsonl as it ends, so a long run keeps them."""
    with (work / "results.jsonl").open("a") as fh:
        fh.write(json.dumps({"district": name, "signals": n, **r}) + "\n")
    return n, r


def _kept(path: Path) -> dict[str, tuple[int, dict]]:
    """The districts an earlier run kept, the last of each name."""
    if not path.is_file():
        return {}
    out = {}
    for line in path.read_text().splitlines():
        row = json.loads(line)
        out[row.pop("district")] = (row.pop("signals"), row)
    return out


def _growth(grids: list[tuple[str, int, dict]]) -> None:
    """Each stage's CPU seconds per district and its exponent from one district to the next."""
    stages = list(grids[-1][2]["stage_cpu_s"])
    print("\nCPU seconds by stage, and k between neighbouring districts (seconds ~ signals^k; 1.0 is linear):")
    print(f"  {'stage':9s} " + "  ".join(f"{n:>4d} sig" for _, n, _ in grids) + "   k: "
          + "  ".join(f"{a}->{b}" for (_, a, _), (_, b, _) in zip(grids, grids[1:])))
    for stage in [*stages, "all"]:
        cpu = [r["cpu_s"] if stage == "all" else r["stage_cpu_s"].get(stage, 0.0) for _, _, r in grids]
        ks = [exponent((a, ca), (b, cb)) for (_, a, _), (_, b, _), ca, cb in zip(grids, grids[1:], cpu, cpu[1:])]
        print(f"  {stage:9s} " + "  ".join(f"{c:8.0f}" for c in cpu) + "   k: " + "  ".join(f"{k:5.2f}" for k in ks))


def _projection(small: tuple[str, int, dict], large: tuple[str, int, dict], seeds: int) -> None:
    """1,000 signals on 32 workers, each stage grown at its exponent between the two largest districts."""
    (_, n0, r0), (_, n1, r1) = small, large
    print(f"\n1,000 signals on 32 workers, each stage grown at its k from {n0} to {n1} signals:")
    from pipeline.sumo.demand import CHUNK_S
    # a stage runs no more at once than it has tasks: the demand's two-hour pieces of each route set
    # (taken as equal, though a peak's piece carries more), the validation's whole-day runs
    jobs = {"demand": 2 * seeds * (86400 // CHUNK_S), "validate": 5 * seeds, "plan": 32}
    ideal = bound = 0.0
    for stage, cpu in r1["stage_cpu_s"].items():
        k = exponent((n0, r0["stage_cpu_s"].get(stage, cpu)), (n1, cpu))
        at = cpu * (1000 / n1) ** k
        spread = at / 32 if stage in PARALLEL_STAGES else at
        width = min(32, jobs.get(stage, 1))
        ideal, bound = ideal + spread, bound + at / width
        print(f"  {stage:9s} k = {k:4.2f}   at 1,000: {at / 3600:7.2f} CPU-h, {spread / 3600:6.2f} h spread over "
              f"32 workers, {at / width / 3600:6.2f} h on its {width} task(s) at once")
    print(f"projection, 1,000 signals on 32 workers: {ideal / 3600:.1f} h if every stage's work spread over all "
          f"workers; {bound / 3600:.1f} h with the demand's {jobs['demand']} pieces and the validation's "
          f"{jobs['validate']} whole-day runs each one task (the plan stage taken as spread)")


def _print(name: str, n: int, r: dict, base: float | None, base_name: str = "sample") -> None:
    s = r["summary"]
    # a resumed nightly's own summary times only its last attempt; the attempts' sum is what it took
    stage_walls, over = ((r["stage_wall_s"], f" summed over {len(r['attempts'])} attempts") if r.get("attempts")
                         else (s["stage_seconds"], ""))
    stages = "  ".join(f"{k} {v:.0f}" for k, v in stage_walls.items() if k != "start")
    cpu = "  ".join(f"{k} {v:.0f}" for k, v in r["stage_cpu_s"].items())
    ratio = f", {r['cpu_s'] / n / base:.2f}x the {base_name}'s" if base else ""
    beside = r.get("beside_cpu_s")
    other = (f"; other work on the machine meanwhile: {beside:.0f} CPU-s" if beside is not None
             else "; other work on the machine not read")
    print(f"{name:>6} {n:4d} signals: wall {r['wall_s']:7.0f} s (stages{over}: {stages}); CPU {r['cpu_s']:7.0f} s "
          f"({r['cpu_s'] / n:6.1f} s/signal{ratio}; by stage: {cpu}); {s['verdict']}{other}", flush=True)
    for i, a in enumerate(r.get("attempts", []), 1):
        walls = "  ".join(f"{k} {v:.0f}" for k, v in a.get("stage_wall_s", {}).items())
        print(f"{'':>6} attempt {i}: wall {a['wall_s']:7.0f} s ({walls}), CPU {a['cpu_s']:7.0f} s"
              + (", ended by a stop" if a.get("stopped") else ", completed"), flush=True)


if __name__ == "__main__":
    main()
