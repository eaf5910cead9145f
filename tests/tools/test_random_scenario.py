"""The random scenario the network benchmark is pointed at: a SUMO network with guessed signals and
an hour of trips that the product reads and routes as a user's `.sumocfg`."""

from __future__ import annotations

from pathlib import Path

from pipeline.network import load_network
from pipeline.sumo.user_demand import read_sumocfg, routed_demand


def test_a_random_scenario_is_a_config_the_product_reads_and_routes(random_scenario, tmp_path, monkeypatch):
    here = tmp_path / "here"
    here.mkdir()
    monkeypatch.chdir(here)
    cfg_path = random_scenario.write_scenario(tmp_path, seed=11, iterations=15, period_s=6.0)
    assert not list(here.iterdir())   # nothing left behind where it was run
    assert {f.name for f in cfg_path.parent.iterdir()} == {"random-11.net.xml", "random-11.trips.xml",
                                                          "random-11.sumocfg"}
    assert cfg_path.parent.name == "random-11"
    cfg = read_sumocfg(cfg_path)
    network = load_network(cfg.net)
    assert network.signals, "netgenerate guessed no signal"
    routes = routed_demand(network.path, list(cfg.routes), list(cfg.additional), tmp_path / "routed.rou.xml")
    text = Path(routes).read_text()
    assert text.count("<vehicle") > 100 and "<route" in text   # SUMO's router gave the trips their routes
    again = random_scenario.write_scenario(tmp_path / "again", seed=11, iterations=15, period_s=6.0)

    def trips(folder: Path) -> list[str]:   # the header carries the time it was written
        return [line for line in (folder / "random-11.trips.xml").read_text().splitlines() if "<trip " in line]
    assert trips(again.parent) == trips(cfg_path.parent)   # the same seed, the same scenario


def test_a_grid_scenario_signals_every_cross_with_protected_lefts(random_scenario, tmp_path):
    cfg_path = random_scenario.write_scenario(tmp_path, seed=3, period_s=6.0, grid=3)
    assert cfg_path.parent.name == "grid3-3"
    network = load_network(read_sumocfg(cfg_path).net)
    assert len(network.signals) == 9      # the fringe's dead ends stay unsignalised
    for sig in network.signals.values():
        greens = [g.green_state for g in sig.groups]
        assert len(greens) == 4, f"{sig.tls_id}: {greens}"   # two through and two protected-left phases
