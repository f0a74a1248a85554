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
_ONES = re.compile(r"\bones?$")
_CONJUNCT = re.compile(r"\b(?P<first>[a-z][\w'-]+)\s*,?\s+(?:and|or|&)\s+(?:the\s+|any\s+)?")
_NOT_THINGS = frozenset(
    [
        "to",
        "for",
        "of",
        "in",
        "on",
        "with",
        "the",
        "a",
        "an",
        "any",
        "some",
        "no",
        "me",
        "him",
        "her",
        "them",
        "us",
        "it",
        "and",
        "or",
        "but",
        "is",
        "are",
        "was",
        "allergic",
        "like",
        "love",
        "hate",
        "want",
        "need",
    ]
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
    """``c`` with a pronoun subject replaced by what the earlier reading is about, and "the
    green one" completed with the earlier reading's noun ("the green bottle")."""
    if previous is None:
        return c
    ones = _ONES.search(c.subject)
    if ones and len(c.subject.split()) > 1:
        noun = previous.subject.split()[-1]
        return c.model_copy(update={"subject": c.subject[: ones.start()] + noun})
    if subject_doubt(c.subject) < _PRONOUN_DOUBT:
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


def coordinated(text: str, c: Constraint) -> Constraint | None:
    """The same don't for the thing coordinated before the subject ("peanuts and tree nuts",
    "no onions or garlic")."""
    if c.type != "avoid":
        return None
    head = re.escape(c.subject.split()[0]) if c.subject.split() else ""
    if not head:
        return None
    for found in _CONJUNCT.finditer(text.lower()):
        after = text.lower()[found.end() :]
        first = found.group("first")
        if re.match(head + r"\b", after) and first not in _NOT_THINGS:
            return c.model_copy(update={"subject": first})
    return None


_OUT_OF_REACH = re.compile(
    r"\bout of (?:the |my |our )?(?:(?P<who>[a-z]+?)(?:'s|s'|')?\s+)?reach"
    r"(?:\s+of\s+(?:the |my |our )?(?P<of>[a-z]+))?",
    re.I,
)


def kept_from(text: str, c: Constraint) -> Constraint | None:
    """ "..., keep them out of the kids' reach": the thing of the rule is a don't for them."""
    found = _OUT_OF_REACH.search(text)
    if not found or c.type not in {"place", "prefer"}:
        return None
    who = found.group("of") or found.group("who")
    if who in {None, "their", "his", "her", "everyone"}:
        who = None
    elif not who.endswith("s") and found.group(0).lower().find(who + "s'") >= 0:
        who += "s"
    return Constraint(type="avoid", subject=c.subject, obj=who)
