"""The stage-1 data without a model: the lookahead teacher on a crafted SUMO state, the templated incidents
(never an evaluation text), expert samples, answers that parse, and the stage-2 rewards."""

from __future__ import annotations

import json
from dataclasses import replace
from pathlib import Path

import pytest

from pipeline.errors import UserError
from planner.control.answer import parse_answer
from planner.control.observation import PROMPT_PHASES, observer_for
from planner.control.prompt import build_prompt
from planner.training import dataset as ds
from planner.training.incident_prompts import (
    TEMPLATES,
    evaluation_overlap,
    evaluation_texts,
    incident_prompts,
    random_observation,
    render,
)
from planner.training.rewards import accepted_action, legal_answer, outcome_score, traffic_outcome


def _eastbound_queue_routes(path: Path) -> Path:
    """Thirty vehicles arriving eastbound at B1 and going straight through: nothing else on the network."""
    vehicles = "\n".join(f'  <vehicle id="v{k}" depart="{k * 2}" route="r" departLane="best"/>' for k in range(30))
    path.write_text(f'<routes>\n  <route id="r" edges="A1B1 A1B1.620.00 B1C1"/>\n{vehicles}\n</routes>\n')
    return path


def test_teacher_picks_the_phase_that_clears_the_queue(tmp_path, sample_network) -> None:
    import libsumo

    from pipeline.sumo.simulation import Simulation
    from planner.training.teacher import LookaheadTeacher
    routes = _eastbound_queue_routes(tmp_path / "queue.rou.xml")
    inter = sample_network.intersections["B1"]
    with Simulation(sample_network, routes, None, 0, 300, 1):
        for i in sample_network.intersections.values():     # north-south green everywhere: the queue builds
            libsumo.trafficlight.setRedYellowGreenState(i.tls_id, i.green_state("NTST"))
        libsumo.simulationStep(90)
        obs = observer_for(sample_network, "B1").observe(90.0, "NTST")
        assert obs.phases["ETWT"].total("early_queued") >= 5
        vehicles = sorted(libsumo.vehicle.getIDList())
        label = LookaheadTeacher(sample_network).label(obs)
        # the saved state is back: same time, same vehicles, the light as it was
        assert libsumo.simulation.getTime() == 90.0
        assert sorted(libsumo.vehicle.getIDList()) == vehicles
        assert libsumo.trafficlight.getRedYellowGreenState(inter.tls_id) == inter.green_state("NTST")
    q = label.queue_veh_s
    assert label.phase == "ETWT", q
    assert q["ETWT"] < min(q[p] for p in PROMPT_PHASES if p != "ETWT")
    think = ds.teacher_think(label)
    assert think.startswith(f"Queued: ETWT {obs.phases['ETWT'].total('early_queued')}, ELWL ")
    assert think.index("ETWT next") > think.index("NLSL")   # the numbers come before the choice
    sample = ds.Sample("rollout", build_prompt(obs), label.phase, think, outcomes=q)
    assert parse_answer(sample.completion).phase == "ETWT"


def test_no_training_incident_is_an_evaluation_text() -> None:
    # every template on every approach, as the builder can render it
    texts = [render(t, a) for ts in TEMPLATES.values() for t in ts for a in "NESW"]
    assert len(evaluation_texts()) >= 40          # both sets are read
    assert evaluation_overlap(texts) == []
    # the check does find an evaluation text, reworded only in case and punctuation
    planted = "at this intersection: A traffic accident in the eastbound lane is causing significant congestion"
    assert evaluation_overlap([*texts, planted])[0][0] == planted
    with pytest.raises(UserError, match="is an evaluation text"):
        obs = replace(random_observation(__import__("random").Random(1)), incident=planted)
        ds.check_no_evaluation_text([ds.Sample("incident", build_prompt(obs), "ETWT", "x")])


def test_incident_prompts_are_labelled_by_their_category() -> None:
    prompts = incident_prompts(50, seed=3)
    assert {p.category for p in prompts} == set(TEMPLATES)
    by = {(p.category, p.text): p for p in prompts}
    amb = next(p for (c, _), p in by.items() if c == "emergency vehicle" and "eastbound" in p.text)
    assert amb.phase == "ETWT"                               # its path: the east-west through
    samples = ds.incident_samples(20, 3, [])
    assert all(parse_answer(s.completion).phase == s.phase for s in samples)
    assert all("Incident Information: " in s.prompt.user for s in samples)


def test_expert_samples(tmp_path) -> None:
    obs = random_observation(__import__("random").Random(2), "B1")
    f = tmp_path / "expert_samples.jsonl"
    f.write_text("")
    with pytest.raises(UserError, match="expert sample file is empty"):
        ds.expert_samples(f)
    lines = [{"expert": {"action": "NTST"}, "observation": obs.to_dict(), "period": "06:30-09:30"},
             {"expert": {"splits": {"NTST": 40}}, "observation": obs.to_dict()}]
    f.write_text("\n".join(json.dumps(x) for x in lines) + "\n")
    samples, splits_only = ds.expert_samples(f)
    assert splits_only == 1 and [s.phase for s in samples] == ["NTST"]
    assert samples[0].prompt.user == build_prompt(obs).user
    f.write_text(json.dumps({"expert": {"action": "NTST"}, "observation": {"queue_veh": 3}}) + "\n")
    with pytest.raises(UserError, match=r"expert_samples.jsonl:1: observation is not"):
        ds.expert_samples(f)


def test_split_holds_out_by_hash_and_drops_repeats() -> None:
    samples = ds.incident_samples(60, 5, [])
    train, held = ds.split(samples + samples[:5], 20)
    assert len(train) + len(held) == len({s.prompt.sha256 for s in samples})
    assert held and all(s.heldout_rank < 20 for s in held)


def test_rewards() -> None:
    outcomes = {"ETWT": 10.0, "ELWL": 40.0, "NTST": 30.0, "NLSL": 50.0}
    assert outcome_score(outcomes, "ETWT") == 1.0 and outcome_score(outcomes, "NLSL") == 0.0
    assert outcome_score(outcomes, "NTST") == pytest.approx(0.5)
    assert outcome_score(outcomes, None) == 0.0
    good = [{"role": "assistant", "content": "<think>ETWT has most</think>\n\\boxed{ETWT}"}]
    bad = [{"role": "assistant", "content": "I choose the east"}]
    assert legal_answer([good, bad]) == [1.0, 0.0]
    assert traffic_outcome([good, bad, good], outcomes=[json.dumps(outcomes), json.dumps(outcomes), ""]) == \
        [1.0, 0.0, None]
    assert accepted_action([good, good], accepted=[["NTST"], []]) == [0.0, None]


def test_card_calls_a_model_that_controls_worse_than_max_pressure_not_usable() -> None:
    from planner.training.card import usability
    from planner.training.heldout import control_against_max_pressure
    outcomes = json.dumps({"ETWT": 10.0, "ELWL": 40.0, "NTST": 30.0, "NLSL": 50.0})
    rows = [{"outcomes": outcomes, "max_pressure": "NTST"}, {"outcomes": outcomes, "max_pressure": "ETWT"},
            {"outcomes": "", "accepted": ["ETWT"]}]             # an incident prompt: no outcome to compare
    worse = control_against_max_pressure(rows, ["NLSL", "ELWL", "ETWT"])
    assert worse["n"] == 2 and worse["model_score"] == pytest.approx((0.0 + 0.25) / 2)
    assert worse["max_pressure_score"] == pytest.approx(0.75) and worse["max_pressure_regret_veh_s"] == 10.0
    ok, why = usability({"fallback_rate": 0.0, "control": worse}, force=False)
    assert not ok and "leave more queue than max-pressure's" in why
    assert usability({"fallback_rate": 0.0, "control": worse}, force=True)[0]
    # worse by either measure is worse: a better mean score with more vehicle-seconds of queue is refused
    mixed = {**worse, "model_score": 0.9, "model_regret_veh_s": 12.0}
    assert not usability({"fallback_rate": 0.0, "control": mixed}, force=False)[0]
    # a fallback runs max-pressure's phase, so it scores as max-pressure does
    better = control_against_max_pressure(rows, ["ETWT", None, "ETWT"])
    assert better["model_score"] == 1.0
    assert usability({"fallback_rate": 0.05, "control": better}, force=False)[0]
    # no rollout prompt held out (or a dataset without the max-pressure phase): not shown to control well
    assert control_against_max_pressure(rows[2:], ["ETWT"])["n"] == 0
    assert not usability({"fallback_rate": 0.0, "control": {"n": 0, "model_score": None}}, force=False)[0]


def test_teacher_explores_between_labels_with_its_own_seed(sample_network) -> None:
    import random

    from planner.policies.max_pressure import max_pressure_phase
    from planner.training.incident_prompts import random_observation
    from planner.training.teacher import LookaheadTeacher
    rng = random.Random(3)
    states = [random_observation(rng, "B1") for _ in range(40)]    # before label_from_s: none is labelled

    def phases(explore: float, seed: int) -> list[str]:
        teacher = LookaheadTeacher(sample_network, label_from_s=1e9, explore=explore, seed=seed)
        return [d.phase for d in teacher.decide(states)]

    assert phases(0.0, 1) == [max_pressure_phase(o) for o in states]
    explored = phases(1.0, 1)
    assert explored == phases(1.0, 1) and explored != phases(1.0, 2)     # seeded, so a dataset rebuilds the same
    assert explored != [max_pressure_phase(o) for o in states] and set(explored) == set(PROMPT_PHASES)


def test_training_demand_is_the_busiest_day_of_the_last_week(sample_network) -> None:
    from pipeline.district import load_district
    from pipeline.history import partition_dates, read_counts
    from planner.training.design_hours import busiest_recent_day
    district = load_district()
    dates = partition_dates(district.history_dir)[-7:]
    day, counts = busiest_recent_day(district, sample_network)
    totals = {d: read_counts(district.history_dir, sample_network, d, d)["count"].sum() for d in dates}
    assert totals[day] == max(totals.values()) and day != dates[-1]      # the sample's last day is a quiet Sunday
    assert counts["count"].sum() == totals[day]
