"""Plan quality on public SUMO scenarios: the product's plan against the street and SUMO's tools.

For every scenario folder (a `.sumocfg` with its net and routes) `signalplan plan`'s planning runs
on the scenario's own demand, then the incumbent, Webster (`tlsCycleAdaptation.py`), Webster +
`tlsCoordinator.py`, the product's recommended plan and adaptive max-pressure on the incumbent's
phases (a reference, not a plan) are simulated on the same demand and seeds. Printed per network:
mean time loss, travel time, max queue, teleports, and whether the goals hold (plan <= 0.95 x the
best of the three tools, <= 1.05 x max-pressure). Max-pressure runs twice: leaving each green by the
street's change after it, whatever comes next (the goal's reference), and changing as the plan's
programs must where it goes to a green the street does not run next (`max-pressure, clearances`).
Rows are appended to `--table` as they finish.

With `--nightly` each network also gets the product's nightly row: a detector district built with
`district init` from counts its own routes produce at loops on every signalised lane
(`tools/scenario_district.py`: a day profile peaking at the scenario's hour, weekends lower, Poisson
noise, one dead detector), the nightly on it, and the nightly's program for the scenario's hour run on
the scenario's own routes beside the rest. The nightly plans from forecast counts, not the routes.
The search budget is `signalplan plan`'s own default (`[planning] refine_budget_runs`, 40 runs)
unless `--budget` sets it: a user's plan is searched with that budget, so the benchmark is too.

    .venv/bin/python benchmarks/plan_quality_networks.py /work/shared/data/networks [--budget RUNS]

Networks nobody here has tuned for: `tools/resco_scenarios.py OUT` (RESCO's real Cologne and
Ingolstadt scenarios and its two grids) and `tools/random_scenario.py OUT` write folders of the
same layout.
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path
from statistics import mean

from flows.commands.plan import (
    CLEARANCE_S,
    counts_from_routes,
    demand_span,
    plan_any_network,
)
from pipeline.network import load_network
from pipeline.sumo.user_demand import read_sumocfg, routed_demand

REPO = Path(__file__).resolve().parents[1]
REFERENCE = "max-pressure"
SAFE_REFERENCE = "max-pressure, clearances"   # the same controller, changing as the plan's programs must
NIGHTLY = "nightly"
NIGHTLY_DAYS = 35          # 30 days of history and the days after it
DECISION_S = 5


def max_pressure(job: tuple) -> dict:
    """Adaptive max-pressure over each signal's incumbent phases, one run in this process.

    It leaves a green by the street's change after it, whatever green comes next. With `clearances`
    it does so only where the street itself runs the next green after it; to any other green it
    changes as the plan's programs must (`pipeline.sumo.programs.passing_change`: a yellow for each
    link the next green does not serve, then the district's all-red where a foe turns green), since
    on a street whose changes are yellow only the street's change before another green holds no red."""
    import libsumo

    from pipeline.district import SignalSettings
    from pipeline.sumo.programs import passing_change
    from pipeline.sumo.simulation import Simulation
    from planner.design.retiming import min_greens
    net, routes, begin, end, seed, clearances = job
    settings = SignalSettings()
    network = load_network(Path(net))
    signals = network.signals
    mins = {s: min_greens(sig, settings) for s, sig in signals.items()}
    state = {s: {"group": 0, "since": begin, "change": []} for s in signals}
    sim = Simulation(network, Path(routes), [], begin, end, seed)
    with sim:
        while sim.time_s < end:
            t = sim.time_s
            for s, sig in signals.items():
                st = state[s]
                if st["change"]:            # inside the change interval towards the next group
                    _phase_state, until = st["change"][0]
                    if t >= until:
                        st["change"].pop(0)
                        if not st["change"]:
                            libsumo.trafficlight.setRedYellowGreenState(s, sig.groups[st["group"]].green_state)
                            st["since"] = t
                        else:
                            libsumo.trafficlight.setRedYellowGreenState(s, st["change"][0][0])
                    continue
                g = sig.groups[st["group"]]
                if t == begin:
                    libsumo.trafficlight.setRedYellowGreenState(s, g.green_state)
                if t - st["since"] < mins[s][g.name] or int(t - begin) % DECISION_S:
                    continue
                best = max(range(len(sig.groups)), key=lambda k: _pressure(sig, sig.groups[k].green_state))
                if best != st["group"] and _pressure(sig, sig.groups[best].green_state) > _pressure(sig, g.green_state):
                    at, change = t, []
                    steps = g.change
                    if clearances and best != (st["group"] + 1) % len(sig.groups):
                        steps = tuple(passing_change(sig, g.name, sig.groups[best].name, g.yellow_s, g.all_red_s,
                                                     settings.all_red_s))
                    for cs, d in steps:
                        at += d
                        change.append((cs, at))
                    st["group"] = best
                    if change:
                        st["change"] = change
                        libsumo.trafficlight.setRedYellowGreenState(s, change[0][0])
                    else:
                        libsumo.trafficlight.setRedYellowGreenState(s, sig.groups[best].green_state)
                        st["since"] = t
            sim.step()
        res = sim.result()
    return {"variant": SAFE_REFERENCE if clearances else REFERENCE, "seed": seed, **res.network.__dict__}


def max_pressure_fresh(job: tuple) -> dict:
    """`max_pressure` as the first simulation of a process, as every plan's run is: a worker's second
    libsumo run differs slightly (`pipeline.sumo.fresh`), and cologne1's reference read 20.9 to 21.3 s
    from one run of this benchmark to the next before it was run this way."""
    from pipeline.sumo.fresh import first_in_process
    return first_in_process(max_pressure, job)


def _pressure(sig, green_state: str) -> float:
    import libsumo
    total = 0.0
    for lk in sig.links:
        if lk.crossing_m or green_state[lk.index] not in "Gg":
            continue
        out_lanes = libsumo.edge.getLaneNumber(lk.to_edge) or 1
        total += (libsumo.lane.getLastStepVehicleNumber(lk.from_lane)
                  - libsumo.edge.getLastStepVehicleNumber(lk.to_edge) / out_lanes)
    return total


def nightly_plan(cfg, work: Path, seeds: tuple[int, ...]):
    """The nightly's plan for a scenario's network from a detector district made of its routes, and
    the nightly's wall seconds; the programs of the period holding the scenario's hour run all day."""
    import importlib.util
    from dataclasses import replace

    from flows.cli import main
    from pipeline.plan import IntersectionPlan, Plan, minutes
    spec = importlib.util.spec_from_file_location("scenario_district", REPO / "tools" / "scenario_district.py")
    assert spec and spec.loader
    tool = importlib.util.module_from_spec(spec)
    sys.modules["scenario_district"] = tool   # its dataclasses look their module up
    spec.loader.exec_module(tool)
    scenario = tool.Scenario(cfg.net, tuple(cfg.routes), int(cfg.begin_s or 0), int(cfg.end_s or 3600))
    district = work / "district"
    if not district.is_dir():
        tool.build(scenario, district, work / "export", days=NIGHTLY_DAYS)
        cfg_file = district / "district.toml"
        seeds_line = f"seeds = [{', '.join(map(str, seeds))}]"
        cfg_file.write_text(cfg_file.read_text().replace("seeds = [1]", seeds_line))
    t0 = time.perf_counter()
    if main(["nightly", "--district", str(district), "--out", str(work / "runs"), "--json"]) != 0:
        raise SystemExit(f"the nightly failed on {district}")
    wall = time.perf_counter() - t0
    run = max((work / "runs").glob("*/*/*"), key=lambda p: p.stat().st_mtime)
    plan = Plan.read(run / "plan.json")
    hour = (scenario.begin_s // 3600 if scenario.begin_s else 8) * 60   # the hour the district's counts peak at
    whole_day = []
    for ip in plan.intersections:
        [prog] = [p for p in ip.periods if minutes(p.start) <= hour < minutes(p.end)]
        whole_day.append(IntersectionPlan(ip.intersection_id, (replace(prog, start="00:00", end="24:00"),)))
    verdict = json.loads((run / "verdict.json").read_text())["verdict"]
    return replace(plan, intersections=tuple(whole_day)), verdict, wall


def bench(folder: Path, work: Path, budget: int | None, seeds: tuple[int, ...], nightly: bool = False) -> dict:
    from dataclasses import replace

    from flows.commands.plan import _district
    from planner.search.selection import parallel_map
    cfg = read_sumocfg(next(folder.glob("*.sumocfg")))
    network = load_network(cfg.net)
    routes = routed_demand(network.path, list(cfg.routes), list(cfg.additional), work / "routed.rou.xml",
                           (cfg.begin_s, cfg.end_s))
    district = _district(network, None, work)
    district = replace(district, planning=replace(district.planning, seeds=seeds))
    import datetime as dt
    day = dt.date(2000, 1, 1)
    demand = counts_from_routes(routes, network, day, district.timezone, by_signal=True)
    t0 = time.process_time()
    decision = plan_any_network(network, district, demand, day, routes, work, budget_runs=budget)
    begin, end = demand_span(demand, day, district.timezone)
    window = (begin, end + CLEARANCE_S)
    mp = parallel_map(max_pressure_fresh, [(str(network.path), str(routes), *window, s, safe)
                                           for safe in (False, True) for s in seeds])
    rows = decision.network_rows + mp
    extra = {}
    if nightly:
        from planner.search.selection import evaluate
        plan, verdict, wall = nightly_plan(cfg, work / "nightly", seeds)
        rows += evaluate({NIGHTLY: plan}, network, {"p50": routes}, seeds, *window, work / "nightly-eval",
                         timezone=district.timezone)[0]
        extra = {"nightly_verdict": verdict, "nightly_wall_s": round(wall, 1)}
    table = {}
    for v in sorted({r["variant"] for r in rows}):
        mine = [r for r in rows if r["variant"] == v]
        table[v] = {k: round(mean(r[k] for r in mine), 2) for k in
                    ("mean_delay_s", "mean_travel_time_s", "queue_max_veh", "teleports")}
    (work / "trials.json").write_text(json.dumps({"trials": decision.search.trials, "kept": decision.search.kept,
                                                  "verdict": decision.verdict}, indent=1))
    plan = decision.chosen
    table["plan"] = dict(table[plan], source=plan)
    tools = min(table[v]["mean_delay_s"] for v in ("incumbent", "webster", "webster+tlsCoordinator") if v in table)
    out = {"network": folder.name, "signals": len(network.signals), "verdict": decision.verdict["verdict"],
           "budget": district.planning.refine_budget_runs if budget is None else budget,
           "table": table, "plan_vs_tools": round(table["plan"]["mean_delay_s"] / tools, 3),
           "plan_vs_max_pressure": round(table["plan"]["mean_delay_s"] / table[REFERENCE]["mean_delay_s"], 3),
           "plan_vs_safe_max_pressure": round(table["plan"]["mean_delay_s"] / table[SAFE_REFERENCE]["mean_delay_s"], 3),
           "cpu_s_main": round(time.process_time() - t0, 1), **extra}
    if nightly:
        out["nightly_vs_tools"] = round(table[NIGHTLY]["mean_delay_s"] / tools, 3)
        out["nightly_vs_max_pressure"] = round(table[NIGHTLY]["mean_delay_s"] / table[REFERENCE]["mean_delay_s"], 3)
        out["nightly_vs_safe_max_pressure"] = round(table[NIGHTLY]["mean_delay_s"]
                                                    / table[SAFE_REFERENCE]["mean_delay_s"], 3)
        out["nightly_vs_plan"] = round(table[NIGHTLY]["mean_delay_s"] / table["plan"]["mean_delay_s"], 3)
    return out


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("networks", type=Path, help="folder of scenario folders, each with a .sumocfg")
    ap.add_argument("--budget", type=int, default=None,
                    help="design-hour search runs per network (default: the product's, [planning] refine_budget_runs)")
    ap.add_argument("--seeds", default="1,2,3")
    ap.add_argument("--only", help="comma-separated scenario names")
    ap.add_argument("--nightly", action="store_true",
                    help="also build a detector district of each network and run the nightly on it")
    ap.add_argument("--work", type=Path, default=Path("/tmp/signalplan-bench-networks"))
    ap.add_argument("--table", type=Path, default=Path("/tmp/signalplan-bench-networks/table.jsonl"))
    args = ap.parse_args(argv)
    seeds = tuple(int(s) for s in args.seeds.split(","))
    folders = sorted(p for p in args.networks.iterdir() if p.is_dir() and any(p.glob("*.sumocfg")))
    if args.only:
        order = args.only.split(",")
        folders = sorted((f for f in folders if f.name in order), key=lambda f: order.index(f.name))
    args.table.parent.mkdir(parents=True, exist_ok=True)
    for folder in folders:
        r = bench(folder, args.work / folder.name, args.budget, seeds, args.nightly)
        with args.table.open("a") as fh:
            fh.write(json.dumps(r) + "\n")
        print(f"\n{r['network']} ({r['signals']} signals, budget {r['budget']} runs): {r['verdict']}; "
              f"plan = {r['table']['plan']['source']}")
        print(f"{'variant':24s} {'time loss':>9s} {'travel':>8s} {'max q':>6s} {'telep':>6s}")
        for v, m in r["table"].items():
            print(f"{v:24s} {m['mean_delay_s']:9.1f} {m['mean_travel_time_s']:8.1f} {m['queue_max_veh']:6.0f} "
                  f"{m['teleports']:6.1f}")
        print(f"plan / best tool {r['plan_vs_tools']:.3f} (goal <= 0.95); plan / max-pressure "
              f"{r['plan_vs_max_pressure']:.3f} (goal <= 1.05); / max-pressure with the plan's clearances "
              f"{r['plan_vs_safe_max_pressure']:.3f}", flush=True)
        if args.nightly:
            print(f"nightly ({r['nightly_verdict']}, {r['nightly_wall_s']:.0f} s): / best tool "
                  f"{r['nightly_vs_tools']:.3f} (goal <= 0.95); / max-pressure {r['nightly_vs_max_pressure']:.3f} "
                  f"(goal <= 1.05); / max-pressure with the plan's clearances {r['nightly_vs_safe_max_pressure']:.3f}; "
                  f"/ plan {r['nightly_vs_plan']:.3f} (what planning from forecast counts costs)",
                  flush=True)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
