"""Demand as users have it: trips and flows by origin and destination routed with duarouter, a .sumocfg read."""

from __future__ import annotations

import xml.etree.ElementTree as ET

import pytest

from pipeline.errors import UserError
from pipeline.sumo import run_binary
from pipeline.sumo.user_demand import read_sumocfg, routed_demand


@pytest.fixture(scope="module")
def net(tmp_path_factory):
    d = tmp_path_factory.mktemp("ud")
    out = d / "g.net.xml"
    run_binary("netgenerate", ["--grid", "--grid.number", "2", "--grid.length", "200", "--grid.attach-length", "100",
                               "--default-junction-type", "traffic_light", "--no-turnarounds", "true", "-o", str(out)])
    return out


def test_trips_and_flows_without_routes_are_routed_by_duarouter(net, tmp_path):
    trips = tmp_path / "trips.xml"
    trips.write_text('<routes><trip id="t1" depart="0" from="left0A0" to="A1top0"/>'
                     '<flow id="f1" begin="0" end="600" number="5" from="bottom1B0" to="B1right1"/></routes>')
    routed = routed_demand(net, [trips], [], tmp_path / "routed.rou.xml")
    root = ET.parse(routed).getroot()
    vehicles = {el.get("id"): el.find("route").get("edges").split() for el in root if el.tag in ("vehicle", "flow")}
    assert vehicles["t1"][0] == "left0A0" and vehicles["t1"][-1] == "A1top0" and len(vehicles["t1"]) >= 3
    # duarouter writes a flow as its vehicles, spaced as SUMO spaces them
    flow = [v for k, v in vehicles.items() if k.startswith("f1.")]
    assert len(flow) == 5 and all(v[0] == "bottom1B0" and v[-1] == "B1right1" for v in flow)


def test_a_file_already_routed_is_used_as_it_is(net, tmp_path):
    routes = tmp_path / "r.rou.xml"
    routes.write_text('<routes><vehicle id="v" depart="0"><route edges="left0A0 A0B0"/></vehicle></routes>')
    assert routed_demand(net, [routes], [], tmp_path / "out.rou.xml") == routes


def test_the_scenario_span_keeps_the_vehicles_sumo_inserts_and_cuts_flows(net, tmp_path):
    routes = tmp_path / "r.rou.xml"
    routes.write_text('<routes><vType id="car"/>'
                      '<vehicle id="early" depart="100"><route edges="left0A0 A0B0"/></vehicle>'
                      '<vehicle id="first" depart="600"><route edges="left0A0 A0B0"/></vehicle>'
                      '<vehicle id="last" depart="1799.5"><route edges="left0A0 A0B0"/></vehicle>'
                      '<vehicle id="late" depart="1800"><route edges="left0A0 A0B0"/></vehicle>'
                      '<flow id="f" begin="0" end="1200" number="12"><route edges="left0A0 A0B0"/></flow>'
                      '<flow id="after" begin="1800" end="2400" number="5"><route edges="left0A0 A0B0"/></flow>'
                      '</routes>')
    cut = routed_demand(net, [routes], [], tmp_path / "cut.rou.xml", (600, 1800))
    root = ET.parse(cut).getroot()
    assert [el.get("id") for el in root] == ["car", "first", "last", "f"]
    flow = root.find("flow")
    assert (flow.get("begin"), flow.get("end"), flow.get("number")) == ("600", "1200", "6")
    assert ET.parse(routes).getroot().find("vehicle").get("id") == "early"   # the user's file is left as it was
    # a span that holds the whole file keeps it as it is
    assert routed_demand(net, [routes], [], tmp_path / "same.rou.xml", (0, None)) == routes
    assert not (tmp_path / "same.rou.xml").exists()


def test_trips_outside_the_span_are_dropped_after_routing(net, tmp_path):
    trips = tmp_path / "trips.xml"
    trips.write_text('<routes><trip id="t0" depart="0" from="left0A0" to="A1top0"/>'
                     '<trip id="t1" depart="900" from="left0A0" to="A1top0"/></routes>')
    routed = routed_demand(net, [trips], [], tmp_path / "routed.rou.xml", (600, None))
    assert [el.get("id") for el in ET.parse(routed).getroot().iter("vehicle")] == ["t1"]


def test_an_unroutable_trip_is_one_line(net, tmp_path):
    trips = tmp_path / "trips.xml"
    trips.write_text('<routes><trip id="t1" depart="0" from="A0left0" to="left0A0"/></routes>')
    with pytest.raises(UserError, match="duarouter cannot route"):
        routed_demand(net, [trips], [], tmp_path / "routed.rou.xml")


def test_sumocfg_names_its_files_relative_to_itself(net, tmp_path):
    (tmp_path / "d.rou.xml").write_text("<routes/>")
    cfg = tmp_path / "s.sumocfg"
    cfg.write_text(f'<configuration><input><net-file value="{net}"/><route-files value="d.rou.xml"/></input>'
                   '<time><begin value="25200"/><end value="28800"/></time></configuration>')
    sc = read_sumocfg(cfg)
    assert sc.net == net and sc.routes == (tmp_path / "d.rou.xml",) and (sc.begin_s, sc.end_s) == (25200, 28800)
    cfg.write_text(f'<configuration><input><net-file value="{net}"/><route-files value="d.rou.xml"/>'
                   '<additional-files value="vtypes.add.xml"/></input></configuration>')
    with pytest.raises(UserError, match="additional-files> names vtypes.add.xml, which does not exist"):
        read_sumocfg(cfg)


def test_a_vehicle_with_a_route_keeps_it_where_trips_beside_it_are_routed(net, tmp_path):
    routes = tmp_path / "mixed.rou.xml"
    detour = "left0A0 A0A1 A1B1 B1B0 B0right0"   # the long way round, which a router would not choose
    routes.write_text(f'<routes><vehicle id="v" depart="0"><route edges="{detour}"/></vehicle>'
                      '<trip id="t" depart="1" from="left0A0" to="B0right0"/></routes>')
    notes: list[str] = []
    routed = routed_demand(net, [routes], [], tmp_path / "routed.rou.xml", notes=notes)
    edges = {el.get("id"): el.find("route").get("edges") for el in ET.parse(routed).getroot().iter("vehicle")}
    assert edges["v"] == detour and edges["t"] == "left0A0 A0B0 B0right0"
    assert len(notes) == 1 and "mixed.rou.xml" in notes[0] and "duarouter" in notes[0]


def test_routed_files_are_merged_in_departure_order_without_routing(net, tmp_path):
    cars, buses = tmp_path / "cars.rou.xml", tmp_path / "buses.rou.xml"
    cars.write_text('<routes><route id="r" edges="left0A0 A0A1 A1B1"/><vehicle id="c0" depart="0" route="r"/>'
                    '<vehicle id="c10" depart="10" route="r"/></routes>')
    buses.write_text('<routes><vType id="bus" vClass="bus"/><flow id="b" type="bus" begin="5" end="60" number="2">'
                     '<route edges="left0A0 A0B0"/></flow><vehicle id="b10" depart="10" route="r"/></routes>')
    notes: list[str] = []
    merged = routed_demand(net, [cars, buses], [], tmp_path / "merged.rou.xml", notes=notes)
    root = ET.parse(merged).getroot()
    assert [el.get("id") for el in root] == ["r", "bus", "c0", "b", "c10", "b10"]   # a tie: the first file first
    assert notes == []
    # the scenario's additional files (vehicle types, stops) alone are no reason to route
    assert routed_demand(net, [cars], [tmp_path / "vtypes.add.xml"], tmp_path / "x.rou.xml") == cars


def test_sumocfg_options_that_change_the_run_are_named(net, tmp_path):
    (tmp_path / "d.rou.xml").write_text("<routes/>")
    cfg = tmp_path / "s.sumocfg"
    cfg.write_text(f'<configuration><input><net-file value="{net}"/><route-files value="d.rou.xml"/></input>'
                   '<time><begin value="0"/><step-length value="0.5"/></time>'
                   '<processing><time-to-teleport value="-1"/></processing>'
                   '<output><tripinfo-output value="trips.xml"/></output><report><verbose value="true"/></report>'
                   '</configuration>')
    assert read_sumocfg(cfg).options == ("step-length=0.5", "time-to-teleport=-1")   # not what it writes
    cfg.write_text(f'<configuration><input><net-file value="{net}"/><route-files value="d.rou.xml"/></input>'
                   '<time><begin value="0"/></time></configuration>')
    assert read_sumocfg(cfg).options == ()


def test_trips_routed_with_the_scenario_types_run_beside_its_additional_files(net, tmp_path):
    types = tmp_path / "vtypes.add.xml"
    types.write_text('<additional><vType id="city_bus" vClass="bus"/></additional>')
    trips = tmp_path / "trips.rou.xml"
    trips.write_text('<routes><vType id="own" length="4"/><trip id="t" type="city_bus" depart="0" from="left0A0" '
                     'to="A1top0"/><trip id="u" type="own" depart="1" from="left0A0" to="A1top0"/></routes>')
    routed = routed_demand(net, [trips], [types], tmp_path / "routed.rou.xml")
    assert [el.get("id") for el in ET.parse(routed).getroot().iter("vType")] == ["own"]
    # SUMO refuses a type defined twice: the routes and the scenario's files load together
    run_binary("sumo", ["-n", str(net), "-r", str(routed), "-a", str(types), "-e", "5", "--no-step-log"])


def test_sumocfg_read_by_the_synonyms_sumo_reads(net, tmp_path):
    (tmp_path / "flows.rou.xml").write_text("<routes/>")
    (tmp_path / "vtypes.add.xml").write_text("<additional/>")
    cfg = tmp_path / "run.sumo.cfg"   # as SUMO's own RiLSA examples write one
    cfg.write_text(f'<c><net value="{net}"/><route-files value="flows.rou.xml"/>'
                   '<additional-files value="vtypes.add.xml"/><log value="sumo_log.txt"/>'
                   '<tripinfo-output value="tripinfos.xml"/></c>')
    sc = read_sumocfg(cfg)
    assert (sc.net, sc.routes, sc.additional) == (net, (tmp_path / "flows.rou.xml",), (tmp_path / "vtypes.add.xml",))
    assert sc.options == ()   # a log and an output name what SUMO writes, not how it runs
