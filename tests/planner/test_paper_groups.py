"""A policy's greens on the paper's four phases read as the street program's own phase groups."""

from __future__ import annotations

from pathlib import Path

import pytest

from pipeline.network import load_network
from pipeline.signals import PED_PHASE, with_programs
from planner.control.phases import paper_groups
from planner.search.incumbent_search import _own_phase_greens

REPO = Path(__file__).resolve().parents[2]
SAMPLE = REPO / "districts" / "sample"
KN_HZ = REPO.parent / "shared" / "data" / "networks" / "hangzhou_1x1_kn-hz_18041608_1h"


def test_the_paper_phases_are_the_street_groups_that_serve_the_same_movements(tmp_path):
    net = with_programs(SAMPLE / "network.net.xml", [SAMPLE / "incumbent.add.xml"], tmp_path / "street.net.xml")
    network = load_network(net)
    inter = network.intersections["A0"]
    assert paper_groups(inter, network.signals[inter.tls_id]) == {"ETWT": "P0", "ELWL": "P1", "NTST": "P2",
                                                                  "NLSL": "P3"}
    rollout = {"A0": {"ETWT": 40.0, "ELWL": 10.0, "NTST": 25.0, "NLSL": 0.0}, "B0": {"ETWT": 0.0}}
    greens = _own_phase_greens(rollout, network.signals, network)
    # the walk gets no green from a policy: the search runs it by the hour; a rollout without green starts nothing
    assert greens == {"A0": {"P0": 40.0, "P1": 10.0, "P2": 25.0, "P3": 0.0, PED_PHASE: 0.0}}


def test_a_street_program_whose_phases_are_not_the_paper_four_takes_no_policy_greens():
    # netconvert's own programs on the sample network let the lefts go with the throughs
    network = load_network(SAMPLE / "network.net.xml")
    inter = network.intersections["A0"]
    assert paper_groups(inter, network.signals[inter.tls_id]) == {}
    assert _own_phase_greens({"A0": {"ETWT": 40.0, "NTST": 20.0}}, network.signals, network) == {}


def test_a_real_cross_maps_in_its_own_order():
    if not KN_HZ.exists():
        pytest.skip("the shared networks are not on this machine")
    network = load_network(next(KN_HZ.glob("*.net.xml")))
    inter = next(iter(network.intersections.values()))
    assert paper_groups(inter, network.signals[inter.tls_id]) == {"ETWT": "P0", "NTST": "P1", "ELWL": "P2",
                                                                  "NLSL": "P3"}
