"""`signalplan district init`: from a SUMO network and a counts export (per movement, or per
detector with a detector map) to a district folder a nightly can run on, with one-line errors
for a bad detector map."""

from __future__ import annotations

import datetime as dt
import os
import tomllib
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from flows.cli import main
from pipeline.district import DataSettings, PlanningSettings, SignalSettings, load_district
from pipeline.history import read_counts
from pipeline.network import PHASES, load_network
from pipeline.scaffold import settings_defaults
from pipeline.sumo.programs import plan_from_additional

REPO = Path(__file__).resolve().parents[2]
SAMPLE = REPO / "districts" / "sample"
SHARED = Path(os.environ.get("SIGNALPLAN_SHARED", REPO.parent / "shared"))
HANGZHOU = SHARED / "data" / "networks" / "hangzhou_1x1_kn-hz_18041608_1h"
ZONE = "Asia/Shanghai"


@pytest.fixture(scope="module")
def sample_export(tmp_path_factory) -> tuple[Path, pd.DataFrame]:
    """31 days of the sample history as a city would export them: naive local times."""
    counts = read_counts(SAMPLE / "history", start="2026-09-15", end="2026-10-15")
    raw = counts.assign(ts=pd.DatetimeIndex(counts["interval_start"]).tz_convert(ZONE).tz_localize(None)
                        .strftime("%Y-%m-%d %H:%M"))[["intersection_id", "approach", "movement", "ts", "count"]]
    path = tmp_path_factory.mktemp("export") / "counts.csv"
    raw.to_csv(path, index=False)
    return path, counts


def test_init_from_movement_counts_is_ready_for_a_nightly(tmp_path, capsys, sample_export):
    path, counts = sample_export
    out = tmp_path / "d"
    assert main(["district", "init", "--net", str(SAMPLE / "network.net.xml"), "--out", str(out),
                 "--counts", str(path), "--key", "intersection_id", "approach", "movement", "--time", "ts",
                 "--value", "count", "--timezone", ZONE, "--country", "CN"]) == 0
    assert f"ready: signalplan nightly --district {out}" in capsys.readouterr().out
    district = load_district(out)
    assert district.timezone == ZONE and district.data == DataSettings()
    raw = tomllib.loads((out / "district.toml").read_text())
    for section, cls in (("signal", SignalSettings), ("planning", PlanningSettings), ("data", DataSettings)):
        text = (out / "district.toml").read_text()
        assert all(f"{f} = " in text for f in settings_defaults(cls)), section
        assert section in raw
    network = load_network(district.network_file)
    back = read_counts(district.history_dir, network)
    assert len(back) == len(counts) and back["count"].sum() == counts["count"].sum()
    assert back["interval_start"].min() == counts["interval_start"].min()   # naive read as local time
    incumbent = plan_from_additional(district.incumbent_file, network, district="d", target_date="2026-10-16",
                                     name="incumbent")
    assert len(incumbent.intersections) == 10
    names = {ph.name for ip in incumbent.intersections for p in ip.periods for ph in p.phases}
    assert names <= set(PHASES)
    lanes = pd.read_csv(out / "detectors.csv")
    assert set(lanes["lane"]) == {lk.from_lane for i in network.intersections.values() for lk in i.links}


def test_init_without_counts_says_what_is_missing(tmp_path, capsys):
    assert main(["district", "init", "--net", str(SAMPLE / "network.net.xml"), "--out", str(tmp_path / "d")]) == 0
    out = capsys.readouterr().out
    assert "before a nightly can run:" in out and "no counts yet" in out


def _detector_map(network, out: Path) -> pd.DataFrame:
    """The template filled in as an engineer would: one detector per lane."""
    assert main(["district", "init", "--net", str(network.path), "--out", str(out)]) == 0
    lanes = pd.read_csv(out / "detectors.csv", dtype=str)
    lanes["detector_id"] = [f"D{n:03d}" for n in range(len(lanes))]
    return lanes


def _detector_counts(network, lanes: pd.DataFrame, volumes: dict[tuple, float], first: dt.date,
                     days: int) -> pd.DataFrame:
    """15-minute counts per detector from hourly movement volumes, a daily profile and noise;
    a movement's vehicles spread evenly over its lanes."""
    rng = np.random.default_rng(2)
    ts = pd.date_range(pd.Timestamp(first), periods=days * 96, freq="15min")
    h = ts.hour + ts.minute / 60
    profile = 0.15 + np.exp(-0.5 * ((h - 8) / 1.5) ** 2) + 0.8 * np.exp(-0.5 * ((h - 17.5) / 2) ** 2)
    per_lane = lanes.assign(moves=lanes["movement"].str.split())
    n_lanes = per_lane.explode("moves").groupby(["intersection_id", "approach", "moves"]).size()
    rows = []
    for r in per_lane.itertuples():
        lam = sum(volumes.get((r.intersection_id, r.approach, m), 0.0) / 4 / n_lanes[(r.intersection_id, r.approach, m)]
                  for m in r.moves)
        rows.append(pd.DataFrame({"detector": r.detector_id, "time": ts.strftime("%Y-%m-%d %H:%M"),
                                  "volume": rng.poisson(lam * profile)}))
    return pd.concat(rows, ignore_index=True)


def test_detector_map_errors_are_one_line(tmp_path, capsys, sample_network):
    lanes = _detector_map(sample_network, tmp_path / "t")
    counts = _detector_counts(sample_network, lanes, {}, dt.date(2026, 9, 1), 2)
    counts.to_csv(tmp_path / "c.csv", index=False)
    for bad, expect in ((lanes.assign(lane=lambda d: d["lane"].where(d.index != 4, "nowhere_0")),
                         "row 4: lane 'nowhere_0' of detector 'D004' is not a lane of network.net.xml"),
                        (lanes.assign(detector_id=lambda d: d["detector_id"].where(d.index != 6, "D002")),
                         "row 6: detector_id 'D002' is listed twice (also row 2)")):
        bad.to_csv(tmp_path / "det.csv", index=False)
        capsys.readouterr()
        assert main(["district", "init", "--net", str(sample_network.path), "--out", str(tmp_path / "x"),
                     "--counts", str(tmp_path / "c.csv"), "--key", "detector", "--time", "time", "--value",
                     "volume", "--detectors", str(tmp_path / "det.csv")]) == 2
        err = capsys.readouterr().err.strip()
        assert expect in err and "det.csv" in err and len(err.splitlines()) == 1, err
        assert not (tmp_path / "x").exists()     # checked before anything is written


@pytest.mark.skipif(not HANGZHOU.is_dir(), reason="shared networks absent beside the checkout")
def test_init_on_a_real_network_with_detector_counts_from_its_routes(tmp_path, capsys):
    net = next(HANGZHOU.glob("*.net.xml"))
    network = load_network(net)
    edges = {(r["from_edge"], r["to_edge"]): (r["intersection_id"], r["approach"], r["movement"])
             for r in network.movement_table}
    volumes: dict[tuple, float] = {}
    for v in ET.parse(next(HANGZHOU.glob("*.rou.xml"))).getroot().iter("vehicle"):
        e = v.find("route").get("edges").split()
        if (e[0], e[1]) in edges:
            volumes[edges[(e[0], e[1])]] = volumes.get(edges[(e[0], e[1])], 0) + 1   # the 08:00 hour
    lanes = _detector_map(network, tmp_path / "template")
    lanes.to_csv(tmp_path / "detectors.csv", index=False)
    counts = _detector_counts(network, lanes, volumes, dt.date(2026, 3, 2), 31)
    counts.to_csv(tmp_path / "counts.csv", index=False)
    out = tmp_path / "hz"
    capsys.readouterr()
    assert main(["district", "init", "--net", str(net), "--out", str(out), "--counts", str(tmp_path / "counts.csv"),
                 "--key", "detector", "--time", "time", "--value", "volume", "--detectors",
                 str(tmp_path / "detectors.csv"), "--timezone", ZONE, "--country", "CN"]) == 0
    printed = capsys.readouterr()
    assert f"ready: signalplan nightly --district {out}" in printed.out, printed
    assert 'detectors = "detectors.csv"' in (out / "district.toml").read_text()
    back = read_counts(out / "history", network, detectors=set(lanes["detector_id"]))
    assert back["count"].sum() == counts["volume"].sum()                  # one series per detector, as counted
    assert set(back["intersection_id"]) == set(lanes["detector_id"]) and set(back["movement"]) == {"-"}
    plan_from_additional(out / "incumbent.add.xml", network, district="hz", target_date="2026-04-02",
                         name="incumbent")


@pytest.mark.slow
def test_a_detector_district_simulates_region_by_region(tmp_path, capsys, sample_network):
    """The regional simulation of a large district takes detector counts too: each region samples
    its demand from the detectors on its own roads."""
    from flows.regional import region_run, regions_of
    lanes = _detector_map(sample_network, tmp_path / "template")
    lanes.to_csv(tmp_path / "detectors.csv", index=False)
    volumes = {(r["intersection_id"], r["approach"], r["movement"]): 120.0 for r in sample_network.movement_table}
    _detector_counts(sample_network, lanes, volumes, dt.date(2026, 9, 1), 2).to_csv(tmp_path / "c.csv", index=False)
    out = tmp_path / "det"
    assert main(["district", "init", "--net", str(sample_network.path), "--out", str(out), "--counts",
                 str(tmp_path / "c.csv"), "--key", "detector", "--time", "time", "--value", "volume",
                 "--detectors", str(tmp_path / "detectors.csv"), "--timezone", ZONE, "--country", "CN"]) == 0
    regions = regions_of(str(out), max_signals=5)
    day = dt.date(2026, 9, 2)
    begin_s, end_s = load_district(out).local_day(day).span_s("08:00", "08:10")
    rows = [region_run(str(out), r, day, begin_s, end_s, 1, str(tmp_path / "work"), str(tmp_path / "cache"))
            for r in regions]
    assert len(rows) == 2 and all(r["network"]["vehicles_loaded"] > 50 for r in rows)
    assert {a["intersection_id"] for r in rows for a in r["approaches"]} == set(sample_network.intersections)
    for r in regions:   # each region's routes were fitted to edge counts of its own detectors
        edges = ET.parse(tmp_path / "work" / r.name / "routes-s1.edges.xml").getroot()
        assert len(edges.findall("interval/edge")) > 0


def test_init_from_a_wide_export_with_a_padded_spring_forward_hour(tmp_path, capsys):
    """A signal system's wide export in Australia/Melbourne: one row per movement and day, 96 columns
    every day, the hour the clocks skip on 2026-10-04 written as zeros."""
    zone = "Australia/Melbourne"
    counts = read_counts(SAMPLE / "history", start="2026-09-15", end="2026-10-15")
    local = pd.DatetimeIndex(counts["interval_start"]).tz_convert(zone)
    keep = (local.date >= dt.date(2026, 9, 20)) & (local.date <= dt.date(2026, 10, 8))
    counts, local = counts[keep].reset_index(drop=True), local[keep]
    keys = ["intersection_id", "approach", "movement"]
    grid = (counts[keys].drop_duplicates().merge(pd.DataFrame({"date": sorted(set(local.date))}), how="cross")
            .merge(pd.DataFrame({"slot": range(96)}), how="cross"))
    cells = counts[keys].assign(date=local.date, slot=local.hour * 4 + local.minute // 15, count=counts["count"])
    wide = grid.merge(cells, how="left", on=[*keys, "date", "slot"])
    skipped = (wide["date"] == dt.date(2026, 10, 4)) & wide["slot"].between(8, 11)
    wide.loc[skipped, "count"] = 0          # elsewhere a lost record stays a blank cell
    wide = (wide.pivot(index=[*keys, "date"], columns="slot", values="count").reset_index())
    wide.columns = [*keys, "date", *[f"{k // 4:02d}:{k % 4 * 15:02d}" for k in range(96)]]
    wide.to_csv(tmp_path / "wide.csv", index=False)
    out = tmp_path / "d"
    assert main(["district", "init", "--net", str(SAMPLE / "network.net.xml"), "--out", str(out),
                 "--counts", str(tmp_path / "wide.csv"), "--wide", "--key", *keys, "--timezone", zone,
                 "--nonexistent-times", "refuse"]) == 0
    err = capsys.readouterr().err
    assert "02:00-02:45 on 2026-10-04, local times that do not exist in Australia/Melbourne" in err
    assert "hold 0 vehicles" in err      # padding is dropped even where counts there would be refused
    district = load_district(out)
    assert district.data.nonexistent_times == "refuse"
    back = read_counts(district.history_dir, load_network(district.network_file))
    back = back[back["quality"] != "missing"]
    assert len(back) == len(counts) and back["count"].sum() == counts["count"].sum()
    assert back["interval_start"].min() == counts["interval_start"].min()
