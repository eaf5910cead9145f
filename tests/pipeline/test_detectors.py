"""The detector map and the turning survey: one-line errors naming file, row and field, and the
movement volumes and routeSampler inputs that detector counts become."""

from __future__ import annotations

import datetime as dt
import xml.etree.ElementTree as ET
from pathlib import Path

import pandas as pd
import pytest

from pipeline.detectors import movement_volumes, read_detectors, turn_shares
from pipeline.district import load_district
from pipeline.errors import UserError
from pipeline.history import read_counts, write_counts
from pipeline.schema import NO_KEY
from pipeline.sumo.edge_counts import write_edge_counts, write_exact_turn_counts, write_turn_ratios
from pipeline.turns import read_turns

ZONE = "UTC"


@pytest.fixture(scope="module")
def junction(sample_network):
    """The sample's first signal: its lanes per approach, by movement served."""
    inter = sample_network.intersections[sorted(sample_network.intersections)[0]]
    return inter


def _lanes(inter) -> list[str]:
    return sorted({lk.from_lane for lk in inter.links})


def _write(tmp_path: Path, rows: list[dict], name: str = "detectors.csv") -> Path:
    path = tmp_path / name
    pd.DataFrame(rows).to_csv(path, index=False)
    return path


def _one_line(exc: pytest.ExceptionInfo) -> str:
    text = str(exc.value)
    assert len(text.splitlines()) == 1, text
    return text


@pytest.mark.parametrize("rows, expect", [
    ([{"detector_id": "A", "lane": "nowhere_0"}], "row 0: lane 'nowhere_0' of detector 'A' is not a lane of"),
    ([{"detector_id": "A", "edge": "nowhere"}], "row 0: edge 'nowhere' of detector 'A' is not an edge of"),
    ([{"detector_id": "A", "lane": "{0}"}, {"detector_id": "A", "lane": "{1}"}],
     "row 1: detector_id 'A' is listed twice (also row 0)"),
    ([{"detector_id": "A", "lane": "{0}"}, {"detector_id": "B", "lane": "{0}"}],
     "row 1: lane '{0}' of detector 'B' is already counted by detector 'A' (row 0)"),
    ([{"detector_id": "A", "lane": "{0}", "edge": "{edge}"}], "row 0: detector 'A' has both a lane and an edge"),
    ([{"detector_id": "A", "lane": "", "edge": ""}], "row 0: detector 'A' has neither a lane nor an edge"),
    ([{"detector_id": "A", "lane": "{0}", "movement": "U"}], "row 0: field 'movement' of detector 'A' names U"),
    ([{"id": "A", "lane": "{0}"}], "field 'detector_id' is missing"),
])
def test_a_bad_detector_map_is_one_line_naming_file_row_and_field(tmp_path, sample_network, junction, rows, expect):
    lanes = _lanes(junction)
    edge = lanes[0].rsplit("_", 1)[0]
    fill = {"0": lanes[0], "1": lanes[1], "edge": edge}
    rows = [{k: v.format(*lanes, **fill) for k, v in r.items()} for r in rows]
    path = _write(tmp_path, rows)
    with pytest.raises(UserError) as exc:
        read_detectors(path, sample_network)
    text = _one_line(exc)
    assert str(path) in text and expect.format(*lanes, **fill) in text, text


def test_an_edge_detector_and_a_lane_detector_on_it_count_the_lane_twice(tmp_path, sample_network, junction):
    lane = _lanes(junction)[0]
    path = _write(tmp_path, [{"detector_id": "E", "edge": lane.rsplit("_", 1)[0]}, {"detector_id": "L", "lane": lane}])
    with pytest.raises(UserError, match=r"row 1: lane .* of detector 'L' is already counted by detector 'E' \(row 0\)"):
        read_detectors(path, sample_network)


def test_lane_detectors_split_over_their_turns_and_feed_movements(tmp_path, sample_network, junction):
    lanes = _lanes(junction)
    rows = [{"detector_id": f"D{n}", "lane": ln} for n, ln in enumerate(lanes)]
    dmap = read_detectors(_write(tmp_path, rows[:-1]), sample_network)      # one lane without a detector
    partial = lanes[-1].rsplit("_", 1)[0]
    assert partial not in dmap.full_edges and any(partial in n for n in dmap.notes)
    shares = turn_shares(dmap, sample_network)
    assert shares.groupby("detector_id")["share"].sum().round(9).eq(1.0).all()
    counts = _counts(list(dmap.detectors), value=40)
    moves = movement_volumes(counts.rename(columns={"count": "p50"}), shares, ["p50"])
    fed = shares[shares["intersection_id"] != NO_KEY]["detector_id"].nunique()
    assert moves["p50"].sum() == pytest.approx(40 * fed * 2)                 # two intervals, nothing lost
    assert set(moves["intersection_id"]) == {junction.id}


def test_a_survey_divides_the_approach_total_instead_of_the_lanes(tmp_path, sample_network, junction):
    lanes = [lk.from_lane for lk in junction.links if lk.approach == junction.links[0].approach]
    app = junction.links[0].approach
    dmap = read_detectors(_write(tmp_path, [{"detector_id": f"D{n}", "lane": ln}
                                            for n, ln in enumerate(sorted(set(lanes)))]), sample_network)
    served = sorted({lk.movement for lk in junction.links if lk.approach == app})
    survey = [{"intersection_id": junction.id, "approach": app, "movement": m, "ratio": 0.0} for m in served]
    survey[0]["ratio"] = 1.0
    ratios = read_turns(_write(tmp_path, survey, "turns.csv"), sample_network)
    shares = turn_shares(dmap, sample_network, ratios)
    moves = movement_volumes(_counts(list(dmap.detectors), 10).rename(columns={"count": "p50"}), shares, ["p50"])
    per = moves.groupby("movement")["p50"].sum()
    assert per[served[0]] == pytest.approx(10 * len(dmap.detectors) * 2) and per.drop(served[0]).sum() == 0
    out = write_turn_ratios(_counts(list(dmap.detectors), 10), shares, dmap, tmp_path / "ratios.xml")
    probs = {r.get("to"): float(r.get("probability")) for r in ET.parse(out).getroot().iter("edgeRelation")}
    assert max(probs.values()) == 1.0 and sum(probs.values()) == pytest.approx(1.0)


@pytest.mark.parametrize("row, expect", [
    ({"approach": "Q"}, "row 0: intersection {iid} has no movement {mov} on approach Q"),
    ({"ratio": "lots"}, "row 0: field 'ratio' is 'lots'; expected a share from 0 to 1"),
    ({"ratio": "0.5"}, "field 'ratio' sums to"),
])
def test_a_bad_survey_is_one_line(tmp_path, sample_network, junction, row, expect):
    lk = junction.links[0]
    base = {"intersection_id": junction.id, "approach": lk.approach, "movement": lk.movement, "ratio": "1.0"}
    path = _write(tmp_path, [{**base, **row}], "turns.csv")
    with pytest.raises(UserError) as exc:
        read_turns(path, sample_network)
    assert expect.format(iid=junction.id, mov=lk.movement) in _one_line(exc) and str(path) in str(exc.value)


def test_edge_counts_sum_a_fully_counted_edges_detectors(tmp_path, sample_network, junction):
    lanes = _lanes(junction)
    dmap = read_detectors(_write(tmp_path, [{"detector_id": f"D{n}", "lane": ln} for n, ln in enumerate(lanes)]),
                          sample_network)
    out = write_edge_counts(_counts(list(dmap.detectors), 7), dmap, dt.date(2026, 9, 1), ZONE, tmp_path / "e.xml")
    intervals = ET.parse(out).getroot().findall("interval")
    assert [iv.get("begin") for iv in intervals] == ["0", "900"]
    per_edge = {e.get("id"): int(e.get("entered")) for e in intervals[0]}
    assert set(per_edge) == set(dmap.full_edges)
    assert all(n == 7 * len(dmap.on_edge(e)) for e, n in per_edge.items())


def _turn_of(sample_network, lane: str, direction: str) -> tuple[str, str]:
    import sumolib
    net = sumolib.net.readNet(str(sample_network.path))
    (to,) = {c.getToLane().getEdge().getID() for c in net.getLane(lane).getOutgoing() if c.getDirection() == direction}
    return lane.rsplit("_", 1)[0], to


def test_turn_lane_detectors_on_a_partly_counted_edge_are_turn_counts(tmp_path, sample_network, junction):
    """The sample's approaches: lane 0 right and through, lane 1 through, lane 2 a left pocket. With
    lane 0 uncounted, the left is counted exactly (its only lane) and the through is not (lane 0
    also serves it); a lane-0 detector of the right turn alone counts the right exactly."""
    right_through, through, left = [ln for ln in _lanes(junction) if ln.startswith(_lanes(junction)[0][:-2])]
    dmap = read_detectors(_write(tmp_path, [{"detector_id": "T", "lane": through},
                                            {"detector_id": "L", "lane": left}]), sample_network)
    edge = left.rsplit("_", 1)[0]
    assert edge not in dmap.full_edges
    assert dmap.turn_counted == {_turn_of(sample_network, left, "l"): ("L",)}
    out = write_exact_turn_counts(_counts(["T", "L"], 9), dmap, dt.date(2026, 9, 1), ZONE, tmp_path / "t.xml")
    assert out is not None
    rows = [(iv.get("begin"), r.get("from"), r.get("to"), r.get("count"))
            for iv in ET.parse(out).getroot().iter("interval") for r in iv]
    turn = _turn_of(sample_network, left, "l")
    assert rows == [("0", *turn, "9"), ("900", *turn, "9")]
    right = read_detectors(_write(tmp_path, [{"detector_id": "R", "lane": right_through, "movement": "R"}]),
                           sample_network)
    assert right.turn_counted == {_turn_of(sample_network, right_through, "r"): ("R",)}
    whole = read_detectors(_write(tmp_path, [{"detector_id": f"D{n}", "lane": ln}
                                             for n, ln in enumerate((right_through, through, left))]), sample_network)
    assert edge in whole.full_edges and whole.turn_counted == {}   # a whole edge is an edge count
    assert write_exact_turn_counts(_counts(["D0"], 1), whole, dt.date(2026, 9, 1), ZONE, tmp_path / "n.xml") is None


def test_routes_meet_a_turn_pockets_count_on_a_partly_counted_edge(tmp_path, sample_network, junction):
    """routeSampler gets the pocket's count as a turn count beside a whole edge's count: the sampled
    routes make that turn as often as its detector counted, where before nothing asked them to."""
    from pipeline.sumo.demand import candidate_routes, routes_from_counts
    by_edge: dict[str, list[str]] = {}
    for ln in _lanes(junction):
        by_edge.setdefault(ln.rsplit("_", 1)[0], []).append(ln)
    whole, partial = sorted(by_edge)[:2]
    pocket = by_edge[partial][-1]
    rows = [{"detector_id": f"W{n}", "lane": ln} for n, ln in enumerate(by_edge[whole])]
    dmap = read_detectors(_write(tmp_path, [*rows, {"detector_id": "P", "lane": pocket}]), sample_network)
    counts = pd.concat([_counts([r["detector_id"] for r in rows], 20), _counts(["P"], 12)], ignore_index=True)
    out = routes_from_counts(counts, sample_network, (dmap, turn_shares(dmap, sample_network)),
                             dt.date(2026, 9, 1), ZONE, candidate_routes(sample_network, tmp_path / "cache"),
                             tmp_path / "routes.rou.xml", seed=1)
    turn = _turn_of(sample_network, pocket, "l")
    made = entered = 0
    for flow in ET.parse(out).getroot().iter("flow"):
        edges = flow.find("route").get("edges").split()
        n = int(flow.get("number", 1))
        made += n * any((a, b) == turn for a, b in zip(edges, edges[1:]))
        entered += n * (whole in edges)
    assert made == 24 and entered == 20 * len(rows) * 2


def test_each_piece_of_the_day_is_sampled_on_its_own_hours_of_the_ratios(tmp_path, sample_network, junction):
    """The day's turning ratios are cut to each two-hour piece's counts: routeSampler solves every
    interval an input names, so the whole day's ratios beside two hours of counts had it solve all 96
    quarter-hours in every piece. Counted at midnight and at 04:00, it solves those four only."""
    from pipeline.sumo.demand import candidate_routes, routes_from_counts
    lanes = _lanes(junction)
    dmap = read_detectors(_write(tmp_path, [{"detector_id": f"D{n}", "lane": ln} for n, ln in enumerate(lanes)]),
                          sample_network)
    night = _counts(list(dmap.detectors), 8)
    counts = pd.concat([night, night.assign(interval_start=night["interval_start"] + pd.Timedelta(hours=4))],
                       ignore_index=True)
    mismatch = tmp_path / "mismatch.xml"
    out = routes_from_counts(counts, sample_network, (dmap, turn_shares(dmap, sample_network)),
                             dt.date(2026, 9, 1), ZONE, candidate_routes(sample_network, tmp_path / "cache"),
                             tmp_path / "routes.rou.xml", seed=1, mismatch=mismatch)
    solved = sorted({float(iv.get("begin")) for iv in ET.parse(mismatch).getroot().iter("interval")})
    assert solved == [0.0, 900.0, 14400.0, 15300.0]
    departs = [float(f.get("begin")) for f in ET.parse(out).getroot().iter("flow")]
    assert departs and min(departs) < 1800 and max(departs) >= 14400   # both pieces are sampled


def test_pieces_sampled_apart_and_joined_are_the_day_sampled_in_one_call(tmp_path, sample_network, junction):
    """The nightly samples each two-hour piece as a task of its own, on whichever worker is free:
    the pieces, sampled last first in calls of their own and joined in time order, are the very
    routes and mismatch of the day sampled in one call."""
    from pipeline.sumo.demand import (
        candidate_routes,
        day_counts,
        day_pieces,
        join_routes,
        routes_from_counts,
        sample_piece,
        sampling_candidates,
    )
    lanes = _lanes(junction)
    dmap = read_detectors(_write(tmp_path, [{"detector_id": f"D{n}", "lane": ln} for n, ln in enumerate(lanes)]),
                          sample_network)
    night = _counts(list(dmap.detectors), 8)
    counts = pd.concat([night, *(night.assign(interval_start=night["interval_start"] + pd.Timedelta(hours=h))
                                 for h in (4, 9))], ignore_index=True)
    counting = (dmap, turn_shares(dmap, sample_network))
    cands = candidate_routes(sample_network, tmp_path / "cache")
    whole = routes_from_counts(counts, sample_network, counting, dt.date(2026, 9, 1), ZONE, cands,
                               tmp_path / "whole.rou.xml", seed=3, mismatch=tmp_path / "whole-mismatch.xml")
    apart = tmp_path / "apart"
    apart.mkdir()
    day = day_counts(counts, sample_network, counting, dt.date(2026, 9, 1), ZONE, apart, "p50")
    pieces = day_pieces(day, apart / "pieces")
    assert [p.key for p in pieces] == [0, 2, 4] and all(p.turn_ratios for p in pieces)
    done = {p.key: sample_piece(p, sampling_candidates(day, cands, sample_network), apart / f"r{p.key}.rou.xml", 3,
                                mismatch=apart / f"m{p.key}.xml") for p in reversed(pieces)}
    join_routes([done[k] for k in sorted(done)], apart / "routes.rou.xml")
    join_routes([apart / f"m{k}.xml" for k in sorted(done)], apart / "mismatch.xml")
    assert (apart / "routes.rou.xml").read_bytes() == whole.read_bytes()
    assert (apart / "mismatch.xml").read_bytes() == (tmp_path / "whole-mismatch.xml").read_bytes()


def test_history_of_a_detector_district_names_an_unknown_detector(tmp_path, sample_network):
    write_counts(_counts(["D0", "D1"], 3), tmp_path / "h")
    assert len(read_counts(tmp_path / "h", sample_network, detectors={"D0", "D1"})) == 4
    with pytest.raises(UserError, match=r"row 2: detector 'D1' \(field 'intersection_id'\) is not in the district's"):
        read_counts(tmp_path / "h", sample_network, detectors={"D0"})
    with pytest.raises(UserError, match="field 'approach' is '-'"):
        read_counts(tmp_path / "h", sample_network)                      # a movement district's history


def _counts(detectors: list[str], value: int) -> pd.DataFrame:
    """Two 15-minute counts per detector at midnight UTC, detector-keyed."""
    t0 = pd.Timestamp("2026-09-01", tz="UTC")
    return pd.DataFrame([{"intersection_id": d, "approach": NO_KEY, "movement": NO_KEY,
                          "interval_start": t0 + pd.Timedelta(minutes=15 * k), "interval_s": 900,
                          "count": value, "quality": "ok"} for d in detectors for k in range(2)])


def test_district_config_names_its_detector_files(district_copy):
    cfg = district_copy / "district.toml"
    text = cfg.read_text()
    cfg.write_text(text.replace("[district]\n", '[district]\nturns = "turns.csv"\n', 1))
    with pytest.raises(UserError, match="turns = \"turns.csv\": turning ratios divide detector counts"):
        load_district(district_copy)
    cfg.write_text(text.replace("[district]\n", '[district]\ndetectors = "detectors.csv"\n', 1))
    with pytest.raises(UserError, match="detectors = \"detectors.csv\": file not found"):
        load_district(district_copy)
    (district_copy / "detectors.csv").write_text("detector_id,lane\n")
    assert load_district(district_copy).counts_kind == "detector"


def test_an_edge_with_a_detector_missing_is_no_edge_count(tmp_path, sample_network, junction):
    lanes = _lanes(junction)
    dmap = read_detectors(_write(tmp_path, [{"detector_id": f"D{n}", "lane": ln} for n, ln in enumerate(lanes)]),
                          sample_network)
    gone = dmap.detectors["D0"].edge                  # D0 has no forecast, not even a fallback's
    counts = _counts([d for d in dmap.detectors if d != "D0"], 5)
    out = write_edge_counts(counts, dmap, dt.date(2026, 9, 1), ZONE, tmp_path / "e.xml")
    edges = {e.get("id") for e in ET.parse(out).getroot().iter("edge")}
    assert gone not in edges and edges == set(dmap.full_edges) - {gone}


def test_init_refuses_a_survey_without_a_detector_map(tmp_path, capsys):
    from flows.cli import main
    (tmp_path / "turns.csv").write_text("intersection_id,approach,movement,ratio\n")
    assert main(["district", "init", "--net", str(tmp_path / "n.net.xml"), "--out", str(tmp_path / "d"),
                 "--turns", str(tmp_path / "turns.csv")]) == 2
    err = capsys.readouterr().err.strip()
    assert "turning ratios divide detector counts; give --detectors too" in err and len(err.splitlines()) == 1


def test_a_detector_district_lists_the_movements_no_detector_feeds(tmp_path, sample_network, junction):
    from pipeline.scaffold import check_district, init_district
    lanes = _lanes(junction)
    det = _write(tmp_path, [{"detector_id": f"D{n}", "lane": ln} for n, ln in enumerate(lanes)])
    t0 = pd.Timestamp("2026-09-01", tz="UTC")
    counts = pd.DataFrame([{"intersection_id": f"D{n}", "approach": NO_KEY, "movement": NO_KEY,
                            "interval_start": t0 + pd.Timedelta(minutes=15 * k), "interval_s": 900, "count": 3,
                            "quality": "ok"} for n in range(len(lanes)) for k in range(96)])
    init_district(sample_network.path, tmp_path / "d", counts=counts, detectors=det)
    missing = check_district(tmp_path / "d")
    others = len(sample_network.movement_table) - len({(lk.approach, lk.movement) for lk in junction.links})
    assert any(f"{others} of {len(sample_network.movement_table)} movements have no counts" in m for m in missing)
