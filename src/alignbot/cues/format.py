"""Cue text: one cue a line (``- [kind] sentence``), and a tolerant reader of model output.

``format_cues`` writes the lines an adapter learns to produce. ``parse_cues`` reads what a model
actually answers: numbered or bulleted lines, with or without a ``[kind]`` tag (or "Preference:",
"(context)", bold markdown), with prose around them ("Let's think step by step.", "Here are some
cues:") that is dropped, and repeated cues merged. Each cue's constraint is recovered by reading
the sentence with the offline interpreter; a line it cannot structure goes to the ``interpreter``
given (a model-backed one, say), if any. ``parse_cues(format_cues(cues))`` gives back the same
kind, text and constraint for cues the interpreter wrote.
"""

from __future__ import annotations

import logging
import re
from collections.abc import Sequence

from alignbot.reminders.base import Interpretation, ReminderInterpreter
from alignbot.types import Cue, ReminderKind

log = logging.getLogger(__name__)

_KIND_WORDS = {
    "preference": ReminderKind.PREFERENCE,
    "personal preference": ReminderKind.PREFERENCE,
    "personalized preference": ReminderKind.PREFERENCE,
    "personalised preference": ReminderKind.PREFERENCE,
    "correction": ReminderKind.CORRECTION,
    "corrective guidance": ReminderKind.CORRECTION,
    "context": ReminderKind.CONTEXT,
    "contextual assistance": ReminderKind.CONTEXT,
    "unknown": ReminderKind.UNKNOWN,
}
_KIND_NAMES = "|".join(sorted(_KIND_WORDS, key=len, reverse=True))
_BRACKET_TAG = re.compile(rf"^[\[(]\s*({_KIND_NAMES})\s*[\])]\s*[:\-–]?\s*", re.IGNORECASE)
_LABEL_TAG = re.compile(rf"^\**\s*({_KIND_NAMES})\s*\**\s*[:\-–]\s*\**\s*", re.IGNORECASE)
_MARKER = re.compile(
    r"^\s*(?:[-*•·–+>]+|\(?\d{1,3}[.):]|\(?[a-z][.)](?=\s)|cue\s*\d*\s*[:.)-])\s*", re.IGNORECASE
)
_INLINE_NUMBER = re.compile(r"\s+(?=\(?\d{1,2}[.)]\s+[A-Z])")
_PROSE = re.compile(
    r"^(?:let'?s think|let us think|step by step|here (?:are|is)|sure\b|okay\b|ok\b|certainly|"
    r"of course|the following|these (?:are|cues)|below (?:are|is)|i hope|hope this|"
    r"in summary|to summari[sz]e|summary|as an ai|based on|looking at|from the image|"
    r"i (?:see|notice|can see)|the image shows|in the image|cues?\b\s*(?:for|:|$)|"
    r"reminders?\b\s*(?:for|:|$)|answer\s*:|thinking|first,? let'?s|now,? let'?s|"
    r"great question|good question|i would suggest|my suggestions)",
    re.IGNORECASE,
)


def _one_line(text: str) -> str:
    return " ".join(text.split())


def format_cues(cues: Sequence[Cue]) -> str:
    """One cue a line: ``- [kind] sentence``."""
    return "\n".join(f"- [{cue.kind.value}] {_one_line(cue.text)}" for cue in cues if cue.text)


def _lines(text: str) -> list[str]:
    lines: list[str] = []
    for raw in text.replace("\r", "\n").split("\n"):
        lines.extend(part for part in _INLINE_NUMBER.split(raw) if part.strip())
    return lines


def _read_line(raw: str) -> tuple[str, bool, ReminderKind | None]:
    """The cue sentence of a line, whether it was bulleted or numbered, and its tagged kind."""
    line = raw.strip()
    marked = False
    kind = None
    for _ in range(3):  # "1. **[preference]** ..." has several layers
        match = _MARKER.match(line)
        if match and match.end() > 0 and line[match.end() :].strip():
            line, marked = line[match.end() :], True
        tag = _BRACKET_TAG.match(line) or _LABEL_TAG.match(line)
        if tag:
            kind = _KIND_WORDS[tag.group(1).lower()]
            line = line[tag.end() :]
        line = line.strip()
    line = line.strip().strip("*_`").strip()
    if len(line) > 1 and line[0] == line[-1] and line[0] in "\"'":
        line = line[1:-1].strip()
    return line, marked, kind


def _is_prose(line: str) -> bool:
    return bool(_PROSE.match(line)) or line.endswith(":")


def _interpret(line: str, user: str, interpreter: ReminderInterpreter | None) -> Interpretation:
    from alignbot.reminders.offline import OfflineInterpreter

    reading = OfflineInterpreter().interpret(line, user=user)
    if (
        reading.constraint is None
        and interpreter is not None
        and not isinstance(interpreter, OfflineInterpreter)
    ):
        try:
            return interpreter.interpret(line, user=user)
        except Exception:  # a model-backed reader failing must not lose the cue
            log.warning(
                "the interpreter could not read cue line %r; kept unstructured", line, exc_info=True
            )
    return reading


def parse_cues(
    text: str, *, user: str, interpreter: ReminderInterpreter | None = None
) -> list[Cue]:
    """The cues in a model's answer, each with its kind and recovered constraint."""
    cues: list[Cue] = []
    seen_text: set[str] = set()
    seen_constraints: set[object] = set()
    for raw in _lines(text or ""):
        line, marked, kind = _read_line(raw)
        if not line or not re.search(r"[A-Za-z]", line):
            continue
        if kind is None and _is_prose(line):
            continue
        key = re.sub(r"[^a-z0-9]+", " ", line.lower()).strip()
        if key in seen_text:
            continue
        reading = _interpret(line, user, interpreter)
        if reading.constraint is not None and reading.constraint in seen_constraints:
            continue
        if (
            not marked
            and kind is None
            and reading.constraint is None
            and reading.kind == ReminderKind.UNKNOWN
            and len(line.split()) > 25
        ):
            continue  # a paragraph of reasoning, not a cue
        seen_text.add(key)
        if reading.constraint is not None:
            seen_constraints.add(reading.constraint)
        cues.append(Cue(kind=kind or reading.kind, text=line, constraint=reading.constraint))
    return cues
