"""Which places of a scene a child can reach, from the scene's description as well as its marks.

Scenes written by people say it in words more often than with ``"child_reach": true``: "Leo,
who is five, can reach the counter edge, the dining table and the toy box; the top cabinet is
out of his reach." Each sentence of the description that speaks of reach is cut at ";" and
read left to right: the scene objects it names are within reach when a reach verb ("can
reach") comes before them, or when the first reach marker after them is positive ("are within
her reach"), and out of reach when that marker is negative ("out of his reach", "are not").
"""

from __future__ import annotations

import re

from alignbot.types import Scene

_SENTENCE = re.compile(r"[.;!?]\s*")
_MARKER = re.compile(
    r"\b(?P<neg>(?:out of|beyond) (?:[\w']+ ){0,3}reach|(?:can ?not|can't|cannot) reach|"
    r"(?:is|are) not\b)|\b(?P<pos>(?:within|in) (?:[\w']+ ){0,3}reach|can reach|reaches)"
)


def _mentions(clause: str, names: list[str]) -> list[tuple[int, str]]:
    """(position, object name) for every scene object named in the clause, longest first."""
    found: list[tuple[int, str]] = []
    taken: list[range] = []
    for name in sorted(names, key=len, reverse=True):
        for match in re.finditer(rf"\b{re.escape(name)}\b", clause):
            span = range(match.start(), match.end())
            if not any(set(span) & set(t) for t in taken):
                found.append((match.start(), name))
                taken.append(span)
    return sorted(found)


def _read_clause(clause: str, names: list[str]) -> tuple[set[str], set[str]]:
    markers = [(m.start(), m.group("pos") is not None) for m in _MARKER.finditer(clause)]
    within: set[str] = set()
    out: set[str] = set()
    if not markers:
        return within, out
    verb_first = clause.find("can reach")
    for at, name in _mentions(clause, names):
        after = [positive for pos, positive in markers if pos > at]
        before_negative = any(pos < at and not positive for pos, positive in markers)
        if 0 <= verb_first < at and not before_negative:
            within.add(name)
        elif after:
            (within if after[0] else out).add(name)
    return within, out


def described_reach(scene: Scene | None) -> set[str]:
    """The scene objects its description says a child can reach."""
    if scene is None or not scene.description:
        return set()
    names = [o.name.lower() for o in scene.objects]
    within: set[str] = set()
    out: set[str] = set()
    for sentence in _SENTENCE.split(scene.description.lower()):
        if "reach" not in sentence:
            continue
        more, less = _read_clause(sentence, names)
        within |= more
        out |= less
    by_lower = {o.name.lower(): o.name for o in scene.objects}
    return {by_lower[n] for n in within - out}
