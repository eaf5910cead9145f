"""The rule policy reads the incident's category from the text and serves what it implies.

Texts here are written for the test, not taken from the evaluation sets in data/incidents/.
"""

from __future__ import annotations

from dataclasses import replace

import pytest
from conftest import t_junction  # at import, as every test module does: a fixture runs after other conftests load

from planner.incident.examples import DEFAULT_EVAL_OBSERVATION
from planner.incident.rules import IncidentRulePolicy, read_incident, rule_decision
from planner.incident.snapshot import observation_from_entry


def obs(text: str, entry: dict = DEFAULT_EVAL_OBSERVATION):
    return replace(observation_from_entry("B0", entry, 0.0, "B0"), incident=text)


@pytest.mark.parametrize("text, category, road, phase", [
    # blocked lane or leg: the crossing road is served
    ("A lorry has broken down in the northbound lane.", "blocked lane", "EW", "ETWT"),
    ("Utility crew working in the eastbound lanes.", "blocked lane", "NS", "NTST"),
    ("The west approach is closed for resurfacing, lane closure in place.", "blocked lane", "NS", "NTST"),
    # congestion or a surge on a movement: that movement is served
    ("Queue spilling back from the southbound approach into the previous junction.", "congestion", "NS", "NTST"),
    ("Heavy westbound traffic after the football match.", "congestion", "EW", "ETWT"),
    ("Long queues in the northbound left-turn lane.", "congestion", "NS", "NLSL"),
    # emergency vehicles: their path
    ("An ambulance is approaching from the north with sirens on.", "emergency vehicle", "NS", "NTST"),
    ("Fire engine heading east towards the depot.", "emergency vehicle", "EW", "ETWT"),
    # pedestrians in the way: the crossing road; waiting to cross along a road: that road
    ("An elderly pedestrian fell in the southbound crosswalk.", "pedestrians", "EW", "ETWT"),
    ("Many students waiting to cross from the east to the west side.", "pedestrians", "EW", "ETWT"),
    # events along a road: its path
    ("A charity parade moves along the southbound lanes.", "procession", "NS", "NTST"),
])
def test_categories_and_the_phase_they_imply(text, category, road, phase):
    reading = read_incident(text)
    assert (reading.category, reading.road) == (category, road), reading
    d, _ = rule_decision(obs(text))
    assert d.phase == phase and category in d.reasoning


def test_the_observation_chooses_within_the_served_road():
    heavy_left = {"approaches": {**DEFAULT_EVAL_OBSERVATION["approaches"],
                                 "E": {"T": {"queued": 1, "segments": [0, 0, 0]},
                                       "L": {"queued": 14, "segments": [2, 1, 0]}},
                                 "W": {"T": {"queued": 1, "segments": [0, 0, 0]},
                                       "L": {"queued": 9, "segments": [1, 0, 0]}}}}
    d, reading = rule_decision(obs("A bus broke down in the southbound lane.", heavy_left))
    assert reading.road == "EW" and d.phase == "ELWL" and "pressure" in d.reasoning


@pytest.mark.parametrize("text", ["Something odd near the junction.", "Crash reported somewhere nearby.",
                                  "Crashes in the eastbound and the northbound lanes."])
def test_without_a_category_or_one_road_the_observation_alone_decides(text):
    d, reading = rule_decision(obs(text))
    assert reading.road is None and d.phase == "ETWT"          # the default state's max-pressure phase
    assert "max pressure" in d.reasoning


def test_rule_policy_beats_max_pressure_on_a_crafted_set():
    texts = {"A van is stalled in the westbound lane.": "NTST",
             "Police car approaching from the south, lights flashing.": "NTST",
             "Traffic is backed up on the northbound approach.": "NTST",
             "A crowd is blocking the eastbound crosswalk.": "NTST"}
    decisions = IncidentRulePolicy().decide([obs(t) for t in texts], [[] for _ in texts])
    assert [d.phase for d in decisions] == list(texts.values())   # max-pressure answers ETWT to all four


@pytest.mark.parametrize("text, category, road, phase", [
    # a queue, a spill-back out of a turn pocket, a surge on a movement: serve that movement
    ("The southbound queue stretches back two blocks.", "congestion", "NS", "NTST"),
    ("Left-turners on the northbound approach spill back out of the turn pocket into the through lane.",
     "congestion", "NS", "NLSL"),
    ("Eastbound right-turn traffic is overflowing from the right-turn bay.", "congestion", "EW", "ETWT"),
    ("A surge of westbound left-turn traffic after the concert.", "congestion", "EW", "ELWL"),
    ("Tailback on the eastbound approach past the petrol station.", "congestion", "EW", "ETWT"),
    # a road closed in both directions: serve the other road
    ("The north-south road is closed in both directions for a water main repair.", "road closed", "EW", "ETWT"),
    ("Elm Street east of the junction is closed in both directions after a gas leak.", "road closed", "NS", "NTST"),
    ("Northbound and southbound lanes are shut in both directions; traffic is backing up.", "road closed", "EW",
     "ETWT"),
])
def test_queues_spill_backs_surges_and_closures(text, category, road, phase):
    reading = read_incident(text)
    assert (reading.category, reading.road) == (category, road), reading
    d, _ = rule_decision(obs(text))
    assert d.phase == phase, d.reasoning
    if category == "road closed":
        assert set(reading.stopped) == ({"N", "S"} if road == "EW" else {"E", "W"})
        assert "closed in both directions" in d.reasoning


def test_a_queue_is_no_longer_read_as_a_blocked_lane():
    """'two blocks' is a distance: the queue is served, not the crossing road."""
    reading = read_incident("The southbound queue stretches back two blocks.")
    assert reading.category == "congestion" and not reading.stopped and reading.approaches == ("N",)


@pytest.fixture(scope="module")
def tee(tmp_path_factory):
    from pipeline.network import load_network
    from planner.control.phases import phase_list
    return phase_list(load_network(t_junction(tmp_path_factory.mktemp("tee"))), "C")


def _tee_obs(pl, text: str):
    cell = {"queued": 3, "segments": [1, 0, 0]}
    entry = {"approaches": {side: {m: cell for m in "TLRU"} for side in "EWS"}}
    return replace(observation_from_entry("C", entry, 0.0, "C", pl), incident=text)


@pytest.mark.parametrize("text, side", [
    ("The northbound queue stretches back two blocks.", "S"),          # the stem: its own phase, no through
    ("A truck has broken down in the westbound lane.", "S"),            # the east leg blocked: the other road
    ("The east-west road is closed in both directions.", "S"),          # the main road closed: the stem
    ("A surge of eastbound traffic from the stadium.", "W"),
    ("Left-turners on the westbound approach spill back out of the turn pocket.", "E"),
])
def test_the_rules_map_the_text_onto_a_t_junctions_own_phases(tee, text, side):
    o = _tee_obs(tee, text)
    assert o.phase_names == ("P0", "P1", "P2")
    d, _ = rule_decision(o)
    assert tee.phase(d.phase).sides == (side,), (d.phase, d.reasoning)
    assert "max pressure" not in d.reasoning


def test_an_approach_the_t_junction_does_not_have_falls_back_with_the_reason(tee):
    d, reading = rule_decision(_tee_obs(tee, "An ambulance is approaching from the north."))
    assert reading.road == "NS" and d.phase in tee.names
    assert "no phase of this signal does that (P0, P1, P2)" in d.reasoning and "max pressure" in d.reasoning
