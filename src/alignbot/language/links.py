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
    """The same rule for the thing coordinated with the subject: before it ("peanuts and tree
    nuts", "no onions or garlic"), or after it with its own determiner ("never run the blender
    or the food processor")."""
    if c.type != "avoid" and c.type not in _SPLITS:
        return None
    head = re.escape(c.subject.split()[0]) if c.subject.split() else ""
    if not head:
        return None
    lowered = text.lower()
    if c.type == "avoid":
        for found in _CONJUNCT.finditer(lowered):
            after = lowered[found.end() :]
            first = found.group("first")
            if re.match(head + r"\b", after) and first not in _NOT_THINGS:
                return c.model_copy(update={"subject": first})
    before = re.search(
        r"\b(?:the|any|my|his|her|our)\s+"
        + _NP
        + r"(?:and|or)\s+(?:(?:the|any|my|his|her|our)\s+)?"
        + head,
        lowered,
    )
    thing = before.group("np").strip() if before is not None else ""
    placed = before is not None and lowered[: before.start()].split()[-1:] in (
        [p] for p in _PREPOSITIONS
    )  # "on the pegboard and the gloves": the place of one rule, not a thing of another
    if (
        thing
        and not placed
        and thing not in (c.subject, c.obj or "")
        and thing.split()[0] not in _NOT_THINGS
    ):
        return c.model_copy(update={"subject": thing})
    last = re.escape(c.subject.split()[-1])
    following = re.search(
        last + r"(?:e?s)?\s+(?:and|or)\s+(?:the|any|my|his|her|our)\s+" + _NP, lowered
    )
    thing = following.group("np").strip() if following is not None else ""
    if thing and thing not in (c.subject, c.obj or "") and thing.split()[0] not in _NOT_THINGS:
        return c.model_copy(update={"subject": thing})
    return None


# up to three words of a noun phrase, before a preposition, a verb or a clause's end
_NP = (
    r"(?P<np>(?:(?!(?:away|from|in|on|at|to|for|after|before|when|if|with|out|off|is|are|go|"
    r"goes|near|by|under)\b)[a-z'-]+(?:\s+|$)){1,3})"
)


_AND_OR = re.compile(r"\s+(?:and|or|&|nor)\s+(?P<det>(?:the|any|my|a|an|some|his|her|our)\s+)?")
# rules a coordinated subject splits into ("keep A and B apart" is one rule about the two)
_SPLITS = frozenset({"avoid", "prefer", "place", "require_at_end"})
_PREPOSITIONS = frozenset({"on", "in", "at", "to", "into", "onto", "from", "by", "with", "under"})


def split_subject(c: Constraint, known: frozenset[str]) -> list[Constraint]:
    """One rule for each thing a coordinated subject names ("the hair dryer or the tumble
    dryer", "the bleach and the oven cleaner"): the second side has its own determiner, or
    both sides' head nouns are known things, so "salt and pepper" splits, "wait and see" not."""
    found = list(_AND_OR.finditer(c.subject))
    if c.type not in _SPLITS or len(found) != 1:
        return [c]
    joint = found[0]
    parts = [c.subject[: joint.start()].strip(), c.subject[joint.end() :].strip()]
    if not all(parts):
        return [c]
    heads = [part.split()[-1].rstrip("s") for part in parts]
    if joint.group("det") is None and not all(h in known or h + "s" in known for h in heads):
        return [c]
    return [c.model_copy(update={"subject": part}) for part in parts]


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
