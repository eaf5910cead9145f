"""The two-group asynchronous communication network (paper, Algorithm 1)."""

from __future__ import annotations

from pathlib import Path

import pytest

from pipeline.network import load_network
from planner.control.messaging import MAX_MESSAGE_CHARS, MAX_MESSAGES, Message, MessageBoard, parse_messages, two_groups

NET = Path(__file__).resolve().parents[2] / "districts" / "sample" / "network.net.xml"


@pytest.fixture(scope="module")
def network():
    return load_network(NET)


def test_groups_alternate_like_a_checkerboard(network):
    g = two_groups(network)
    assert set(g.values()) == {0, 1}
    for i in network.intersections:
        for j in network.neighbours(i):
            assert g[i] != g[j]
    assert g["A0"] == g["B1"] != g["B0"]


def test_recipients_are_other_group_neighbours_within_2km(network):
    board = MessageBoard(network)
    for i, rec in board.recipients.items():
        assert all(board.group[j] != board.group[i] and network.distance_m(i, j) <= 2000 for j in rec)
    assert set(board.recipients["B0"]) == {"A0", "C0", "B1"}
    near = MessageBoard(network, within_m=700)
    assert "C0" not in near.recipients["B0"]           # 780 m apart


def test_mailbox_keeps_the_latest_per_sender_and_empties_on_read(network):
    board = MessageBoard(network)
    n = board.post([Message("A0", "B0", "first"), Message("A0", "B0", "second"),
                    Message("C0", "B0", "from C0"), Message("A0", "C0", "not a neighbour"),
                    Message("B1", "A0", "same group")])
    assert n == 3
    assert [(m.sender, m.text) for m in board.read("B0")] == [("A0", "second"), ("C0", "from C0")]
    assert board.read("B0") == []
    assert board.read("C0") == [] and board.read("A0") == []


def test_message_parsing_is_bounded():
    many = "".join(f'<message to="all">m{k}</message>' for k in range(20))
    assert len(parse_messages(many, "B0", ("A0", "C0"))) == MAX_MESSAGES * 2
    long = '<message to="A0">' + "z" * 1_000 + "</message>"
    assert len(parse_messages(long, "B0", ("A0",))[0].text) == MAX_MESSAGE_CHARS
    assert parse_messages('<message to="A0">' + "z" * 10_000 + "</message>", "B0", ("A0",)) == []
    assert parse_messages('<message to="A0"><b></b>\x00</message>', "B0", ("A0",)) == []
    assert parse_messages('<message to="A0">unclosed', "B0", ("A0",)) == []
    text = parse_messages('<message to=A0>turn <i>left</i> now</message>', "B0", ("A0",))[0].text
    assert text == "turn left now"
