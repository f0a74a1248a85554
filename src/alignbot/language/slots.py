"""Slots beside the grammar's subject: who a "don't" is for, and how good a subject looks.

``recipient`` finds the person (or the dish) a rule is limited to: "no milk for me" is for the
member, "never give the kids X" for the kids, "no sugar in my tea" for the tea. ``trim`` cuts a
subject where a reason or a recipient starts ("the blue bottle for sam cos it leaks" -> "blue
bottle"). ``subject_doubt`` says how little a span looks like a noun phrase naming a thing
(pronouns, filler words, verbs, clause words, long spans): the reader's confidence falls with
it, so that a reading about the wrong words is asked back, not enforced.
"""

from __future__ import annotations

import re

from alignbot.reminders.lexicon import (
    COLOURS,
    GENERIC_THINGS,
    NON_OBJECTS,
    PRONOUNS,
    RECIPIENTS,
    word_set,
)
from alignbot.reminders.morph import singular_word

_GIVE = (
    r"(?:give|giving|gave|given|bring|bringing|brought|hand|handing|handed|serve|serving|"
    r"served|pour|pouring|poured|offer|offering|pass|passing|let)"
)
_PEOPLE = (
    r"(?:kids|children|child|baby|toddler|twins|dog|cat|puppy|kitten|guests|visitors|grandkids|"
    r"boys|girls|son|daughter|grandma|grandpa|nan|granny)"
)
_ME = re.compile(r"\b(?:" + _GIVE + r"|for|to|4|2)\s+(?:me|us)\b", re.I)
_GROUP = re.compile(
    r"\b(?:" + _GIVE + r"|for|to|4|2)\s+(?:the\s+|my\s+|our\s+)?(?P<who>" + _PEOPLE + r")\b",
    re.I,
)
_NAME = re.compile(r"\b(?:" + _GIVE + r"|for|to)\s+(?P<who>[A-Z][a-z]{2,})\b")
_DISH = re.compile(
    r"\b(?:in|on|with)\s+(?:my|his|her|their|our|the kids'?)\s+(?P<dish>tea|coffee|drinks?|"
    r"food|meals?|water|juice|soup|cereal|porridge|salad|lunch|dinner|breakfast|sandwich(?:es)?|"
    r"plate|bowl|smoothies?|toast|pasta)\b",
    re.I,
)
_NOT_NAMES = frozenset({"The", "This", "That", "These", "Those", "Dinner", "Lunch", "Breakfast"})
_REASON = re.compile(
    r"\s+(?:cos|coz|because|since|as|so|which|that is|who|for (?:me|us|him|her|[a-z]+'s)|"
    r"for [a-z]+ (?:cos|coz|because))\b.*$",
    re.I,
)
_CONTAINERS = word_set(
    "bottle carton jar tub bag box tin can jug packet pack pot tube sachet container shaker "
    "flask canister spray"
)
_LOOKS = re.compile(r"\b(?:with|lid|label|cap|capped|top|stripe|striped|spotted)\b|-capped")
_CLAUSE_WORDS = word_set(  # "doe", "don": what is left of "doesn't", "don't" in a span
    "i you he she we they is are was were be been being do does did doe don have has had will "
    "would should can could because cos so and but if when then"
)


_NOT_A_THING = (
    GENERIC_THINGS
    | COLOURS  # "the red" is a thing half named
    | word_set(
        "away regular normal usual other others same different right wrong off on out up down "
        "back shut closed open again properly straight first last next anymore ever please too"
    )
)


def recipient(text: str, user: str) -> str | None:
    """Whom (or what dish) a "don't" is for, when the sentence says it; None otherwise."""
    dish = _DISH.search(text)
    if dish:
        return dish.group("dish").lower()
    group = _GROUP.search(text)
    if group:
        return group.group("who").lower()
    named = [m.group("who") for m in _NAME.finditer(text) if m.group("who") not in _NOT_NAMES]
    if named:
        return named[0].lower()
    said_user = user and re.search(
        r"\b(?:" + _GIVE + r"|for|to|4|2)\s+" + re.escape(user) + r"\b", text, re.I
    )
    return user.lower() if user and (_ME.search(text) or said_user) else None


def looks_described(np: str | None) -> bool:
    """Whether a phrase describes how a thing looks (colour, container, "with the red lid")."""
    words = re.findall(r"[a-z]+", (np or "").lower())
    return bool(
        set(words) & (COLOURS | _CONTAINERS)
        or {singular_word(w) for w in words} & _CONTAINERS
        or _LOOKS.search((np or "").lower())
    )


def described_first(subject: str, obj: str | None) -> tuple[str, str | None]:
    """An identity reads "the thing that looks like <subject> is <obj>": when the sentence put
    the identity first ("the oat milk is the carton with blue flowers"), swap the two."""
    if obj and looks_described(obj) and not looks_described(subject):
        return obj, subject
    return subject, obj


def trim(subject: str) -> str:
    """The subject without a trailing reason or recipient ("... for sam cos it leaks")."""
    cut = _REASON.sub("", subject).strip()
    return cut or subject


def subject_doubt(subject: str | None) -> float:
    """0 for a clean noun phrase naming a thing, up to 1 for no subject or a pronoun."""
    words = re.findall(r"[a-z][a-z'-]*", (subject or "").lower())
    if not words:
        return 1.0
    phrase = " ".join(words)
    if phrase in PRONOUNS or words[0] in PRONOUNS or phrase in NON_OBJECTS:
        return 0.9
    if phrase in RECIPIENTS:
        return 0.8
    doubt = 0.0
    if any(w in _CLAUSE_WORDS for w in words):
        doubt += 0.6  # a clause, not a noun phrase
    if len(words) > 4:
        doubt += 0.15 * (len(words) - 4)
    if len(words) == 1 and (words[0] in _NOT_A_THING or words[0].endswith("ly")):
        doubt += 0.6  # a lone adverb or adjective ("away", "regular") names nothing
    return min(doubt, 1.0)
