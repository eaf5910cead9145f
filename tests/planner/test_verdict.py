"""The verdict on paired seeds: the delay gain on every seed or by its interval, no seed that gridlocks,
P90 held, a failing seed named; one seed only where the district allows it."""

from __future__ import annotations

import dataclasses

import pytest
from scipy import stats

from pipeline.district import SAMPLE_DISTRICT, District, load_district
from pipeline.network import load_network
from pipeline.paired import paired
from pipeline.plan import Plan
from planner.judge.verdict import GRIDLOCK_TELEPORTS, judge


@pytest.fixture(scope="module")
def setting():
    district = load_district(SAMPLE_DISTRICT)
    return district, load_network(district.network_file)


def _district(district: District, **planning) -> District:
    return dataclasses.replace(district, planning=dataclasses.replace(district.planning, **planning))


def _rows(delays: dict[str, dict[str, list[float]]], teleports: dict[tuple[str, int], int] | None = None,
          unfinished: dict[tuple[str, int], int] | None = None) -> list[dict]:
    """Network rows: `delays[variant][demand]` is each seed's mean delay, seeds 1, 2, 3, ..."""
    rows = []
    for variant, by_demand in delays.items():
        for demand, values in by_demand.items():
            for seed, delay in enumerate(values, start=1):
                rows.append({"variant": variant, "demand": demand, "seed": seed, "mean_delay_s": delay,
                             "vehicles_loaded": 2000,
                             "teleports": (teleports or {}).get((variant, seed), 0) if demand == "p50" else 0,
                             "unfinished": (unfinished or {}).get((variant, seed), 10) if demand == "p50" else 10})
    return rows


EMPTY = Plan("sample", "2026-10-19", "candidate", {}, {}, ())


def _judge(setting, rows, **planning) -> dict:
    district, network = setting
    return judge(EMPTY, network, _district(district, **planning), rows, [])


def test_a_gain_on_every_seed_is_recommended_with_its_interval(setting) -> None:
    rows = _rows({"incumbent": {"p50": [100, 104, 98], "p90": [150, 160, 155]},
                  "candidate": {"p50": [90, 93, 88], "p90": [149, 158, 150]}})
    v = _judge(setting, rows, seeds=(1, 2, 3), single_seed=False)
    assert v["verdict"] == "recommended" and v["reasons"] == [] and v["failed_seeds"] == []
    assert v["seeds"] == [1, 2, 3] and not v["single_seed"]
    diffs = [-10, -11, -10]
    half = stats.t.ppf(0.975, 2) * stats.tstd(diffs) / 3 ** 0.5
    [p50] = [p for p in v["paired"] if p["demand"] == "p50"]
    assert p50["mean_diff"] == pytest.approx(sum(diffs) / 3)
    assert p50["ci95"] == pytest.approx([sum(diffs) / 3 - half, sum(diffs) / 3 + half])
    assert any("95 % interval" in n for n in v["notes"])


def test_the_jam_one_seed_hides_is_named(setting) -> None:
    """The plan of the issue's harness: a triumph on two seeds, a jam with 15 teleports on the third."""
    rows = _rows({"incumbent": {"p50": [110.0, 112.0, 109.0]}, "candidate": {"p50": [93.3, 215.9, 93.1]}},
                 teleports={("candidate", 2): 15})
    v = _judge(setting, rows, seeds=(1, 2, 3), single_seed=False)
    assert v["verdict"] == "not recommended"
    assert "seed 2: P50 mean delay 215.9 s does not beat the incumbent's 112.0 s by the required 5%" in v["reasons"]
    assert any(r.startswith("seed 2, P50: the plan gridlocks: 15 teleported") for r in v["reasons"])
    assert any(r.startswith("P50 paired difference") and "is not below" in r for r in v["reasons"])
    assert {(f["seed"], f["demand"]) for f in v["failed_seeds"]} == {(2, "p50")}
    # the same delays on one seed each would have read as a triumph, or as a failure
    one = paired(rows, "mean_delay_s", "p50")
    assert [pr.diff < 0 for pr in one.pairs] == [True, False, True]


def test_a_seed_short_of_the_margin_passes_when_the_interval_clears_it(setting) -> None:
    """Seed 3 gains 4 % (short of 5 %), but the five seeds' interval lies well below -5 %: recommended,
    and the seed is still named."""
    rows = _rows({"incumbent": {"p50": [100, 100, 100, 100, 100]}, "candidate": {"p50": [85, 86, 96, 84, 85]}})
    v = _judge(setting, rows, seeds=(1, 2, 3, 4, 5), single_seed=False)
    assert v["verdict"] == "recommended", v["reasons"]
    assert any(n.startswith("seed 3: P50 mean delay 96.0 s") and "interval still lies below" in n for n in v["notes"])
    assert [f["seed"] for f in v["failed_seeds"]] == [3]


def test_p90_must_hold_and_unfinished_vehicles_beyond_the_incumbent_s_gridlock(setting) -> None:
    rows = _rows({"incumbent": {"p50": [100, 100, 100], "p90": [150, 150, 150]},
                  "candidate": {"p50": [90, 90, 90], "p90": [149, 160, 152]}},
                 unfinished={("candidate", 1): 10 + 21, ("incumbent", 1): 10})
    v = _judge(setting, rows, seeds=(1, 2, 3), single_seed=False)
    assert "P90 mean delay 153.7 s is worse than the incumbent's 150.0 s (worse on seed(s) 2, 3)" in v["reasons"]
    assert any(r.startswith("seed 1, P50: the plan gridlocks: 0 teleported and 31 unfinished") for r in v["reasons"])
    # 20 more unfinished of 2,000 loaded (1 %) are vehicles still on their way at the span's end
    rows = _rows({"incumbent": {"p50": [100, 100, 100]}, "candidate": {"p50": [90, 90, 90]}},
                 unfinished={("candidate", 1): 30})
    assert _judge(setting, rows, seeds=(1, 2, 3), single_seed=False)["verdict"] == "recommended"


def test_a_teleport_where_the_street_strands_more_is_no_gridlock(setting) -> None:
    """hangzhou sb-sx: the plan teleported 1 vehicle on seed 3, where the street's run left 40 unfinished
    and teleported none: the plan strands fewer, so the seed is not a gridlock (the notes still count it)."""
    rows = _rows({"incumbent": {"p50": [180, 185, 187]}, "candidate": {"p50": [26, 27, 27]}},
                 teleports={("candidate", 3): 1}, unfinished={("incumbent", 3): 40, ("candidate", 3): 0})
    v = _judge(setting, rows, seeds=(1, 2, 3), single_seed=False)
    assert v["verdict"] == "recommended", v["reasons"]
    # the same teleport where the street strands none is the plan's: named, short of a gridlock
    rows = _rows({"incumbent": {"p50": [180, 185, 187]}, "candidate": {"p50": [26, 27, 27]}},
                 teleports={("candidate", 3): 1}, unfinished={("incumbent", 3): 0, ("candidate", 3): 0})
    v = _judge(setting, rows, seeds=(1, 2, 3), single_seed=False)
    assert v["verdict"] == "recommended", v["reasons"]
    assert any(n.startswith("seed 3, P50: the plan teleported 1 more vehicle(s) than the incumbent")
               and f"fewer than the {GRIDLOCK_TELEPORTS}" in n for n in v["notes"]), v["notes"]
    # as many as mark a gridlock, and the seed fails
    rows = _rows({"incumbent": {"p50": [180, 185, 187]}, "candidate": {"p50": [26, 27, 27]}},
                 teleports={("candidate", 3): GRIDLOCK_TELEPORTS}, unfinished={("incumbent", 3): 0})
    v = _judge(setting, rows, seeds=(1, 2, 3), single_seed=False)
    assert v["verdict"] == "not recommended"
    assert any(r.startswith(f"seed 3, P50: the plan gridlocks: {GRIDLOCK_TELEPORTS} teleported") for r in v["reasons"])
    assert {(f["seed"], f["demand"]) for f in v["failed_seeds"]} == {(3, "p50")}


def test_one_seed_is_refused_unless_allowed_and_then_said(setting) -> None:
    rows = _rows({"incumbent": {"p50": [100]}, "candidate": {"p50": [90]}})
    refused = _judge(setting, rows, seeds=(1,), single_seed=False)
    assert refused["verdict"] == "not recommended" and refused["single_seed"]
    assert refused["reasons"][0].startswith("validated on one seed (1): one random draw")
    allowed = _judge(setting, rows, seeds=(1,), single_seed=True)
    assert allowed["verdict"] == "recommended"
    said = "validated on one seed (1), as [planning] single_seed = true allows"
    assert any(n.startswith(said) for n in allowed["notes"])
    [p50] = allowed["paired"]
    assert p50["n"] == 1 and p50["ci95"] is None
