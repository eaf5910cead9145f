"""The detector map (`detectors.csv`): the SUMO lane or edge each count detector counts.

Columns: `detector_id`; `lane` or `edge` (one per row); optional `movement`, the turns (L/T/R,
space-separated) a detector counts when its lane serves more than it does. Other columns (the
template's intersection_id and approach) are for the engineer and not read. A row without a
detector_id is a lane without a detector. Every lane and edge is checked against the network,
and each lane may be counted by one detector only, so no vehicle is counted twice.

Assumption where no survey says otherwise: a detector's vehicles split evenly over its lanes and
each lane's vehicles evenly over the turns its connections in the network serve.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import pandas as pd
import sumolib

from pipeline.district import District
from pipeline.errors import UserError
from pipeline.network import Network
from pipeline.schema import KEYS, NO_KEY
from pipeline.turns import TurnRatios, read_text_table

_DIRECTION = {"s": "T", "l": "L", "L": "L", "r": "R", "R": "R", "t": "U"}
COLUMNS = "detector_id, lane or edge, and optionally movement"


@dataclass(frozen=True)
class Turn:
    """A turn a detector's vehicles make at the junction ahead, with the share assumed to make it."""

    from_edge: str
    to_edge: str
    movement: str                    # L/T/R (U for a U-turn)
    share: float


@dataclass(frozen=True)
class Detector:
    """One detector: the edge and lanes it counts, and the turns its vehicles make."""

    id: str
    edge: str
    lanes: tuple[str, ...]
    turns: tuple[Turn, ...]
    row: int


@dataclass(frozen=True)
class DetectorMap:
    """Every detector of a district, and the edges whose every lane is counted."""

    path: Path
    detectors: dict[str, Detector]
    full_edges: tuple[str, ...]      # edges counted in full: their count is an edge count
    notes: tuple[str, ...]
    # turns off a partly counted edge whose every lane is counted by detectors of that turn alone
    # (a turn pocket's detector): their sum is the turn's count
    turn_counted: dict[tuple[str, str], tuple[str, ...]] = field(default_factory=dict)

    def on_edge(self, edge: str) -> list[Detector]:
        return [d for d in self.detectors.values() if d.edge == edge]


def read_detectors(path: Path | str, network: Network) -> DetectorMap:
    """Read and check `detectors.csv` against the network; a bad row is one UserError line."""
    path = Path(path)
    table = read_text_table(path)
    if "detector_id" not in table.columns:
        raise UserError(f"{path}: field 'detector_id' is missing; expected columns {COLUMNS}")
    if "lane" not in table.columns and "edge" not in table.columns:
        raise UserError(f"{path}: neither field 'lane' nor field 'edge'; expected columns {COLUMNS}")
    net = sumolib.net.readNet(str(network.path))
    detectors: dict[str, Detector] = {}
    counted_by: dict[str, Detector] = {}          # lane -> the detector counting it
    for row, r in enumerate(table.to_dict("records")):
        det = _cell(r, "detector_id")
        if not det:
            continue
        if det in detectors:
            raise UserError(f"{path}: row {row}: detector_id {det!r} is listed twice (also row "
                            f"{detectors[det].row}); expected each detector once")
        lane_id, edge_id = _cell(r, "lane"), _cell(r, "edge")
        if bool(lane_id) == bool(edge_id):
            which = "both a lane and an edge" if lane_id else "neither a lane nor an edge"
            raise UserError(f"{path}: row {row}: detector {det!r} has {which}; expected one of them")
        if lane_id:
            if not _has_lane(net, lane_id):
                raise UserError(f"{path}: row {row}: lane {lane_id!r} of detector {det!r} is not a lane of "
                                f"{network.path.name}; expected a lane id, e.g. from the template")
            lanes = [net.getLane(lane_id)]
        else:
            if not net.hasEdge(edge_id):
                raise UserError(f"{path}: row {row}: edge {edge_id!r} of detector {det!r} is not an edge of "
                                f"{network.path.name}")
            lanes = [ln for ln in net.getEdge(edge_id).getLanes() if ln.allows("passenger")]
            if not lanes:
                raise UserError(f"{path}: row {row}: edge {edge_id!r} of detector {det!r} has no lane for cars")
        for ln in lanes:
            other = counted_by.get(ln.getID())
            if other is not None:
                raise UserError(f"{path}: row {row}: lane {ln.getID()!r} of detector {det!r} is already "
                                f"counted by detector {other.id!r} (row {other.row}); expected one "
                                "detector per lane, or its vehicles are counted twice")
        detector = Detector(det, lanes[0].getEdge().getID(), tuple(ln.getID() for ln in lanes),
                            _turns(lanes, _cell(r, "movement"), path, row, det), row)
        detectors[det] = detector
        counted_by.update({ln: detector for ln in detector.lanes})
    if not detectors:
        raise UserError(f"{path}: no row has a detector_id; expected each detector's id beside its lane")
    full, notes = _coverage(detectors, counted_by, net, path)
    exact = _turns_counted(detectors, counted_by, net, full)
    return DetectorMap(path, detectors, full, tuple(notes), exact)


def _has_lane(net, lane_id: str) -> bool:
    edge, _, index = lane_id.rpartition("_")
    return net.hasEdge(edge) and index.isdigit() and int(index) < len(net.getEdge(edge).getLanes())


def _cell(r: dict, name: str) -> str:
    return str(r.get(name, "") or "").strip()


def _turns(lanes: list, named: str, path: Path, row: int, det: str) -> tuple[Turn, ...]:
    """The turns the lanes' connections serve; `named` keeps only those a turn-lane detector counts."""
    served: list[list[tuple[str, str, str]]] = []
    for ln in lanes:
        seen: dict[str, tuple[str, str, str]] = {}
        for c in ln.getOutgoing():
            to = c.getToLane().getEdge().getID()
            seen.setdefault(to, (ln.getEdge().getID(), to, _DIRECTION.get(c.getDirection(), "T")))
        served.append(list(seen.values()))
    if named:
        wanted = named.split()
        have = {t[2] for lane in served for t in lane}
        bad = [m for m in wanted if m not in have]
        if bad:
            raise UserError(f"{path}: row {row}: field 'movement' of detector {det!r} names {' '.join(bad)}, "
                            f"which its lane does not serve; expected some of {' '.join(sorted(have)) or '(none)'}")
        served = [[t for t in lane if t[2] in wanted] for lane in served]
    shares: dict[tuple[str, str, str], float] = {}
    for lane in served:
        for t in lane:
            shares[t] = shares.get(t, 0.0) + 1.0 / len(lane) / len(served)
    return tuple(Turn(f, to, m, s) for (f, to, m), s in shares.items())


def _coverage(detectors: dict[str, Detector], counted_by: dict[str, Detector], net,
              path: Path) -> tuple[tuple[str, ...], list[str]]:
    """Edges with every lane counted (their sum is the edge's count) and a note per partial one."""
    full, notes = [], []
    for edge in sorted({d.edge for d in detectors.values()}):
        lanes = [ln.getID() for ln in net.getEdge(edge).getLanes() if ln.allows("passenger")]
        missing = [ln for ln in lanes if ln not in counted_by]
        if missing:
            notes.append(f"{path}: edge {edge}: {len(lanes) - len(missing)} of its {len(lanes)} lanes have a "
                         f"detector ({', '.join(missing)} none); its counts shape the movements but not "
                         "the edge's total in the demand, except a turn whose every lane they count")
        else:
            full.append(edge)
    return tuple(full), notes


def _turns_counted(detectors: dict[str, Detector], counted_by: dict[str, Detector], net,
                   full: tuple[str, ...]) -> dict[tuple[str, str], tuple[str, ...]]:
    """Turns off partly counted edges that their detectors count exactly: every car lane with a
    connection to the turn's exit is counted by a detector that counts that turn and nothing else."""
    out: dict[tuple[str, str], tuple[str, ...]] = {}
    for edge in sorted({d.edge for d in detectors.values()} - set(full)):
        serving: dict[str, set[str]] = {}
        for ln in net.getEdge(edge).getLanes():
            if ln.allows("passenger"):
                for c in ln.getOutgoing():
                    serving.setdefault(c.getToLane().getEdge().getID(), set()).add(ln.getID())
        for to, lanes in sorted(serving.items()):
            if not all(ln in counted_by for ln in lanes):
                continue
            by = {counted_by[ln] for ln in lanes}
            if all({(t.from_edge, t.to_edge) for t in d.turns} == {(edge, to)} and set(d.lanes) <= lanes
                   for d in by):
                out[(edge, to)] = tuple(sorted(d.id for d in by))
    return out


def turn_shares(dmap: DetectorMap, network: Network, ratios: TurnRatios | None = None) -> pd.DataFrame:
    """Per detector, the turns its vehicles make and the share making each: the survey's ratios
    where `turns.csv` covers its approach, else its lanes' split. Columns: detector_id, from_edge,
    to_edge, share and the Counts keys of the movement (NO_KEY where no planned signal controls it)."""
    movement_of = {(r["from_edge"], r["to_edge"]): (r["intersection_id"], r["approach"], r["movement"])
                   for r in network.movement_table}
    exit_of = {(r["intersection_id"], r["approach"], r["movement"]): (r["from_edge"], r["to_edge"])
               for r in network.movement_table}
    approach_of = {edge: (i.id, a) for i in network.intersections.values() for a, edge in i.approach_edges.items()}
    rows = []
    for d in dmap.detectors.values():
        survey = (ratios or {}).get(approach_of.get(d.edge, ("", "")))
        if survey:   # the approach's total times the survey's ratio, whatever lane counted it
            iid, app = approach_of[d.edge]
            rows += [(d.id, *exit_of[(iid, app, m)], share, iid, app, m) for m, share in survey.items()]
            continue
        for t in d.turns:
            keys = movement_of.get((t.from_edge, t.to_edge), (NO_KEY, NO_KEY, NO_KEY))
            rows.append((d.id, t.from_edge, t.to_edge, t.share, *keys))
    return pd.DataFrame(rows, columns=["detector_id", "from_edge", "to_edge", "share", *KEYS])


def movement_volumes(series: pd.DataFrame, shares: pd.DataFrame, values: list[str]) -> pd.DataFrame:
    """Detector-keyed rows (counts or a forecast) as movement rows: each detector's volume times the
    share of each movement it feeds, summed per movement and interval. Quantiles are summed as
    they are, which overstates the spread of a movement fed by several detectors a little."""
    feeds = shares[shares["intersection_id"] != NO_KEY].rename(columns={"intersection_id": "iid"})
    m = series.drop(columns=["approach", "movement"]).rename(columns={"intersection_id": "detector_id"}).merge(
        feeds[["detector_id", "share", "iid", "approach", "movement"]], on="detector_id")
    for v in values:
        m[v] = m[v] * m["share"]
    out = (m.rename(columns={"iid": "intersection_id"})
           .groupby([*KEYS, "interval_start", "interval_s"], as_index=False)[values].sum())
    return out


def district_detectors(district: District, network: Network) -> tuple[DetectorMap, pd.DataFrame] | None:
    """A detector district's map and its detectors' turn shares; None for a movement district."""
    if district.detectors_file is None:
        return None
    from pipeline.turns import read_turns
    dmap = read_detectors(district.detectors_file, network)
    ratios = read_turns(district.turns_file, network) if district.turns_file is not None else None
    return dmap, turn_shares(dmap, network, ratios)
