"""A trained policy against its base model, its teacher, max-pressure and fixed-time: closed-loop SUMO and
incident EAA.

    .venv/bin/python benchmarks/trained_policy.py --trained train/sample/model
        [--base .cache/models/SmolLM2-135M-Instruct] [--backend transformers|vllm] [--minutes 5]
        [--networks hangzhou_1x1_kn-hz_18041608_1h,hangzhou_1x1_qc-yn_18041608_1h]

Scenarios (each run through `signalplan evaluate --json`, so the figures are the product's own):
- the sample district's busiest design hour of its held-out actual day (routeSampler on that
  day's counts): a day no training rollout saw, since `signalplan train` drives a day of the
  history or a nightly run's forecast;
- two networks of `../shared/data/networks/` on their own demand, from its start.
Printed per scenario and policy: mean delay, ATT, the delay's ratio to max-pressure (the goal is
<= 1.05), decisions, fallbacks and their rate (goal <= 2 %), decisions per second over the
command's wall time (model loading included). Then `signalplan incidents-eval` on the paper's
examples and the district set for the rules, the base model and the trained model (goal: EAA
>= 0.85). The model card of the trained model is shown first, so the table says what it is; a
model the card refuses is measured all the same and labelled so. The lookahead teacher's row is
what the trained model imitates, so it bounds what training on it can reach.
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
SHARED = ROOT.parent / "shared" / "data" / "networks"
DEFAULT_BASE = ROOT / ".cache" / "models" / "SmolLM2-135M-Instruct"
DEFAULT_NETWORKS = "hangzhou_1x1_kn-hz_18041608_1h,hangzhou_1x1_qc-yn_18041608_1h"
SETS = ("paper_examples", "district_set")


@dataclasses.dataclass(frozen=True)
class Scenario:
    name: str
    net: Path
    routes: Path
    begin_s: int


def sample_scenario(work: Path) -> Scenario:
    """The bundled district's busiest design hour of its held-out actual day."""
    from pipeline.district import load_district
    from pipeline.network import load_network
    from planner.training.design_hours import design_hours
    district = load_district()
    if district.actual_dir is None:
        raise SystemExit("the sample district has no held-out actual day")
    network = load_network(district.network_file)
    held_out = dataclasses.replace(district, history_dir=district.actual_dir)
    (hour,), source = design_hours(held_out, network, work / "no-runs", work / "sample", limit=1)
    return Scenario(f"sample {hour.period} ({source.split(' (')[0].replace('history', 'actual day')})",
                    district.network_file, hour.routes, hour.begin_s)


def network_scenario(name: str, work: Path) -> Scenario:
    from pipeline.network import load_network
    from pipeline.sumo.user_demand import read_sumocfg, routed_demand
    folder = SHARED / name
    cfg = read_sumocfg(next(folder.glob("*.sumocfg")))
    routes = routed_demand(load_network(cfg.net).path, list(cfg.routes), list(cfg.additional),
                           work / f"{name}.rou.xml", (cfg.begin_s, cfg.end_s))
    return Scenario(name, cfg.net, routes, 0)


def signalplan(args: list[str]) -> tuple[dict, float]:
    """One `signalplan ... --json` command: its JSON and its wall time."""
    t0 = time.perf_counter()
    proc = subprocess.run([sys.executable, "-m", "flows.cli", *args, "--json"], cwd=ROOT, capture_output=True,
                          text=True)
    wall = time.perf_counter() - t0
    if proc.returncode != 0:
        raise SystemExit(f"signalplan {' '.join(args[:1])} failed ({proc.returncode}):\n{proc.stderr[-2000:]}")
    return json.loads(proc.stdout[proc.stdout.index("{"):]), wall


def evaluate(sc: Scenario, minutes: float, backend: str, models: dict[str, Path]) -> list[dict]:
    """Fixed-time, max-pressure and the lookahead teacher (what training imitates), then each model."""
    span = ["--net", str(sc.net), "--routes", str(sc.routes), "--begin", str(sc.begin_s),
            "--end", str(sc.begin_s + round(minutes * 60))]
    out, wall = signalplan(["evaluate", *span, "--policy", "fixed-time,max-pressure,lookahead"])
    rows = [dict(r, label=r["policy"], wall_s=wall / 3) for r in out["results"]]
    for label, model in models.items():
        out, wall = signalplan(["evaluate", *span, "--policy", "llm", "--backend", backend, "--model", str(model),
                                "--max-new-tokens", "256"])
        rows += [dict(r, label=label, wall_s=wall) for r in out["results"]]
    return rows


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--trained", required=True, type=Path, help="model folder written by signalplan train")
    ap.add_argument("--base", type=Path, default=DEFAULT_BASE, help="the base model it was trained from")
    ap.add_argument("--backend", default="transformers", choices=("transformers", "vllm"))
    ap.add_argument("--minutes", type=float, default=5.0, help="simulated minutes per scenario (default 5)")
    ap.add_argument("--networks", default=DEFAULT_NETWORKS, help="comma-separated folders of ../shared/data/networks")
    ap.add_argument("--no-sample", action="store_true", help="leave out the sample district")
    ap.add_argument("--sets", default=",".join(SETS), help="incident sets of data/incidents to score ('' for none)")
    args = ap.parse_args(argv)
    from planner.training.card import read_card
    card = read_card(args.trained)
    shown = ("base_model", "stages", "heldout", "eaa", "usable", "wall_seconds")
    print(f"trained model {args.trained}: "
          + (json.dumps({k: card[k] for k in shown if k in card}, default=str)[:1500] if card else "no model card"))
    refused = card is not None and card.get("usable") is False
    models = {"base model": args.base, ("trained (refused)" if refused else "trained model"): args.trained}
    if refused:   # measured all the same: the figures say how far it is from usable
        print(f"trained model not usable ({card.get('usable_because')}): measured, and refused for planning")
    with tempfile.TemporaryDirectory(prefix="signalplan-trained-") as tmp:
        work = Path(tmp)
        scenarios = [] if args.no_sample else [sample_scenario(work)]
        scenarios += [network_scenario(n, work) for n in args.networks.split(",") if n and (SHARED / n).is_dir()]
        for sc in scenarios:
            rows = evaluate(sc, args.minutes, args.backend, models)
            ref = next(r for r in rows if r["label"] == "max-pressure")["delay_s"]
            print(f"\n{sc.name}: {args.minutes:g} min from {sc.begin_s} s, backend {args.backend}")
            print(f"{'policy':<15}{'delay s':>9}{'ATT s':>8}{'÷ max-p':>9}{'decisions':>10}{'fallbacks':>10}"
                  f"{'rate':>7}{'dec/s':>7}")
            for r in rows:
                rate = r["fallbacks"] / r["decisions"] if r["decisions"] else 0.0
                print(f"{r['label']:<15}{r['delay_s']:>9.1f}{r['att_s']:>8.1f}{r['delay_s'] / ref:>9.3f}"
                      f"{r['decisions']:>10}{r['fallbacks']:>10}{rate:>7.1%}{r['decisions'] / r['wall_s']:>7.3f}")
    sets = [n for n in args.sets.split(",") if n]
    if sets:
        print("\nincident EAA (signalplan incidents-eval)")
    for name in sets:
        line = [f"{name:<16}"]
        for label, extra in (("rules", ["--backend", "rules"]),
                             *((k, ["--backend", args.backend, "--model", str(m)]) for k, m in models.items())):
            res, _ = signalplan(["incidents-eval", "--set", str(ROOT / "data" / "incidents" / f"{name}.jsonl"),
                                 *extra])
            line.append(f"{label} {res['eaa']:.2f} ({res['fallbacks']} unusable)")
        print("  ".join(line))
    return 0


if __name__ == "__main__":
    sys.exit(main())
