"""The report's account of the search: each period's screened starts, and the starts it did not run."""

from __future__ import annotations

import json

from pipeline import runfolder as rf
from reports.choice import choice_section
from reports.runview import RunView


def test_the_search_section_names_the_starts_left_out_over_capacity_and_counts_only_runs(tmp_path):
    rows = [{"period": "0645", "trial": "incumbent", "mean_delay_s": 204.2, "queue_max_veh": 30, "seed": 1},
            {"period": "0645", "trial": "webster", "mean_delay_s": 132.6, "queue_max_veh": 22, "seed": 1},
            {"period": "0645", "trial": "cycle x0.6", "not_run": "over capacity at A0 lane a_0: 498 veh/h "
                                                                  "against a capacity of 175 (x = 2.84)"},
            {"period": "0645", "trial": "cycle x1.25", "mean_delay_s": 91.1, "queue_max_veh": 20, "seed": 1}]
    (tmp_path / rf.SCREENING).parent.mkdir(parents=True, exist_ok=True)
    (tmp_path / rf.SCREENING).write_text(json.dumps({"network": rows, "kept": {}, "notes": []}))
    section = choice_section(RunView(run_dir=tmp_path))
    assert section["available"] and section["search"]
    assert section["refine_runs"] == 3                     # the start not run is no design-hour run
    assert section["not_run"] == ["from 06:45: cycle x0.6, over capacity at A0 lane a_0: 498 veh/h against "
                                  "a capacity of 175 (x = 2.84)"]
    (period,) = section["periods"]
    assert period["winner"] == "cycle x1.25" and period["runs"] == 3
