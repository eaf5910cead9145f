"""Offsets that coordinate each arterial: a two-way green wave on the coordinated phase ETWT.

An *arterial* is a chain of intersections linked east-west, each feeding the next one's W
approach. Per period the arterial runs one common cycle (the longest its intersections need).
For every adjacent pair the relative offset is chosen, on a 1 s grid, to maximise the share of
each direction's platoon that arrives on green: the platoon leaves the upstream ETWT green and
travels the link at the progression speed; the two directions are weighted by their through
flow. An arterial is a path, so choosing each pair's offset on its own is the exact optimum of
the summed objective.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import numpy as np
import sumolib

from pipeline.district import SignalSettings
from pipeline.network import Network
from pipeline.plan import PeriodProgram
from planner.synthesis import retime

COORDINATED = "ETWT"
START_UP_S = 2.0          # a platoon's head needs this long to get going after the green starts


@dataclass(frozen=True)
class Link:
    """One arterial link between adjacent intersections, as travel times in each direction."""

    west: str
    east: str
    eastbound_s: float    # from the west intersection's stop line to the east one's
    westbound_s: float


def arterials(network: Network) -> list[list[str]]:
    """Chains of two or more intersections linked east-west, each listed from west to east."""
    east_of: dict[str, str] = {}
    for iid in network.intersections:
        west = network.upstream(iid, "W")
        if west is not None and network.upstream(west, "E") == iid:
            east_of[west] = iid
    has_west = set(east_of.values())
    chains = []
    for head in sorted(i for i in east_of if i not in has_west):
        chain = [head]
        while chain[-1] in east_of and east_of[chain[-1]] not in chain:
            chain.append(east_of[chain[-1]])
        chains.append(chain)
    return chains


@lru_cache(maxsize=8)
def _edge_times(net_path: str) -> dict[str, float]:
    """Free-flow seconds to drive each edge at its speed limit."""
    net = sumolib.net.readNet(net_path)
    return {e.getID(): e.getLength() / max(e.getSpeed(), 0.1) for e in net.getEdges()}


def arterial_links(network: Network, chain: list[str], speed_factor: float = 1.0) -> list[Link]:
    """Travel times along an arterial's links: the approach edges back to the previous junction."""
    times = _edge_times(str(network.path))
    out = []
    for west, east in zip(chain, chain[1:]):
        eb = sum(times[e] for e in network.intersections[east].approach_chains["W"]) / speed_factor
        wb = sum(times[e] for e in network.intersections[west].approach_chains["E"]) / speed_factor
        out.append(Link(west, east, eb, wb))
    return out


def _green_mask(cycle: int, start: float, length: float) -> np.ndarray:
    t = np.arange(cycle)
    return ((t - start) % cycle) < length


def pair_offset(cycle: int, green_w: int, green_e: int, link: Link, weight_eb: float,
                weight_wb: float) -> int:
    """Offset of the east intersection's ETWT green relative to the west one's, in [0, cycle)."""
    best, best_d = -1.0, 0
    wb_weight = weight_wb / (weight_eb + weight_wb) if weight_eb + weight_wb > 0 else 0.5
    eb_platoon = _green_mask(cycle, link.eastbound_s + START_UP_S, green_w)  # arrivals at east
    for d in range(cycle):
        on_green_e = (eb_platoon & _green_mask(cycle, d, green_e)).sum() / max(green_w, 1)
        wb_platoon = _green_mask(cycle, d + link.westbound_s + START_UP_S, green_e)  # arrivals at west
        on_green_w = (wb_platoon & _green_mask(cycle, 0, green_w)).sum() / max(green_e, 1)
        score = (1 - wb_weight) * on_green_e + wb_weight * on_green_w
        if score > best + 1e-9:
            best, best_d = score, d
    return best_d


def coordinated_green_start(program: PeriodProgram) -> int:
    """Seconds from the program's start to the start of its coordinated green."""
    t = 0
    for ph in program.phases:
        if ph.name == COORDINATED:
            return t
        t += ph.duration_s
    raise ValueError(f"program {program.start}-{program.end} has no {COORDINATED} phase")


def green_wave(network: Network, chain: list[str], programs: dict[str, PeriodProgram],
               flows: dict[str, tuple[float, float]], speed_factor: float = 1.0) -> dict[str, int]:
    """Program offsets along one arterial whose programs share a cycle.

    `flows[iid]` is (eastbound, westbound) through flow entering that intersection: W and E
    approaches. The westmost intersection keeps offset 0 for its coordinated green.
    """
    cycle = programs[chain[0]].cycle_s
    if any(programs[i].cycle_s != cycle for i in chain):
        raise ValueError("a green wave needs one common cycle along the arterial")
    green_start = {chain[0]: 0}
    for link in arterial_links(network, chain, speed_factor):
        gw = _green_of(programs[link.west])
        ge = _green_of(programs[link.east])
        d = pair_offset(cycle, gw, ge, link, flows.get(link.east, (1.0, 1.0))[0],
                        flows.get(link.west, (1.0, 1.0))[1])
        green_start[link.east] = (green_start[link.west] + d) % cycle
    # SUMO starts a program at simulation time == offset (mod cycle)
    return {i: (green_start[i] - coordinated_green_start(programs[i])) % cycle for i in chain}


def _green_of(program: PeriodProgram) -> int:
    return next(p.green_s for p in program.phases if p.name == COORDINATED)


def coordinate_period(network: Network, programs: dict[str, PeriodProgram], signal: SignalSettings,
                      flows: dict[str, tuple[float, float]], speed_factor: float = 1.0
                      ) -> dict[str, PeriodProgram]:
    """One period's programs with a common cycle per arterial and green-wave offsets."""
    out = dict(programs)
    for chain in arterials(network):
        chain = [i for i in chain if i in programs]
        if len(chain) < 2:
            continue
        cycle = max(programs[i].cycle_s for i in chain)
        common = {i: retime(programs[i], network.intersections[i], signal, cycle) for i in chain}
        offsets = green_wave(network, chain, common, flows, speed_factor)
        for i in chain:
            out[i] = retime(common[i], network.intersections[i], signal, cycle, offsets[i])
    return out
