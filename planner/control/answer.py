"""Reading a model's answer: the `<think>` text, the last `\\boxed{}` phase, and any messages.

Only the signal's own phases are legal: the paper's four on a four-phase cross, the phase list of any
other signal (`planner.control.phases`). An answer that is over-long, has no `\\boxed{}`, boxes something
other than exactly one of them (another word, two phases, markup, a phase this signal does not have),
is unusable: the caller falls back to max-pressure for that decision and counts it. Reasoning kept
for reports is plain, bounded text.
"""

from __future__ import annotations

import re
from collections.abc import Sequence
from dataclasses import dataclass, field

from pipeline.network import PHASES
from planner.control.messaging import Message, parse_messages

MAX_ANSWER_CHARS = 8000        # the paper's answers average 437 tokens (~2,000 characters)
MAX_REASONING_CHARS = 2000
_BOXED = re.compile(r"\\boxed\s*\{([^{}]{0,64}(?:\{[^{}]{0,64}\})?[^{}]{0,16})\}")
_TEXT_WRAP = re.compile(r"^\\(?:text|mathrm|textbf)\s*\{([^{}]*)\}$")
_THINK = re.compile(r"<think>(.*?)</think>", re.DOTALL | re.IGNORECASE)
_TAGS = re.compile(r"<[^>]{0,200}>")
_CONTROL = re.compile(r"[\x00-\x08\x0b-\x1f\x7f]")


@dataclass
class ParsedAnswer:
    """What could be read from an answer; `phase` is None when it is unusable (see `error`)."""

    phase: str | None
    reasoning: str
    error: str = ""
    messages: list[Message] = field(default_factory=list)


def parse_answer(text: str, sender: str = "", recipients: tuple[str, ...] = (),
                 time_s: float = 0.0, phases: Sequence[str] = PHASES) -> ParsedAnswer:
    """Parse one answer against the signal's `phases`; never raises on any input text."""
    if not isinstance(text, str) or not text.strip():
        return ParsedAnswer(None, "", "empty answer")
    if len(text) > MAX_ANSWER_CHARS:
        return ParsedAnswer(None, _plain(text[:MAX_REASONING_CHARS]), f"answer over {MAX_ANSWER_CHARS} characters")
    think = _THINK.findall(text)
    boxes = list(_BOXED.finditer(text))
    reasoning = _plain(think[-1] if think else text[: boxes[-1].start()] if boxes else text)
    if not boxes:
        return ParsedAnswer(None, reasoning, "no \\boxed{} answer")
    last = boxes[-1]
    content = last.group(1).strip()
    wrapped = _TEXT_WRAP.match(content)
    if wrapped:
        content = wrapped.group(1).strip()
    phase = content.upper()
    if phase not in phases:
        return ParsedAnswer(None, reasoning, f"illegal phase {content[:40]!r}: this signal's phases are "
                                             f"{', '.join(phases)}")
    msgs = parse_messages(text[last.end():], sender, recipients, time_s) if sender else []
    return ParsedAnswer(phase, reasoning, "", msgs)


def _plain(s: str) -> str:
    """Reasoning as plain text for logs and reports: no tags, no control characters, bounded."""
    s = _CONTROL.sub(" ", _TAGS.sub("", s)).strip()
    return s[:MAX_REASONING_CHARS]
