"""Demand as users have it: route files with vehicles, trips and flows, or a SUMO `.sumocfg`.

Every edge a file names is checked against the network first, so a wrong edge is one line that
names the file and the vehicle. Trips and flows given by origin and destination are routed with
duarouter, as SUMO would route them; the result is one route file with embedded routes that every
simulation, `tlsCycleAdaptation.py` and `tlsCoordinator.py` read alike.
"""

from __future__ import annotations

import xml.etree.ElementTree as ET
from dataclasses import dataclass, field
from pathlib import Path
from typing import cast

import sumolib

from pipeline.errors import UserError
from pipeline.sumo import run_binary

_DEMAND_TAGS = ("vehicle", "trip", "flow")


@dataclass(frozen=True)
class SumoConfig:
    """What a `.sumocfg` names: the network, its demand and additional files, and its time span."""

    net: Path
    routes: tuple[Path, ...]
    additional: tuple[Path, ...] = field(default=())
    begin_s: int | None = None
    end_s: int | None = None
    # its other options that change how SUMO runs it ("time-to-teleport=-1"): runs do not apply them
    options: tuple[str, ...] = ()


def read_sumocfg(path: Path) -> SumoConfig:
    """The files of a SUMO configuration, each checked to exist (relative paths from its folder)."""
    if not path.is_file():
        raise UserError(f"--config {path}: file not found")
    try:
        root = ET.parse(path).getroot()
    except ET.ParseError as exc:
        raise UserError(f"--config {path}: not a readable SUMO configuration ({exc})") from exc

    def find(tag: str) -> ET.Element | None:
        """The option by its name or by a synonym SUMO reads it by (`net` for `net-file`)."""
        return next((el for name in _SYNONYMS[tag] for el in root.iter(name)), None)

    def values(tag: str) -> list[Path]:
        el = find(tag)
        if el is None or not el.get("value"):
            return []
        files = [path.parent / v.strip() for v in cast(str, el.get("value")).split(",") if v.strip()]
        for f in files:
            if not f.is_file():
                raise UserError(f"--config {path}: <{tag}> names {f.name}, which does not exist "
                                f"(looked in {f.parent})")
        return files

    nets = values("net-file")
    if not nets:
        raise UserError(f"--config {path}: no <net-file>; expected the network the scenario runs on")
    routes = values("route-files")
    if not routes:
        raise UserError(f"--config {path}: no <route-files>; expected the scenario's demand")

    def time(tag: str) -> int | None:
        el = find(tag)
        return int(float(cast(str, el.get("value")))) if el is not None and el.get("value") else None

    return SumoConfig(nets[0], tuple(routes), tuple(values("additional-files")), time("begin"), time("end"),
                      _other_options(root))


_SYNONYMS = {"net-file": ("net-file", "net", "n"), "route-files": ("route-files", "routes", "r"),
             "additional-files": ("additional-files", "additional", "a"), "begin": ("begin", "b"),
             "end": ("end", "e")}
_READ = {name for names in _SYNONYMS.values() for name in names}
_NOT_RUN = {"output", "report", "gui_only"}   # sections that name what is written or shown, not what runs


def _other_options(root: ET.Element) -> tuple[str, ...]:
    """The options of a configuration besides the files and span read here, as `name=value`."""
    out = []
    for section in root:
        if section.tag in _NOT_RUN:
            continue
        for el in [section] if section.get("value") is not None else list(section):
            if el.tag not in _READ and el.get("value") is not None and not _written(el.tag):
                out.append(f"{el.tag}={el.get('value')}")
    return tuple(out)


def _written(option: str) -> bool:
    """An option that names what SUMO writes or reports (`tripinfo-output`, `log`), not how it runs."""
    return "output" in option or "log" in option or option in ("verbose", "no-warnings", "precision")


def check_edges(route_file: Path, net: sumolib.net.Net, net_name: str) -> bool:
    """Refuse a route file naming an edge the network lacks; True when some demand needs routing."""
    needs_routing = False
    try:
        for _, el in ET.iterparse(route_file):
            if el.tag == "route" and el.get("id") and el.get("edges"):   # a named route of its own
                _known(cast(str, el.get("edges")).split(), net, route_file, f"route {el.get('id')}", net_name)
            elif el.tag in _DEMAND_TAGS:
                inner = el.find("route")
                edges = [cast(str, el.get(k)) for k in ("from", "to") if el.get(k)] + (el.get("via") or "").split()
                edges += (inner.get("edges") or "").split() if inner is not None else []
                _known(edges, net, route_file, f"{el.tag} {el.get('id')}", net_name)
                if inner is None and not el.get("route") and (el.get("from") or el.get("to")):
                    needs_routing = True
                el.clear()
    except ET.ParseError as exc:
        raise UserError(f"{route_file}: not a readable SUMO route file ({exc})") from exc
    return needs_routing


def _known(edges: list[str], net: sumolib.net.Net, route_file: Path, what: str, net_name: str) -> None:
    for e in edges:
        if not net.hasEdge(e):
            raise UserError(f"{route_file}: {what} names edge {e!r}, which {net_name} does not have")


def routed_demand(net_path: Path, route_files: list[Path], additional: list[Path], out: Path,
                  span_s: tuple[int | None, int | None] = (None, None), notes: list[str] | None = None) -> Path:
    """One route file with every vehicle routed, as SUMO runs the given files: vehicles and flows
    keep the routes they have; only trips and flows given by origin and destination are routed
    (duarouter, with the scenario's `additional` files for their vehicle types and stops), and
    `notes` then says so. Several files are merged into one in departure order.
    `span_s` is the scenario's begin and end (a `.sumocfg`'s): the vehicles SUMO would never
    insert there are left out, so that the plan is made for the demand the scenario runs."""
    for f in route_files:
        if not f.is_file():
            raise UserError(f"--routes {f}: file not found")
    net = sumolib.net.readNet(str(net_path))
    needs = [check_edges(f, net, net_path.name) for f in route_files]
    if not any(needs):
        merged = route_files[0] if len(route_files) == 1 else merge_routes(route_files, out)
        return within_span(merged, span_s, out)
    out.parent.mkdir(parents=True, exist_ok=True)
    # --skip-new-routes: a vehicle that has a route keeps it (duarouter would otherwise route it anew)
    args = ["-n", str(net_path), "-r", ",".join(str(f) for f in route_files), "-o", str(out),
            "--no-step-log", "--no-warnings", "--ignore-errors", "false", "--write-trips", "false",
            "--skip-new-routes"]
    if additional:
        args += ["-a", ",".join(str(a) for a in additional)]
    try:
        run_binary("duarouter", args)
    except RuntimeError as exc:
        last = str(exc).strip().splitlines()[-1] if str(exc).strip() else str(exc)
        raise UserError(f"{', '.join(f.name for f in route_files)}: duarouter cannot route the demand "
                        f"({last})") from exc
    _drop_types(out, additional)
    if notes is not None:
        routed = ", ".join(f.name for f, n in zip(route_files, needs) if n)
        notes.append(f"demand: the trips and flows of {routed} given by origin and destination were routed "
                     f"with duarouter ({out}); every vehicle with a route keeps it")
    return within_span(out, span_s, out)


def _drop_types(routes: Path, additional: list[Path]) -> None:
    """Leave out of duarouter's output the vehicle types it copied from the additional files: every
    run loads those files too, and SUMO refuses a type defined twice."""
    types = {el.get("id") for a in additional for el in ET.parse(a).getroot().iter()
             if el.tag in ("vType", "vTypeDistribution")}
    if not types:
        return
    tree = ET.parse(routes)
    root = tree.getroot()
    for el in [el for el in root if el.tag in ("vType", "vTypeDistribution") and el.get("id") in types]:
        root.remove(el)
    tree.write(routes, encoding="UTF-8", xml_declaration=True)


def merge_routes(route_files: list[Path], out: Path) -> Path:
    """Several route files as one, as SUMO loads them: the definitions (vehicle types, routes)
    first, then the vehicles, flows and persons in departure order, of the first file first where
    they depart together."""
    defs: list[ET.Element] = []
    demand: list[tuple[float, int, ET.Element]] = []
    for f in route_files:
        try:
            root = ET.parse(f).getroot()
        except ET.ParseError as exc:
            raise UserError(f"{f}: not a readable SUMO route file ({exc})") from exc
        for el in root:
            if el.tag in (*_DEMAND_TAGS, "person", "personFlow", "container", "containerFlow"):
                t = el.get("depart", el.get("begin", "0"))
                demand.append((float(t) if t.replace(".", "", 1).isdigit() else 0.0, len(demand), el))
            else:
                defs.append(el)
    root = ET.Element("routes")
    root.extend(defs)
    root.extend(el for _, _, el in sorted(demand, key=lambda d: (d[0], d[1])))
    out.parent.mkdir(parents=True, exist_ok=True)
    ET.ElementTree(root).write(out, encoding="UTF-8", xml_declaration=True)
    return out


def within_span(route_file: Path, span_s: tuple[int | None, int | None], out: Path) -> Path:
    """The route file as SUMO runs it from `begin` to `end`: a vehicle departing before the
    begin or at the end or later is dropped, a flow is cut to the span. The file itself when
    all of it is inside, else the cut copy written to `out`."""
    begin, end = (float("-inf") if span_s[0] is None else span_s[0],
                  float("inf") if span_s[1] is None else span_s[1])
    tree = ET.parse(route_file)
    root, cut = tree.getroot(), False
    for el in list(root):
        if el.tag == "flow":
            b, e = float(el.get("begin", 0)), float(el.get("end", 3600))
            lo, hi = max(b, begin), min(e, end)
            if (lo, hi) == (b, e):
                continue
            cut = True
            if hi <= lo:
                root.remove(el)
                continue
            if el.get("number"):   # the same vehicles an hour, as the cut leaves the flow's rate alone
                el.set("number", str(round(int(float(cast(str, el.get("number")))) * (hi - lo) / (e - b))))
            el.set("begin", f"{lo:g}")
            el.set("end", f"{hi:g}")
        elif el.tag in (*_DEMAND_TAGS, "person"):
            dep = el.get("depart", "0")
            if dep.replace(".", "", 1).isdigit() and not begin <= float(dep) < end:
                root.remove(el)
                cut = True
    if not cut:
        return route_file
    out.parent.mkdir(parents=True, exist_ok=True)
    tree.write(out, encoding="UTF-8", xml_declaration=True)
    return out


def departures(el: ET.Element) -> list[float]:
    """Departure times of one `vehicle`, `trip` or `flow` element, as SUMO spaces a flow's vehicles."""
    if el.tag != "flow":
        dep = el.get("depart", "0")
        return [float(dep)] if dep.replace(".", "", 1).isdigit() else [0.0]
    b, e = float(el.get("begin", 0)), float(el.get("end", 3600))
    if el.get("number"):
        n = int(float(cast(str, el.get("number"))))
    elif el.get("vehsPerHour") or el.get("perHour"):
        n = round((e - b) * float(cast(str, el.get("vehsPerHour") or el.get("perHour"))) / 3600)
    elif el.get("period"):
        n = int((e - b) // max(float(cast(str, el.get("period")).split("(")[-1].rstrip(")") or 1), 1e-6))
    elif el.get("probability"):
        n = round((e - b) * float(cast(str, el.get("probability"))))
    else:
        n = 0
    return [b + k * (e - b) / n for k in range(n)] if n else []
