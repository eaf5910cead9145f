"""A complete, schema-valid run folder built in a temporary directory, so the report and the
approval commands are tested without waiting for the nightly flow.

The run uses the bundled sample district: its network, its incumbent plan, and a candidate plan
with five time-of-day periods per intersection. Counts, forecast, decisions and validation rows
are synthetic but follow the contracts in pipeline/runfolder.py and pipeline/schema.py.
"""

from __future__ import annotations

import datetime as dt
import json
import math
import os
import random
import shutil
from pathlib import Path
from typing import Any

import pyarrow as pa
import pyarrow.parquet as pq
import pytest
from filelock import FileLock

from pipeline import runfolder as rf
from pipeline.district import SAMPLE_DISTRICT, load_district
from pipeline.network import APPROACHES, Intersection, Network, load_network
from pipeline.plan import IntersectionPlan, PeriodProgram, PhaseTiming, Plan
from pipeline.runstate import write_state
from pipeline.schema import COUNTS, FORECAST
from pipeline.signals import PED_PHASE
from pipeline.sumo.demand import DemandFit
from pipeline.sumo.programs import plan_from_additional, plan_to_additional
from pipeline.timing_sheets import write_plan_sheets
from planner.judge.constraints import minimum_greens, needs_ped_phase, ped_phase_green_s

DISTRICT = "sample"
TARGET_DATE = dt.date(2026, 12, 15)
UTC_OFFSET_H = 8            # the sample district is in Asia/Shanghai
SEEDS = (1, 2, 3)
DEMANDS = ("p50", "p90")
PHASE_SHARE = {"ETWT": 0.42, "ELWL": 0.14, "NTST": 0.30, "NLSL": 0.14}
PERIODS = (("00:00", "06:30", 80), ("06:30", "09:30", 120), ("09:30", "16:30", 90),
           ("16:30", "19:30", 130), ("19:30", "24:00", 80))


def _profile(minute_of_day: float) -> float:
    """Vehicles per 15 min on one movement: a night floor with morning and evening peaks."""
    h = minute_of_day / 60.0
    return 4 + 38 * math.exp(-((h - 8.0) / 1.3) ** 2) + 44 * math.exp(-((h - 17.8) / 1.6) ** 2) \
        + 16 * math.exp(-((h - 12.5) / 3.0) ** 2)


def _period(inter: Intersection, start: str, end: str, cycle: int, offset: int) -> PeriodProgram:
    """A four-phase program (plus the pedestrian phase in its mandatory hours) whose greens meet
    the sample district's minimums and share the rest of the cycle after yellow and all-red."""
    signal = load_district(SAMPLE_DISTRICT).signal
    ped = needs_ped_phase(start, end, signal)
    mins = minimum_greens(inter, signal, ped)
    lost = 4 * (signal.yellow_s + signal.all_red_s)
    ped_s = ped_phase_green_s(inter, signal) + signal.all_red_s if ped else 0
    spare = cycle - lost - ped_s - sum(mins.values())
    assert spare >= 0, f"fixture cycle {cycle} s too short for {inter.id} {start}-{end}"
    greens = {name: mins[name] + int(spare * share) for name, share in PHASE_SHARE.items()}
    greens["ETWT"] += cycle - lost - ped_s - sum(greens.values())
    phases = [PhaseTiming(n, g, signal.yellow_s, signal.all_red_s) for n, g in greens.items()]
    if ped:
        phases.append(PhaseTiming(PED_PHASE, ped_phase_green_s(inter, signal), 0, signal.all_red_s))
    return PeriodProgram(start, end, cycle, offset, tuple(phases))


def _local_midnight_utc(day: dt.date) -> dt.datetime:
    return dt.datetime.combine(day, dt.time(0), tzinfo=dt.UTC) - dt.timedelta(hours=UTC_OFFSET_H)


def _write_history(root: Path, network: Network, rng: random.Random) -> Path:
    """30 days of counts as a hive dataset (`date=YYYY-MM-DD/part-0.parquet`)."""
    keys = [(m["intersection_id"], m["approach"], m["movement"]) for m in network.movement_table]
    for back in range(30, 0, -1):
        day = TARGET_DATE - dt.timedelta(days=back)
        midnight = _local_midnight_utc(day)
        weekday_factor = 0.7 if day.weekday() >= 5 else 1.0
        rows: dict[str, list] = {f.name: [] for f in COUNTS}
        for iid, app, mov in keys:
            scale = 1.6 if mov == "T" else 0.5
            for b in range(96):
                mean = _profile(b * 15) * scale * weekday_factor
                quality = "ok"
                count = max(0, int(rng.gauss(mean, math.sqrt(mean + 1))))
                if iid == "B2" and app == "N" and back == 9 and 30 <= b < 40:
                    quality = "imputed"   # a dead detector, filled from the same weekday profile
                rows["intersection_id"].append(iid)
                rows["approach"].append(app)
                rows["movement"].append(mov)
                rows["interval_start"].append(midnight + dt.timedelta(minutes=15 * b))
                rows["interval_s"].append(900)
                rows["count"].append(count)
                rows["quality"].append(quality)
        part = root / f"date={day.isoformat()}"
        part.mkdir(parents=True, exist_ok=True)
        pq.write_table(pa.Table.from_pydict(rows, schema=COUNTS), part / "part-0.parquet")
    return root


def _forecast(network: Network) -> pa.Table:
    rows: dict[str, list] = {f.name: [] for f in FORECAST}
    midnight = _local_midnight_utc(TARGET_DATE)
    for m in network.movement_table:
        scale = 1.6 if m["movement"] == "T" else 0.5
        for b in range(96):
            p50 = _profile(b * 15) * scale
            rows["intersection_id"].append(m["intersection_id"])
            rows["approach"].append(m["approach"])
            rows["movement"].append(m["movement"])
            rows["interval_start"].append(midnight + dt.timedelta(minutes=15 * b))
            rows["interval_s"].append(900)
            rows["p10"].append(round(p50 * 0.78, 2))
            rows["p50"].append(round(p50, 2))
            rows["p90"].append(round(p50 * 1.27, 2))
    return pa.Table.from_pydict(rows, schema=FORECAST)


def _validation(intersections: list[str], rng: random.Random) -> dict[str, list[dict[str, Any]]]:
    base = {"incumbent": 1.0, "candidate": 0.84, "webster": 0.92}
    network, approaches = [], []
    for variant, k in base.items():
        for demand in DEMANDS:
            d = 1.0 if demand == "p50" else 1.35
            for seed in SEEDS:
                j = 1 + rng.uniform(-0.02, 0.02)
                loaded = int(41000 * (1.27 if demand == "p90" else 1.0))
                unfinished = int(120 * k * d * j)
                network.append({
                    "variant": variant, "demand": demand, "seed": seed,
                    "vehicles_loaded": loaded, "vehicles_arrived": loaded - unfinished,
                    "unfinished": unfinished, "teleports": int(3 * k * d),
                    "mean_delay_s": round(38.0 * k * d * j, 2),
                    "mean_travel_time_s": round(210.0 * (0.8 + 0.2 * k) * d * j, 2),
                    "mean_waiting_s": round(24.0 * k * d * j, 2),
                    "mean_stops": round(2.1 * k * j, 3),
                    "queue_mean_veh": round(5.2 * k * d * j, 2),
                    "queue_max_veh": round(31.0 * k * d * j, 1),
                    "throughput_veh": loaded - unfinished,
                })
                for i, iid in enumerate(intersections):
                    for app in APPROACHES:
                        delay = (18 + 6 * (i % 4) + (9 if app in "EW" else 0)) * k * d * j
                        approaches.append({
                            "variant": variant, "demand": demand, "seed": seed,
                            "intersection_id": iid, "approach": app,
                            "control_delay_s": round(delay, 2), "los": _los(delay),
                            "queue_mean_veh": round(delay / 6, 2),
                            "queue_max_veh": round(delay / 1.7, 1)})
    return {"network": network, "approaches": approaches}


def _los(delay_s: float) -> str:
    for letter, limit in zip("ABCDE", (10, 20, 35, 55, 80)):
        if delay_s <= limit:
            return letter
    return "F"


def _decisions(plan: Plan, reasoning: str | None, rng: random.Random) -> list[dict[str, Any]]:
    out = []
    for ip in plan.intersections:
        for period in ip.periods:
            label = f"{period.start}-{period.end}"
            start_s = int(period.start[:2]) * 3600 + int(period.start[3:]) * 60
            for k in range(3):
                fallback = (ip.intersection_id == "A1" and k == 2)
                queues = {f"{a}{m}": rng.randint(0, 14) for a in APPROACHES for m in "LT"}
                phase = max(("ETWT", "NTST", "ELWL", "NLSL"),
                            key=lambda p: queues[p[0] + p[1]] + queues[p[2] + p[3]])
                text = reasoning or (
                    f"Queues on {phase[:2]} and {phase[2:]} are the longest ({queues[phase[:2]]} and "
                    f"{queues[phase[2:]]} vehicles), and the upstream neighbour reports a platoon "
                    f"arriving; serving {phase} clears the most waiting vehicles.")
                out.append({
                    "period": label, "time_s": start_s + 300 * k, "intersection_id": ip.intersection_id,
                    "phase": phase, "fallback": fallback,
                    "reasoning": "" if fallback else text,
                    "prompt_sha256": f"{rng.getrandbits(256):064x}",
                    "observation": {"queue_veh": queues, "approaching_veh": {a: rng.randint(0, 9) for a in APPROACHES},
                                    "current_phase": "ETWT", "neighbour_messages": ["B0: platoon eastbound"]},
                })
    return out


def build_run(out_root: Path, *, reasoning: str | None = None, plan_note: str | None = None) -> Path:
    """Write every file of a run folder under `out_root/runs/sample/<date>/<run-id>/`; return it."""
    rng = random.Random(7)
    network = load_network(SAMPLE_DISTRICT / "network.net.xml")
    history = _write_history(out_root / "district" / "history", network, rng)
    inputs_hashes = {"history": rf.sha256_tree(history),
                     "network": rf.sha256_file(SAMPLE_DISTRICT / "network.net.xml"),
                     "incumbent": rf.sha256_file(SAMPLE_DISTRICT / "incumbent.add.xml")}
    policy = {"policy": "traffic-r1", "backend": "transformers", "model": "SmolLM2-135M-Instruct (smoke model)",
              "model_sha256": "9c" * 32, "note": "Smoke model standing in for Traffic-R1; not the paper's weights."}
    run_id = rf.run_id_for(inputs_hashes, {"policy": policy, "seeds": SEEDS})
    run = rf.run_dir(out_root / "runs", DISTRICT, TARGET_DATE.isoformat(), run_id)

    incumbent = plan_from_additional(SAMPLE_DISTRICT / "incumbent.add.xml", network, district=DISTRICT,
                                     target_date=TARGET_DATE.isoformat(), name="incumbent")
    incumbent.write(run / rf.INCUMBENT)
    ids = sorted(network.intersections)
    plan = Plan(district=DISTRICT, target_date=TARGET_DATE.isoformat(), name="policy-distilled",
                inputs=inputs_hashes, policy=policy,
                intersections=tuple(IntersectionPlan(iid, tuple(
                    _period(network.intersections[iid], s, e, c, (17 * i) % c) for s, e, c in PERIODS))
                    for i, iid in enumerate(ids)),
                notes=tuple(n for n in (plan_note,) if n))
    plan.write(run / rf.PLAN)
    plan_to_additional(plan, network, run / rf.PLAN_SUMO, timezone=load_district(SAMPLE_DISTRICT).timezone)
    write_plan_sheets(plan, network, load_district(SAMPLE_DISTRICT), run / rf.TIMING_SHEETS)

    rf.write_json(run / rf.INPUTS, {
        "run_id": run_id, "district": DISTRICT, "target_date": TARGET_DATE.isoformat(),
        "inputs": inputs_hashes, "versions": {"signalplan": "0.1.0", "sumo": "1.28.0", "lightgbm": "4.6.0",
                                              "pyarrow": pa.__version__},
        "policy": policy, "seeds": list(SEEDS), "demand_levels": list(DEMANDS), "history": str(history),
        "district_dir": str(SAMPLE_DISTRICT),
    })
    rf.write_json(run / rf.FINDINGS, [
        {"check": "dead_detector", "intersection_id": "B2", "approach": "N", "movement": "T",
         "day": (TARGET_DATE - dt.timedelta(days=9)).isoformat(), "rows": 10,
         "detail": "zero counts for 2.5 h in daytime", "action": "imputed"},
        {"check": "duplicate_interval", "intersection_id": "A3", "approach": "E", "movement": "L",
         "day": (TARGET_DATE - dt.timedelta(days=4)).isoformat(), "rows": 4,
         "detail": "4 intervals reported twice", "action": "dropped duplicates"},
        {"check": "clock_change", "intersection_id": None, "approach": None, "movement": None,
         "day": None, "rows": 0, "detail": "no clock change in the window", "action": "none"},
    ])
    pq.write_table(_forecast(network), run / rf.FORECAST)
    rf.write_json(run / rf.ROLLOUTS, {p[0] + "-" + p[1]: {} for p in PERIODS})
    with open(run / rf.DECISIONS, "w") as f:
        for d in _decisions(plan, reasoning, rng):
            f.write(json.dumps(d) + "\n")
    seal = rf.plan_seal(run, plan.plan_id)
    rf.write_json(run / rf.VALIDATION, {**_validation(ids, rng), **seal})
    screened = ("incumbent", "webster+offsets", "webster+progression")
    rf.write_json(run / rf.SCREENING, {
        "per_period": {f"{s}-{e}": "webster+progression" for s, e, _ in PERIODS},
        "network": [{"period": f"{s}-{e}", "variant": v, "mean_delay_s": round(rng.uniform(40, 200), 2),
                     "queue_max_veh": rng.randint(5, 40)} for s, e, _ in PERIODS for v in screened],
        "refinements": [{"period": "06:30", "knobs": {"cycle_s": 0}, "mean_delay_s": 80.0, "queue_max_veh": 20}]})
    for level, seed, short in (("p50", 1, 0), ("p90", 1, 2400)):   # P90 left short: the report must say so
        fit = DemandFit(counted=60_000, short=short, extra=12, counts=4800,
                        geh_ok=4800 - short // 3, geh_max=3.1 + short / 100)
        rf.write_json(run / rf.DEMAND_FIT.format(level=level, seed=seed),
                      {"level": level, "seed": seed, **fit.to_dict()})
    rf.write_json(run / rf.VERDICT, {**seal, "verdict": "recommended", "monitor": [],
                                     "reasons": ["mean delay 16% below the incumbent on P50 demand",
                                                 "no more unfinished or teleported vehicles than the incumbent"]})
    rf.write_json(run / rf.SUMMARY, {"stage_s": {"load": 2.1, "forecast": 14.0, "plan": 310.2, "validate": 122.4}})
    (run / rf.LOG).write_text("nightly run finished\n")
    write_state(run, "complete", stage="report")
    return run


@pytest.fixture(scope="session")
def fixture_run_template(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """Built once per test run, for every xdist worker (building it loads the network and writes 30
    parquet partitions): the first worker to ask builds it under the run's shared temporary folder,
    the others wait on the lock and read it. Tests only copy it (`run_folder`), never change it."""
    if not os.environ.get("PYTEST_XDIST_WORKER"):
        return build_run(tmp_path_factory.mktemp("template"))
    root = tmp_path_factory.getbasetemp().parent / "run-template"
    built = root.with_name("run-template.built")     # names the run folder once it is whole
    with FileLock(str(root) + ".lock"):
        if not built.is_file():
            built.write_text(str(build_run(root)))
    return Path(built.read_text())


@pytest.fixture
def run_folder(fixture_run_template: Path, tmp_path: Path) -> Path:
    """A private copy of the complete run folder (tests change and approve it)."""
    src_root = fixture_run_template.parents[3]
    shutil.copytree(src_root, tmp_path / "root")
    run = tmp_path / "root" / fixture_run_template.relative_to(src_root)
    inputs = rf.read_json(run / rf.INPUTS)
    inputs["history"] = str(tmp_path / "root" / "district" / "history")
    rf.write_json(run / rf.INPUTS, inputs)
    return run


@pytest.fixture
def dead_pid() -> int:
    """The id of a process that has exited: a run state naming it reads as interrupted."""
    pid = os.fork()
    if pid == 0:
        os._exit(0)
    os.waitpid(pid, 0)
    return pid
