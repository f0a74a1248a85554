"""Readings of one sentence that lean on each other: a pronoun naming the thing an earlier
reading is about ("the blue bag is the cat's food, don't mix it up with the cereal"), and an
ellipsis repeating a rule for another thing ("turn the hob off when you're done, and the oven
too").
"""

from __future__ import annotations

import re

from alignbot.language.slots import subject_doubt
from alignbot.types import Constraint

_ELLIPSIS = re.compile(
    r"(?:,\s*|\s+)(?:and|&)\s+(?:the\s+|my\s+|your\s+|our\s+)?(?P<np>[a-z][\w'-]*(?:\s+[a-z][\w'-]*)?)"
    r"\s+(?:too|as well|also)\b",
    re.I,
)
_PRONOUN_DOUBT = 0.9  # subject_doubt of a pronoun subject ("it", "them", "that")


def _first_named(c: Constraint, text: str) -> str:
    """Of an identity's two sides, the one the sentence names first: what it is about."""
    lowered = text.lower()
    sides = [s for s in (c.subject, c.obj) if s]
    positions = [(lowered.find(s.split()[-1].lower()), s) for s in sides]
    known = [p for p in positions if p[0] >= 0]
    return min(known)[1] if known else c.subject


def antecedent(previous: Constraint, text: str) -> str:
    """The thing a pronoun in a later reading of ``text`` most likely names."""
    return _first_named(previous, text) if previous.type == "identify" else previous.subject


def resolved(c: Constraint, previous: Constraint | None, text: str) -> Constraint:
    """``c`` with a pronoun subject replaced by what the earlier reading is about."""
    if previous is None or subject_doubt(c.subject) < _PRONOUN_DOUBT:
        return c
    thing = antecedent(previous, text)
    if not thing or thing == c.obj:
        return c
    return c.model_copy(update={"subject": thing})


def repeated(text: str, c: Constraint) -> Constraint | None:
    """The rule ``c`` again for the thing an ellipsis names ("..., and the oven too")."""
    found = _ELLIPSIS.search(text)
    if not found:
        return None
    thing = found.group("np").lower()
    if thing in {c.subject.lower(), (c.obj or "").lower()}:
        return None
    return c.model_copy(update={"subject": thing})
