"""The policy on a signal that is no four-phase cross: a T-junction with three phases of its own.

The observation, the prompt and the answer parser use the signal's own phases (P0, P1, P2), each named
by the movements it serves; max-pressure and the rollout drive the signal on them in SUMO; the real
small model (SmolLM2) answers the prompt, and whatever it boxes is read against that phase list.
"""

from __future__ import annotations

import os
from pathlib import Path

import pytest

import pipeline.sumo  # noqa: F401

# isort: split
import libsumo
from conftest import t_junction

from pipeline.network import load_network
from pipeline.sumo import run_tool
from pipeline.sumo.simulation import Simulation
from planner.control.answer import parse_answer
from planner.control.observation import Observer, observer_for
from planner.control.phases import phase_list, phase_lists
from planner.control.prompt import TASK, build_prompt
from planner.control.rollout import run_rollout
from planner.policies.fixed_time import FixedTimePolicy
from planner.policies.llm import LLMPolicy, Sampling
from planner.policies.max_pressure import MaxPressurePolicy, max_pressure_phase

ROOT = Path(__file__).resolve().parents[2]
CACHE = Path(os.environ.get("SIGNALPLAN_MODEL_CACHE", ROOT / ".cache" / "models"))
GGUF = CACHE / "smollm2-135m-instruct-gguf" / "SmolLM2-135M-Instruct.Q4_1.gguf"


def t_routes(net: Path, d: Path, end_s: int = 600) -> Path:
    out = d / "t.rou.xml"
    run_tool("randomTrips.py", ["-n", str(net), "-r", str(out), "-o", str(d / "t.trips.xml"), "-b", "0",
                                "-e", str(end_s), "-p", "2", "--fringe-factor", "max", "--validate", "--seed", "5"])
    return out


@pytest.fixture(scope="module")
def tee(tmp_path_factory):
    d = tmp_path_factory.mktemp("tee")
    net = t_junction(d)
    return load_network(net), t_routes(net, d)


def test_a_t_junction_has_its_own_three_phases_named_by_what_they_serve(tee):
    network, _ = tee
    assert "C" in network.skipped and not network.intersections        # no four-phase cross here
    pl = phase_list(network, "C")
    assert not pl.paper and pl.names == ("P0", "P1", "P2")
    assert pl.names == tuple(g.name for g in network.signals["C"].groups)     # the incumbent's own
    # netconvert's incoming layout: one road per phase, every movement it has
    assert sorted(p.sides for p in pl.phases) == [("E",), ("S",), ("W",)]
    by_side = {p.sides[0]: p for p in pl.phases}
    assert by_side["S"].label == "S left and right"
    assert by_side["W"].label == "W through and right" and by_side["E"].label == "E through and left"
    assert set(phase_lists(network)) == {"C"}


def test_the_observation_and_prompt_name_the_signals_own_phases(tee):
    network, routes = tee
    pl = phase_list(network, "C")
    observer = observer_for(network, "C")
    with Simulation(network, routes, None, 0, 400, 1) as sim:
        libsumo.trafficlight.setRedYellowGreenState("C", pl.red_state)    # queues build on every road
        sim.step(240)
        obs = observer.observe(sim.time_s, "P1")
        for ph in pl.phases:
            [(side, movs)] = ph.columns
            lanes = sorted({s.from_lane for s in pl.streams if s.side == side and s.movement in movs})
            on_lanes = sum(libsumo.lane.getLastStepVehicleNumber(ln) for ln in lanes)
            counts = obs.phases[ph.name].counts[0]
            assert counts.early_queued + counts.segment_1 + counts.segment_2 + counts.segment_3 == on_lanes
        sim.result()
    assert not obs.paper and obs.phase_names == ("P0", "P1", "P2")
    assert sum(po.total("early_queued") for po in obs.phases.values()) > 0
    assert max_pressure_phase(obs) in pl.names

    prompt = build_prompt(obs)
    user = prompt.user
    assert TASK not in user and "3 signal phases" in user and "west, east" not in user
    assert "approaches come from the east, south and west" in user
    for ph in pl.phases:
        po = obs.phases[ph.name]
        [side] = po.directions
        name = {"E": "East", "S": "South", "W": "West"}[side]
        c = po.counts[0]
        assert (f"Signal: {ph.name}\nAllowed lanes: {ph.label}\n"
                f"- Early queued: {c.early_queued} ({name}), {c.early_queued} (Total)\n") in user
    for code in ("ETWT", "NTST", "ELWL", "NLSL"):
        assert code not in user
    assert prompt.phases == ("P0", "P1", "P2")


@pytest.mark.parametrize("answer, phase, error", [
    ("<think>the south road is queued</think>\\boxed{P1}", "P1", ""),
    ("<think>x</think>\\boxed{ p2 }", "P2", ""),
    ("<think>x</think>\\boxed{\\text{P0}}", "P0", ""),
    ("<think>x</think>\\boxed{ETWT}", None, "illegal phase 'ETWT': this signal's phases are P0, P1, P2"),
    ("<think>x</think>\\boxed{P3}", None, "illegal phase 'P3'"),
    ("<think>x</think>\\boxed{P1 or P2}", None, "illegal phase"),
    ("P1 looks best", None, "no \\boxed{} answer"),
])
def test_answers_are_parsed_against_the_signals_phase_list(answer, phase, error):
    parsed = parse_answer(answer, phases=("P0", "P1", "P2"))
    assert parsed.phase == phase and error in parsed.error


def test_a_paper_code_still_parses_on_a_four_phase_cross_and_a_signal_phase_does_not():
    assert parse_answer("<think>x</think>\\boxed{NTST}").phase == "NTST"
    assert "illegal phase 'P1'" in parse_answer("<think>x</think>\\boxed{P1}").error


@pytest.mark.slow
def test_max_pressure_and_fixed_time_drive_the_t_junction_on_its_own_phases(tee):
    network, routes = tee
    names = phase_list(network, "C").names
    mp = run_rollout(network, routes, 0, 600, MaxPressurePolicy(), 1, every_signal=True)
    assert mp.decisions and {d["intersection_id"] for d in mp.decisions} == {"C"}
    assert {d["phase"] for d in mp.decisions} <= set(names) and not mp.fallbacks
    assert set(mp.green_s["C"]) == set(names) and sum(mp.green_s["C"].values()) > 0
    assert mp.metrics.network.vehicles_arrived > 0
    ft = run_rollout(network, routes, 0, 600, FixedTimePolicy(), 1, every_signal=True)
    assert [d["phase"] for d in ft.decisions[:4]] == ["P0", "P1", "P2", "P0"]     # its own cycle
    # without every_signal the signal keeps its program: no policy decision at all
    assert run_rollout(network, routes, 0, 120, MaxPressurePolicy(), 1).decisions == []


@pytest.mark.llm
@pytest.mark.slow
@pytest.mark.skipif(not GGUF.is_file(), reason=f"no SmolLM2 GGUF at {GGUF}: run tools/fetch_smollm2.py")
def test_the_small_model_answers_a_t_junction_prompt_with_one_of_its_phases(tee):
    from planner.policies.transformers_backend import TransformersGenerator
    network, routes = tee
    observer = Observer(phase_list(network, "C"))
    with Simulation(network, routes, None, 0, 200, 1) as sim:
        sim.step(120)
        obs = observer.observe(sim.time_s, None)
        sim.result()
    gen = TransformersGenerator(GGUF, Sampling(max_new_tokens=48))
    [d] = LLMPolicy(gen).decide([obs], [[]])
    assert d.phase in ("P0", "P1", "P2") and d.output_tokens > 0
    if d.fallback:      # a smoke model often boxes nothing usable: max-pressure on the signal's own phases
        assert d.fallback_reason and d.phase == max_pressure_phase(obs)
