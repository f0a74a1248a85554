"""Requests of several steps and what their pronouns stand for: a fetch that a later clause
makes a means, "shut it" as the thing that can be shut, "them both" as the group, a shared
verb ("the mug on the table and a teaspoon in it"), handing over to someone else, statements
said around a request, and idioms of wanting with no object word ("a cold one")."""

from __future__ import annotations

import pytest

from alignbot.domain.world import WorldState, world_from_scene
from alignbot.language.encoder import shared_encoder
from alignbot.planning.phrases import clauses, is_statement, normalise
from alignbot.planning.tasks import default_home, read_task
from alignbot.types import Scene, SceneObject

pytestmark = pytest.mark.skipif(
    not shared_encoder().available, reason="the sentence encoder package is not installed"
)

Fact = tuple[str, str, str | None]


def _scene() -> Scene:
    o = SceneObject
    return Scene(
        objects=[
            o(name="kitchen table", category="furniture"),
            o(name="counter", category="furniture"),
            o(name="fridge", category="appliance", states=["closed"]),
            o(name="hob", category="appliance", states=["off"], location="counter"),
            o(name="toy box", category="furniture", states=["closed"]),
            o(name="bed", category="furniture"),
            o(name="semi-skimmed milk", category="drinks", location="fridge"),
            o(name="ginger beer", category="drinks", location="fridge"),
            o(name="eggs", category="food", location="fridge"),
            o(name="pear", category="fruit", location="kitchen table"),
            o(name="paring knife", category="cutlery", location="counter"),
            o(name="side plate", category="tableware", location="counter"),
            o(name="cup", category="tableware", location="counter"),
            o(name="spoon", category="cutlery", location="counter"),
            o(name="rag doll", category="toys", location="bed"),
            o(name="toy train", category="toys", location="bed"),
            o(name="jigsaw", category="toys", location="toy box"),
            o(name="storybook", category="books", location="counter"),
        ]
    )


@pytest.fixture(scope="module")
def world() -> WorldState:
    return world_from_scene(_scene())


def _facts(world: WorldState, task: str) -> set[Fact]:
    reading = read_task(task, world)
    assert reading.ok, reading.problems
    return {
        (lit.predicate, lit.target.text, lit.place.text if lit.place else None)
        for lit in reading.goal.literals
    }


def test_a_fetch_is_a_means_when_a_later_clause_places_the_thing(world: WorldState) -> None:
    facts = _facts(world, "take the pear out, slice it and put it on the plate")
    assert facts == {("cut", "pear", None), ("at", "pear", "plate")}


def test_taking_something_out_alone_fetches_it(world: WorldState) -> None:
    assert _facts(world, "take the eggs out of the fridge") == {("at", "eggs", "kitchen table")}


def test_pour_me_a_glass_serves_what_was_just_named(world: WorldState) -> None:
    facts = _facts(world, "get the ginger beer out and pour me a glass")
    assert facts == {("at", "ginger beer", "kitchen table")}


def test_shut_it_is_the_thing_that_can_be_shut(world: WorldState) -> None:
    facts = _facts(world, "put the rag doll in the toy box and shut it")
    assert ("closed", "toy box", None) in facts
    assert ("closed", "rag doll", None) not in facts


def test_them_both_is_the_whole_group(world: WorldState) -> None:
    facts = _facts(world, "grab the rag doll and the toy train and put them both on the counter")
    assert facts == {("at", "rag doll", "counter"), ("at", "toy train", "counter")}


def test_a_second_placement_shares_the_verb(world: WorldState) -> None:
    assert clauses("put the cup on the table and a spoon in it") == [
        "put the cup on the table",
        "put a spoon in it",
    ]
    facts = _facts(world, "put the cup on the kitchen table and a spoon in it")
    assert facts == {("at", "cup", "kitchen table"), ("at", "spoon", "cup")}


def test_by_a_fixture_is_where_that_fixture_stands(world: WorldState) -> None:
    assert _facts(world, "put the eggs by the hob") == {("at", "eggs", "counter")}


def test_laying_the_table_puts_each_item_on_it(world: WorldState) -> None:
    facts = _facts(world, "lay the table: a plate, a spoon and a cup")
    assert {f[2] for f in facts} == {"table"} and len(facts) == 3


def test_someone_else_wanting_something_is_handed_it(world: WorldState) -> None:
    assert _facts(world, "lily wants her rag doll") == {("held", "rag doll", None)}
    assert _facts(world, "give him the storybook") == {("held", "storybook", None)}


def test_picking_one_thing_up_alone_ends_holding_it(world: WorldState) -> None:
    assert _facts(world, "pick up the toy train off the bed") == {("held", "toy train", None)}


def test_a_statement_names_what_it_is_and_asks_nothing_beside_a_request(
    world: WorldState,
) -> None:
    assert is_statement("the pear's going brown") and not is_statement("put the pear away")
    facts = _facts(world, "the storybook is on the counter, put it on the bed")
    assert facts == {("at", "storybook", "bed")}


@pytest.mark.parametrize(
    "task", ["grab me a cold one", "fancy a cold one?", "pour me one", "get me something fizzy"]
)
def test_a_drink_asked_for_without_an_object_word(world: WorldState, task: str) -> None:
    reading = read_task(task, world)
    assert reading.ok, reading.problems
    [literal] = reading.goal.literals
    assert literal.target.text == "drink" and literal.target.quantifier == "any"


@pytest.mark.parametrize(
    ("said", "means"), [("i'd kill for some eggs", "eggs"), ("fancy a pear", "pear")]
)
def test_idioms_of_wanting(world: WorldState, said: str, means: str) -> None:
    assert _facts(world, said) == {("at", means, "kitchen table")}


def test_text_speak_and(world: WorldState) -> None:
    assert normalise("the eggs n the pear") == "the eggs and the pear"


def test_tidying_leaves_what_is_already_stored(world: WorldState) -> None:
    assert default_home(world, "jigsaw") == "toy box"
    facts = _facts(world, "tidy the toys away")
    assert facts == {("at", "rag doll", "toy box"), ("at", "toy train", "toy box")}


def _bins_scene() -> WorldState:
    o = SceneObject
    return world_from_scene(
        Scene(
            objects=[
                o(name="worktop", category="furniture"),
                o(name="pedal bin", category="container"),
                o(name="bread bin", category="kitchenware", location="worktop"),
                o(name="cola can", category="drinks", location="worktop"),
                o(name="banana peel", category="waste", location="worktop"),
            ]
        )
    )


@pytest.mark.parametrize(
    "task",
    [
        "put the peel in the trash can",
        "throw the peel in the garbage",
        "get rid of the peel",
        "bin the banana peel",
    ],
)
def test_rubbish_goes_in_the_rubbish_bin(task: str) -> None:
    world = _bins_scene()
    reading = read_task(task, world)
    assert reading.ok, reading.problems
    [literal] = reading.goal.literals
    assert literal.place is not None and literal.place.text in ("bin", "pedal bin")
    assert literal.target.text in ("peel", "banana peel")


@pytest.mark.parametrize(
    ("task", "fact"),
    [
        ("put the hob on", ("switched_on", "hob", None)),
        (
            "pick the rag doll up off the bed and hang it on the toy box",
            ("at", "rag doll", "toy box"),
        ),
        ("pass me the storybook, I've lost my place", ("at", "storybook", "kitchen table")),
        ("storybook please", ("at", "storybook", "kitchen table")),
    ],
)
def test_everyday_shapes(world: WorldState, task: str, fact: Fact) -> None:
    assert _facts(world, task) == {fact}


def test_a_kettle_put_on_is_boiled() -> None:
    o = SceneObject
    world = world_from_scene(
        Scene(objects=[o(name="worktop"), o(name="kettle", category="appliance", states=["off"])])
    )
    assert _facts(world, "put the kettle on") == {("boiled", "kettle", None)}
