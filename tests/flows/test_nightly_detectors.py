"""A detector district end to end: a public SUMO network, detector counts its own routes produce at
induction loops and a turning survey of two of its approaches, `signalplan district init
--detectors --turns`, then the nightly's stages: the forecast of the detectors' series, and
demand sampled from it as edge counts and turning ratios (surveyed, else by the lanes' split).
Run in the scenario's own zone and in New York, whose window holds the spring-forward day
(8 March 2026); in both, one detector is down for two hours, and another is dead from 8 March,
so it is excluded and served by its own profile from its four good days."""

from __future__ import annotations

import datetime as dt
import os
import re
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
import sumolib

from flows.cli import main
from pipeline import runfolder as rf
from pipeline.network import load_network
from pipeline.sumo import run_binary

REPO = Path(__file__).resolve().parents[2]
SHARED = Path(os.environ.get("SIGNALPLAN_SHARED", REPO.parent / "shared"))
HANGZHOU = SHARED / "data" / "networks" / "hangzhou_1x1_kn-hz_18041608_1h"
FIRST_DAY, DAYS = dt.date(2026, 3, 2), 9
PEAK_HOUR = 8                       # the scenario's routes are its 08:00 hour
QUICK = {"history_days": "7"}

pytestmark = [pytest.mark.slow,
              pytest.mark.skipif(not HANGZHOU.is_dir(), reason="shared networks absent beside the checkout")]


def loop_counts(net: Path, routes: Path, lanes: list[str], work: Path) -> dict[str, int]:
    """Vehicles each lane's stop-line induction loop counts in one SUMO run of the scenario's hour."""
    snet = sumolib.net.readNet(str(net))
    root = ET.Element("additional")
    for n, lane in enumerate(lanes):
        ET.SubElement(root, "inductionLoop", id=f"L{n}", lane=lane, file="loops.xml", period="3600",
                      pos=f"{snet.getLane(lane).getLength() - 3:.1f}")
    (work / "loops.add.xml").write_text(ET.tostring(root, encoding="unicode"))
    run_binary("sumo", ["-n", str(net), "-r", str(routes), "-a", "loops.add.xml", "-e", "3600",
                        "--no-step-log", "--no-warnings"], cwd=work)
    loops = ET.parse(work / "loops.xml").getroot().iter("interval")
    seen = {el.get("id"): int(el.get("nVehContrib", 0)) for el in loops if float(el.get("begin", -1)) == 0}
    return {lane: seen[f"L{n}"] for n, lane in enumerate(lanes)}


def detector_export(hourly: dict[str, int], ids: dict[str, str], zone: str) -> pd.DataFrame:
    """A city's detector export: 15-minute counts per detector in local wall-clock time (a
    spring-forward day has 92 intervals), the loops' peak hour spread over a day by a two-peak
    profile, with Poisson noise."""
    rng = np.random.default_rng(7)
    ts = pd.date_range(pd.Timestamp(FIRST_DAY, tz=zone), periods=DAYS * 96, freq="15min")
    h = ts.hour + ts.minute / 60
    profile = 0.1 + np.exp(-0.5 * ((h - PEAK_HOUR) / 1.5) ** 2) + 0.7 * np.exp(-0.5 * ((h - 17.5) / 2) ** 2)
    weekend = np.where(ts.day_of_week >= 5, 0.7, 1.0)
    rows = [pd.DataFrame({"det": ids[lane], "time": ts.strftime("%Y-%m-%d %H:%M"),
                          "veh": rng.poisson(n / 4 * profile * weekend / profile.max())})
            for lane, n in hourly.items()]
    return pd.concat(rows, ignore_index=True)


def survey(routes: Path, network, approaches: tuple[str, ...]) -> pd.DataFrame:
    """A turning survey of some approaches: the share of each approach's vehicles per movement in the
    scenario's routes (the other approaches are left to their lanes' split)."""
    movement = {(r["from_edge"], r["to_edge"]): (r["intersection_id"], r["approach"], r["movement"])
                for r in network.movement_table}
    made = []
    for vehicle in ET.parse(routes).getroot().iter("vehicle"):
        edges = vehicle.find("route").get("edges").split()
        if tuple(edges[:2]) in movement:
            made.append(movement[tuple(edges[:2])])
    turns = pd.DataFrame(made, columns=["intersection_id", "approach", "movement"])
    turns = turns[turns["approach"].isin(approaches)]
    per = turns.value_counts().rename("n").reset_index()
    return per.assign(ratio=per["n"] / per.groupby("approach")["n"].transform("sum")).drop(columns="n")


def peak_movement_geh(run: Path, network, target: dt.date, zone: str) -> dict[str, float]:
    """GEH of each movement's peak-hour vehicles in the sampled routes against the movement forecast."""
    movement = {(r["from_edge"], r["to_edge"]): f"{r['approach']}{r['movement']}" for r in network.movement_table}
    fc = pd.read_parquet(run / rf.MOVEMENT_FORECAST)
    start = pd.Timestamp(dt.datetime.combine(target, dt.time(PEAK_HOUR)), tz=zone)
    in_peak = (fc["interval_start"] >= start) & (fc["interval_start"] < start + pd.Timedelta(hours=1))
    want = fc[in_peak].groupby(fc["approach"] + fc["movement"])["p50"].sum()
    got = dict.fromkeys(want.index, 0)
    begin = PEAK_HOUR * 3600
    for flow in ET.parse(run / "demand" / "routes-p50-s1.rou.xml").getroot().iter("flow"):
        if begin <= float(flow.get("begin", -1)) < begin + 3600:
            edges = flow.find("route").get("edges").split()
            for a, b in zip(edges, edges[1:]):
                if (a, b) in movement:
                    got[movement[(a, b)]] += int(flow.get("number", 1))
    return {m: round(float(np.sqrt(2 * (got[m] - w) ** 2 / (got[m] + w))) if got[m] + w else 0.0, 2)
            for m, w in want.items()}


@pytest.mark.parametrize("zone, country", [("Asia/Shanghai", "CN"), ("America/New_York", "US")])
def test_nightly_stages_build_demand_from_detector_counts(tmp_path, capsys, zone, country):
    net, routes = next(HANGZHOU.glob("*.net.xml")).resolve(), next(HANGZHOU.glob("*.rou.xml")).resolve()
    network = load_network(net)
    lanes = sorted({lk.from_lane for i in network.intersections.values() for lk in i.links})
    ids = {lane: f"BARKERS_RD_{n}" for n, lane in enumerate(lanes)}
    hourly = loop_counts(net, routes, lanes, tmp_path)
    assert sum(hourly.values()) > 600                  # the scenario's ~740 vehicles, those that reached a loop
    pd.DataFrame({"detector_id": list(ids.values()), "lane": list(ids)}).to_csv(tmp_path / "det.csv", index=False)
    export = detector_export(hourly, ids, zone)
    gap = (export["det"] == ids[lanes[0]]) & export["time"].between("2026-03-04 10:00", "2026-03-04 11:45")
    # busy enough that its zeros cannot be quiet hours, small enough to stay under the volume limit
    dead = ids[max((la for la in lanes[1:] if hourly[la] < 0.1 * sum(hourly.values())), key=hourly.__getitem__)]
    export.loc[(export["det"] == dead) & (export["time"] >= "2026-03-08"), "veh"] = 0   # 4 good days left
    export[~gap].to_csv(tmp_path / "counts.csv", index=False)     # a detector down for two hours
    surveyed = survey(routes, network, ("N", "S"))
    surveyed.to_csv(tmp_path / "turns.csv", index=False)

    out = tmp_path / "hz"
    assert main(["district", "init", "--net", str(net), "--out", str(out), "--counts", str(tmp_path / "counts.csv"),
                 "--key", "det", "--time", "time", "--value", "veh", "--detectors", str(tmp_path / "det.csv"),
                 "--turns", str(tmp_path / "turns.csv"), "--timezone", zone, "--country", country]) == 0
    printed = capsys.readouterr().out
    cfg = out / "district.toml"
    text = cfg.read_text()
    for key, value in QUICK.items():   # a short window: the demand path, not the forecast's accuracy
        text = re.sub(rf"^{key} = .*$", f"{key} = {value}", text, count=1, flags=re.M)
    cfg.write_text(text)
    assert 'detectors = "detectors.csv"' in text and 'turns = "turns.csv"' in text
    # all it lacks is the 30 days of the default window; every movement is fed by a detector
    assert "a nightly needs 30" in printed and "have no counts" not in printed, printed

    # the nightly's stages as plain functions, in its order (the whole flow on Prefect passes too, in
    # about two minutes here: over this suite's budget for one test)
    from flows.nightly import (
        demand_counts_task,
        demand_join_task,
        demand_piece_task,
        forecast_task,
        load_and_check,
        preflight,
    )
    target = preflight(str(out), None)
    run = tmp_path / "run"
    run.mkdir()
    history, findings = load_and_check.fn(str(out), target, run)
    [excluded] = [f for f in findings if f["check"] == "unusable_series"]
    assert excluded["intersection_id"] == dead and excluded["fallback"] == "own_profile", excluded
    forecast_task.fn(str(out), history, target, run)
    pieces = demand_counts_task.fn(str(out), str(run / rf.FORECAST), target, "p50", run, tmp_path / "cache")
    assert {p["region"] for p in pieces} == {None}   # no larger than one region: sampled whole
    parts = [(p["region"], *demand_piece_task.fn(p["turns"], p["edges"], p["ratios"], p["candidates"],
                                                 str(run / "pieces"), p["key"], 1)) for p in pieces]
    demand_join_task.fn(parts, run, "p50", 1, "detector", str(net))
    forecast = pd.read_parquet(run / rf.FORECAST)
    assert set(forecast["intersection_id"]) == set(ids.values()) and set(forecast["approach"]) == {"-"}
    movements = pd.read_parquet(run / rf.MOVEMENT_FORECAST)
    assert len(movements.groupby(["approach", "movement"])) == len(network.movement_table)
    assert movements["p50"].sum() == pytest.approx(forecast["p50"].sum(), rel=1e-6)   # every lane feeds a movement
    edges = ET.parse(run / "demand" / "p50.edges.xml").getroot()
    peak = [iv for iv in edges.iter("interval") if iv.get("begin") == str(PEAK_HOUR * 3600)][0]
    approaches = set(network.intersections["intersection_1_1"].approach_edges.values())
    assert {e.get("id") for e in peak.iter("edge")} == approaches    # every approach's lanes are counted
    ratios = {(r.get("from"), r.get("to")): float(r.get("probability"))
              for r in ET.parse(run / "demand" / "p50.ratios.xml").getroot().iter("edgeRelation")}
    inter = network.intersections["intersection_1_1"]
    for r in surveyed.itertuples():       # the survey's approaches turn as surveyed, the others by lanes
        key = (inter.approach_edges[r.approach], inter.exit_edges[(r.approach, r.movement)])
        assert ratios[key] == pytest.approx(r.ratio, abs=1e-4)
    assert len(ratios) == len(network.movement_table)
    fit = rf.read_json(run / rf.DEMAND_FIT.format(level="p50", seed=1))
    assert fit["counts_kind"] == "detector" and fit["counts"] > 0
    assert fit["geh_ok_share"] > 0.9 and fit["ratio_mismatch"] < 0.12, fit
    sampled = sum(int(f.get("number", 1)) for f in
                  ET.parse(run / "demand" / "routes-p50-s1.rou.xml").getroot().iter("flow"))
    assert sampled == fit["counted"]          # one signal: no vehicle meets two counts by turning back
    geh = peak_movement_geh(run, network, target, zone)     # the turns SUMO will drive, against the movement forecast
    assert max(geh.values()) < 5, geh
    from planner.design.periods import periods_from_forecast
    periods = periods_from_forecast(movements, timezone=zone)        # the planner reads movement volumes
    assert periods[0][0] == "00:00" and periods[-1][1] == "24:00" and len(periods) > 1
    from reports.demand_fit import demand_fit_section
    from reports.runview import load_run
    section = demand_fit_section(load_run(run))
    assert section["against"] == "edge counts and turning ratios (detector counts)"
    assert "edge counts within GEH 5" in section["lines"][0]["text"]
    print("detector district:", {k: fit[k] for k in ("counts", "geh_ok_share", "geh_max", "short", "counted",
                                                        "ratio_mismatch")}, geh)
    # the report names the series as detectors, not as intersection, approach and movement
    from reports.render import render_report
    html = render_report(run).read_text()
    quality = html[html.index('<section id="quality">'):].split("</section>")[0]
    assert f"<td>{ids[lanes[0]]}</td>" in quality, quality[:3000]      # its gap is a finding, named by detector
    assert "<th>Detector</th>" in quality and "<th>Movement</th>" not in quality, quality[:3000]
