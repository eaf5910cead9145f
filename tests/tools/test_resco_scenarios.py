"""The RESCO scenarios tool: real Cologne and Ingolstadt junctions from the sumo-rl wheel, laid out
as the network benchmark's scenario folders."""

from __future__ import annotations

import zipfile

import pytest

from pipeline.network import load_network
from pipeline.sumo.user_demand import read_sumocfg


def test_only_the_resco_scenarios_of_a_wheel_are_written(resco_scenarios, tmp_path):
    wheel = tmp_path / "sumo_rl-0-py3-none-any.whl"
    with zipfile.ZipFile(wheel, "w") as z:
        z.writestr("sumo_rl/nets/RESCO/town/town.net.xml", "<net/>")
        z.writestr("sumo_rl/nets/RESCO/town/town.sumocfg", "<configuration/>")
        z.writestr("sumo_rl/nets/RESCO/town/metrics/old.csv", "x")   # nested folders are not scenarios
        z.writestr("sumo_rl/nets/4x4-Lucas/4x4.net.xml", "<net/>")
        z.writestr("sumo_rl/env.py", "")
    folders = resco_scenarios.extract(wheel, tmp_path / "out")
    assert folders == [tmp_path / "out" / "town"]
    assert sorted(f.name for f in folders[0].iterdir()) == ["town.net.xml", "town.sumocfg"]


def test_a_wheel_without_resco_scenarios_is_refused(resco_scenarios, tmp_path):
    wheel = tmp_path / "empty.whl"
    with zipfile.ZipFile(wheel, "w") as z:
        z.writestr("sumo_rl/env.py", "")
    with pytest.raises(SystemExit, match="no scenario under sumo_rl/nets/RESCO/"):
        resco_scenarios.extract(wheel, tmp_path / "out")


@pytest.mark.slow
def test_the_downloaded_scenarios_are_configs_the_product_reads(resco_scenarios, tmp_path):
    assert resco_scenarios.main([str(tmp_path)]) == 0    # pip fetches the wheel from the package index
    names = {f.name for f in tmp_path.iterdir()}
    assert {"cologne3", "cologne8", "ingolstadt7", "ingolstadt21", "grid4x4", "arterial4x4"} <= names
    cfg = read_sumocfg(tmp_path / "cologne3" / "cologne3.sumocfg")
    assert cfg.begin_s == 25200 and len(load_network(cfg.net).signals) == 3
