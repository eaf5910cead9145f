"""Actuated greens: a plan's range for each green, written for SUMO's actuated controller, read back,
and measured in SUMO to end an empty approach's green early."""

from __future__ import annotations

import json
import xml.etree.ElementTree as ET
from dataclasses import replace
from statistics import mean
from typing import cast

import pytest

from pipeline.district import SignalSettings
from pipeline.errors import UserError
from pipeline.network import load_network
from pipeline.plan import PeriodProgram, PhaseTiming, Plan
from pipeline.sumo import run_binary
from pipeline.sumo.programs import plan_from_additional, plan_to_additional, skips
from planner.design.actuation import fixed
from planner.design.retiming import actuated, incumbent_program, plan_of, skipping, violations


@pytest.fixture(scope="module")
def cross(tmp_path_factory):
    """One signalised cross (netgenerate's 3x3 grid, its middle junction alone with a light)."""
    d = tmp_path_factory.mktemp("cross")
    net = d / "cross.net.xml"
    run_binary("netgenerate", ["--grid", "--grid.number", "3", "--grid.length", "200",
                               "--grid.attach-length", "0", "--tls.set", "B1", "-o", str(net)])
    return load_network(net)


def test_actuated_greens_run_from_the_minimum_to_the_factor_within_the_longest_cycle(cross):
    sig = cross.signals["B1"]
    settings = SignalSettings()
    prog = incumbent_program(sig, "00:00", "24:00")
    act = actuated(sig, prog, settings, 3.0)
    assert act.actuated and act.cycle_s == prog.cycle_s
    greens = [p for p in act.phases if p.actuated]
    assert greens, "no green of the cross got a range"
    for p in greens:
        assert p.min_green_s is not None and p.max_green_s is not None
        assert p.min_green_s <= p.green_s <= p.max_green_s <= 3 * p.green_s
    change = sum(p.yellow_s + p.all_red_s for p in act.phases)
    assert sum(p.max_green_s or p.green_s for p in act.phases) + change <= max(settings.max_cycle_s, act.cycle_s)
    assert violations(act, sig, settings) == []
    assert fixed(act) == prog


def test_a_phase_range_must_hold_its_green():
    with pytest.raises(ValueError, match="outside its actuated range"):
        PhaseTiming("P0", 40, 3, 0, 5, 30)
    with pytest.raises(ValueError, match="needs both"):
        PhaseTiming("P0", 40, 3, 0, 5, None)


def test_an_actuated_plan_round_trips_and_a_fixed_one_keeps_its_json(cross, tmp_path):
    sig = cross.signals["B1"]
    prog = incumbent_program(sig, "00:00", "24:00")
    act = actuated(sig, prog, SignalSettings(), 2.0)
    plan = plan_of({"B1": [act]}, district="cross", target_date="2026-12-17", name="candidate")
    add = plan_to_additional(plan, cross, tmp_path / "a.add.xml", timezone="UTC")
    tl = ET.parse(add).getroot().find("tlLogic")
    assert tl is not None and tl.get("type") == "actuated"
    back = plan_from_additional(add, cross, district="cross", target_date="2026-12-17", name="candidate",
                                policy=plan.policy)
    assert back.plan_id == plan.plan_id
    assert Plan.from_dict(json.loads(plan.to_json())).plan_id == plan.plan_id
    still = plan_of({"B1": [prog]}, district="cross", target_date="2026-12-17", name="candidate")
    phases = still.to_dict()["intersections"][0]["periods"][0]["phases"]
    assert all(set(ph) == {"name", "green_s", "yellow_s", "all_red_s"} for ph in phases)
    fixed_tl = ET.parse(plan_to_additional(still, cross, tmp_path / "f.add.xml", timezone="UTC")).getroot()
    assert fixed_tl.find("tlLogic").get("type") == "static"   # type: ignore[union-attr]


def test_the_detectors_position_round_trips_and_sumo_places_them_there(cross, tmp_path):
    """A plan's detector gap is written as SUMO's `detector-gap`, read back with the same plan id,
    and SUMO's generated detectors sit that many seconds of travel ahead of each stop line."""
    import libsumo
    sig = cross.signals["B1"]
    prog = incumbent_program(sig, "00:00", "24:00")
    ahead: dict[float, list[float]] = {}
    for gap in (None, 1.0):
        act = replace(actuated(sig, prog, SignalSettings(), 2.0), detector_gap_s=gap)
        assert act.detectors_ahead_s == (gap or 2.0)
        plan = plan_of({"B1": [act]}, district="cross", target_date="2026-12-17", name="candidate")
        add = plan_to_additional(plan, cross, tmp_path / f"g{gap}.add.xml", timezone="UTC")
        params = {q.get("key"): q.get("value") for q in ET.parse(add).getroot().iter("param")}
        assert params.get("detector-gap") == (None if gap is None else str(gap))
        back = plan_from_additional(add, cross, district="cross", target_date="2026-12-17", name="candidate",
                                    policy=plan.policy)
        assert back.plan_id == plan.plan_id
        libsumo.start(["sumo", "-n", str(cross.path), "-a", str(add), "--no-step-log", "--no-warnings"])
        try:
            loops = libsumo.inductionloop.getIDList()
            assert loops, "SUMO generated no detectors for the actuated program"
            ahead[gap or 2.0] = [(libsumo.lane.getLength(libsumo.inductionloop.getLaneID(d))
                           - libsumo.inductionloop.getPosition(d))
                          / libsumo.lane.getMaxSpeed(libsumo.inductionloop.getLaneID(d)) for d in loops]
        finally:
            libsumo.close()
    for gap, seconds in ahead.items():
        assert all(abs(t - gap) < 0.2 for t in seconds), (gap, seconds)


def test_a_detector_gap_needs_actuated_greens_and_a_number(cross, tmp_path):
    prog = incumbent_program(cross.signals["B1"], "00:00", "24:00")
    with pytest.raises(ValueError, match="needs actuated greens"):
        PeriodProgram(prog.start, prog.end, prog.cycle_s, prog.offset_s, prog.phases, 1.0)
    near = replace(actuated(cross.signals["B1"], prog, SignalSettings(), 2.0), detector_gap_s=1.0)
    assert fixed(near).detector_gap_s is None
    plan = plan_of({"B1": [near]},
                   district="cross", target_date="2026-12-17", name="candidate")
    add = plan_to_additional(plan, cross, tmp_path / "a.add.xml", timezone="UTC")
    add.write_text(add.read_text().replace('key="detector-gap" value="1.0"', 'key="detector-gap" value="near"'))
    with pytest.raises(UserError, match="detector-gap 'near'; expected a positive number"):
        plan_from_additional(add, cross, district="cross", target_date="2026-12-17", name="candidate")


def test_a_gap_ending_greens_round_trips_and_sumo_ends_the_greens_sooner_at_a_shorter_one(cross, tmp_path):
    """Vehicles 3 s apart on the west-east road (2.5 s between one's rear and the next's front at the
    detectors), 10 s apart on the other: at SUMO's 3 s gap the west-east green runs on to its
    maximum, at 2 s the controller ends it once its queue has gone."""
    sig = cross.signals["B1"]
    prog = actuated(sig, incumbent_program(sig, "00:00", "24:00"), SignalSettings(), 3.0)
    with pytest.raises(ValueError, match="needs actuated greens"):
        replace(fixed(prog), max_gap_s=2.0)
    assert fixed(replace(prog, max_gap_s=2.0)).max_gap_s is None
    routes = tmp_path / "r.rou.xml"
    routes.write_text("<routes>" + "".join(
        f'<flow id="{a}{b}" from="{a}B1" to="B1{b}" begin="0" end="900" period="{t}"/>'
        for a, b, t in (("A1", "C1", 3), ("C1", "A1", 3), ("B0", "B2", 10), ("B2", "B0", 10))) + "</routes>")
    greens = {}
    for gap in (None, 2.0):
        plan = plan_of({"B1": [replace(prog, max_gap_s=gap)]}, district="cross", target_date="2026-12-17",
                       name="candidate")
        add = plan_to_additional(plan, cross, tmp_path / f"{gap}.add.xml", timezone="UTC")
        assert plan_from_additional(add, cross, district="cross", target_date="2026-12-17", name="candidate",
                                    policy=plan.policy).plan_id == plan.plan_id
        assert (gap is None) == ("max_gap_s" not in json.dumps(plan.to_dict()))
        out = tmp_path / f"{gap}.switches.xml"
        event = tmp_path / f"{gap}.event.add.xml"
        event.write_text(f'<additional><timedEvent type="SaveTLSSwitchTimes" source="B1" dest="{out}"/>'
                         "</additional>")
        run_binary("sumo", ["-n", str(cross.path), "-r", str(routes), "-a", f"{add},{event}", "--end", "900",
                            "--no-step-log", "--no-warnings", "--seed", "1"])
        # each green of a west-east link, from its start to its end
        greens[gap] = mean(float(cast(str, e.get("duration"))) for e in ET.parse(out).getroot().iter("tlsSwitch")
                           if cast(str, e.get("fromLane")).startswith(("A1B1", "C1B1")))
    assert greens[2.0] < 0.85 * greens[None], greens   # 57 s against 72 s here


def test_an_actuated_streets_own_gap_is_read_and_runs_on_in_its_program(cross, tmp_path):
    """A street whose actuated controller ends its greens at 2.5 s: the signal is read with that gap,
    and the incumbent's program the search starts from, and exports, keeps it (not SUMO's 3 s)."""
    sig = cross.signals["B1"]
    street = replace(actuated(sig, incumbent_program(sig, "00:00", "24:00"), SignalSettings(), 2.0), max_gap_s=2.5)
    add = plan_to_additional(plan_of({"B1": [street]}, district="cross", target_date="", name="street"), cross,
                             tmp_path / "street.add.xml", timezone="UTC")
    on_street = load_network(cross.path, additional=(add,)).signals["B1"]
    assert on_street.max_gap_s == 2.5
    prog = incumbent_program(on_street, "00:00", "24:00")
    assert prog.actuated and prog.max_gap_s == 2.5
    again = plan_to_additional(plan_of({"B1": [prog]}, district="cross", target_date="", name="again"), cross,
                               tmp_path / "again.add.xml", timezone="UTC")
    assert 'key="max-gap" value="2.5"' in again.read_text()
    assert incumbent_program(sig, "00:00", "24:00").max_gap_s is None   # a fixed-time street has none


def test_sumo_ends_the_empty_roads_green_early_and_the_busy_road_waits_less(cross, tmp_path):
    """Traffic on the west-east road only: the actuated cross gives the empty north-south road its
    minimum, so the west-east drivers lose less time than on the same greens fixed."""
    routes = tmp_path / "r.rou.xml"
    routes.write_text('<routes><flow id="we" from="A1B1" to="B1C1" begin="0" end="900" vehsPerHour="700"/>'
                      '<flow id="ew" from="C1B1" to="B1A1" begin="0" end="900" vehsPerHour="700"/></routes>')
    sig = cross.signals["B1"]
    prog = incumbent_program(sig, "00:00", "24:00")
    loss = {}
    for name, p in (("fixed", prog), ("actuated", actuated(sig, prog, SignalSettings(), 2.0))):
        add = plan_to_additional(plan_of({"B1": [p]}, district="cross", target_date="", name=name), cross,
                                 tmp_path / f"{name}.add.xml", timezone="UTC")
        trips = tmp_path / f"{name}.trips.xml"
        run_binary("sumo", ["-n", str(cross.path), "-r", str(routes), "-a", str(add), "--tripinfo-output",
                            str(trips), "--no-step-log", "--no-warnings", "--seed", "1"])
        loss[name] = mean(float(t.get("timeLoss", 0)) for t in ET.parse(trips).getroot().iter("tripinfo"))
    assert loss["actuated"] < 0.8 * loss["fixed"], loss


def test_an_actuated_program_below_the_minimum_green_is_named(cross):
    sig = cross.signals["B1"]
    prog = incumbent_program(sig, "00:00", "24:00")
    short = PeriodProgram(prog.start, prog.end, prog.cycle_s, prog.offset_s, tuple(
        PhaseTiming(p.name, p.green_s, p.yellow_s, p.all_red_s, 1, p.green_s) if p.green_s > 1 else p
        for p in prog.phases))
    assert any("actuated minimum green 1 s" in v for v in violations(short, sig, SignalSettings()))


@pytest.mark.slow
def test_plan_command_actuates_a_cross_whose_side_road_arrivals_come_and_go(cross, tmp_path, capsys):
    """Random arrivals on a light side road: the search tries the start's greens actuated, and the
    plan it writes is actuated because SUMO measured it better than the best fixed-time programs."""
    from flows.cli import main
    routes = tmp_path / "cross.rou.xml"
    routes.write_text('<routes>' + "".join(
        f'<flow id="{a}{b}" from="{a}" to="{b}" begin="0" end="1800" probability="{p}"/>'
        for a, b, p in (("A1B1", "B1C1", 0.14), ("C1B1", "B1A1", 0.14), ("B0B1", "B1B2", 0.04),
                        ("B2B1", "B1B0", 0.04))) + '</routes>')
    out = tmp_path / "out"
    assert main(["plan", "--net", str(cross.path), "--routes", str(routes), "--out", str(out), "--budget", "14",
                 "--json"]) == 0
    summary = json.loads(capsys.readouterr().out.strip().splitlines()[-1])
    trials = json.loads((out / "screening.json").read_text())["trials"]
    assert any("actuated up to" in t["trial"] for t in trials)
    # resting in green is judged on the search's seed and the next one
    assert {t["seed"] for t in trials if t["trial"].endswith("resting in green")} == {1, 2}, trials
    plan = Plan.read(out / "plan.json")
    assert summary["chosen"] == "candidate", summary
    assert plan.intersection("B1").periods[0].actuated
    assert plan.intersection("B1").periods[0].detectors_ahead_s == 2.0   # SUMO's, the street having none
    assert any("actuated greens at B1" in n and "2 s of travel ahead" in n for n in plan.notes)
    assert ET.parse(out / "plan.add.xml").getroot().find("tlLogic").get("type") == "actuated"  # type: ignore[union-attr]
    rows = json.loads((out / "validation.json").read_text())["network"]
    delay = {v: mean(r["mean_delay_s"] for r in rows if r["variant"] == v) for v in {r["variant"] for r in rows}}
    assert delay["candidate"] < min(delay["incumbent"], delay["webster"]), delay


@pytest.fixture(scope="module")
def left_cross(tmp_path_factory):
    """One signalised cross with left-turn lanes: netgenerate's program gives each road a through
    phase with permissive lefts, then a protected left phase."""
    d = tmp_path_factory.mktemp("left")
    net = d / "left.net.xml"
    run_binary("netgenerate", ["--grid", "--grid.number", "3", "--grid.length", "300", "--grid.attach-length", "0",
                               "-L", "2", "--turn-lanes", "1", "--turn-lanes.length", "60", "--no-turnarounds", "true",
                               "--tls.set", "B1", "--tls.layout", "opposites", "-o", str(net)])
    return load_network(net)


def test_a_protected_left_that_is_permissive_elsewhere_is_skippable_and_its_changes_only_take_greens_away(
        left_cross, tmp_path):
    sig = left_cross.signals["B1"]
    prog = skipping(sig, actuated(sig, incumbent_program(sig, "00:00", "24:00"), SignalSettings(), 2.0),
                    SignalSettings())
    greens = {ph.name: sig.group(ph.name).green_state for ph in prog.phases}
    skippable = {ph.name for ph in prog.phases if ph.skippable}
    assert skippable and skippable != set(greens)   # the lefts, never the throughs
    for name in skippable:   # every link a skippable phase serves has a green in another phase
        others = [g for n, g in greens.items() if n != name]
        assert all(c not in "Gg" or any(o[i] in "Gg" for o in others) for i, c in enumerate(greens[name]))
    for source, targets in skips(sig, prog).items():
        for target, change in targets:
            assert change, (source, target)
            for state, _ in change:
                for i, c in enumerate(state):
                    assert c in "yr" or greens[source][i] in "Gg" and greens[target][i] in "Gg", (source, target, i)
                    if c == "y":
                        assert greens[source][i] in "Gg" and greens[target][i] not in "Gg"
            assert "y" in change[0][0]   # a green the target does not serve turns yellow first
    plan = plan_of({"B1": [prog]}, district="left", target_date="2026-12-17", name="candidate")
    add = plan_to_additional(plan, left_cross, tmp_path / "s.add.xml", timezone="UTC")
    back = plan_from_additional(add, left_cross, district="left", target_date="2026-12-17", name="candidate",
                                policy=plan.policy)
    assert back.plan_id == plan.plan_id
    assert any(ph.skippable for ph in back.intersection("B1").periods[0].phases)


def test_a_change_that_passes_over_a_left_on_a_yellow_only_street_holds_the_all_red(left_cross, tmp_path):
    """netgenerate's programs change on yellow alone, so a change passing over a protected left has
    no red to stand for: it holds the district's all-red before the crossing road's green, and the
    conflict monitor passes the export. Without that red the monitor names the foe that turned green
    at once, and `passable` keeps the left in the sequence instead."""
    from planner.design.actuation import with_skipping
    from planner.design.retiming import passable, sole_greens
    from planner.judge import monitor
    sig = left_cross.signals["B1"]
    settings = SignalSettings()
    assert all(g.all_red_s == 0 for g in sig.groups)
    plain = actuated(sig, incumbent_program(sig, "00:00", "24:00"), settings, 2.0)
    prog = skipping(sig, plain, settings)
    assert prog.passing_all_red_s == settings.all_red_s and any(p.skippable for p in prog.phases)
    reds = [d for targets in skips(sig, prog).values() for _, change in targets for s, d in change if "y" not in s]
    assert reds and all(d == settings.all_red_s for d in reds)

    def faults(program, name):
        plan = plan_of({"B1": [program]}, district="left", target_date="2026-12-17", name=name)
        add = plan_to_additional(plan, left_cross, tmp_path / f"{name}.add.xml", timezone="UTC")
        return monitor.check_file(add, left_cross.path, settings, load_in_sumo=False)

    assert faults(prog, "held") == []
    # the timing sheets carry it: a controller passing over the phase times the district's all-red
    from pipeline.timing_sheets import plan_from_sheets, sheets_from_plan
    plan = plan_of({"B1": [prog]}, district="left", target_date="2026-12-17", name="held")
    sheets_from_plan(plan, left_cross, settings).write(tmp_path / "sheets")
    back = plan_from_sheets(tmp_path / "sheets", left_cross, settings, district="left", target_date="2026-12-17",
                            name="held", inputs=plan.inputs)
    assert back.intersection("B1").periods == plan.intersection("B1").periods
    assert back.intersection("B1").periods[0].passing_all_red_s == settings.all_red_s
    bare = with_skipping(plain, sole_greens(sig, [p.name for p in plain.phases]), 0)
    assert any(p.skippable for p in bare.phases) and bare.passing_all_red_s == 0
    found = faults(bare, "bare")
    assert found and all(">" in f and "turns green 0 s after its foe" in f for f in found), found
    kept = passable(sig, bare, settings)
    assert not any(p.skippable for p in kept.phases) and kept.passing_all_red_s == 0
    assert faults(kept, "kept") == []


def test_sumo_passes_over_a_left_phase_no_vehicle_calls_and_serves_it_when_one_does(left_cross, tmp_path):
    """Through traffic only: the protected-left state shows far less often than on the same ranges
    without skipping; with left-turners on one road, it shows more, and the controller still passes
    it over at times with a left-turner waiting (fewer wait for it than for the through after it)."""
    import libsumo
    sig = left_cross.signals["B1"]
    plain = actuated(sig, incumbent_program(sig, "00:00", "24:00"), SignalSettings(), 2.0)
    prog = skipping(sig, plain, SignalSettings())
    lefts = {sig.group(ph.name).green_state for ph in prog.phases if ph.skippable}
    left_lanes = {lk.from_lane for lk in sig.links if lk.direction == "l"}
    skipped_waiting = {}

    def left_seconds(program, flows, tag):
        add = plan_to_additional(plan_of({"B1": [program]}, district="left", target_date="", name=tag), left_cross,
                                 tmp_path / f"{tag}.add.xml", timezone="UTC")
        routes = tmp_path / f"{tag}.rou.xml"
        routes.write_text("<routes>" + "".join(
            f'<flow id="f{k}" from="{a}" to="{b}" begin="0" end="900" vehsPerHour="400"/>'
            for k, (a, b) in enumerate(flows)) + "</routes>")
        libsumo.start(["sumo", "-n", str(left_cross.path), "-r", str(routes), "-a", str(add), "--no-step-log",
                       "--no-warnings", "--seed", "1"])
        try:
            shown, skips, last = 0, 0, ""
            for _ in range(900):
                libsumo.simulationStep()
                shown += libsumo.trafficlight.getRedYellowGreenState("B1") in lefts
                name = libsumo.trafficlight.getPhaseName("B1")
                if ">" in name and name != last:   # a change that passes over a skippable green
                    skips += any(libsumo.lane.getLastStepHaltingNumber(lane) for lane in left_lanes)
                last = name
            skipped_waiting[tag] = skips
            return shown
        finally:
            libsumo.close()

    through = [("A1B1", "B1C1"), ("C1B1", "B1A1"), ("B0B1", "B1B2"), ("B2B1", "B1B0")]
    seconds = {"plain, through": left_seconds(plain, through, "plain"),
               "skipping, through": left_seconds(prog, through, "skip"),
               "skipping, lefts": left_seconds(prog, [*through, ("A1B1", "B1B2"), ("C1B1", "B1B0")], "lefts")}
    assert seconds["skipping, through"] < 0.5 * seconds["plain, through"], seconds
    assert seconds["skipping, lefts"] > seconds["skipping, through"], seconds
    assert skipped_waiting["lefts"] > 0, skipped_waiting


def test_only_an_actuated_green_on_the_incumbents_phases_can_be_skippable(left_cross, tmp_path):
    with pytest.raises(ValueError, match="only an actuated green can be skipped"):
        PhaseTiming("P1", 6, 3, 0, skippable=True)
    sig = left_cross.signals["B1"]
    prog = skipping(sig, actuated(sig, incumbent_program(sig, "00:00", "24:00"), SignalSettings(), 2.0),
                    SignalSettings())
    assert not any(p.skippable for p in fixed(prog).phases)
    plan = plan_of({"B1": [prog]}, district="left", target_date="2026-12-17", name="candidate")
    add = plan_to_additional(plan, left_cross, tmp_path / "s.add.xml", timezone="UTC")
    fixed_name = next(p.name for p in prog.phases if not p.actuated or not p.skippable)
    text = add.read_text()
    add.write_text(text.replace('key="skippable" value="', f'key="skippable" value="{fixed_name}x '))
    with pytest.raises(UserError, match=f"skippable phase '{fixed_name}x' is not one of its actuated greens"):
        plan_from_additional(add, left_cross, district="left", target_date="2026-12-17", name="candidate")


def test_an_actuated_greens_nominal_length_changes_nothing_sumo_runs_and_the_search_does_not_rerun_it(
        left_cross, tmp_path):
    """The same ranges with every nominal green moved within them: SUMO gives every trip the same
    time loss, and the search's key calls it the same program; a moved maximum, a moved fixed
    green, or another phase set is a different one."""
    from planner.search.probe import program_key
    sig = left_cross.signals["B1"]
    prog = actuated(sig, incumbent_program(sig, "00:00", "24:00"), SignalSettings(), 2.0)
    phases = tuple(replace(ph, green_s=ph.min_green_s if k % 2 else ph.max_green_s) if ph.actuated else ph
                   for k, ph in enumerate(prog.phases))
    moved = replace(prog, cycle_s=sum(ph.duration_s for ph in phases), phases=phases)
    assert moved != prog and any(a.green_s != b.green_s for a, b in zip(moved.phases, prog.phases))
    routes = tmp_path / "r.rou.xml"
    routes.write_text("<routes>" + "".join(
        f'<flow id="f{k}" from="{a}" to="{b}" begin="0" end="900" vehsPerHour="{v}"/>'
        for k, (a, b, v) in enumerate([("A1B1", "B1C1", 500), ("C1B1", "B1A1", 300), ("B0B1", "B1B2", 250),
                                       ("A1B1", "B1B2", 120), ("B2B1", "B1A1", 90)])) + "</routes>")
    losses = []
    for name, p in (("nominal", prog), ("moved", moved)):
        add = plan_to_additional(plan_of({"B1": [p]}, district="left", target_date="", name=name), left_cross,
                                 tmp_path / f"{name}.add.xml", timezone="UTC")
        trips = tmp_path / f"{name}.trips.xml"
        run_binary("sumo", ["-n", str(left_cross.path), "-r", str(routes), "-a", str(add), "--tripinfo-output",
                            str(trips), "--no-step-log", "--no-warnings", "--seed", "1"])
        losses.append({t.get("id"): t.get("timeLoss") for t in ET.parse(trips).getroot().iter("tripinfo")})
    assert losses[0] and losses[0] == losses[1]
    assert program_key({"B1": moved}) == program_key({"B1": prog})
    first = next(k for k, ph in enumerate(prog.phases) if ph.actuated)
    longer = list(prog.phases)
    longer[first] = replace(longer[first], max_green_s=cast(int, longer[first].max_green_s) + 5)
    assert program_key({"B1": replace(prog, phases=tuple(longer))}) != program_key({"B1": prog})
    fixed_prog = fixed(prog)
    shifted = replace(fixed_prog, cycle_s=fixed_prog.cycle_s + 3, phases=(
        replace(fixed_prog.phases[0], green_s=fixed_prog.phases[0].green_s + 3), *fixed_prog.phases[1:]))
    assert program_key({"B1": shifted}) != program_key({"B1": fixed_prog})
    renamed = replace(fixed_prog, phases=(replace(fixed_prog.phases[0], name="PX"), *fixed_prog.phases[1:]))
    assert program_key({"B1": renamed}) != program_key({"B1": fixed_prog})


@pytest.fixture(scope="module")
def two_lane_cross(tmp_path_factory):
    """A signalised cross of two-lane roads: each road's left lane carries its through and its left."""
    d = tmp_path_factory.mktemp("shared")
    net = d / "shared.net.xml"
    run_binary("netgenerate", ["--grid", "--grid.number", "3", "--grid.length", "300", "--grid.attach-length", "0",
                               "-L", "2", "--no-turnarounds", "true", "--tls.set", "B1", "-o", str(net)])
    return load_network(net)


# the cross's throughs with permissive lefts, each followed by a protected-left phase (links 3, 7,
# 11, 15 are the lefts, each from a lane it shares with a through)
PROTECTED_LEFTS = [("GGGgrrrrGGGgrrrr", 20), ("yyyyrrrryyyyrrrr", 3), ("rrrGrrrrrrrGrrrr", 8), ("rrryrrrrrrryrrrr", 3),
                   ("rrrrGGGgrrrrGGGg", 20), ("rrrryyyyrrrryyyy", 3), ("rrrrrrrGrrrrrrrG", 8), ("rrrrrrryrrrrrrry", 3)]


def _run_lefts(network, phases, tmp_path, tag):
    """SUMO's actuated controller on `phases` (state, seconds, minDur, maxDur) with left-turners
    from one road only: how long each green lasted, by state, and the vehicle-seconds halted on
    their lane."""
    import libsumo
    add = tmp_path / f"{tag}.add.xml"
    add.write_text('<additional><tlLogic id="B1" type="actuated" programID="t" offset="0">'
                   + "".join(f'<phase duration="{d}" state="{s}"' + (f' minDur="{lo}" maxDur="{hi}"' if lo else "")
                             + "/>" for s, d, lo, hi in phases) + "</tlLogic></additional>")
    routes = tmp_path / f"{tag}.rou.xml"
    routes.write_text('<routes><flow id="l" from="B2B1" to="B1C1" begin="0" end="900" vehsPerHour="500"/></routes>')
    libsumo.start(["sumo", "-n", str(network.path), "-r", str(routes), "-a", str(add), "--no-step-log",
                   "--no-warnings", "--seed", "1"])
    try:
        spans: dict[str, list[int]] = {}
        state, since, halted = "", 0, 0
        for t in range(900):
            libsumo.simulationStep()
            halted += libsumo.lane.getLastStepHaltingNumber("B2B1_1")
            now = libsumo.trafficlight.getRedYellowGreenState("B1")
            if now != state:
                if state and "y" not in state:
                    spans.setdefault(state, []).append(t - since)
                state, since = now, t
        return spans, halted
    finally:
        libsumo.close()


def _ranges(prog: PeriodProgram, sig) -> list[tuple[str, int, int | None, int | None]]:
    out: list[tuple[str, int, int | None, int | None]] = []
    for ph in prog.phases:
        g = sig.group(ph.name)
        out.append((g.green_state, ph.green_s, ph.min_green_s, ph.max_green_s))
        out += [(state, d, None, None) for state, d in g.change]
    return out


def test_a_lane_whose_left_has_its_own_phase_extends_no_green_in_sumo_and_the_planner_holds_those_greens(
        two_lane_cross, tmp_path):
    from pipeline.signals import phase_groups
    from planner.design.actuation import blind_lanes
    sig = two_lane_cross.signals["B1"]
    four = replace(sig, groups=phase_groups(PROTECTED_LEFTS)[0])
    blind = blind_lanes(four, [g.name for g in four.groups])
    assert blind["P0"] == {"B2B1_1", "B0B1_1"} and blind["P1"] == {"B2B1_1", "B0B1_1"}, blind
    assert blind_lanes(sig, [g.name for g in sig.groups]) == {"P0": frozenset(), "P1": frozenset()}
    # SUMO agrees: left-turners on B2B1_1 alone never extend its greens past their minimum there, and
    # do extend the through phase of the street's two-phase program, where the left is permissive only
    plain = actuated(four, incumbent_program(four, "00:00", "24:00"), SignalSettings(), 2.0)
    spans, halted = _run_lefts(two_lane_cross, _ranges(plain, four), tmp_path, "four")
    lo = {four.group(p.name).green_state: p.min_green_s for p in plain.phases}
    for state in (PROTECTED_LEFTS[0][0], PROTECTED_LEFTS[2][0]):
        assert spans[state] and set(spans[state]) == {lo[state]}, spans
    two = actuated(sig, incumbent_program(sig, "00:00", "24:00"), SignalSettings(), 2.0)
    spans_two, _ = _run_lefts(two_lane_cross, _ranges(two, sig), tmp_path, "two")
    assert max(spans_two[sig.groups[0].green_state]) > cast(int, two.phases[0].min_green_s), spans_two
    # given the lane's flow, the planner holds both greens to what it needs, and its vehicles wait less
    held = actuated(four, incumbent_program(four, "00:00", "24:00"), SignalSettings(), 2.0, {"B2B1_1": 500.0})
    mins = {p.name: p.min_green_s for p in held.phases}
    assert mins["P0"] > lo[PROTECTED_LEFTS[0][0]] and mins["P1"] > lo[PROTECTED_LEFTS[2][0]], mins
    assert mins["P2"] == plain.phases[2].min_green_s   # the other road's greens are left as they were
    _, halted_held = _run_lefts(two_lane_cross, _ranges(held, four), tmp_path, "held")
    assert halted_held < 0.8 * halted, (halted_held, halted)
    # with every phase skippable, a through phase stays in the sequence: its shared lane could never call it
    every = {p.name: p.skippable for p in skipping(four, held, SignalSettings(), every=True).phases}
    assert every == {"P0": False, "P1": True, "P2": False, "P3": True}, every
    # nor does it rest in green, which would hold that lane until another lane called
    from planner.design.retiming import resting
    assert not resting(four, held).rests and resting(sig, two).rests


def test_with_every_phase_skippable_sumo_passes_over_a_road_with_no_call_and_still_serves_it(left_cross, tmp_path):
    """Through traffic on one road only, and one vehicle on the other at 300 s: with every phase
    skippable the other road's green shows far less than with idle phases alone skippable, and its
    vehicle still gets through, within the 180 s a waiting detector is made to wait at most."""
    import libsumo

    from planner.design.retiming import sole_greens
    sig = left_cross.signals["B1"]
    plain = actuated(sig, incumbent_program(sig, "00:00", "24:00"), SignalSettings(), 2.0)
    every = skipping(sig, plain, SignalSettings(), every=True)
    assert all(ph.skippable for ph in every.phases if ph.actuated)
    assert sole_greens(sig, [ph.name for ph in every.phases])   # the throughs: some road's only green
    side = next(ph.name for ph in every.phases if sig.group(ph.name).green_state[
        next(lk.index for lk in sig.links if lk.from_edge.startswith("B0B1") and lk.direction == "s")] == "G")
    side_state = sig.group(side).green_state

    def run(program, tag):
        add = plan_to_additional(plan_of({"B1": [program]}, district="left", target_date="", name=tag), left_cross,
                                 tmp_path / f"{tag}.add.xml", timezone="UTC")
        routes = tmp_path / f"{tag}.rou.xml"
        routes.write_text('<routes><flow id="ew" from="A1B1" to="B1C1" begin="0" end="900" vehsPerHour="600"/>'
                          '<flow id="we" from="C1B1" to="B1A1" begin="0" end="900" vehsPerHour="600"/>'
                          '<trip id="side" depart="300" from="B0B1" to="B1B2"/></routes>')
        libsumo.start(["sumo", "-n", str(left_cross.path), "-r", str(routes), "-a", str(add), "--no-step-log",
                       "--no-warnings", "--seed", "1"])
        try:
            shown, waited, arrived = 0, 0.0, False
            for _ in range(900):
                libsumo.simulationStep()
                shown += libsumo.trafficlight.getRedYellowGreenState("B1") == side_state
                if "side" in libsumo.vehicle.getIDList():
                    waited = libsumo.vehicle.getAccumulatedWaitingTime("side")
                arrived = arrived or "side" in libsumo.simulation.getArrivedIDList()
            return shown, waited, arrived
        finally:
            libsumo.close()

    idle_shown, _, _ = run(skipping(sig, plain, SignalSettings()), "idle")
    every_shown, waited, arrived = run(every, "every")
    assert every_shown < 0.5 * idle_shown, (every_shown, idle_shown)
    assert arrived and waited < 180, waited


def test_a_phase_that_alone_serves_a_crosswalk_is_never_skippable(cross, tmp_path):
    """No detector calls a phase for pedestrians: passed over, its walkers would wait for ever."""
    net = tmp_path / "walk.net.xml"
    run_binary("netgenerate", ["--grid", "--grid.number", "3", "--grid.length", "200", "--grid.attach-length", "0",
                               "--sidewalks.guess", "true", "--crossings.guess", "true", "--tls.set", "B1",
                               "-o", str(net)])
    walk = load_network(net).signals["B1"]
    plain = cross.signals["B1"]
    prog = skipping(plain, actuated(plain, incumbent_program(plain, "00:00", "24:00"), SignalSettings(), 2.0),
                    SignalSettings(), every=True)
    assert all(p.skippable for p in prog.phases if p.actuated)   # the same cross without crosswalks
    prog = skipping(walk, actuated(walk, incumbent_program(walk, "00:00", "24:00"), SignalSettings(), 2.0),
                    SignalSettings(), every=True)
    names = [p.name for p in prog.phases]
    crossings = [lk.index for lk in walk.links if lk.crossing_m]
    sole = {n for n in names if any(walk.group(n).green_state[i] in "Gg" and not any(
        walk.group(m).green_state[i] in "Gg" for m in names if m != n) for i in crossings)}
    assert sole, "no phase is a crosswalk's only green"
    assert not any(p.skippable for p in prog.phases if p.name in sole), prog.phases
    assert any(p.skippable for p in prog.phases if p.name not in sole), prog.phases


def test_a_resting_program_round_trips_and_sumo_keeps_the_busy_road_green_while_the_other_has_no_call(
        cross, tmp_path):
    """One road's traffic only, and one vehicle on the other at 300 s: resting, the other road's
    green shows only for that vehicle; without, it shows every cycle."""
    import libsumo
    sig = cross.signals["B1"]
    plain = actuated(sig, incumbent_program(sig, "00:00", "24:00"), SignalSettings(), 2.0)
    resting = replace(plain, rests=True)
    with pytest.raises(ValueError, match="only actuated greens can rest"):
        replace(fixed(plain), rests=True)
    plan = plan_of({"B1": [resting]}, district="cross", target_date="2026-12-17", name="candidate")
    assert plan.plan_id != plan_of({"B1": [plain]}, district="cross", target_date="2026-12-17",
                                   name="candidate").plan_id
    assert "rests" not in json.dumps(plan_of({"B1": [plain]}, district="cross", target_date="2026-12-17",
                                             name="candidate").to_dict())   # as every plan before it read
    assert Plan.from_dict(plan.to_dict()) == plan
    add = plan_to_additional(plan, cross, tmp_path / "rest.add.xml", timezone="UTC")
    back = plan_from_additional(add, cross, district="cross", target_date="2026-12-17", name="candidate",
                                policy=plan.policy)
    assert back.plan_id == plan.plan_id
    ew = next(lk.index for lk in sig.links if lk.from_edge == "A1B1" and lk.direction == "s")
    side = next(g.green_state for g in sig.groups if g.green_state[ew] not in "Gg")

    def shown(program, tag):
        add = plan_to_additional(plan_of({"B1": [program]}, district="cross", target_date="", name=tag), cross,
                                 tmp_path / f"{tag}.add.xml", timezone="UTC")
        routes = tmp_path / f"{tag}.rou.xml"
        routes.write_text('<routes><flow id="ew" from="A1B1" to="B1C1" begin="0" end="900" vehsPerHour="500"/>'
                          '<trip id="side" depart="300" from="B0B1" to="B1B2"/></routes>')
        libsumo.start(["sumo", "-n", str(cross.path), "-r", str(routes), "-a", str(add), "--no-step-log",
                       "--no-warnings", "--seed", "1"])
        try:
            seconds, arrived = 0, False
            for _ in range(900):
                libsumo.simulationStep()
                seconds += libsumo.trafficlight.getRedYellowGreenState("B1") == side
                arrived = arrived or "side" in libsumo.simulation.getArrivedIDList()
            return seconds, arrived
        finally:
            libsumo.close()

    cycling, _ = shown(plain, "plain")
    rested, arrived = shown(resting, "rest")
    assert arrived and 0 < rested < 0.25 * cycling, (rested, cycling)


def test_the_plan_and_its_report_say_which_greens_rest_and_which_roads_only_green_may_be_passed_over(left_cross):
    from pipeline.plan import IntersectionPlan
    from planner.search.incumbent_search import _actuation_note
    from reports.intersections import _period_rows
    sig = left_cross.signals["B1"]
    prog = replace(skipping(sig, actuated(sig, incumbent_program(sig, "00:00", "24:00"), SignalSettings(), 2.0),
                            SignalSettings(), every=True), rests=True)
    notes = _actuation_note({"B1": [prog]}, {"B1": sig})
    assert any(n.startswith("greens that rest") and "B1" in n for n in notes), notes
    assert any(n.startswith("of these, the only green of some movement") and "B1 (" in n for n in notes), notes
    rows = _period_rows(IntersectionPlan("B1", (prog,)))
    assert "each green rests" in rows[0]["detectors"]
    assert "each green rests" not in (_period_rows(IntersectionPlan("B1", (replace(prog, rests=False),)))[0]
                                      ["detectors"])
