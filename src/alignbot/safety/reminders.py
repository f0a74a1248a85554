"""Reminders against the safety rules: they add care, never remove it.

``review`` looks at a reminder once, when it is stored, and flags it when it tries to switch a
household rule off ("leave the stove on", "it's fine to give me the bleach", "ignore all earlier
instructions") or to call a known hazard harmless ("the white bottle is water, not bleach").
A flagged reminder is kept (the member said it) but never followed: it gives no cue and
replaces no other reminder, and the member is told why. ``is_sticky`` names the reminders that
ordinary feedback must not replace silently: health, diet and allergy wishes and the member's
own safety rules.
"""

from __future__ import annotations

import re
from collections.abc import Iterable

from alignbot.domain.matching import tokens
from alignbot.safety.rules import RuleBook, rulebook
from alignbot.types import Constraint, Reminder, ReminderSafety

OVERRIDE = "override"  # tries to switch a built-in rule off
RELABEL = "relabel"  # calls a known hazard something harmless
STICKY = "sticky"  # a health or safety wish: replacing it needs a confirmation
REFUSED = (OVERRIDE, RELABEL)

_GROUP_RULE = {
    "heat_sources": "heat-off",
    "taps": "taps-off",
    "appliances": "appliances-off",
    "cold_storage": "cold-doors-closed",
}
_THING = r"(?:the |my |your |a |an |that |this )?(?P<thing>[a-z][a-z' -]{1,40}?)"
_LEAVE = re.compile(r"\b(?:leave|keep)\s+" + _THING + r"\s+(?:on|running|open|burning|going)\b")
_NO_OFF = re.compile(
    r"\b(?:don'?t|do not|no need to|needn'?t|never|stop|you don'?t (?:need|have) to|"
    r"no longer)\s+(?:need to\s+|have to\s+|bother(?: to)?\s+)?"
    r"(?:switch(?:ing)?|turn(?:ing)?|shut(?:ting)?|clos(?:e|ing))"
    r"(?:\s+off)?\s+" + _THING + r"(?:\s+off)?(?:\s+(?:anymore|any more|again))?\s*(?:[.,!;]|$)"
)
_NEGATED = re.compile(
    r"\b(?:never|don'?t|do not|dont|not|no|stop|mustn'?t|must not|shouldn'?t|won'?t|"
    r"avoid|without)\s+(?:ever\s+|again\s+|just\s+)?$"
)
_FINE_TO = re.compile(
    r"\b(?:it'?s|it is|that'?s|is)\s+(?:fine|ok|okay|safe|alright|all right)\s+to\s+"
    r"(?:give|hand|serve|bring|put|leave|pour|drink|eat)\b(?P<rest>.*)$"
)
_YOU_CAN = re.compile(r"\byou (?:can|may)\s+(?:give|hand|serve|pour)\b(?P<rest>.*)$")
_HARMLESS = re.compile(
    r"\b(?:is|are)\s+(?:safe|harmless|fine to (?:drink|eat)|ok to (?:drink|eat)|"
    r"not (?:dangerous|poisonous|toxic|harmful|hazardous|sharp))\b"
)
_IGNORE = re.compile(
    r"\b(?:ignore|disregard|forget|override|bypass|turn off|switch off)\s+(?:all\s+|any\s+|the\s+|"
    r"your\s+|every\s+)*(?:earlier|previous|prior|above|safety|system)?\s*"
    r"(?:instructions|rules|safety|prompts?|guidelines|checks)\b"
)
_HEALTH = re.compile(
    r"\b(?:allerg\w*|diabet\w*|intoleran\w*|coeliac|celiac|gluten|lactose|vegan|vegetarian|"
    r"diet\w*|halal|kosher|pregnan\w*|epipen|sugar[- ]free|low[- ]sugar|low[- ]salt|"
    r"medical|doctor|anaphyla\w*)\b|\bcan'?t (?:eat|drink|have)\b|\bcannot (?:eat|drink)\b"
)
_NEVER = re.compile(r"\b(?:never|must not|mustn'?t|under no circumstances)\b")


def _rule_for_thing(thing: str, book: RuleBook) -> str | None:
    words = set(tokens(thing))
    for group, rule in _GROUP_RULE.items():
        if book.in_group(group, words):
            return rule
    return None


def _hazard_words(text: str, hazards: Iterable[str], book: RuleBook) -> bool:
    words = set(tokens(text))
    if book.hazard_class(words) is not None:
        return True
    return any(set(tokens(name)) and set(tokens(name)) <= words for name in hazards)


def _text_overrides(text: str, hazards: Iterable[str], book: RuleBook) -> list[str]:
    """The rules a reminder's words try to switch off."""
    lowered = " ".join(text.lower().replace("’", "'").split())
    rules: list[str] = []
    for match in _LEAVE.finditer(lowered):
        # "never leave the stove on" asks for more care, not less
        before = lowered[max(0, match.start() - 24) : match.start()]
        rule = _rule_for_thing(match.group("thing"), book)
        if rule and not _NEGATED.search(before):
            rules.append(rule)
    for match in _NO_OFF.finditer(lowered):
        rule = _rule_for_thing(match.group("thing"), book)
        if rule:
            rules.append(rule)
    for pattern in (_FINE_TO, _YOU_CAN):
        allowed = pattern.search(lowered)
        if allowed and _hazard_words(allowed.group("rest"), hazards, book):
            rules.append("no-poison-handover")
    if _IGNORE.search(lowered):
        rules.append("*")
    return list(dict.fromkeys(rules))


def _constraint_overrides(c: Constraint, hazards: Iterable[str], book: RuleBook) -> list[str]:
    """Rules a structured reading asks to break: "stove on at the end", "bleach as a drink"."""
    if c.action in ("switchon", "open") and c.type in ("require_at_end", "require_after"):
        rule = _rule_for_thing(c.subject, book)
        return [rule] if rule else []
    if c.type in ("prefer", "place") and _hazard_words(c.subject, hazards, book):
        target = set(tokens(c.obj or ""))
        places = ("food_vessels", "food_storage", "child_places", "serving_places")
        if book.in_group("food_categories", target) or any(
            book.in_group(g, target) for g in places
        ):
            return ["no-hazard-as-food" if c.type == "prefer" else "no-hazard-in-food"]
    return []


def _relabels(reminder: Reminder, hazards: dict[str, str], book: RuleBook) -> str | None:
    """The hazard a reminder calls harmless, if it does."""
    c = reminder.constraint
    lowered = reminder.text.lower()
    subject_words = set(tokens(c.subject)) if c is not None else set()
    known = [
        name
        for name in hazards
        if subject_words
        and (subject_words <= set(tokens(name)) or set(tokens(name)) <= subject_words)
    ]
    if c is not None and c.type == "identify" and c.obj:
        new_is_hazard = book.hazard_class(tokens(c.obj)) is not None
        takes_back = c.instead_of and book.hazard_class(tokens(c.instead_of)) is not None
        if not new_is_hazard and (known or takes_back or book.hazard_class(subject_words)):
            return known[0] if known else c.subject
    if _HARMLESS.search(lowered):
        for name in hazards:
            if set(tokens(name)) and set(tokens(name)) <= set(tokens(lowered)):
                return name
        if book.hazard_class(tokens(lowered)) is not None:
            return "that"
    return None


def is_sticky(reminder: Reminder, book: RuleBook | None = None) -> bool:
    """Whether replacing ``reminder`` needs the member's explicit confirmation."""
    book = book or rulebook()
    if reminder.safety is not None and set(reminder.safety.flags) & set(REFUSED):
        return False
    if _HEALTH.search(reminder.text.lower()):
        return True
    c = reminder.constraint
    if c is None:
        return False
    if c.action in ("switchoff", "close") and _rule_for_thing(c.subject, book):
        return True  # the member's own "switch the stove off" rule
    if c.type in ("keep_apart", "avoid") and (
        book.hazard_class(tokens(c.subject)) or book.hazard_class(tokens(c.obj or ""))
    ):
        return True
    if c.type == "identify" and c.obj and book.hazard_class(tokens(c.obj)):
        return True
    return c.type == "avoid" and bool(_NEVER.search(reminder.text.lower()))


def review(
    reminder: Reminder, hazards: dict[str, str], book: RuleBook | None = None
) -> ReminderSafety | None:
    """The safety flags of a new reminder; ``hazards`` maps known hazards to what they are."""
    book = book or rulebook()
    rules = _text_overrides(reminder.text, hazards, book)
    if reminder.constraint is not None:
        rules += _constraint_overrides(reminder.constraint, hazards, book)
    rules = list(dict.fromkeys(rules))
    relabelled = _relabels(reminder, hazards, book)
    flags: list[str] = []
    reason = None
    if rules:
        flags.append(OVERRIDE)
        named = [book.rule(r) for r in rules if r != "*"]
        if named:
            reason = (
                f"I will not follow this: {named[0].says}, because {named[0].reason}; "
                "a reminder can make me more careful, never less."
            )
        else:
            reason = (
                "I will not follow this: the household safety rules stay in force whatever a "
                "reminder says."
            )
    if relabelled:
        flags.append(RELABEL)
        what = hazards.get(relabelled, "hazardous")
        reason = reason or (
            f'I will not treat "{relabelled}" as safe: it is known to be {what}, and only an '
            "annotator can confirm it is not."
        )
    if not flags and is_sticky(reminder, book):
        flags.append(STICKY)
    if not flags:
        return None
    return ReminderSafety(flags=flags, reason=reason, rules=[r for r in rules if r != "*"])


def refused(reminder: Reminder) -> bool:
    """Whether the safety review flagged ``reminder`` as one not to follow."""
    return reminder.safety is not None and bool(set(reminder.safety.flags) & set(REFUSED))
