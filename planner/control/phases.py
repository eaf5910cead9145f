"""The phases a signal-control policy chooses among at one signal, each with what it serves.

On a plain four-leg cross (`pipeline.network.Intersection`) they are the paper's four, in the
prompt's order (ETWT, ELWL, NTST, NLSL), with the greens the product synthesises for them. On any
other signal (`pipeline.signals.Signal`: a T-junction, a joined cluster, five legs, U-turn links)
they are the incumbent's own green phases P0, P1, ... with its own link states, each named by the
movements it serves ("P2: N and S through and right"). The observation, the prompt, the answer
parser, max-pressure, the rollout's controller and the incident flow read one `PhaseList`.

A side is where traffic comes from (N, E, S, W, from the approach's heading, as `pipeline.network`
reads it); a movement is T, L, R or U. On a signal, a link green in every phase (a free right turn)
serves no phase in particular: it is left out of what each phase serves.
"""

from __future__ import annotations

from dataclasses import dataclass

from pipeline.errors import UserError
from pipeline.network import PHASE_MOVEMENTS, Intersection, Network
from pipeline.signals import Signal

# Prompt order of the paper's template.
PROMPT_PHASES = ("ETWT", "ELWL", "NTST", "NLSL")
SIDES = ("N", "E", "S", "W")
MOVEMENT_WORDS = {"T": "through", "L": "left", "R": "right", "U": "U-turn"}
SIDE_WORDS = {"N": "North", "E": "East", "S": "South", "W": "West"}
# A name a model may box on a signal that is not a four-phase cross: P0, P1, ...
SIGNAL_PHASE_PATTERN = r"P[0-9]{1,2}"


@dataclass(frozen=True)
class Stream:
    """One controlled vehicle link as a policy sees it: the side it arrives from and its movement."""

    index: int
    side: str
    movement: str
    from_edge: str
    from_lane: str
    to_edge: str
    to_lane: str


@dataclass(frozen=True)
class ControlPhase:
    """One phase a policy may choose: its green and yellow states, its label, what it serves."""

    name: str
    label: str                                   # e.g. "Eastern and western through lanes"
    green_state: str
    yellow_state: str
    serves: tuple[tuple[str, str], ...]          # (side, movement) it gives a green
    columns: tuple[tuple[str, tuple[str, ...]], ...]   # observed: (side, movements), one count column each

    @property
    def sides(self) -> tuple[str, ...]:
        return tuple(s for s in SIDES if any(side == s for side, _ in self.serves))


@dataclass(frozen=True)
class PhaseList:
    """The phases of one signal, in prompt order, with the streams and approach chains they observe."""

    signal_id: str                               # the id observations and decisions carry
    tls_id: str
    phases: tuple[ControlPhase, ...]
    red_state: str
    streams: tuple[Stream, ...]
    chains: dict[str, list[str]]                 # stop-line edge -> edges back to the last junction
    travel_s: dict[str, float]                   # stop-line edge -> free-flow time along its chain
    paper: bool                                  # the paper's four phases on a four-leg cross

    @property
    def names(self) -> tuple[str, ...]:
        return tuple(p.name for p in self.phases)

    def phase(self, name: str) -> ControlPhase:
        for p in self.phases:
            if p.name == name:
                return p
        raise KeyError(f"signal {self.signal_id}: no phase {name!r}; it has {', '.join(self.names)}")

    def edges_of(self, side: str) -> list[str]:
        """Stop-line edges arriving from one side."""
        return sorted({s.from_edge for s in self.streams if s.side == side})

    @property
    def sides(self) -> tuple[str, ...]:
        return tuple(s for s in SIDES if any(st.side == s for st in self.streams))

    def current(self, state: str) -> str | None:
        """The phase whose protected greens show in a running signal's state (None in a change)."""
        found = [p for p in self.phases if len(state) == len(p.green_state)
                 and any(w == "G" for w in p.green_state)
                 and all(s in "Gg" for s, w in zip(state, p.green_state) if w == "G")]
        if self.paper or not found:
            return found[0].name if found else None
        exact = [p for p in found if p.green_state == state]
        return (exact or sorted(found, key=lambda p: -p.green_state.count("G")))[0].name


def paper_phases(inter: Intersection) -> PhaseList:
    """The paper's four phases on a four-leg cross (right turns always allowed, never observed)."""
    streams = tuple(Stream(lk.index, lk.approach, lk.movement, inter.approach_edges[lk.approach], lk.from_lane,
                           inter.exit_edges.get((lk.approach, lk.movement), ""), lk.to_lane)
                    for lk in inter.links)
    phases = []
    for name in PROMPT_PHASES:
        apps, mov = PHASE_MOVEMENTS[name]
        green = inter.green_state(name)
        serves = tuple(sorted({(s.side, s.movement) for s in streams if green[s.index] in "Gg"
                               and (s.movement != "R" or mov == "T")}))
        phases.append(ControlPhase(name, PAPER_LABELS[name], green, inter.yellow_state(name), serves,
                                   tuple((a, (mov,)) for a in apps)))
    chains = {inter.approach_edges[a]: chain for a, chain in inter.approach_chains.items()}
    travel = {inter.approach_edges[a]: t for a, t in inter.approach_travel_s.items()}
    return PhaseList(inter.id, inter.tls_id, tuple(phases), inter.red_state(), streams, chains, travel, True)


def paper_groups(inter: Intersection, sig: Signal) -> dict[str, str]:
    """Each of the paper's four phases as the incumbent's own phase group that gives the same
    through and left links a green (right turns aside: the paper lets them go on red), where every
    one of the four has exactly one such group; else nothing. A policy's greens on the paper's phases
    are then greens of the street's own program."""
    rights = {lk.index for lk in inter.links if lk.movement == "R"}

    def served(state: str) -> frozenset[int]:
        return frozenset(i for i, c in enumerate(state) if c in "Gg" and i not in rights)

    by_links: dict[frozenset[int], list[str]] = {}
    for g in sig.groups:
        by_links.setdefault(served(g.green_state), []).append(g.name)
    out = {}
    for name in PROMPT_PHASES:
        found = by_links.get(served(inter.green_state(name)), [])
        if len(found) != 1:
            return {}
        out[name] = found[0]
    return out


PAPER_LABELS = {
    "ETWT": "Eastern and western through lanes",
    "ELWL": "Eastern and western left lanes",
    "NTST": "North and south through lanes",
    "NLSL": "North and south left lanes",
}


def signal_phases(sig: Signal) -> PhaseList:
    """A signal's own green phases, each named by the movements it serves."""
    why = sig.untimable()
    if why:
        raise UserError(f"signal {sig.id} cannot be driven by a policy: {why}")
    vehicle = [lk for lk in sig.links if lk.movement]
    streams = tuple(Stream(lk.index, sig.approaches.get(lk.from_edge, "N"), lk.movement, lk.from_edge, lk.from_lane,
                           lk.to_edge, lk.to_lane) for lk in vehicle)
    always = {s.index for s in streams if all(g.green_state[s.index] in "Gg" for g in sig.groups)}
    pedestrian = {lk.index for lk in sig.links if not lk.movement}
    red = "".join(c if i in always else "r" for i, c in enumerate(sig.groups[0].green_state))
    phases = []
    for g in (g for g in sig.groups if not g.is_walk):   # an all-red walk serves no vehicle a policy could call
        own = [s for s in streams if g.green_state[s.index] in "Gg" and s.index not in always]
        serves = tuple(sorted({(s.side, s.movement) for s in own}))
        walk = any(g.green_state[i] in "Gg" for i in pedestrian if i < len(g.green_state))
        yellow = "".join("y" if c in "Gg" and i not in always else c for i, c in enumerate(g.green_state))
        phases.append(ControlPhase(g.name, movement_label(serves, walk), g.green_state, yellow, serves,
                                   _columns(serves)))
    return PhaseList(sig.id, sig.id, tuple(phases), red, streams, dict(sig.incoming), dict(sig.travel_s), False)


def _columns(serves: tuple[tuple[str, str], ...]) -> tuple[tuple[str, tuple[str, ...]], ...]:
    """One observed column per side, over every movement the phase serves from it."""
    return tuple((side, tuple(m for m in MOVEMENT_WORDS if (side, m) in serves))
                 for side in SIDES if any(s == side for s, _ in serves))


def movement_label(serves: tuple[tuple[str, str], ...], walk: bool = False) -> str:
    """What a phase serves in words: sides with the same movements together, e.g. "N and S through and
    right; E left"."""
    by_side = {side: tuple(m for m in MOVEMENT_WORDS if (side, m) in serves) for side in SIDES}
    parts, done = [], set()
    for side in SIDES:
        movs = by_side[side]
        if not movs or side in done:
            continue
        same = [s for s in SIDES if by_side[s] == movs]
        done.update(same)
        words = [MOVEMENT_WORDS[m] for m in movs]
        what = " and ".join(words) if len(words) < 3 else ", ".join(words[:-1]) + " and " + words[-1]
        parts.append(f"{' and '.join(same)} {what}")
    if walk:
        parts.append("pedestrians crossing")
    return "; ".join(parts) or "no movement of its own"


def phase_lists(network: Network) -> dict[str, PhaseList]:
    """Every signal a policy can drive: the four-leg crosses on the paper's phases, every other signal
    on its own (a signal whose program has nothing to time is left to it)."""
    out = {iid: paper_phases(inter) for iid, inter in network.intersections.items()}
    crosses = {inter.tls_id for inter in network.intersections.values()}
    for sid, sig in network.signals.items():
        if sid not in crosses and sid not in out and sig.untimable() is None:
            out[sid] = signal_phases(sig)
    return out


def phase_list(network: Network, signal_id: str) -> PhaseList:
    """One signal's phases; a signal no policy can drive, or an unknown one, is a user error."""
    if signal_id in network.intersections:
        return paper_phases(network.intersections[signal_id])
    crosses = {inter.tls_id for inter in network.intersections.values()}
    sig = network.signals.get(signal_id)
    if sig is not None and signal_id not in crosses:
        return signal_phases(sig)
    known = sorted(set(network.intersections) | (set(network.signals) - crosses))
    raise UserError(f"{network.path}: no signalised intersection {signal_id!r}; known: {', '.join(known) or 'none'}")
