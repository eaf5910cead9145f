"""Asynchronous communication network between intersection agents (Traffic-R1, Algorithm 1).

Intersections are split into two groups by position parity: the neighbour graph is two-coloured
by breadth-first search from the south-west-most intersection, which on a grid is the
checkerboard (i + j) mod 2. Each control step has two half-steps: group 1 observes, reads the
messages group 2 wrote in the previous half-step, decides and may write; then group 2 does the
same with group 1's fresh messages. A message reaches only other-group neighbours within 2 km.

With the paper's timing (15 s green, plus 3 s yellow and 2 s all-red on a change) intersections
that keep their phase decide every 15 s and those that change every 20 s, so their clocks drift
apart. A half-step is therefore one group's decisions at one instant, and a message waits in the
recipient's mailbox until the recipient next decides (the latest message of each sender is kept;
reading empties the mailbox).

Message syntax a model writes after its answer (outside `<think>`):

    \\boxed{ETWT}
    <message to="B0">Heavy eastbound platoon leaving towards you.</message>
    <message to="all">Queue spilling back on my west approach.</message>

`to` is a neighbour id or `all` (every eligible neighbour). Parsing is bounded: only the last
4,000 characters are read, at most MAX_MESSAGES tags, a body over 2,000 characters is dropped and
any other cut to MAX_MESSAGE_CHARS, tags and control characters removed; a message to an
intersection that is not an eligible neighbour is dropped.
"""

from __future__ import annotations

import re
from collections import deque
from dataclasses import dataclass

from pipeline.network import Network

NEIGHBOUR_RANGE_M = 2000.0
MAX_MESSAGES = 4
MAX_MESSAGE_CHARS = 300
_SCAN_CHARS = 4000   # only the tail of an answer is searched: a runaway answer costs nothing
_TAG = re.compile(r"<message\s+to\s*=\s*[\"']?([A-Za-z0-9_.:#-]{1,64}|all)[\"']?\s*>(.{0,2000}?)</message>",
                  re.DOTALL | re.IGNORECASE)
_MARKUP = re.compile(r"<[^>]{0,200}>")
_CONTROL = re.compile(r"[\x00-\x08\x0b-\x1f\x7f]")


@dataclass(frozen=True)
class Message:
    """A short text from one intersection agent to one neighbour."""

    sender: str
    recipient: str
    text: str
    time_s: float = 0.0


def parse_messages(answer: str, sender: str, allowed: tuple[str, ...] | list[str],
                   time_s: float = 0.0) -> list[Message]:
    """Messages written in an answer, addressed only to `allowed` neighbours, bounded in size."""
    out: list[Message] = []
    allowed = tuple(allowed)
    for m in list(_TAG.finditer(answer[-_SCAN_CHARS:]))[:MAX_MESSAGES]:
        to, text = m.group(1), m.group(2)
        text = _CONTROL.sub(" ", _MARKUP.sub("", text)).strip()[:MAX_MESSAGE_CHARS]
        if not text:
            continue
        targets = allowed if to.lower() == "all" else ((to,) if to in allowed else ())
        out.extend(Message(sender, r, text, time_s) for r in targets)
    return out


def two_groups(network: Network) -> dict[str, int]:
    """Group (0 or 1) of every intersection by position parity of the neighbour graph."""
    ids = sorted(network.intersections, key=lambda i: (network.intersections[i].x + network.intersections[i].y, i))
    group: dict[str, int] = {}
    for root in ids:
        if root in group:
            continue
        group[root] = 0
        todo = deque([root])
        while todo:
            i = todo.popleft()
            for j in network.neighbours(i, within_m=float("inf")):
                if j not in group:
                    group[j] = 1 - group[i]
                    todo.append(j)
    return group


class MessageBoard:
    """Mailboxes of the two-group network: who may write to whom, and what waits to be read."""

    def __init__(self, network: Network, within_m: float = NEIGHBOUR_RANGE_M):
        self.group = two_groups(network)
        # Only other-group neighbours within range: a same-group neighbour decides in the same
        # half-step and could not read the message in time.
        self.recipients = {i: tuple(j for j in network.neighbours(i, within_m)
                                    if self.group[j] != self.group[i])
                           for i in network.intersections}
        self._mailbox: dict[str, dict[str, Message]] = {i: {} for i in network.intersections}

    def read(self, intersection_id: str) -> list[Message]:
        """Messages waiting for an intersection (one per sender, the latest), emptying its mailbox."""
        box = self._mailbox[intersection_id]
        msgs = [box[s] for s in sorted(box)]
        box.clear()
        return msgs

    def post(self, messages: list[Message]) -> int:
        """Deliver messages to eligible recipients; returns how many were delivered."""
        n = 0
        for m in messages:
            if m.recipient in self.recipients.get(m.sender, ()):
                self._mailbox[m.recipient][m.sender] = m
                n += 1
        return n
