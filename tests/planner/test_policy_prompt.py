"""The paper's prompt template, rendered from an observation."""

from __future__ import annotations

from planner.control.messaging import Message
from planner.control.observation import DirectionCounts, Observation, PhaseObservation
from planner.control.prompt import FORMAT, SYSTEM, build_prompt, observation_text


def paper_observation(**kw) -> Observation:
    """The numbers of the paper's appendix example (with North/South where the paper misprints)."""
    c = DirectionCounts
    phases = {
        "ETWT": PhaseObservation("ETWT", ("E", "W"), (c(2, 0, 1, 1), c(1, 0, 0, 2)), 3),
        "ELWL": PhaseObservation("ELWL", ("E", "W"), (c(0, 0, 3, 1), c(1, 0, 0, 0)), 1),
        "NTST": PhaseObservation("NTST", ("N", "S"), (c(0, 0, 1, 1), c(0, 0, 0, 1)), 0),
        "NLSL": PhaseObservation("NLSL", ("N", "S"), (c(1, 0, 0, 1), c(0, 0, 0, 0)), 1),
    }
    return Observation("B0", 120.0, phases, **kw)


def test_observation_blocks_match_the_paper():
    text = observation_text(paper_observation())
    assert text.split("\n\n")[0] == (
        "Signal: ETWT\n"
        "Allowed lanes: Eastern and western through lanes\n"
        "- Early queued: 2 (East), 1 (West), 3 (Total)\n"
        "- Segment 1: 0 (East), 0 (West), 0 (Total)\n"
        "- Segment 2: 1 (East), 0 (West), 1 (Total)\n"
        "- Segment 3: 1 (East), 2 (West), 3 (Total)")
    assert [b.splitlines()[0] for b in text.split("\n\n")] == [
        "Signal: ETWT", "Signal: ELWL", "Signal: NTST", "Signal: NLSL"]
    assert "Allowed lanes: North and south left lanes\n- Early queued: 1 (North), 0 (South), 1 (Total)" in text


def test_prompt_sections_in_the_paper_order():
    p = build_prompt(paper_observation())
    assert p.system == SYSTEM == "You are a helpful traffic control agent."
    assert p.user.startswith("Task Description: The crossroad connects two roads: north-south and east-west")
    assert p.user.index("Structured Traffic Observation:") < p.user.index("Format Instruction:")
    assert p.user.endswith(FORMAT)
    assert "Incident Information" not in p.user and "Messages from Neighbours" not in p.user
    assert "\\boxed{}" in FORMAT and "<think>...</think>" in FORMAT


def test_incident_and_messages_and_how_to_reply():
    obs = paper_observation(incident="A traffic accident in the eastbound lane is causing significant congestion.",
                            neighbours=("A0", "C0"))
    p = build_prompt(obs, [Message("A0", "B0", "Heavy platoon heading east.")])
    u = p.user
    assert u.index("Structured Traffic Observation") < u.index("Incident Information: A traffic accident") \
        < u.index("Messages from Neighbours:\n- From A0: Heavy platoon heading east.") < u.index("Format Instruction")
    assert u.endswith('as <message to="ID">text</message>, with ID one of them or all.')
    assert p.recipients == ("A0", "C0")
    assert build_prompt(obs, allow_messages=False).recipients == ()


def test_prompt_hash_changes_with_content():
    a, b = build_prompt(paper_observation()), build_prompt(paper_observation(incident="x"))
    assert len(a.sha256) == 64 and a.sha256 != b.sha256
    assert a.sha256 == build_prompt(paper_observation()).sha256
