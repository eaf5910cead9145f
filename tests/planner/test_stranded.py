"""The choices' notes: teleported and unfinished vehicles are named per variant."""

from __future__ import annotations

from planner.search.selection import stranded


def _row(variant: str, seed: int, teleports: int, unfinished: int = 0) -> dict:
    return {"variant": variant, "seed": seed, "demand": "p50", "mean_delay_s": 20.0, "queue_max_veh": 8,
            "teleports": teleports, "unfinished": unfinished}


def test_teleports_and_unfinished_vehicles_are_named_per_variant_over_all_runs():
    rows = [_row("incumbent", 1, 0), _row("incumbent", 2, 0),
            _row("webster", 1, 1), _row("webster", 2, 2, unfinished=3),
            _row("candidate", 1, 0), _row("candidate", 2, 1)]
    assert stranded(rows) == ["candidate: 1 teleported and 0 unfinished vehicles over 2 run(s)",
                              "webster: 3 teleported and 3 unfinished vehicles over 2 run(s)"]
    assert stranded([_row("incumbent", 1, 0)]) == []
    # the nightly's verdict names its candidate and baseline, in that order, over every demand
    p90 = {**_row("incumbent", 1, 2), "demand": "p90"}
    assert stranded([*rows, p90], ("candidate", "incumbent")) == [
        "candidate: 1 teleported and 0 unfinished vehicles over 2 run(s)",
        "incumbent: 2 teleported and 0 unfinished vehicles over 3 run(s)"]
