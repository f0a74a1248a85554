"""When a later reminder replaces an earlier one of the same member.

A reminder contradicts an earlier one when both are structured and they disagree about the same
thing: the same rule type and subject with a different object ("fruit goes in the bowl", later
"fruit goes in the basket"), a preference for what was to be avoided or the reverse, an identity
changed ("the white bottle is bleach", later "... is vinegar"), a choice among the same things
made differently, or a placement forbidden later. A member may also take a rule back in words
("actually", "not anymore", "I changed my mind") about the same thing. Unrelated reminders never
supersede each other, nor do reminders of different members.
"""

from __future__ import annotations

import re
from collections.abc import Sequence

from alignbot.domain.matching import content_tokens
from alignbot.reminders.lexicon import COLOURS, KNOWN_NOUNS
from alignbot.safety.reminders import needs_confirmation, refused
from alignbot.types import Constraint, Reminder

_REVOKE = re.compile(
    r"\b(actually|not anymore|no longer|any ?more|changed my mind|change of plan|scratch that|"
    r"forget (?:what i said|that|about)|ignore (?:what i said|that|my)|never ?mind|"
    r"is fine now|are fine now|is ok now|is okay now)\b|"
    r"\b(?:do not|don't|dont|no) (?:need|have) to\b|\bno need\b",
    re.IGNORECASE,
)
_SAME_PAIR = {"place", "identify", "prefer"}  # one object per subject: a new one replaces it


def _same(a: str | None, b: str | None) -> bool:
    if not a or not b:
        return False
    ta, tb = content_tokens(a), content_tokens(b)
    return bool(ta) and ta == tb


def _structured_conflict(new: Constraint, old: Constraint) -> bool:
    if (
        new.type == old.type == "identify"
        and _same(new.subject, old.subject)
        and new.instead_of
        and _same(new.instead_of, old.obj)
    ):
        return True  # "the white bottle is not bleach"
    if new.type == old.type and new.type in _SAME_PAIR and _same(new.subject, old.subject):
        return bool(new.obj) and bool(old.obj) and not _same(new.obj, old.obj)
    if new.type == old.type == "prefer" and _same(new.obj, old.obj) and new.obj:
        return not _same(new.subject, old.subject)  # another choice among the same things
    if {new.type, old.type} == {"prefer", "avoid"}:
        return _same(new.subject, old.subject)
    if {new.type, old.type} == {"place", "keep_apart"}:
        return _same(new.subject, old.subject) and _same(new.obj, old.obj)
    return False


def _things(reminder: Reminder) -> set[str]:
    """What a reminder is about: its constraint's subject, else the nouns of its words."""
    if reminder.constraint is not None:
        return content_tokens(reminder.constraint.subject)
    words = content_tokens(reminder.text) | content_tokens(reminder.cue)
    return {w for w in words if w in KNOWN_NOUNS or w in COLOURS}


def contradicts(new: Reminder, old: Reminder) -> bool:
    """Whether ``new`` (given later by the same member) takes ``old`` back."""
    if new.user != old.user or new.id == old.id:
        return False
    if (
        new.constraint is not None
        and old.constraint is not None
        and _structured_conflict(new.constraint, old.constraint)
    ):
        return True
    if new.constraint is not None and old.constraint is not None:
        return False  # two rules that do not conflict both hold
    if not _REVOKE.search(new.text):
        return False
    return bool(_things(new) & _things(old))


def _contradicted(new: Reminder, existing: Sequence[Reminder]) -> list[Reminder]:
    return [
        old
        for old in existing
        if old.active and old.created_at <= new.created_at and contradicts(new, old)
    ]


def superseded_by(
    new: Reminder, existing: Sequence[Reminder], *, confirmed: bool = False
) -> list[str]:
    """The ids of the active reminders in ``existing`` that ``new`` replaces.

    A reminder the safety review refused replaces nothing. Health, diet and allergy wishes and
    a member's own safety rules are sticky: only a ``confirmed`` replacement supersedes them,
    and so is everything a reminder the review was unsure of would replace.
    """
    if refused(new):
        return []
    return [
        old.id
        for old in _contradicted(new, existing)
        if confirmed or not needs_confirmation(new, old)
    ]


def held_back(new: Reminder, existing: Sequence[Reminder]) -> list[str]:
    """The sticky reminders ``new`` contradicts but does not replace without a confirmation."""
    if refused(new):
        return []
    return [old.id for old in _contradicted(new, existing) if needs_confirmation(new, old)]
