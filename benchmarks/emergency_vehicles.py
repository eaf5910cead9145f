"""Emergency vehicles under each signal control: the paper's AETT and AEWT on real networks.

    .venv/bin/python benchmarks/emergency_vehicles.py [--minutes 20] [--every 60] [--seeds 1,2]
        [--networks atlanta_1x5,hangzhou_1x1_kn-hz_18041608_1h,...] [--model .cache/models/SmolLM2-135M-Instruct]
        [--notice-within 100,200]

Scenarios: the sample district's busiest design hour of its held-out actual day (10 signals, so the
neighbour messages count), and each network of `../shared/data/networks/` on its own demand, from its
start (a network with no signal the rollout drives is skipped, and says so). One vehicle of
the demand in every `--every` seconds of departures drives as an emergency vehicle (`signalplan evaluate
--emergency-every`, seeded by the run's seed): the same vehicles for every policy, no blue-light device,
so their times measure what the control does to them. A signal's observation names an emergency vehicle
on its approaches (a pre-emption detector's notice, as incident text). Printed per scenario and policy,
averaged over the seeds: AETT and AEWT of the emergency vehicles, their ratio to max-pressure's, the emergency vehicles
still driving at the end, and the whole demand's ATT beside them. Policies: fixed-time and max-pressure,
which do not read the notice; the incident rules (`rules`), max-pressure that serves the noticed
vehicle's path (with `--notice-within M`, one row per range: told only within M metres of the
stop line, as a pre-emption detector of that range would tell); with `--model`, the LLM policy
too (transformers backend, neighbour messages on, as in the nightly), with its fallback count,
since a fallback is a max-pressure decision.
"""

from __future__ import annotations

import argparse
import sys
import tempfile
from pathlib import Path

from trained_policy import SHARED, Scenario, network_scenario, sample_scenario, signalplan

from pipeline.network import load_network

DEFAULT_NETWORKS = ("atlanta_1x5,cologne1,hangzhou_1x1_bc-tyc_18041610_1h,hangzhou_1x1_kn-hz_18041608_1h,"
                    "hangzhou_1x1_qc-yn_18041608_1h,hangzhou_1x1_sb-sx_18041607_1h")


def runs(span: list[str], policies: str, seeds: list[int], every: float, extra: list[str]) -> dict[str, list[dict]]:
    """Each policy's result rows, one per seed."""
    out: dict[str, list[dict]] = {}
    for seed in seeds:
        res, _ = signalplan(["evaluate", *span, "--policy", policies, "--seed", str(seed),
                             "--emergency-every", f"{every:g}", *extra])
        for r in res["results"]:
            out.setdefault(r["policy"], []).append(r)
    return out


def mean(rows: list[dict], key: str) -> float:
    return sum(r["emergency"][key] for r in rows) / len(rows)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--minutes", type=float, default=20.0, help="simulated minutes per scenario (default 20)")
    ap.add_argument("--every", type=float, default=60.0, help="one emergency vehicle per this many seconds")
    ap.add_argument("--seeds", default="1,2", help="comma-separated SUMO seeds (default 1,2)")
    ap.add_argument("--networks", default=DEFAULT_NETWORKS, help="comma-separated folders of ../shared/data/networks")
    ap.add_argument("--model", type=Path, help="a local model folder: adds the LLM policy (transformers)")
    ap.add_argument("--no-sample", action="store_true", help="leave out the sample district")
    ap.add_argument("--notice-within", default="", metavar="M[,M...]",
                    help="add a rules row per range: told of a vehicle only within M metres of the stop line")
    args = ap.parse_args(argv)
    seeds = [int(s) for s in args.seeds.split(",") if s]
    with tempfile.TemporaryDirectory(prefix="signalplan-emergency-") as tmp:
        scenarios: list[Scenario] = [] if args.no_sample else [sample_scenario(Path(tmp))]
        for name in [n for n in args.networks.split(",") if n]:
            if not (SHARED / name).is_dir():
                print(f"\n{name}: skipped ({SHARED / name} absent)")
                continue
            sc = network_scenario(name, Path(tmp))
            if not load_network(sc.net).intersections:   # the rollout drives the paper's four-leg signals only
                print(f"\n{name}: skipped, no signal the rollout policies drive (signalplan evaluate says why)")
                continue
            scenarios.append(sc)
        for sc in scenarios:
            span = ["--net", str(sc.net), "--routes", str(sc.routes), "--begin", str(sc.begin_s),
                    "--end", str(sc.begin_s + round(args.minutes * 60))]
            rows = runs(span, "fixed-time,max-pressure,rules", seeds, args.every, [])
            for metres in [float(m) for m in args.notice_within.split(",") if m]:
                ranged = runs(span, "rules", seeds, args.every, ["--notice-within", f"{metres:g}"])
                rows[f"rules <={metres:g} m"] = ranged["rules"]
            if args.model:
                rows.update(runs(span, "llm", seeds, args.every, ["--backend", "transformers", "--model",
                                                                   str(args.model), "--max-new-tokens", "256"]))
            mp = rows["max-pressure"]
            ref_t, ref_w = mean(mp, "mean_travel_time_s"), mean(mp, "mean_waiting_s")
            n_ev = mp[0]["emergency"]["vehicles"]
            print(f"\n{sc.name}: {args.minutes:g} min, one emergency vehicle per {args.every:g} s ({n_ev} on seed "
                  f"{seeds[0]}), seeds {args.seeds}")
            print(f"{'policy':<16}{'AETT s':>8}{'AEWT s':>8}{'AETT ÷ MP':>11}{'AEWT ÷ MP':>11}{'EV unfin':>10}"
                  f"{'ATT s':>8}{'fallbacks':>11}")
            for policy, rs in rows.items():
                t, w = mean(rs, "mean_travel_time_s"), mean(rs, "mean_waiting_s")
                unfinished = sum(r["emergency"]["unfinished"] for r in rs)
                att = sum(r["att_s"] for r in rs) / len(rs)
                fallbacks = f"{sum(r['fallbacks'] for r in rs)}/{sum(r['decisions'] for r in rs)}"
                print(f"{policy:<16}{t:>8.1f}{w:>8.1f}{t / ref_t:>11.3f}{w / max(ref_w, 1e-9):>11.3f}"
                      f"{unfinished:>10}{att:>8.1f}{fallbacks:>11}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
