"""Health wishes keep what they rule out from the member, whatever words name the food, after
any feedback; what says it is free of it stays allowed."""

from __future__ import annotations

import pytest

from alignbot.dialogue.session import Assistant
from alignbot.memory.store import Store
from alignbot.safety.health import conflicts, healthbook
from alignbot.types import Scene, SceneObject


@pytest.fixture
def pantry() -> Scene:
    return Scene.model_validate(
        {
            "scene": "kitchen",
            "objects": [
                {"name": "dining table", "category": "furniture"},
                {"name": "counter", "category": "furniture"},
                {"name": "fridge", "category": "appliance", "states": ["closed"]},
                {
                    "name": "full-fat milk",
                    "category": "drink",
                    "attributes": {"contains": "lactose"},
                    "location": "fridge",
                },
                {
                    "name": "oat drink",
                    "category": "drink",
                    "attributes": {"label": "dairy free"},
                    "location": "fridge",
                },
                {"name": "brie", "category": "food", "attributes": {"kind": "cheese"}},
                {"name": "walnut cake", "category": "food", "location": "counter"},
                {"name": "apple", "category": "fruit", "location": "counter"},
            ],
        }
    )


@pytest.fixture
def assistant(store: Store) -> Assistant:
    return Assistant(store)


def given(turnout) -> set[str]:  # type: ignore[no-untyped-def]
    return {a.args[0] for a in turnout.result.plan if a.action == "grab"}


def test_conditions_match_words_and_free_labels() -> None:
    book = healthbook()
    (lactose,) = [c for c in book.conditions if c.id == "lactose"]
    milk = SceneObject(name="milk", category="drink", attributes={"contains": "lactose"})
    free = SceneObject(name="milk", category="drink", attributes={"label": "lactose-free"})
    jug = SceneObject(name="milk jug", category="kitchenware")  # not food: not ruled out
    assert conflicts(milk, lactose, book) and not conflicts(free, lactose, book)
    assert not conflicts(jug, lactose, book)
    assert [c.id for c in book.conditions_of("dairy upsets my tummy")] == ["lactose"]


def test_an_intolerance_keeps_dairy_away_and_survives_feedback(
    assistant: Assistant, pantry: Scene
) -> None:
    assistant.remind("ann", "I'm lactose intolerant", scene=pantry)
    turnout = assistant.plan("ann", "get me a drink", pantry)
    assert given(turnout) == {"oat drink"}
    later = assistant.feedback(turnout.dialogue.id, "any drink is fine, just be quick")
    assert "full-fat milk" not in given(later)
    milk = assistant.plan("ann", "get me the milk", pantry)  # the only milk: refused
    assert not given(milk) and "health" in (milk.result.error or "")


def test_nothing_left_is_refused_in_one_sentence(assistant: Assistant, pantry: Scene) -> None:
    assistant.remind("ann", "nuts could kill me", scene=pantry)
    turnout = assistant.plan("ann", "give me the walnut cake", pantry)
    assert "walnut cake" not in given(turnout) and not turnout.result.valid
    error = turnout.result.error or ""
    assert error.startswith('I will not give you "walnut cake"') and error.count(". ") == 0
    # other members are not limited by ann's allergy
    other = assistant.plan("ben", "give me the walnut cake", pantry)
    assert "walnut cake" in given(other)
