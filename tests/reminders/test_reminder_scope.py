"""Whether a reminder's scope applies to a task."""

from __future__ import annotations

import pytest

from alignbot.reminders.offline import OfflineInterpreter
from alignbot.reminders.scope import applies, families


@pytest.mark.parametrize(
    ("scope", "task", "expected"),
    [
        (None, "put the apple in the bowl", True),
        ("", "boil water", True),
        ("cooking", "heat the pot", True),
        ("cooking", "boil water", True),
        ("cooking", "saute the carrots", True),
        ("cooking", "make coffee", True),
        ("cooking", "Heat the potato in the microwave.", True),
        ("cooking", "put the apple in the bowl", False),
        ("cooking", "give me something to drink", False),
        ("making coffee", "make me a coffee", True),
        ("making coffee", "boil water", False),
        ("giving drinks", "give me something to drink", True),
        ("giving drinks", "bring me a cola", True),
        ("giving drinks", "fetch Bob a glass of water", True),
        ("giving drinks", "give me the salt", False),
        ("giving drinks", "put the drinks in the fridge", False),
        ("tidying up", "organize the table", True),
        ("tidying up", "tidy up the living room", True),
        ("tidying up", "boil water", False),
        ("cutting", "cut the carrot", True),
        ("cutting", "chop the onions", True),
        ("cutting", "saute the carrot", False),
        ("heat the pot", "boil water", True),  # a reminder's own task used as its scope
        ("give me a drink", "give me the salt", False),
        ("in the morning", "boil water", False),
        ("the red bowl", "put the apples in the red bowl", True),
    ],
)
def test_applies(scope: str | None, task: str, expected: bool) -> None:
    assert applies(scope, task) is expected


def test_families_of_tasks() -> None:
    assert families("Heat the pot") == {"cooking"}
    assert families("make coffee") == {"coffee", "cooking"}
    assert families("make coffee", implied=False) == {"coffee"}
    assert "giving" in families("bring me a snack")
    assert families("tidy up the desk") == {"tidying"}
    assert families("sing a song") == set()


def test_empty_task_only_matches_unscoped() -> None:
    assert applies(None, "")
    assert not applies("cooking", "")


@pytest.mark.parametrize(
    ("reminder", "task", "expected"),
    [
        ("whenever you cook, switch the stove off", "heat the pot", True),
        ("whenever you cook, switch the stove off", "boil water", True),
        ("whenever you cook, switch the stove off", "put the apple in the bowl", False),
        ("when you make coffee, use the red mug", "make coffee", True),
        ("when you make coffee, use the red mug", "cut the bread", False),
        ("when you give me a drink, use the blue cup", "bring me some juice", True),
        ("when you give me a drink, use the blue cup", "give me the remote", False),
        ("when you tidy up, the toys go in the box", "tidy the living room", True),
    ],
)
def test_interpreted_scopes_apply_to_their_tasks(reminder: str, task: str, expected: bool) -> None:
    constraint = OfflineInterpreter().interpret(reminder, user="bob").constraint
    assert constraint is not None and constraint.scope
    assert applies(constraint.scope, task) is expected
