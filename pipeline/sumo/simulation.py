"""One libsumo simulation per process: start it, step it, and measure what engineers judge plans by.

`Simulation` is a context manager around libsumo. A controller (a policy rollout) can step it and
set phases; a fixed-time run just steps to the end. Network metrics come from SUMO's tripinfo
output (unfinished trips included), approach queues are sampled from the control loop, and
approach delay from SUMO's edgeData `timeLoss`.
"""

from __future__ import annotations

import os
import tempfile
import xml.etree.ElementTree as ET
from collections.abc import Sequence
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import cast

from pipeline.los import level_of_service
from pipeline.network import Network
from pipeline.sumo import binary
from pipeline.sumo.emergency import EMERGENCY_TYPE, EmergencyMetrics, emergency_metrics
from pipeline.sumo.fresh import mark_started
from pipeline.sumo.live import libsumo

QUEUE_SAMPLE_S = 30


@dataclass
class NetworkMetrics:
    vehicles_loaded: int = 0
    vehicles_arrived: int = 0
    unfinished: int = 0
    teleports: int = 0
    mean_delay_s: float = 0.0         # tripinfo timeLoss
    mean_travel_time_s: float = 0.0
    mean_waiting_s: float = 0.0
    mean_stops: float = 0.0           # tripinfo waitingCount
    queue_mean_veh: float = 0.0       # mean over approaches and samples of halting vehicles
    queue_max_veh: float = 0.0        # worst approach, worst sample
    throughput_veh: int = 0


@dataclass
class ApproachMetrics:
    intersection_id: str
    approach: str
    control_delay_s: float
    los: str
    queue_mean_veh: float
    queue_max_veh: float
    vehicles: int


@dataclass
class SimulationResult:
    network: NetworkMetrics
    approaches: list[ApproachMetrics] = field(default_factory=list)
    emergency: EmergencyMetrics | None = None    # only when the demand has emergency vehicles

    def to_rows(self, **labels) -> tuple[dict, list[dict]]:
        """Validation-result rows (one network row, approach rows) tagged with variant/demand/seed."""
        return ({**labels, **asdict(self.network)}, [{**labels, **asdict(a)} for a in self.approaches])


class Simulation:
    """A libsumo run of a network with demand and signal programs, measured on exit."""

    def __init__(self, network: Network, routes: Path, additional: list[Path] | None = None,
                 begin_s: int = 0, end_s: int = 3600, seed: int = 1, time_to_teleport_s: int = 300):
        self.network = network
        self.routes = Path(routes)
        self.additional = [Path(a) for a in (additional or [])]
        self.begin_s, self.end_s, self.seed = begin_s, end_s, seed
        self.time_to_teleport_s = time_to_teleport_s
        self._tmp = tempfile.TemporaryDirectory(prefix="signalplan-sim-")
        self._queue_sum: dict[tuple[str, str], float] = {}
        self._queue_max: dict[tuple[str, str], float] = {}
        self._samples = 0
        self.teleports = 0
        self._closed = False
        self._lanes = {
            (i.id, app): [f"{e}_{k}" for e in chain for k in range(_lanes_of(network, e))]
            for i in network.intersections.values() for app, chain in i.approach_chains.items()}
        for sig in _beyond_four_phase(network):  # a road into any other signal is an approach too
            for edge, chain in sig.incoming.items():
                self._lanes[(sig.id, edge)] = [f"{e}_{k}" for e in chain for k in range(_lanes_of(network, e))]

    # -- lifecycle ---------------------------------------------------------------------------
    def __enter__(self) -> Simulation:
        tmp = Path(self._tmp.name)
        edge_add = tmp / "edgedata.add.xml"
        edge_add.write_text(
            f'<additional><edgeData id="delay" file="{tmp / "edgedata.xml"}" begin="{self.begin_s}" '
            f'end="{self.end_s}" excludeEmpty="true"/></additional>\n')
        adds = ",".join(str(a) for a in [*self.additional, edge_add])
        mark_started()
        libsumo.start([
            binary("sumo"), "-n", str(self.network.path), "-r", str(self.routes),
            "-a", adds, "-b", str(self.begin_s), "-e", str(self.end_s), "--seed", str(self.seed),
            "--tripinfo-output", str(tmp / "tripinfo.xml"), "--tripinfo-output.write-unfinished",
            "--statistic-output", str(tmp / "statistics.xml"),
            "--time-to-teleport", str(self.time_to_teleport_s), "--no-step-log", "--no-warnings",
            "--duration-log.disable", "--ignore-route-errors",
        ])
        return self

    def __exit__(self, *exc) -> None:
        if not self._closed:
            self._closed = True
            libsumo.close()
            self._tmp.cleanup()

    # -- stepping ----------------------------------------------------------------------------
    @property
    def time_s(self) -> float:
        return libsumo.simulation.getTime()

    def step(self, until_s: float | None = None) -> None:
        """Advance to `until_s` (or one step), sampling queues every QUEUE_SAMPLE_S seconds.

        SUMO steps itself between samples: a Python call per simulated second cost more than the
        simulation of a quiet night.
        """
        target = self.time_s + 1 if until_s is None else min(until_s, self.end_s)
        while self.time_s < target:
            sample_at = (int(self.time_s) // QUEUE_SAMPLE_S + 1) * QUEUE_SAMPLE_S
            libsumo.simulationStep(min(target, sample_at))
            if int(self.time_s) % QUEUE_SAMPLE_S == 0:
                self._sample_queues()

    def run_to_end(self) -> None:
        self.step(self.end_s)

    def _sample_queues(self) -> None:
        self._samples += 1
        for key, lanes in self._lanes.items():
            q = sum(libsumo.lane.getLastStepHaltingNumber(ln) for ln in lanes)
            self._queue_sum[key] = self._queue_sum.get(key, 0.0) + q
            self._queue_max[key] = max(self._queue_max.get(key, 0.0), q)

    # -- results -----------------------------------------------------------------------------
    def result(self) -> SimulationResult:
        """Close SUMO (flushing its outputs) and read the metrics."""
        self._closed = True
        libsumo.close()
        tmp = Path(self._tmp.name)
        try:
            net, emergency = _trip_metrics(tmp / "tripinfo.xml")
            net.teleports = self.teleports = _teleports(tmp / "statistics.xml")
            approaches = self._approach_metrics(tmp / "edgedata.xml")
        finally:
            self._tmp.cleanup()
        n = max(self._samples, 1)
        if self._queue_sum:
            net.queue_mean_veh = sum(self._queue_sum.values()) / (n * len(self._queue_sum))
            net.queue_max_veh = max(self._queue_max.values())
        return SimulationResult(net, approaches, emergency)

    def _approach_metrics(self, edgedata: Path) -> list[ApproachMetrics]:
        loss: dict[str, tuple[float, int]] = {}
        if edgedata.is_file():
            for el in ET.parse(edgedata).getroot().iter("edge"):
                tl, left = float(el.get("timeLoss", 0)), int(float(el.get("left", 0)))
                a, b = loss.get(cast(str, el.get("id")), (0.0, 0))
                loss[cast(str, el.get("id"))] = (a + tl, b + left)  # edgeData timeLoss is summed over vehicles
        n = max(self._samples, 1)

        def measured(signal_id: str, approach: str, chain: Sequence[str]) -> ApproachMetrics:
            total = sum(loss.get(e, (0.0, 0))[0] for e in chain)
            vehicles = loss.get(chain[0], (0.0, 0))[1]
            delay = total / vehicles if vehicles else 0.0
            return ApproachMetrics(signal_id, approach, round(delay, 2), level_of_service(delay),
                                   round(self._queue_sum.get((signal_id, approach), 0.0) / n, 2),
                                   self._queue_max.get((signal_id, approach), 0.0), vehicles)

        out = [measured(inter.id, app, chain) for inter in self.network.intersections.values()
               for app, chain in sorted(inter.approach_chains.items())]
        out += [measured(sig.id, edge, chain) for sig in _beyond_four_phase(self.network)
                for edge, chain in sorted(sig.incoming.items())]
        return out


def _beyond_four_phase(network: Network) -> list:
    """Signals the four-phase reading does not cover (none on a network of plain four-leg crosses)."""
    if not network.skipped:
        return []
    covered = {i.tls_id for i in network.intersections.values()}
    return [s for s in network.signals.values() if s.id not in covered]


_LANE_COUNTS: dict[str, dict[str, int]] = {}


def _lanes_of(network: Network, edge_id: str) -> int:
    """Lane count of an edge, read once per network with sumolib (libsumo is not started yet)."""
    key = str(network.path)
    if key not in _LANE_COUNTS:
        import sumolib
        _LANE_COUNTS[key] = {e.getID(): e.getLaneNumber() for e in sumolib.net.readNet(key).getEdges()}
    return _LANE_COUNTS[key].get(edge_id, 0)


def _teleports(statistics: Path) -> int:
    """Teleports of the whole run, from SUMO's statistic output."""
    el = ET.parse(statistics).getroot().find("teleports")
    return int(el.get("total", 0)) if el is not None else 0


def _trip_metrics(tripinfo: Path) -> tuple[NetworkMetrics, EmergencyMetrics | None]:
    """Every vehicle's means, and the emergency vehicles' apart (they are in both)."""
    m = NetworkMetrics()
    if not tripinfo.is_file():
        return m, None
    delay = travel = wait = stops = 0.0
    emergency: list[dict[str, str]] = []
    for _, el in ET.iterparse(tripinfo):
        if el.tag != "tripinfo":
            continue
        m.vehicles_loaded += 1
        if el.get("arrival", "-1") in ("-1", "-1.00") or float(el.get("arrival", -1)) < 0:
            m.unfinished += 1
        else:
            m.vehicles_arrived += 1
        delay += float(el.get("timeLoss", 0))
        travel += float(el.get("duration", 0))
        wait += float(el.get("waitingTime", 0))
        stops += float(el.get("waitingCount", 0))
        if el.get("vType") == EMERGENCY_TYPE:
            emergency.append(dict(el.attrib))
        el.clear()
    n = max(m.vehicles_loaded, 1)
    m.mean_delay_s, m.mean_travel_time_s = round(delay / n, 2), round(travel / n, 2)
    m.mean_waiting_s, m.mean_stops = round(wait / n, 2), round(stops / n, 3)
    m.throughput_veh = m.vehicles_arrived
    return m, emergency_metrics(emergency)


def run_fixed_time(network: Network, routes: Path, additional: list[Path], begin_s: int, end_s: int,
                   seed: int) -> SimulationResult:
    """Simulate fixed-time programs (plans, incumbent) to the end and measure."""
    sim = Simulation(network, routes, additional, begin_s, end_s, seed)
    with sim:
        sim.run_to_end()
        return sim.result()


def cpu_workers() -> int:
    return max(1, min(os.cpu_count() or 1, 8))
