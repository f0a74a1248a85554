"""Reading requests the grammar alone missed: synonyms, colloquial verbs, indirect wants,
typos, trailing words, pronouns across clauses, lists of any length; and the answer when a
request cannot be done."""

from __future__ import annotations

import pytest

from alignbot.domain.goals import candidates
from alignbot.domain.world import WorldState, world_from_scene
from alignbot.language.encoder import shared_encoder
from alignbot.planning.tasks import read_task
from alignbot.types import Scene, SceneObject

pytestmark = pytest.mark.skipif(
    not shared_encoder().available, reason="the sentence encoder package is not installed"
)


def _scene() -> Scene:
    return Scene(
        objects=[
            SceneObject(name="dining table", category="furniture"),
            SceneObject(name="counter", category="furniture"),
            SceneObject(name="fridge", category="appliance", states=["closed"]),
            SceneObject(name="cola", category="drinks", location="fridge"),
            SceneObject(name="orange juice", category="drinks", location="counter"),
            SceneObject(name="stove", category="appliance", states=["off"]),
            SceneObject(name="pot", category="cookware", location="counter"),
            SceneObject(name="carrot", category="vegetable", location="counter"),
            SceneObject(name="knife", category="cutlery", location="counter"),
            SceneObject(name="cutting board", category="kitchenware", location="counter"),
            SceneObject(name="red apple", category="fruit", location="dining table"),
            SceneObject(name="banana", category="fruit", location="dining table"),
            SceneObject(name="milk", category="drinks", location="dining table"),
            SceneObject(name="bread", category="bakery", location="dining table"),
            SceneObject(name="blue bowl", category="tableware", location="counter"),
        ]
    )


@pytest.fixture(scope="module")
def world() -> WorldState:
    return world_from_scene(_scene())


def _facts(world: WorldState, task: str) -> set[tuple[str, str, str | None]]:
    reading = read_task(task, world)
    assert reading.ok, reading.problems
    return {
        (lit.predicate, lit.target.text, lit.place.text if lit.place else None)
        for lit in reading.goal.literals
    }


@pytest.mark.parametrize(
    ("task", "fact"),
    [
        ("could I have a coke pls", ("at", "cola", "dining table")),
        ("pop the coke in the fridge to chill", ("at", "cola", "fridge")),
        ("switch the hob on", ("switched_on", "stove", None)),
        ("bring the oj over to me", ("at", "orange juice", "dining table")),
        ("opne the fridge", ("open", "fridge", None)),
    ],
)
def test_everyday_phrasings_read(world: WorldState, task: str, fact: tuple) -> None:
    assert fact in _facts(world, task)


def test_indirect_want_is_a_drink(world: WorldState) -> None:
    reading = read_task("I'm parched", world)
    assert reading.ok
    [literal] = reading.goal.literals
    assert literal.predicate == "at" and literal.target.quantifier == "any"
    assert set(candidates(world, literal.target)) == {"cola", "orange juice", "milk"}


def test_pronoun_resolves_across_clauses(world: WorldState) -> None:
    assert ("cut", "carrot", None) in _facts(world, "grab the carrot and cut it up")


def test_a_list_is_read_whole(world: WorldState) -> None:
    facts = _facts(world, "put the red apple, the banana, the milk and the bread in the fridge")
    assert {t for _, t, _ in facts} == {"red apple", "banana", "milk", "bread"}


def test_not_doable_says_what_was_understood_and_what_can_be_done(world: WorldState) -> None:
    reading = read_task("bring me a beer", world)
    assert not reading.ok
    assert "I understood: bring you" in reading.explanation
    assert "beer" in reading.explanation and "cola" in reading.explanation
    assert "cannot read" not in reading.explanation


def test_not_a_household_task_is_refused_with_what_can_be_done(world: WorldState) -> None:
    reading = read_task("tell me a joke", world)
    assert not reading.ok
    assert any("not a household task" in p and "I can" in p for p in reading.problems)


def _named(world: WorldState, task: str) -> set[tuple[str, str, str | None]]:
    """The goal's literals with each query's best scene object."""
    reading = read_task(task, world)
    assert reading.ok, reading.problems
    return {
        (
            lit.predicate,
            candidates(world, lit.target)[0],
            candidates(world, lit.place)[0] if lit.place else None,
        )
        for lit in reading.goal.literals
    }


def _bathroom() -> WorldState:
    return world_from_scene(
        Scene(
            objects=[
                SceneObject(name="washbasin", category="fixture"),
                SceneObject(name="mirror cabinet", category="furniture", states=["closed"]),
                SceneObject(name="shelf", category="furniture"),
                SceneObject(name="ceiling light", category="appliance", states=["off"]),
                SceneObject(name="aspirin", category="medicine", location="mirror cabinet"),
                SceneObject(name="comb", category="toiletries", location="shelf"),
            ]
        )
    )


def test_compound_names_are_read_by_their_last_noun() -> None:
    # "medicine cabinet": a cabinet, not the medicine in it
    assert ("open", "mirror cabinet", None) in _named(_bathroom(), "open the medicine cabinet")


def test_misspelt_everyday_word_reaches_the_scene() -> None:
    facts = _named(_bathroom(), "put the comb in the cuboard")
    assert ("at", "comb", "mirror cabinet") in facts


def test_verbless_request_reads() -> None:
    assert ("switched_on", "ceiling light", None) in _named(_bathroom(), "light on please")


def test_handed_over_where_there_is_no_table() -> None:
    reading = read_task("bring me the comb", _bathroom())
    assert reading.ok
    assert [(lit.predicate, lit.target.text) for lit in reading.goal.literals] == [("held", "comb")]
