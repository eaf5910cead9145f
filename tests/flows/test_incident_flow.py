"""The incident flow as Prefect runs it for a deployment triggered by hand: the same parameters, one record."""

from __future__ import annotations

import inspect
import json
from pathlib import Path

import pytest

from flows.incident import incident
from flows.serve import build_deployments


def test_deployment_parameters_match_the_command():
    params = inspect.signature(incident.fn).parameters
    assert {"intersection", "text", "district_dir", "out", "at", "observation", "backend", "model"} <= set(params)
    assert params["intersection"].default is inspect.Parameter.empty
    assert params["text"].default is inspect.Parameter.empty


def test_served_with_the_district(tmp_path):
    served = build_deployments(None, tmp_path / "runs")
    assert "incident/sample" in served.names and served.incident_missing is None


@pytest.mark.slow
def test_flow_run_writes_one_record(prefect_harness, tmp_path):
    cell = {"queued": 2, "segments": [1, 0, 0]}
    entry = {"approaches": {a: {"T": dict(cell), "L": dict(cell)} for a in "NESW"}}
    entry["approaches"]["N"]["T"]["queued"] = 9
    snap = tmp_path / "snap.json"
    snap.write_text(json.dumps({"intersections": {"C1": entry}}))
    out = tmp_path / "runs"
    res = incident(intersection="C1", text="Heavy southbound queue after a concert", out=str(out), at="17:40",
                   observation=str(snap), backend="max-pressure")
    assert res["phase"] == "NTST" and res["status"] == "awaiting operator"
    rec = json.loads(Path(res["record"]).read_text())
    assert rec["at"] == "17:40" and rec["check"]["rows"]
    assert len(list((out / "sample" / "incidents").iterdir())) == 1
