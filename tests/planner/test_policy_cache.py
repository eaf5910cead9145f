"""The decision cache: an identical prompt under greedy decoding is answered without generating again."""

from __future__ import annotations

from dataclasses import replace

from planner.control.observation import DirectionCounts, Observation, PhaseObservation
from planner.policies.llm import DecisionCache, Generation, LLMPolicy, Sampling


def observation(queued_east: int, iid: str = "B0") -> Observation:
    c = DirectionCounts
    phases = {p: PhaseObservation(p, apps, (c(q, 0, 0, 0), c(0, 0, 0, 0)), q)
              for p, apps, q in (("ETWT", ("E", "W"), queued_east), ("ELWL", ("E", "W"), 1),
                                 ("NTST", ("N", "S"), 2), ("NLSL", ("N", "S"), 1))}
    return Observation(iid, 60.0, phases, "ETWT")


class _Counting:
    """A generator that answers NTST and counts the prompts it was really asked."""

    def __init__(self, temperature: float = 0.0):
        self.asked = 0
        self.sampling = Sampling(temperature=temperature)

    def generate(self, prompts):
        self.asked += len(prompts)
        return [Generation("<think>north-south queue</think>\\boxed{NTST}", 9, "stop") for _ in prompts]

    def identity(self):
        return {"policy": "llm", "backend": "counting", "model": "counting", "sampling": self.sampling.__dict__}


def test_identical_prompts_are_generated_once_and_hits_counted():
    gen = _Counting()
    policy = LLMPolicy(gen)
    first = policy.decide([observation(3), observation(3), observation(5)], [[], [], []])
    assert gen.asked == 2                                        # the in-batch repeat is not generated
    assert [d.cached for d in first] == [False, True, False]
    again = policy.decide([observation(5), observation(7)], [[], []])
    assert gen.asked == 3 and [d.cached for d in again] == [True, False]
    assert all(d.phase == "NTST" and not d.fallback for d in first + again)
    assert policy.cache_stats() == {"enabled": True, "lookups": 5, "hits": 2, "hit_rate": 0.4}


def test_an_incident_or_a_message_changes_the_prompt_so_it_is_not_a_hit():
    gen = _Counting()
    policy = LLMPolicy(gen)
    policy.decide([observation(3)], [[]])
    d = policy.decide([replace(observation(3), incident="a crash blocks the eastbound lane")], [[]])
    assert not d[0].cached and gen.asked == 2


def test_sampled_decoding_is_never_cached():
    gen = _Counting(temperature=0.7)
    policy = LLMPolicy(gen)
    policy.decide([observation(3), observation(3)], [[], []])
    assert gen.asked == 2 and policy.cache_stats()["enabled"] is False


def test_cache_is_bounded_least_recently_used_first():
    cache = DecisionCache(max_entries=2)
    for k in "abc":
        cache.put(k, Generation(k, 1))
    assert cache.get("a") is None and cache.get("c").text == "c"
    assert cache.stats() == {"lookups": 2, "hits": 1, "hit_rate": 0.5}
