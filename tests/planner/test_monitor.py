"""The conflict monitor: its program checks on a two-link junction, and the planner's greens on real junctions."""

from __future__ import annotations

import os
from pathlib import Path

import pytest

from pipeline.district import SignalSettings
from pipeline.network import PHASES, load_network, network_conflicts
from planner.judge.monitor import SignalConflicts, Step, check_program, clearances, concurrent_conflicts

SIG = SignalSettings(min_cycle_s=40, max_cycle_s=120, min_green_s=7, yellow_s=3, all_red_s=2)
FOES = SignalConflicts("J", 2, frozenset({(0, 1)}), frozenset({(1, 0)}), ("N T", "E L"))


def _program(*phases: tuple[float, str]) -> list[Step]:
    return [Step(d, s, f"p{k}") for k, (d, s) in enumerate(phases)]


GOOD = [(20, "Gr"), (3, "yr"), (2, "rr"), (20, "rG"), (3, "ry"), (2, "rr")]


def test_a_safe_program_passes() -> None:
    assert check_program("J", "x", 0, _program(*GOOD), FOES, SIG) == []


@pytest.mark.parametrize("phases, offset, message", [
    ([(20, "GG")] + GOOD[1:], 0, "link 0 (N T) and link 1 (E L) conflict and are green together (G/G)"),
    ([(20, "Gr"), (1, "yr")] + GOOD[2:], 0, "green ends with 1 s of yellow, the district sets 3 s"),
    ([(20, "Gr"), (3, "rr")] + GOOD[2:], 0, "green ends with 0 s of yellow"),
    ([(20, "Gr"), (3, "yr")] + GOOD[3:], 0, "turns green 0 s after its foe link 0 (N T) turned red"),
    ([(5, "Gr")] + GOOD[1:], 0, "link 0 (N T) green 5 s, below the minimum 7 s"),
    ([(20, "Gr"), (3, "yr"), (2, "Gr")] + GOOD[3:], 0, "goes from yellow back to green without red"),
    (GOOD, 50, "offset 50 s outside the cycle"),
    ([(100, "Gr")] + GOOD[1:], 0, "cycle 130 s outside the district's 40-120 s"),
    ([(20, "G")] + GOOD[1:], 0, "state has 1 signals, the junction has 2 links"),
])
def test_each_fault_is_named(phases, offset: float, message: str) -> None:
    faults = check_program("J", "x", offset, _program(*phases), FOES, SIG)
    assert any(message in f for f in faults), faults


def test_an_actuated_green_is_judged_at_its_shortest_and_its_cycle_at_its_longest() -> None:
    ok = [Step(20, "Gr", "p0", 7, 40), *_program(*GOOD[1:])]
    assert check_program("J", "x", 0, ok, FOES, SIG) == []
    short = [Step(20, "Gr", "p0", 5, 40), *_program(*GOOD[1:])]
    assert any("green 5 s, below the minimum 7 s" in f for f in check_program("J", "x", 0, short, FOES, SIG))
    long = [Step(20, "Gr", "p0", 7, 100), *_program(*GOOD[1:])]
    assert any("every green at its maximum makes a 130 s cycle" in f
               for f in check_program("J", "x", 0, long, FOES, SIG))


def test_a_plan_may_clear_as_briefly_as_the_street_does_and_no_more_briefly() -> None:
    # the street runs its foes 1 s apart and a 2 s yellow (a published program, shorter than the district's)
    street = clearances(_program((20, "Gr"), (2, "yr"), (1, "rr"), (20, "rG"), (2, "ry"), (1, "rr")), FOES)
    same = _program((30, "Gr"), (2, "yr"), (1, "rr"), (25, "rG"), (2, "ry"), (1, "rr"))
    assert check_program("J", "x", 0, same, FOES, SIG, street) == []
    faults = check_program("J", "x", 0, same, FOES, SIG)     # held to the district without the street's
    assert any("below the all-red of 2 s" in f for f in faults) and any("the district sets 3 s" in f for f in faults)
    shorter = _program((30, "Gr"), (2, "yr"), (25, "rG"), (2, "ry"), (1, "rr"))
    assert any("turns green 0 s after its foe link 0 (N T) turned red, below the all-red of 1 s" in f
               for f in check_program("J", "x", 0, shorter, FOES, SIG, street))


def test_a_yellow_back_to_green_the_street_runs_is_its_own_and_no_other_link_s() -> None:
    """cologne3's signal 360082 ends its cycle with link 7 yellow, then green again in its first
    phase; a plan that keeps that change interval is not refused for it, a plan that does the same
    to another link is."""
    street = clearances(_program((20, "Gr"), (3, "yr"), (2, "Gr"), (20, "rG"), (3, "ry"), (2, "rr")), FOES)
    same = _program((25, "Gr"), (3, "yr"), (2, "Gr"), (25, "rG"), (3, "ry"), (2, "rr"))
    assert not any("back to green" in f for f in check_program("J", "x", 0, same, FOES, SIG, street))
    other = _program((25, "Gr"), (3, "yr"), (2, "rr"), (25, "rG"), (3, "ry"), (2, "rG"))
    assert any("link 1 (E L) goes from yellow back to green" in f
               for f in check_program("J", "x", 0, other, FOES, SIG, street))


def test_foes_the_street_gives_green_together_are_its_own_and_no_others() -> None:
    together = _program((20, "GG"), (3, "yy"), (2, "rr"), (20, "rr"), (3, "rr"), (2, "rr"))
    street = clearances(together, FOES)
    assert not any("green together" in f for f in check_program("J", "x", 0, together, FOES, SIG, street))
    assert any("green together" in f for f in check_program("J", "x", 0, together, FOES, SIG))
    three = SignalConflicts("J", 3, frozenset({(0, 1), (0, 2)}), frozenset(), ("a", "b", "c"))
    own = clearances(_program((20, "GGr"), (3, "yyr"), (2, "rrr"), (20, "rrG"), (3, "rry"), (2, "rrr")), three)
    other = _program((20, "GrG"), (3, "yry"), (2, "rrr"), (20, "rGr"), (3, "ryr"), (2, "rrr"))
    assert any("link 0 (a) and link 2 (c) conflict" in f for f in check_program("J", "x", 0, other, three, SIG, own))


def test_a_change_over_a_skipped_green_is_not_part_of_the_cycle() -> None:
    # p0 -> p1 -> p2 in sequence, or p0 straight to p2 through its own change when p1 is not called
    steps = [Step(20, "Grr", "A"), Step(3, "yrr", "A:y"), Step(2, "rrr", "A:r"), Step(10, "rGr", "B"),
             Step(3, "ryr", "B:y"), Step(2, "rrr", "B:r"), Step(20, "rrG", "C"), Step(3, "rry", "C:y"),
             Step(2, "rrr", "C:r"), Step(3, "yrr", "A>C:y"), Step(2, "rrr", "A>C:r")]
    three = SignalConflicts("J", 3, frozenset({(0, 1), (0, 2), (1, 2)}), frozenset(), ("a", "b", "c"))
    assert check_program("J", "x", 0, steps, three, SIG) == []   # a 65 s cycle, not 70 s
    short = [*steps[:-2], Step(1, "yrr", "A>C:y"), steps[-1]]
    assert any("'A>C:y': a change over skipped greens of 1 s of yellow" in f
               for f in check_program("J", "x", 0, short, three, SIG))


def test_a_change_over_a_skipped_green_holds_the_all_red_and_never_turns_yellow_back_to_green() -> None:
    base = [Step(20, "GrG", "A"), Step(3, "yry", "A:y"), Step(2, "rrr", "A:r"), Step(10, "rGr", "B"),
            Step(3, "ryr", "B:y"), Step(2, "rrr", "B:r"), Step(20, "rrG", "C"), Step(3, "rry", "C:y"),
            Step(2, "rrr", "C:r")]
    two = SignalConflicts("J", 3, frozenset({(0, 1), (1, 2)}), frozenset(), ("a", "b", "c"))
    assert check_program("J", "x", 0, base, two, SIG) == []
    # A passes over B to C: link 0 ends, and link 2 carries on (no foe of 0 starts), so no red is due
    assert check_program("J", "x", 0, [*base, Step(3, "yrG", "A>C:y")], two, SIG) == []
    # C passes over A to B: link 1 (a foe of 2) starts as the yellow ends
    faults = check_program("J", "x", 0, [*base, Step(3, "rry", "C>B:y")], two, SIG)
    assert faults == ["J program x phase 'C>B': link 1 (b) turns green 0 s after its foe link 2 (c) turned red, "
                      "below the all-red of 2 s"]
    assert check_program("J", "x", 0, [*base, Step(3, "rry", "C>B:y"), Step(2, "rrr", "C>B:r")], two, SIG) == []
    # a green straight to red, and a yellow that turns green again in the target
    assert any("link 2 (c) goes from green to red without yellow" in f
               for f in check_program("J", "x", 0, [*base, Step(2, "rrr", "C>B:r")], two, SIG))
    # unless the street itself ends that link's green with no yellow (atlanta_1x5's programs do)
    street = clearances([Step(20, "GrG", "A"), Step(3, "yry", "A:y"), Step(2, "rrr", "A:r"), Step(10, "rGr", "B"),
                         Step(3, "ryr", "B:y"), Step(2, "rrr", "B:r"), Step(20, "rrG", "C"), Step(2, "rrr", "C:r")],
                        two)
    assert street.yellow_s[2] == 0
    assert check_program("J", "x", 0, [*base, Step(2, "rrr", "C>B:r")], two, SIG, street) == []
    assert any("link 0 (a) goes from yellow back to green without red" in f
               for f in check_program("J", "x", 0, [*base, Step(3, "yrG", "A>A:y")], two, SIG))


def test_a_permissive_green_that_yields_is_not_a_conflict() -> None:
    # Link 1 gives way to link 0 (FOES.yields), so g beside G is what SUMO's response allows;
    # the reverse, link 0 permissive beside a protected link 1, is not covered by a yield.
    assert check_program("J", "x", 0, _program((20, "Gg"), (3, "yy"), (2, "rr"), (20, "rG"), (3, "ry"),
                                               (2, "rr")), FOES, SIG) == []
    faults = check_program("J", "x", 0, _program((20, "gG"), (3, "yy"), (2, "rr"), (20, "Gr"), (3, "yr"),
                                                 (2, "rr")), FOES, SIG)
    assert any("conflict and are green together (g/G)" in f for f in faults), faults


def test_unknown_phase_names_are_a_fault_not_a_crash() -> None:
    from pipeline.plan import PeriodProgram, PhaseTiming
    from planner.judge.constraints import violations

    class _Inter:
        id, crossing_m = "J", {}
    prog = PeriodProgram("00:00", "24:00", 60, 0, (PhaseTiming("P2", 55, 3, 2),))
    faults = violations(prog, _Inter(), SIG)
    assert any("P2: not a phase of the plan" in f for f in faults), faults


REPO = Path(__file__).resolve().parents[2]
SAMPLE = REPO / "districts" / "sample"
SHARED = Path(os.environ.get("SIGNALPLAN_SHARED", REPO.parent / "shared"))
HANGZHOU = sorted((SHARED / "data" / "networks").glob("hangzhou_*/*.net.xml"))


@pytest.mark.parametrize("net_file", [SAMPLE / "network.net.xml", *HANGZHOU], ids=lambda p: p.parent.name)
def test_the_four_phase_greens_pass_the_monitor_on_real_junctions(net_file) -> None:
    """Hangzhou's opposing left turns cross: one of them must be a permissive green that yields."""
    network = load_network(net_file)
    conflicts = network_conflicts(str(net_file))
    assert network.intersections
    for inter in network.intersections.values():
        for phase in PHASES:
            state = inter.green_state(phase)
            assert concurrent_conflicts(state, conflicts[inter.tls_id]) == [], (inter.id, phase, state)
            assert state.count("G") + state.count("g") >= 2, (inter.id, phase, state)


def test_crossing_left_turns_keep_one_protected_and_one_permissive() -> None:
    if not HANGZHOU:
        pytest.skip("the public Hangzhou junctions are not in ../shared/data/networks")
    inter = next(iter(load_network(HANGZHOU[0]).intersections.values()))
    state = inter.green_state("ELWL")
    lefts = [lk.index for lk in inter.links if lk.movement == "L" and lk.approach in "EW"]
    assert {state[i] for i in lefts} == {"G", "g"}
    # a left that gives way to nothing green in its phase stays protected
    assert all(state[i] == "G" for i in lefts if not any(a == i and b in lefts for a, b in inter.yields))
