"""`signalplan plan`: plan every signal of any SUMO network for the span of the given demand.

Demand is route files (vehicles, trips, flows; routed with duarouter where they need it), a
`.sumocfg` given with `--config`, or a Counts parquet file; the incumbent is the program SUMO runs
there: the last one the scenario's additional files load for a signal, else the network's own. A
scenario's additional files load in every run, before the plan's programs. Every signal is planned
on its own phases by the nightly's one search (`planner.judge.keep_or_change`): Webster, Webster +
tlsCoordinator, on plain crosses the four-phase plans, and a SUMO search from them, validated with
the incumbent on the same demand and seeds, and never worse than the best of them. The result is
written as JSON and as a SUMO additional file; when nothing beats the street, it says "keep the
current plan" and why.
"""

from __future__ import annotations

import argparse
import datetime as dt
import json
import time
import tomllib
import xml.etree.ElementTree as ET
from collections import defaultdict
from collections.abc import Sequence
from pathlib import Path
from typing import TYPE_CHECKING, cast

from pipeline.errors import UserError

if TYPE_CHECKING:
    import pandas as pd

    from pipeline.daytime import LocalDay

INTERVAL_S = 900
CLEARANCE_S = 900         # simulate past the demand so late trips are measured, not cut off


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("plan", help="plan an arbitrary SUMO network from routes or counts",
                       description="Plan time-of-day programs (fixed-time, or actuated where SUMO measures "
                                   "that better) for the signals of a SUMO network over the span of the "
                                   "given demand, validate against the programs the scenario runs (the "
                                   "network's own, or those its .sumocfg loads), and write "
                                   "plan JSON and a SUMO additional.")
    p.add_argument("--net", metavar="NET.net.xml", help="SUMO network (default: the --config scenario's)")
    demand = p.add_mutually_exclusive_group()
    demand.add_argument("--routes", metavar="R.rou.xml[,R2...]",
                        help="SUMO demand: vehicles, trips or flows (trips are routed with duarouter)")
    demand.add_argument("--counts", metavar="FILE", help="Counts parquet (a file or a dataset folder)")
    p.add_argument("--config", metavar="X.sumocfg|district.toml",
                   help="a SUMO scenario (its net, routes and additional files) or [signal]/[planning] settings")
    p.add_argument("--settings", metavar="district.toml", help="[signal] and [planning] settings to use")
    p.add_argument("--out", metavar="DIR", default="plan-out", help="output folder (default: ./plan-out)")
    p.add_argument("--budget", type=int, metavar="RUNS", help="SUMO runs for refinement "
                                                              "(default: [planning] refine_budget_runs)")
    p.add_argument("--four-phase", action="store_true", help=argparse.SUPPRESS)   # retired: refused with why
    p.add_argument("--json", action="store_true", help="print a one-line JSON summary")
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    from pipeline.network import load_network
    t0 = time.perf_counter()
    if args.four_phase:
        raise UserError("plan --four-phase: the four-phase planner was retired; plan searches every signal on "
                        "its own phases, with the four-phase plans of its plain crosses among the search's "
                        "starts (the nightly's planner). Run it without --four-phase")
    scenario, settings = _config_files(args)
    net_path = Path(args.net) if args.net else scenario.net if scenario else None
    if net_path is None:
        raise UserError("plan: no network; expected --net NET.net.xml or --config X.sumocfg")
    if not (args.routes or args.counts or scenario):
        raise UserError("plan: no demand; expected --routes, --counts or --config X.sumocfg")
    network = load_network(net_path, scenario.additional if scenario else ())
    check_programs(network.path, network.additional)
    notes = scenario_notes(scenario, network)   # reads the scenario's programs: a refused file leaves nothing
    district = _district(network, settings, Path(args.out))
    from planner.judge.constraints import check_settings
    check_settings(district.signal)
    for inter in network.intersections.values():
        check_settings(district.signal, inter)
    out = Path(args.out)   # made once the demand is read, so that refused input leaves nothing behind
    if args.counts:
        if network.skipped:   # counts are keyed by four-leg approaches and turns
            raise UserError(f"--counts {args.counts}: counts are keyed by four-leg approaches, and "
                            f"{net_path.name} has other signals ({next(iter(network.skipped))}); expected --routes")
        out.mkdir(parents=True, exist_ok=True)
        day, routes = _routes_from_counts(Path(args.counts), network, district, out)
    else:
        from pipeline.sumo.user_demand import routed_demand
        files = ([Path(r) for r in args.routes.split(",")] if args.routes else list(scenario.routes))
        span = (scenario.begin_s, scenario.end_s) if scenario else (None, None)
        routes = routed_demand(network.path, files, list(network.additional), out / "routed.rou.xml", span,
                               notes=notes)
        day = dt.date(2000, 1, 1)
    # the search reads each signal's turns in the routes (those sampled from counts too)
    demand = counts_from_routes(routes, network, day, district.timezone, by_signal=True)
    if demand.empty:
        raise UserError("the demand crosses none of the network's signals")
    out.mkdir(parents=True, exist_ok=True)
    if network.additional:   # planned on a copy whose own programs are the scenario's (`with_programs`)
        from pipeline.signals import with_programs
        street = with_programs(network.path, network.additional, out / "scenario" / network.path.name)
        if street != network.path:
            network = load_network(street, network.additional)
            district = _district(network, settings, out)
    # a scenario is measured from its begin to its end, as `sumo -c` runs it
    window = (scenario.begin_s, scenario.end_s) if scenario else (None, None)
    return _report_any(network, district, demand, day, routes, out, args, t0, notes, window)


def _write_outputs(out: Path, network, timezone: str, outcome, findings: list[str], screening: dict,
                   t0: float, as_json: bool) -> int:
    """The plan, its SUMO export, validation, summary and screening files."""
    from pipeline.sumo.programs import plan_to_additional
    plan = outcome.plans[outcome.chosen]
    plan.write(out / "plan.json")
    plan_to_additional(plan, network, out / "plan.add.xml", timezone=timezone)
    summary = {"chosen": outcome.chosen, "plan_id": plan.plan_id, "verdict": outcome.verdict["verdict"],
               "reasons": outcome.verdict["reasons"], "notes": outcome.verdict["notes"],
               "monitor": outcome.verdict.get("monitor"),
               "selection": outcome.reasons, "findings": findings,
               "plan": str(out / "plan.json"), "sumo": str(out / "plan.add.xml"),
               "wall_s": round(time.perf_counter() - t0, 1)}
    (out / "validation.json").write_text(json.dumps({"network": outcome.network_rows,
                                                     "approaches": outcome.approach_rows}, indent=1))
    (out / "summary.json").write_text(json.dumps(summary, indent=2))
    (out / "screening.json").write_text(json.dumps(screening, indent=1, default=str))
    _print(summary, [*findings, *outcome.reasons], as_json)
    return 0


def _print(summary: dict, lines: list[str], as_json: bool) -> None:
    if as_json:
        print(json.dumps(summary))
        return
    for line in lines:
        print(line)
    print(f"verdict: {summary['verdict']}")
    for r in summary["reasons"]:
        print(f"  - {r}")
    print(f"plan: {summary['plan']}\nsumo: {summary['sumo']}")


def _config_files(args: argparse.Namespace):
    """The SUMO scenario and the settings file named by --config / --settings."""
    from pipeline.sumo.user_demand import read_sumocfg
    scenario, settings = None, Path(args.settings) if args.settings else None
    if args.config and args.config.endswith(".toml"):
        settings = Path(args.config)
    elif args.config:   # a SUMO configuration, whatever it is named (X.sumocfg, run.sumo.cfg)
        scenario = read_sumocfg(Path(args.config))
    return scenario, settings


def check_programs(net: Path, additional: Sequence[Path] = ()) -> None:
    """Refuse a network (with the scenario's `additional` files) whose signal programs SUMO itself
    rejects, with SUMO's own reason."""
    from pipeline.sumo import run_binary
    adds = ["-a", ",".join(str(a) for a in additional)] if additional else []
    try:
        run_binary("sumo", ["-n", str(net), *adds, "-e", "1", "--no-step-log", "--no-warnings"])
    except RuntimeError as exc:
        lines = [ln for ln in str(exc).splitlines() if "Error" in ln] or str(exc).splitlines()
        what = "the network" + (" and " + ", ".join(a.name for a in additional) if additional else "")
        raise UserError(f"{net}: SUMO rejects {what} ({lines[0].split(': ', 1)[-1].strip()})") from exc


def scenario_notes(scenario, network) -> list[str]:
    """What a `.sumocfg` brings besides its network and routes, said in the output: the files
    every run loads, and which programs the incumbent is."""
    if scenario is None:
        return []
    unapplied = ([f"scenario: {', '.join(scenario.options)} not applied (runs use SUMO's defaults and "
                  "300 s to teleport)"] if scenario.options else [])
    if not network.additional:
        return [*unapplied, "incumbent: the network's own programs (the scenario loads no additional files)"]
    from pipeline.signals import loaded_programs
    loaded = loaded_programs(network.additional)
    ours = sorted(set(loaded) & set(network.signals))
    lines = [*unapplied, f"scenario: every run loads {', '.join(a.name for a in network.additional)}"]
    if not ours:
        return [*lines, "incumbent: the network's own programs (the scenario's files load none)"]
    ids = sorted({loaded[s]._id for s in ours})
    rest = len(network.signals) - len(ours)
    return [*lines, f"incumbent: program {', '.join(map(repr, ids))} of the scenario's additional files at "
                    f"{len(ours)} signal(s)" + (f", the network's own at the other {rest}" if rest else "")]


def _report_any(network, district, demand: pd.DataFrame, day: dt.date, routes: Path, out: Path,
                args: argparse.Namespace, t0: float, notes: list[str],
                window: tuple[int | None, int | None]) -> int:
    """Plan a network on its incumbent's phases and write the plan, its validation and its evidence."""
    decision = plan_any_network(network, district, demand, day, routes, out, budget_runs=args.budget,
                                window_s=window)
    findings = [*notes, *(n for n in decision.verdict["notes"] if ": kept on" in n or ": keep the current" in n)]
    screening = {"trials": decision.search.trials, "kept": decision.search.kept}
    return _write_outputs(out, network, district.timezone, decision, findings, screening, t0, args.json)


def plan_any_network(network, district, demand: pd.DataFrame, day: dt.date, routes: Path, work: Path, *,
                     budget_runs: int | None = None, map_fn=None, span_s: tuple[int, int] | None = None,
                     window_s: tuple[int | None, int | None] = (None, None)):
    """Every signal planned on its incumbent's phases; the never-worse choice (`planner.judge.keep_or_change`).
    `window_s` is the span to validate over where the scenario sets it (default: the demand's span
    and then CLEARANCE_S)."""
    from planner.judge.keep_or_change import decide
    begin, end = span_s or demand_span(demand, day, district.timezone)
    periods = span_periods(demand, day, district.timezone, begin, end)
    from planner.judge.keep_or_change import kept_as_is
    frozen = kept_as_is(network)
    budget = district.planning.refine_budget_runs if budget_runs is None else budget_runs
    window = _window(begin, end, day, district.timezone, window_s)
    from planner.design.candidates import four_phase_starts
    four_phase = four_phase_starts(network, district, counts_from_routes(routes, network, day, district.timezone),
                                   day, periods, routes, work)
    return decide(network, district, demand, day, periods, routes, window, work, budget_runs=budget,
                  frozen=frozen, map_fn=map_fn, four_phase=four_phase)


def _window(begin: int, end: int, day: dt.date, timezone: str, given: tuple[int | None, int | None]
            ) -> tuple[int, int]:
    """The validation runs' span: the demand's and a clearance after it, or the scenario's own ends."""
    default = (begin, min(end, _local_day(day, timezone).length_s) + CLEARANCE_S)
    return (default[0] if given[0] is None else given[0], default[1] if given[1] is None else given[1])


def demand_span(demand: pd.DataFrame, day: dt.date, timezone: str) -> tuple[int, int]:
    """Seconds after midnight of the first and past the last demand interval."""
    t = (demand["interval_start"] - _midnight(day, timezone)).dt.total_seconds()
    return int(t.min()), int(t.max()) + INTERVAL_S


def span_periods(demand: pd.DataFrame, day: dt.date, timezone: str, begin_s: int, end_s: int
                 ) -> list[tuple[str, str]]:
    """Periods segmented over the span's intervals, the first and last stretched to the whole day.

    A cut is the local clock time of its interval (on a clock-change day too); one inside the
    repeated hour of a fall-back day, which no clock time names, is dropped."""
    from planner.design.periods import segment, volume_matrix
    local = _local_day(day, timezone)
    t = (demand["interval_start"] - local.midnight).dt.total_seconds()
    part = demand[(t >= begin_s) & (t < end_s)]
    cuts = [local.clock(begin_s + a * INTERVAL_S) for a, _ in segment(volume_matrix(part))][1:]
    hhmm = ["00:00"]
    for cut in cuts:
        if cut > hhmm[-1]:
            hhmm.append(cut)
    hhmm.append("24:00")
    return list(zip(hhmm[:-1], hhmm[1:]))


def counts_from_routes(routes: Path, network, day: dt.date, timezone: str, by_signal: bool = False
                       ) -> pd.DataFrame:
    """Movement counts per 15 minutes implied by a route file (by departure time): a P50 stand-in.

    With `by_signal` a movement is (signal, incoming edge, outgoing edge) of any signal, not a
    four-leg approach and turn."""
    import pandas as pd

    from pipeline.sumo.user_demand import departures
    if by_signal:
        key = {(lk.from_edge, lk.to_edge): (sig.id, lk.from_edge, lk.to_edge)
               for sig in network.signals.values() for lk in sig.links if not lk.crossing_m}
    else:
        key = {(r["from_edge"], r["to_edge"]): (r["intersection_id"], r["approach"], r["movement"])
               for r in network.movement_table}
    named: dict[str, str] = {}
    counts: dict[tuple, float] = defaultdict(float)
    try:
        for _, el in ET.iterparse(routes):
            if el.tag == "route" and el.get("id") and el.get("edges"):
                named[cast(str, el.get("id"))] = cast(str, el.get("edges"))   # both checked just above
            if el.tag not in ("vehicle", "flow"):
                continue
            inner = el.find("route")
            edges = (cast(str, inner.get("edges")) if inner is not None else named.get(el.get("route", ""), "")).split()
            departs = departures(el)
            for a, b2 in zip(edges, edges[1:]):
                if (a, b2) in key:
                    for dep in departs:
                        counts[(*key[(a, b2)], int(dep // INTERVAL_S))] += 1
            el.clear()
    except ET.ParseError as exc:
        raise UserError(f"{routes}: not a readable SUMO route file ({exc})") from exc
    mid = _midnight(day, timezone)
    n_intervals = _local_day(day, timezone).length_s // INTERVAL_S   # 92 or 100 on a clock-change day
    rows = [{"intersection_id": i, "approach": a, "movement": m, "interval_s": INTERVAL_S,
             "interval_start": mid + pd.Timedelta(seconds=k * INTERVAL_S), "count": c, "p50": c}
            for (i, a, m, k), c in counts.items() if 0 <= k < n_intervals]
    return _dense(pd.DataFrame(rows), sorted(set(key.values())))


def _dense(df: pd.DataFrame, keys: list[tuple]) -> pd.DataFrame:
    """Every movement in every interval of the span (zeros where nothing was counted)."""
    import pandas as pd

    if df.empty:
        return df
    idx = pd.MultiIndex.from_product([keys, sorted(df["interval_start"].unique())], names=["key", "interval_start"])
    df = df.assign(key=list(zip(df.intersection_id, df.approach, df.movement)))
    full = df.groupby(["key", "interval_start"])[["count", "p50"]].sum().reindex(idx, fill_value=0).reset_index()
    full[["intersection_id", "approach", "movement"]] = pd.DataFrame(full["key"].tolist(), index=full.index)
    full["interval_s"] = INTERVAL_S
    return full.drop(columns="key")


def _routes_from_counts(path: Path, network, district, out: Path) -> tuple[dt.date, Path]:
    import pandas as pd

    from pipeline.sumo.demand import candidate_routes, sample_routes, write_turn_counts
    if not path.exists():
        raise UserError(f"--counts {path}: not found")
    try:
        counts = pd.read_parquet(path)
    except Exception as exc:
        raise UserError(f"--counts {path}: not a readable Counts parquet ({exc})") from exc
    missing = {"intersection_id", "approach", "movement", "interval_start", "count"} - set(counts.columns)
    if missing:
        raise UserError(f"--counts {path}: missing column(s) {sorted(missing)}")
    local = counts["interval_start"].dt.tz_convert(district.timezone)
    day = local.dt.date.min()
    counts = counts[local.dt.date == day].assign(p50=lambda d: d["count"].astype(float))
    if "interval_s" not in counts:
        counts["interval_s"] = INTERVAL_S
    turns = write_turn_counts(counts, network, day, district.timezone, out / "turns.xml")
    routes = sample_routes(turns, candidate_routes(network, out / ".cache"), out / "routes.rou.xml", seed=1)
    return day, routes


def _district(network, config: Path | None, out: Path):
    """Settings for a network without a district folder: defaults, or [signal]/[planning] of a TOML."""
    from pipeline.district import District, PlanningSettings, SignalSettings, _section
    signal, planning, timezone = SignalSettings(), PlanningSettings(), "UTC"
    if config is not None:
        try:
            raw = tomllib.loads(config.read_text())
        except (OSError, tomllib.TOMLDecodeError) as exc:
            raise UserError(f"--config {config}: not a readable TOML file ({exc})") from exc
        signal = _section(raw, "signal", SignalSettings, config)
        planning = _section(raw, "planning", PlanningSettings, config)
        timezone = raw.get("district", {}).get("timezone", timezone)
    return District(name=network.path.name.split(".")[0], root=out, timezone=timezone, country="",
                    network_file=network.path, incumbent_file=network.path, history_dir=out,
                    actual_dir=None, signal=signal, planning=planning)


def _midnight(day: dt.date, timezone: str) -> pd.Timestamp:
    return _local_day(day, timezone).midnight


def _local_day(day: dt.date, timezone: str) -> LocalDay:
    # pandas is loaded only when a command plans
    from pipeline.daytime import LocalDay
    return LocalDay(day, timezone)
