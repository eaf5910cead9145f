"""Offsets that coordinate each arterial (a two-way green wave on ETWT) and the arterials with each other.

An *arterial* is a chain of intersections linked east-west, each feeding the next one's W
approach. Per period the arterial runs one common cycle (the longest its intersections need).
For every adjacent pair the relative offset is chosen, on a 1 s grid, to maximise the share of
each direction's platoon that arrives on green: the platoon leaves the upstream ETWT green and
travels the link at the progression speed; the two directions are weighted by their through
flow. An arterial is a path, so choosing each pair's offset on its own is the exact optimum of
the summed objective. Arterials that share a cycle are then shifted as wholes against each
other so the cross streets' through platoons (NTST) meet green too.
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from functools import lru_cache

import numpy as np
import sumolib

from pipeline.district import SignalSettings
from pipeline.network import Network
from pipeline.plan import PeriodProgram
from planner.design.synthesis import retime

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


def green_start(program: PeriodProgram, phase: str = COORDINATED) -> int:
    """Seconds from the program's start to the start of a phase's green."""
    t = 0
    for ph in program.phases:
        if ph.name == phase:
            return t
        t += ph.duration_s
    raise ValueError(f"program {program.start}-{program.end} has no {phase} phase")


def coordinated_green_start(program: PeriodProgram) -> int:
    """Seconds from the program's start to the start of its coordinated green."""
    return green_start(program, COORDINATED)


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


def coordinate_chain(network: Network, chain: list[str], programs: dict[str, PeriodProgram],
                     signal: SignalSettings, flows: dict[str, tuple[float, float]], cycle_s: int,
                     speed_factor: float = 1.0) -> dict[str, PeriodProgram]:
    """One arterial's programs retimed to a common cycle, with green-wave offsets."""
    common = {i: retime(programs[i], network.intersections[i], signal, cycle_s) for i in chain}
    offsets = green_wave(network, chain, common, flows, speed_factor)
    return {i: retime(common[i], network.intersections[i], signal, cycle_s, offsets[i]) for i in chain}


def coordinate_period(network: Network, programs: dict[str, PeriodProgram], signal: SignalSettings,
                      flows: dict[str, tuple[float, float]], speed_factor: float = 1.0
                      ) -> dict[str, PeriodProgram]:
    """One period's programs with a common cycle per arterial (the longest it needs) and offsets."""
    out = dict(programs)
    for chain in arterials(network):
        chain = [i for i in chain if i in programs]
        if len(chain) < 2:
            continue
        cycle = max(programs[i].cycle_s for i in chain)
        out.update(coordinate_chain(network, chain, programs, signal, flows, cycle, speed_factor))
    return out


CROSS = "NTST"


def cross_links(network: Network, south: list[str], north: list[str]) -> list[tuple[str, str, float, float]]:
    """(south, north, northbound s, southbound s) for each cross street joining two arterials directly."""
    times = _edge_times(str(network.path))
    out = []
    for s in south:
        for n in north:
            if network.upstream(n, "S") == s and network.upstream(s, "N") == n:
                out.append((s, n, sum(times[e] for e in network.intersections[n].approach_chains["S"]),
                            sum(times[e] for e in network.intersections[s].approach_chains["N"])))
    return out


def align_arterials(network: Network, chains: list[list[str]], programs: dict[str, PeriodProgram],
                    cross_flows: dict[str, tuple[float, float]]) -> dict[str, PeriodProgram]:
    """Shift whole arterials against their southern neighbour so cross-street platoons meet green too.

    Shifting every offset of an arterial by the same amount keeps its own green wave; the shift
    is chosen, on a 1 s grid, to maximise the cross-street through traffic (NTST) that leaves one
    arterial on green and arrives at the next on green, weighted by flow. Arterials on another
    cycle than their neighbour cannot be aligned and keep their offsets. `cross_flows[iid]` is
    (northbound, southbound) through flow entering that intersection: S and N approaches.
    """
    out = dict(programs)
    chains = [c for c in ([i for i in chain if i in programs] for chain in chains) if c]
    for south, north in zip(chains, chains[1:]):
        links = cross_links(network, south, north)
        if not links:
            south, north = north, south
            links = cross_links(network, south, north)
        cycle = out[north[0]].cycle_s
        if not links or any(out[i].cycle_s != cycle for i in south + north):
            continue
        t = np.arange(cycle)
        best, best_shift = -1.0, 0
        for shift in range(cycle):
            score = 0.0
            for s, n, nb_s, sb_s in links:
                gs, gn = _cross_green(out[s]), _cross_green(out[n])
                start_s = out[s].offset_s + green_start(out[s], CROSS)
                start_n = out[n].offset_s + shift + green_start(out[n], CROSS)
                nb = ((t - start_s - nb_s - START_UP_S) % cycle < gs) & ((t - start_n) % cycle < gn)
                sb = ((t - start_n - sb_s - START_UP_S) % cycle < gn) & ((t - start_s) % cycle < gs)
                score += cross_flows.get(n, (1.0, 1.0))[0] * nb.sum() / max(gs, 1)
                score += cross_flows.get(s, (1.0, 1.0))[1] * sb.sum() / max(gn, 1)
            if score > best + 1e-9:
                best, best_shift = score, shift
        for i in north:
            out[i] = replace(out[i], offset_s=(out[i].offset_s + best_shift) % cycle)
    return out


def _cross_green(program: PeriodProgram) -> int:
    return next(p.green_s for p in program.phases if p.name == CROSS)
