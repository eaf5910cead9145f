"""The street's programs through the day: a WAUT's patterns read per signal, each period given the
pattern the street runs longest in it, one model of each signal (its fullest pattern) that every
plan is written on, and a pattern with phases the model lacks named instead of silently retimed."""

from __future__ import annotations

import copy
import datetime as dt
import xml.etree.ElementTree as ET
from pathlib import Path

import pytest

from pipeline.district import load_district
from pipeline.errors import UserError
from pipeline.signals import PED_PHASE
from pipeline.street import street
from pipeline.sumo.programs import plan_to_additional
from planner.judge.keep_or_change import incumbent_plan

SAMPLE = Path(__file__).resolve().parents[2] / "districts" / "sample"
ODD = "B1"   # the signal whose evening pattern serves a movement its other patterns do not


def _patterns(out: Path) -> Path:
    """The sample's street as three patterns a day: as it is from midnight, without its walk and
    with 5 s more on its first green from 09:00, and at 17:00 as it is, except at `ODD`, whose first
    green there also lets one more link go."""
    root = ET.parse(SAMPLE / "incumbent.add.xml").getroot()
    new = ET.Element("additional")
    for tl in root.iter("tlLogic"):
        tls = tl.get("id", "")
        new.append(tl)
        day = copy.deepcopy(tl)
        day.set("programID", "incumbent@09:00")
        for ph in list(day.iter("phase")):
            if ph.get("name", "").startswith(PED_PHASE):
                day.remove(ph)
        first = day.find("phase")
        assert first is not None
        first.set("duration", str(int(first.get("duration", "0")) + 5))
        new.append(day)
        evening = copy.deepcopy(tl)
        evening.set("programID", "incumbent@17:00")
        if tls == ODD:
            first = evening.find("phase")
            assert first is not None
            state = first.get("state", "")
            first.set("state", "G" + state[1:])
        new.append(evening)
        waut = ET.SubElement(new, "WAUT", id=f"w_{tls}", refTime="0", startProg="incumbent@00:00")
        ET.SubElement(waut, "wautSwitch", time=str(9 * 3600), to="incumbent@09:00")
        ET.SubElement(waut, "wautSwitch", time=str(17 * 3600), to="incumbent@17:00")
        ET.SubElement(new, "wautJunction", wautID=f"w_{tls}", junctionID=tls)
    ET.ElementTree(new).write(out)
    return out


def test_each_period_is_given_the_pattern_the_street_runs_longest_in_it(tmp_path: Path) -> None:
    s = street(SAMPLE / "network.net.xml", _patterns(tmp_path / "patterns.add.xml"), tmp_path / "street")
    assert s.switches and s.network.additional == ()   # the WAUT is not loaded: a trial's programs would lose
    model = s.network.signals["A0"]
    assert PED_PHASE in {g.name for g in model.groups}   # the fullest pattern is the model
    night, day = s.in_period("00:00", "09:00").signals["A0"], s.in_period("09:00", "17:00").signals["A0"]
    assert PED_PHASE in {g.name for g in night.groups} and PED_PHASE not in {g.name for g in day.groups}
    assert day.groups[0].green_s == night.groups[0].green_s + 5
    # 08:00-10:00 is one hour of each: the earlier; 08:30-10:00 is mostly the day's
    assert PED_PHASE in {g.name for g in s.in_period("08:00", "10:00").signals["A0"].groups}
    assert s.in_period("08:30", "10:00").signals["A0"].groups == day.groups
    assert s.in_period("09:00", "12:00") is s.in_period("10:00", "17:00")   # one network per set of patterns


def test_a_pattern_with_phases_the_model_lacks_is_named_and_compared_as_the_model(tmp_path: Path) -> None:
    s = street(SAMPLE / "network.net.xml", _patterns(tmp_path / "patterns.add.xml"), tmp_path / "street")
    [note] = s.notes
    assert note.startswith(f"{ODD}: pattern(s) incumbent@17:00") and "searched against incumbent@00:00" in note
    evening = s.in_period("17:00", "24:00")
    assert evening.signals[ODD].groups == s.network.signals[ODD].groups
    assert evening.signals["A0"].groups[0].green_state == s.network.signals["A0"].groups[0].green_state


def test_the_street_by_period_is_written_on_each_signals_one_model(tmp_path: Path) -> None:
    s = street(SAMPLE / "network.net.xml", _patterns(tmp_path / "patterns.add.xml"), tmp_path / "street")
    district = load_district(SAMPLE)
    periods = [("00:00", "09:00"), ("09:00", "17:00"), ("17:00", "24:00")]
    plan = incumbent_plan(s.network, district, dt.date(2026, 10, 19), periods, s)
    a0 = plan.intersection("A0")
    assert [PED_PHASE in {ph.name for ph in p.phases} for p in a0.periods] == [True, False, True]
    written = plan_to_additional(plan, s.network, tmp_path / "incumbent.add.xml", timezone=district.timezone)
    programs = [tl for tl in ET.parse(written).getroot().iter("tlLogic") if tl.get("id") == "A0"]
    assert len(programs) == 3 and all(len(list(tl.iter("phase"))) > 0 for tl in programs)


def test_a_waut_that_switches_to_a_program_the_file_lacks_is_one_line(tmp_path: Path) -> None:
    add = _patterns(tmp_path / "patterns.add.xml")
    add.write_text(add.read_text().replace('to="incumbent@17:00"', 'to="evening"', 1))
    with pytest.raises(UserError, match=r"patterns\.add\.xml: WAUT 'w_A0' switches A0 to evening"):
        street(SAMPLE / "network.net.xml", add, tmp_path / "street")
