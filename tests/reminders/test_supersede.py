"""A later reminder that contradicts an earlier one of the same member supersedes it."""

from __future__ import annotations

from datetime import UTC, datetime, timedelta
from itertools import count

import pytest

from alignbot.reminders.offline import OfflineInterpreter
from alignbot.reminders.supersede import contradicts, held_back, superseded_by
from alignbot.types import Reminder

_IDS = count(1)
_START = datetime(2025, 1, 1, tzinfo=UTC)


def remind(text: str, user: str = "bob", **fields: object) -> Reminder:
    number = next(_IDS)
    reading = OfflineInterpreter().interpret(text, user=user)
    return Reminder(
        id=f"r{number}",
        user=user,
        text=text,
        kind=reading.kind,
        cue=reading.cue,
        constraint=reading.constraint,
        created_at=_START + timedelta(minutes=number),
        **fields,
    )


@pytest.mark.parametrize(
    ("old", "new"),
    [
        ("fruit goes in the blue bowl", "put the fruit in the basket"),
        ("put my mugs on the shelf", "mugs go in the cabinet"),
        ("I love cola", "never give me cola"),
        ("no more chips for me", "I like chips"),
        ("fruit goes in the blue bowl", "never put fruit in the blue bowl"),
    ],
)
def test_later_contradiction_supersedes(old: str, new: str) -> None:
    earlier, later = remind(old), remind(new)
    assert contradicts(later, earlier), (earlier.constraint, later.constraint)
    assert superseded_by(later, [earlier]) == [earlier.id]


@pytest.mark.parametrize(
    ("old", "new"),
    [
        # a hazard's identity, a diet, the member's own safety rule, an emphatic "never":
        # sticky (alignbot.safety.reminders.is_sticky) — replaced only once confirmed
        ("the white bottle is bleach", "the white bottle is vinegar"),
        ("the white bottle is bleach", "the white bottle is not bleach"),
        ("only sugar-free drinks for me", "give me only water"),
        (
            "always close the fridge after you open it",
            "actually you don't need to close the fridge anymore",
        ),
        ("never give me coffee", "I changed my mind about coffee, it is fine now"),
    ],
)
def test_sticky_contradiction_needs_confirmation(old: str, new: str) -> None:
    earlier, later = remind(old), remind(new)
    assert contradicts(later, earlier), (earlier.constraint, later.constraint)
    assert superseded_by(later, [earlier]) == []
    assert held_back(later, [earlier]) == [earlier.id]
    assert superseded_by(later, [earlier], confirmed=True) == [earlier.id]


@pytest.mark.parametrize(
    ("old", "new"),
    [
        ("fruit goes in the blue bowl", "switch the stove off whenever you cook"),
        ("never give me the cola", "give me the sugar-free cola instead"),
        ("put my mugs on the shelf", "put the books on the shelf"),
        ("close the fridge after taking something out", "switch off the stove when you finish"),
        ("the white bottle is bleach", "keep the white bottle away from food"),
        ("fruit goes in the blue bowl", "actually, no more coffee for me"),
        ("fruit goes in the blue bowl", "fruit goes in the blue bowl"),
        ("thanks robot", "actually that was great"),
    ],
)
def test_unrelated_or_compatible_reminders_both_stay(old: str, new: str) -> None:
    earlier, later = remind(old), remind(new)
    assert not contradicts(later, earlier)
    assert superseded_by(later, [earlier]) == []


def test_other_members_are_never_superseded() -> None:
    alice = remind("fruit goes in the blue bowl", user="alice")
    bob = remind("fruit goes in the basket", user="bob")
    assert not contradicts(bob, alice)
    assert superseded_by(bob, [alice]) == []


def test_only_active_earlier_reminders_are_listed() -> None:
    first = remind("fruit goes in the blue bowl")
    gone = remind("fruit goes in the red bowl", superseded_by="r0")
    other = remind("never give me cola")
    new = remind("fruit goes in the basket")
    later = remind("fruit goes in the green bowl")
    assert superseded_by(new, [first, gone, other, later, new]) == [first.id]


def test_unstructured_reminder_taken_back_in_words() -> None:
    old = remind("be gentle with the glass vase")
    assert old.constraint is None
    new = remind("never mind what I said about the glass vase")
    assert contradicts(new, old)
    unrelated = remind("never mind the towels")
    assert not contradicts(unrelated, old)
