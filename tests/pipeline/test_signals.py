"""Signals of any shape read as they are (U-turns, T-junctions, crossings) and written back on their own phases."""

from __future__ import annotations

from pathlib import Path

import pytest

from pipeline.district import SignalSettings
from pipeline.network import load_network
from pipeline.plan import IntersectionPlan, Plan
from pipeline.signals import phase_groups
from pipeline.sumo import run_binary
from pipeline.sumo.programs import additional_to_periods, plan_to_additional
from pipeline.sumo.simulation import run_fixed_time
from planner.design.retiming import incumbent_program, min_greens, program, violations


@pytest.fixture(scope="module")
def real_net(tmp_path_factory) -> Path:
    """A 3x2 grid as netconvert builds real ones: U-turn links, corner T-junctions, crosswalks."""
    d = tmp_path_factory.mktemp("real")
    net = d / "real.net.xml"
    run_binary("netgenerate", ["--grid", "--grid.x-number", "3", "--grid.y-number", "2", "--grid.length", "200",
                               "--default-junction-type", "traffic_light", "-L", "2",
                               "--sidewalks.guess", "--crossings.guess", "-o", str(net)])
    return net


def test_every_signal_is_read_whatever_its_shape(real_net):
    network = load_network(real_net)
    signals = network.signals
    assert len(signals) == 6
    # the four-phase reading refuses these (U-turns, three legs); the signal reading keeps every link
    assert network.skipped and set(network.skipped) <= set(signals)
    assert any(lk.direction == "t" for s in signals.values() for lk in s.links)
    assert any(lk.crossing_m > 0 for s in signals.values() for lk in s.links)
    for sig in signals.values():
        assert sig.groups and sum(g.green_s + g.yellow_s + g.all_red_s for g in sig.groups) == sig.cycle_s
        assert all(len(g.green_state) == sig.n_links for g in sig.groups)


def test_a_program_that_opens_with_its_change_interval_is_rotated_not_lost():
    groups, offset = phase_groups([("yyrr", 3), ("GGrr", 30), ("rrGG", 20), ("rryy", 3)], offset_s=0)
    assert [(g.green_state, g.green_s, g.change) for g in groups] == [
        ("GGrr", 30, ()), ("rrGG", 20, (("rryy", 3), ("yyrr", 3)))]
    assert offset == 3


def test_plan_on_the_incumbent_phases_keeps_states_and_sumo_runs_it(real_net, tmp_path):
    network = load_network(real_net)
    settings = SignalSettings()
    programs = {}
    for sid, sig in network.signals.items():
        inc = incumbent_program(sig, "00:00", "24:00")
        prog = program(sig, "00:00", "24:00", {g.name: 2 * g.green_s for g in sig.groups}, settings, cycle_s=70)
        assert prog.cycle_s == 70 and violations(prog, sig, settings) == []
        assert [p.name for p in prog.phases] == [p.name for p in inc.phases]
        assert all(p.green_s >= min_greens(sig, settings)[p.name] for p in prog.phases)
        programs[sid] = (prog,)
    plan = Plan(district="real", target_date="2000-01-01", name="retimed", inputs={}, policy={},
                intersections=tuple(IntersectionPlan(s, ps) for s, ps in sorted(programs.items())))
    add = plan_to_additional(plan, network, tmp_path / "plan.add.xml", timezone="UTC")
    back = additional_to_periods(add, network)
    assert {s: tuple(ps) for s, ps in back.items()} == programs
    text = add.read_text()
    for sig in network.signals.values():   # every incumbent state, U-turns and crosswalks included
        for g in sig.groups:
            assert f'state="{g.green_state}"' in text
    from pipeline.sumo import run_tool
    routes = tmp_path / "r.rou.xml"
    run_tool("randomTrips.py", ["-n", str(real_net), "-r", str(routes), "-o", str(tmp_path / "t.xml"), "-e", "300",
                                "-p", "2", "--validate", "--seed", "3"])
    res = run_fixed_time(network, routes, [add], 0, 400, 1)
    assert res.network.vehicles_loaded > 50 and res.network.teleports == 0
    assert {a.intersection_id for a in res.approaches} >= set(network.skipped)


def test_a_short_incumbent_phase_is_its_own_minimum_and_crosswalks_raise_it(real_net):
    network = load_network(real_net)
    settings = SignalSettings(min_green_s=7)
    for sig in network.signals.values():
        mins = min_greens(sig, settings)
        for g in sig.groups:
            assert mins[g.name] >= min(7, g.green_s)
            if sig.crossing_time_m(g):
                assert mins[g.name] >= settings.pedestrian_walk_s


def test_a_phase_is_left_out_only_where_every_movement_keeps_a_green_and_no_green_ends_abruptly():
    from pipeline.signals import Signal
    from planner.design.retiming import can_skip, lean_structures
    # paired phases (N+S through, E+W through) and single-approach phases that repeat them
    groups, _ = phase_groups([("GGrr", 20), ("rrrr", 3), ("rrGG", 20), ("rrrr", 3),
                              ("Grrr", 10), ("rrrr", 3), ("rGrr", 5), ("rrrr", 3)])
    sig = Signal("J", ("J",), 0, 0, [], groups, 0)
    settings = SignalSettings()
    assert can_skip(sig, frozenset({"P2", "P3"}), settings) and not can_skip(sig, frozenset({"P0", "P2"}), settings)
    assert lean_structures(sig, {"P0": 20, "P1": 20, "P2": 10, "P3": 5}, settings)[0] == {"P2", "P3"}
    assert not can_skip(sig, frozenset({"P1", "P2", "P3"}), settings)   # never down to one phase
    prog = program(sig, "00:00", "24:00", {"P0": 30, "P1": 20}, SignalSettings(), skip=frozenset({"P2", "P3"}))
    assert [p.name for p in prog.phases] == ["P0", "P1"] and violations(prog, sig, SignalSettings()) == []
    # a green that the next phase does not carry on, with no change interval between: never left out
    abrupt, _ = phase_groups([("GGrr", 20), ("GGGG", 5), ("rrGG", 20), ("rryy", 3)])
    assert not can_skip(Signal("K", ("K",), 0, 0, [], abrupt, 0), frozenset({"P1"}), settings)


def test_a_phase_is_left_out_only_where_the_change_that_now_leads_on_clears_the_foes_it_lets_go():
    from pipeline.signals import Signal
    from planner.design.retiming import can_skip
    # link 0 (a through) and link 3 (the crossing left) are foes; the street runs P0 -> P1 -> P2, each
    # change yellow only, as RESCO's grid4x4 does, so link 3 never starts as link 0 ends
    groups, _ = phase_groups([("GrGr", 20), ("yryr", 3), ("rGrr", 10), ("ryrr", 3), ("rGrG", 20), ("ryry", 3)])
    settings = SignalSettings(all_red_s=2)
    crossing = Signal("X", ("X",), 0, 0, [], groups, 0, foes=frozenset({(0, 3)}))
    # without P1, link 0's yellow leads straight into link 3's green: 0 s of the district's 2 s
    assert not can_skip(crossing, frozenset({"P1"}), settings)
    assert can_skip(Signal("X", ("X",), 0, 0, [], groups, 0), frozenset({"P1"}), settings)   # were they no foes
    # a change that ends with 2 s of red clears them
    cleared, _ = phase_groups([("GrGr", 20), ("yryr", 3), ("rrrr", 2), ("rGrr", 10), ("ryrr", 3), ("rGrG", 20),
                               ("ryry", 3)])
    assert can_skip(Signal("X", ("X",), 0, 0, [], cleared, 0, foes=frozenset({(0, 3)})), frozenset({"P1"}), settings)
    # nor a yellow that turns green again: link 1 ends P0 on yellow and P2 gives it green
    street = [("rrGr", 10), ("rryr", 3), ("rGGG", 20), ("ryyr", 3), ("rrrG", 10), ("rrry", 3)]
    back, _ = phase_groups([("GGrr", 20), ("yyrr", 3), *street])
    assert not can_skip(Signal("X", ("X",), 0, 0, [], back, 0), frozenset({"P1"}), settings)
    red, _ = phase_groups([("GGrr", 20), ("yyrr", 3), ("rrrr", 2), *street])
    assert can_skip(Signal("X", ("X",), 0, 0, [], red, 0), frozenset({"P1"}), settings)


def test_an_incumbent_giving_crossing_throughs_green_together_is_a_conflict(tmp_path):
    import sumolib

    from pipeline.signals import read_signals
    good = tmp_path / "good.net.xml"
    run_binary("netgenerate", ["--grid", "--grid.number", "2", "--grid.length", "200", "--grid.attach-length", "100",
                               "--default-junction-type", "traffic_light", "--no-turnarounds", "true", "-o", str(good)])
    text = good.read_text()
    at = text.index('state="', text.index('<tlLogic id="A0"')) + len('state="')
    width = text.index('"', at) - at
    bad = tmp_path / "bad.net.xml"
    bad.write_text(text[:at] + "G" * width + text[at + width:])   # every link green at once
    for path, expected in ((good, set()), (bad, {"A0"})):
        net = sumolib.net.readNet(str(path), withPrograms=True)
        found = {s for s, sig in read_signals(path).items() if sig.conflicts(net)}
        assert found == expected


def test_an_actuated_incumbent_keeps_its_ranges_and_detectors_and_runs_as_the_street_does(tmp_path):
    """A network whose lights are SUMO's `actuated` type: the incumbent read from it is actuated
    with the street's own minDur/maxDur and detector-gap, and the program written back from that
    reading runs in SUMO exactly as the network's own (same trips, same time loss)."""
    import xml.etree.ElementTree as ET
    net = tmp_path / "act.net.xml"
    run_binary("netgenerate", ["--grid", "--grid.number", "3", "--grid.length", "200", "--grid.attach-length", "0",
                               "--tls.set", "B1", "--tls.default-type", "actuated", "-o", str(net)])
    tree = ET.parse(net)
    tl = tree.getroot().find("tlLogic")
    assert tl is not None and tl.get("type") == "actuated"
    ET.SubElement(tl, "param", key="detector-gap", value="1.5")
    tree.write(net)
    network = load_network(net)
    sig = network.signals["B1"]
    ranged = [g for g in sig.groups if g.green_range_s]
    assert ranged and sig.detector_gap_s == 1.5
    prog = incumbent_program(sig, "00:00", "24:00")
    assert prog.actuated and prog.detectors_ahead_s == 1.5
    assert [(p.min_green_s, p.max_green_s) for p in prog.phases if p.actuated] == [g.green_range_s for g in ranged]
    plan = Plan(district="act", target_date="2026-12-17", name="incumbent", inputs={}, policy={},
                intersections=(IntersectionPlan("B1", (prog,)),))
    add = plan_to_additional(plan, network, tmp_path / "inc.add.xml", timezone="UTC")
    routes = tmp_path / "r.rou.xml"
    routes.write_text('<routes><flow id="we" from="A1B1" to="B1C1" begin="0" end="600" probability="0.2"/>'
                      '<flow id="ns" from="B2B1" to="B1B0" begin="0" end="600" probability="0.05"/></routes>')
    loss = {}
    for name, extra in (("street", []), ("read back", ["-a", str(add)])):
        trips = tmp_path / f"{name.replace(' ', '_')}.xml"
        run_binary("sumo", ["-n", str(net), "-r", str(routes), *extra, "--tripinfo-output", str(trips),
                            "--no-step-log", "--no-warnings", "--seed", "3"])
        loss[name] = sorted(float(t.get("timeLoss", 0)) for t in ET.parse(trips).getroot().iter("tripinfo"))
    assert loss["street"] and loss["read back"] == loss["street"]


def test_the_incumbent_is_the_program_the_additional_files_load_last(real_net, tmp_path):
    from pipeline.errors import UserError
    from pipeline.signals import read_signals
    own = load_network(real_net).signals
    sid, sig = sorted(own.items())[0]
    states = [g.green_state for g in sig.groups]

    def program(prog_id: str, green_s: int) -> str:
        phases = [f'<phase duration="{green_s}" state="{s}"/><phase duration="4" state="{yellow(s)}"/>'
                  for s in states]
        return f'<tlLogic id="{sid}" programID="{prog_id}" offset="5">{"".join(phases)}</tlLogic>'

    def yellow(state: str) -> str:
        return state.replace("G", "y").replace("g", "y")
    first, second = tmp_path / "a.add.xml", tmp_path / "b.add.xml"
    first.write_text(f"<additional>{program('early', 11)}</additional>")
    second.write_text(f"<additional>{program('street', 17)}</additional>")
    loaded = read_signals(real_net, [first, second])
    assert [g.green_s for g in loaded[sid].groups] == [17] * len(states)   # SUMO runs the last one loaded
    assert [g.green_s for g in read_signals(real_net, [second, first])[sid].groups] == [11] * len(states)
    assert {s: x.groups for s, x in loaded.items() if s != sid} == {s: x.groups for s, x in own.items() if s != sid}
    waut = tmp_path / "waut.add.xml"
    waut.write_text(f'<additional><WAUT id="w" refTime="0" startProg="street"><wautSwitch time="3600" to="early"/>'
                    f'</WAUT><wautJunction wautID="w" junctionID="{sid}"/></additional>')
    with pytest.raises(UserError, match="waut.add.xml: WAUT 'w' switches signal programs by time of day"):
        read_signals(real_net, [first, second, waut])


def test_a_network_with_the_scenario_programs_reads_as_the_scenario_runs(real_net, tmp_path):
    from pipeline.signals import read_signals, with_programs
    sid, sig = sorted(load_network(real_net).signals.items())[0]
    # a program of another shape than the net's: its first green twice in the cycle
    phases = "".join(f'<phase duration="{d}" state="{s}"/>' for s, d in
                     [(sig.groups[0].green_state, 13), *sig.groups[0].change,
                      *((g.green_state, 21) for g in sig.groups[1:]), *sig.groups[-1].change,
                      (sig.groups[0].green_state, 9), *sig.groups[0].change])
    add = tmp_path / "street_tls.add.xml"
    add.write_text(f'<additional><tlLogic id="{sid}" type="static" programID="street" offset="3">{phases}'
                   '</tlLogic></additional>')
    street = with_programs(real_net, [add], tmp_path / "street.net.xml")
    assert {s: x.groups for s, x in read_signals(street).items()} == \
        {s: x.groups for s, x in read_signals(real_net, [add]).items()}
    assert len(read_signals(street)[sid].groups) == len(sig.groups) + 1
    # SUMO loads the copy, and the scenario's file after it (the copy keeps the network's program id)
    run_binary("sumo", ["-n", str(street), "-a", str(add), "-e", "1", "--no-step-log"])
    assert with_programs(real_net, [], tmp_path / "none.net.xml") == real_net


@pytest.mark.parametrize("phases, why", [
    ([("rrrr", 30), ("yyyy", 3)], "never shows a green"),
    ([("GGGG", 30), ("gggg", 10)], "every link stays green in every phase"),
    ([("GGrr", 30), ("yyrr", 3), ("rrGG", 0), ("rryy", 3)], "phase P1 runs 0 s"),
    ([("GGrr", 30), ("yyrr", 3), ("rrGG", 20), ("rryy", 3)], None),
])
def test_a_program_with_nothing_to_time_says_why(phases, why):
    from pipeline.signals import Signal
    groups, offset = phase_groups(phases)
    sig = Signal("J", ("J",), 0.0, 0.0, [], groups, offset)
    assert (sig.untimable() is None) if why is None else why in sig.untimable()
