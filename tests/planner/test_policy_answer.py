"""Answer parsing: the last \\boxed{} phase, <think> text, and everything that must fall back."""

from __future__ import annotations

import pytest

from planner.control.answer import MAX_ANSWER_CHARS, MAX_REASONING_CHARS, parse_answer
from planner.control.observation import DirectionCounts, Observation, PhaseObservation
from planner.policies.llm import Generation, LLMPolicy, Sampling


def paper_observation() -> Observation:
    c = DirectionCounts
    phases = {p: PhaseObservation(p, apps, (c(q, 0, 0, 0), c(0, 0, 0, 0)), q)
              for p, apps, q in (("ETWT", ("E", "W"), 3), ("ELWL", ("E", "W"), 1),
                                 ("NTST", ("N", "S"), 0), ("NLSL", ("N", "S"), 1))}
    return Observation("B0", 120.0, phases)


def test_well_formed_answer():
    a = parse_answer("<think>East has 3 queued.</think> \\boxed{ETWT}")
    assert (a.phase, a.reasoning, a.error) == ("ETWT", "East has 3 queued.", "")


@pytest.mark.parametrize("text,phase", [
    ("<think>maybe \\boxed{NTST}?</think>\\boxed{NLSL}", "NLSL"),       # the last box counts
    ("\\boxed{ elwl }", "ELWL"),                                        # spaces and case
    ("<think>x</think>\\boxed{\\text{NTST}}", "NTST"),                  # LaTeX text wrapper
    ("no think at all \\boxed{ETWT}", "ETWT"),
])
def test_accepted_variants(text, phase):
    assert parse_answer(text).phase == phase


@pytest.mark.parametrize("text,why", [
    ("", "empty"),
    ("   ", "empty"),
    ("<think>I pick ETWT</think> ETWT", "no \\boxed"),
    ("\\boxed{NSTS}", "illegal phase"),
    ("\\boxed{ETWT or NTST}", "illegal phase"),
    ("\\boxed{ETWT, NTST}", "illegal phase"),
    ("\\boxed{<b>ETWT</b>}", "illegal phase"),
    ("\\boxed{}", "illegal phase"),
    ("<think>" + "a" * 10_000 + "</think>\\boxed{ETWT}", "over"),
    ("\\boxed{ETWT" + "}" * 3, ""),   # stray braces after a legal box are harmless
])
def test_unusable_answers(text, why):
    a = parse_answer(text)
    if why:
        assert a.phase is None and why in a.error
    else:
        assert a.phase == "ETWT"


def test_reasoning_is_plain_and_bounded():
    a = parse_answer("<think><script>alert(1)</script>Queue \x07east " + "x" * 5000 + "</think>\\boxed{ETWT}")
    assert a.phase == "ETWT" and "<script>" not in a.reasoning and "\x07" not in a.reasoning
    assert len(a.reasoning) <= MAX_REASONING_CHARS
    assert len(parse_answer("y" * (MAX_ANSWER_CHARS + 1)).reasoning) <= MAX_REASONING_CHARS


def test_messages_after_the_answer_only_to_allowed_neighbours():
    text = ("<think>t</think>\\boxed{ETWT}\n<message to=\"C0\">Platoon of 12 heading east.</message>"
            "<message to=\"Z9\">not a neighbour</message>")
    a = parse_answer(text, "B0", ("A0", "C0"), 30.0)
    assert [(m.sender, m.recipient, m.text, m.time_s) for m in a.messages] == \
        [("B0", "C0", "Platoon of 12 heading east.", 30.0)]
    assert parse_answer('<message to="C0">early</message>\\boxed{ETWT}', "B0", ("C0",)).messages == []


class _Canned:
    """A generator that returns fixed texts: exercises the policy's fallback accounting."""

    def __init__(self, texts):
        self.texts = texts

    def generate(self, prompts):
        return [Generation(t, len(t.split()), "stop") for t in self.texts[: len(prompts)]]

    def identity(self):
        return {"policy": "llm", "backend": "canned", "model": "canned", "sampling": Sampling().__dict__}


def test_llm_policy_falls_back_to_max_pressure_and_says_why():
    obs = [paper_observation(), paper_observation()]
    # two identical prompts with different canned answers: the decision cache is off to see both
    d = LLMPolicy(_Canned(["<think>ok</think>\\boxed{NLSL}", "I cannot decide."]), cache=False).decide(obs, [[], []])
    assert (d[0].phase, d[0].fallback) == ("NLSL", False)
    assert (d[1].phase, d[1].fallback) == ("ETWT", True)      # ETWT has the largest pressure
    assert "no \\boxed" in d[1].fallback_reason
    assert d[0].prompt_sha256 == d[1].prompt_sha256 != ""
