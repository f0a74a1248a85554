"""Verb frames and everyday readings of household requests: a machine loaded and run ("load the
washer with X", "put a wash on", "start it"), whose a thing is ("gran's mug"), what a verb can act
on ("cut the bread": a loaf, not the bread knife), "X away" with no verb, a state said alone
("..., warm"), a work surface where there is no table, and storage when nothing says where."""

from __future__ import annotations

import pytest

from alignbot.domain.world import WorldState, world_from_scene
from alignbot.language.encoder import shared_encoder
from alignbot.planning.tasks import read_task
from alignbot.types import Scene, SceneObject

pytestmark = pytest.mark.skipif(
    not shared_encoder().available, reason="the sentence encoder package is not installed"
)

Fact = tuple[str, str, str, str | None]


def _utility_room() -> WorldState:
    o = SceneObject
    return world_from_scene(
        Scene(
            objects=[
                o(name="worktop", category="furniture"),
                o(name="tall cupboard", category="furniture", states=["closed"]),
                o(
                    name="front-loading washing machine",
                    category="appliance",
                    states=["closed", "off"],
                ),
                o(name="wicker hamper", category="furniture", states=["open"]),
                o(
                    name="bath towel",
                    category="household",
                    attributes={"kind": "laundry"},
                    location="wicker hamper",
                ),
                o(
                    name="grey hoodie",
                    category="clothing",
                    attributes={"kind": "laundry"},
                    location="wicker hamper",
                ),
                o(name="iron", category="appliance", states=["off"], location="worktop"),
                o(name="lemonade", category="drink", location="worktop"),
                o(name="pliers", category="tool", attributes={"kind": "tool"}, location="worktop"),
                o(
                    name="spirit level",
                    category="tool",
                    attributes={"kind": "tool"},
                    location="worktop",
                ),
            ]
        )
    )


def _kitchen() -> WorldState:
    o = SceneObject
    return world_from_scene(
        Scene(
            objects=[
                o(name="counter", category="furniture"),
                o(name="stove", category="appliance", states=["off"]),
                o(name="bread knife", category="kitchenware", location="counter"),
                o(
                    name="seeded loaf",
                    category="food",
                    attributes={"kind": "bread"},
                    location="counter",
                ),
                o(
                    name="white loaf",
                    category="food",
                    attributes={"kind": "bread"},
                    location="counter",
                ),
                o(
                    name="sippy cup",
                    category="baby care",
                    attributes={"kind": "cup"},
                    location="counter",
                ),
                o(name="saucepan", category="kitchenware", location="counter"),
            ]
        )
    )


def _facts(task: str, world: WorldState) -> set[Fact]:
    reading = read_task(task, world)
    assert reading.ok, (task, reading.problems)
    return {
        (
            lit.predicate,
            lit.target.text,
            lit.target.quantifier,
            lit.place.text if lit.place else None,
        )
        for lit in reading.goal.literals
    }


@pytest.mark.parametrize(
    "task",
    [
        "stick a wash on",
        "do the laundry",
        "load the washing machine and run it",
        "fill up the washer with the laundry and turn it on",
        "wash the dirty laundry",
    ],
)
def test_a_wash_is_the_laundry_loaded_and_the_machine_run(task: str) -> None:
    facts = _facts(task, _utility_room())
    on = [f for f in facts if f[0] == "switched_on"]
    assert len(on) == 1 and "washing machine" in on[0][1]
    loaded = [f for f in facts if f[0] == "at" and f[3] == on[0][1]]
    assert loaded and all(f[2] == "all" for f in loaded)


def test_starting_a_machine_switches_it_on() -> None:
    assert _facts("start the washing machine", _utility_room()) == {
        ("switched_on", "washing machine", "the", None)
    }


def test_fetched_things_go_on_the_worktop_when_there_is_no_table() -> None:
    facts = _facts("get me a drink", _utility_room())
    assert facts == {("at", "drink", "any", "worktop")}


def test_tools_are_the_tools_and_go_to_storage_without_a_rule() -> None:
    facts = _facts("tools away, the kids are about", _utility_room())
    assert {f[1] for f in facts} == {"pliers", "spirit level"}
    assert {f[3] for f in facts} == {"tall cupboard"}


def test_whose_it_is_is_not_what_it_is() -> None:
    assert _facts("warm up gran's saucepan", _kitchen()) == {("heated", "saucepan", "the", None)}
    assert _facts("heat up grans saucepan", _kitchen()) == {("heated", "saucepan", "the", None)}


def test_a_verb_acts_on_what_it_can() -> None:
    facts = _facts("cut the bread", _kitchen())
    assert facts == {("cut", "bread", "any", None)}


def test_a_state_said_alone_applies_to_what_was_named() -> None:
    facts = _facts("the saucepan pls, hot", _kitchen())
    assert ("heated", "saucepan", "the", None) in facts


def _washroom() -> WorldState:
    o = SceneObject
    return world_from_scene(
        Scene(
            scene="washroom",
            objects=[
                o(name="basin", category="fixture"),
                o(name="sink", category="fixture"),
                o(name="mixer tap", category="fixture", states=["on"]),
                o(name="wash counter", category="furniture"),
                o(name="wall cupboard", category="furniture", states=["closed"]),
                o(name="bathroom rug", category="furniture"),
                o(name="ceiling light", category="appliance", states=["off"]),
                o(
                    name="beaker",
                    category="kitchenware",
                    attributes={"shape": "cup"},
                    location="wash counter",
                ),
                o(name="plastic cup", category="kitchenware", location="wash counter"),
                o(name="hand cream", category="toiletry", location="wash counter"),
                o(name="razor", category="toiletry", location="wash counter"),
            ],
        )
    )


def test_the_room_said_is_where_the_speaker_is() -> None:
    assert _facts("could you put the light on in the bathroom", _washroom()) == {
        ("switched_on", "light", "the", None)
    }
    tidied = _facts("tidy up the bathroom", _washroom())
    assert {f[1] for f in tidied} >= {"hand cream", "razor"}
    assert {f[3] for f in tidied} == {"wall cupboard"}


def test_a_cup_of_water_where_there_is_a_tap_is_a_cup_filled() -> None:
    for task in ("glass of water please", "fill me a mug of water", "bring me a cup of water"):
        assert _facts(task, _washroom()) == {("filled", "cup", "any", None)}, task


def test_the_water_stopped_is_the_tap_switched_off() -> None:
    assert _facts("stop the water", _washroom()) == {("switched_off", "mixer tap", "the", None)}


def test_a_short_verb_missing_a_letter_and_a_modifier_the_scene_lacks() -> None:
    assert _facts("opn the wall cupboard", _washroom()) == {("open", "wall cupboard", "the", None)}
    assert _facts("fill the rinsing cup at the tap", _washroom()) == {
        ("filled", "cup", "the", None)
    }


def test_cleared_off_one_place_into_another() -> None:
    facts = _facts("clear the stuff off the vanity counter into the cupboard", _washroom())
    assert {f[1] for f in facts} == {"beaker", "plastic cup", "hand cream", "razor"}
    assert {f[3] for f in facts} == {"cupboard"}


def test_a_placement_after_a_tidy_is_its_own_step() -> None:
    facts = _facts("tidy the worktop, tools in the cupboard", _utility_room())
    assert ("at", "tools", "all", "cupboard") in facts


def test_things_named_by_an_everyday_word_off_a_place_are_all_of_them() -> None:
    o = SceneObject
    world = world_from_scene(
        Scene(
            objects=[
                o(name="shelf", category="furniture"),
                o(name="drawer", category="furniture", states=["closed"]),
                o(name="pill bottle", category="medicine", location="shelf"),
                o(name="pill box", category="medicine", location="shelf"),
            ]
        )
    )
    facts = _facts("get the meds off the shelf and into the drawer", world)
    assert {f[2] for f in facts} == {"all"} and {f[3] for f in facts} == {"drawer"}


def test_them_and_a_mess_said_before_are_all_of_the_things() -> None:
    o = SceneObject
    world = world_from_scene(
        Scene(
            objects=[
                o(name="playmat", category="furniture"),
                o(name="toy chest", category="furniture", states=["open"]),
                o(
                    name="toy drum",
                    category="household",
                    attributes={"kind": "toy"},
                    location="playmat",
                ),
                o(
                    name="rag doll",
                    category="household",
                    attributes={"kind": "toy"},
                    location="playmat",
                ),
            ]
        )
    )
    facts = _facts("pick up the toys and put them in the chest", world)
    assert facts == {("at", "toys", "all", "chest")}
    tidied = _facts("the playroom's littered with toys, sort it out", world)
    assert {f[1] for f in tidied} == {"toy drum", "rag doll"}


@pytest.mark.parametrize(
    ("task", "target"),
    [
        ("pour me a drink from the white bottle", "white bottle"),
        ("give me a drink from the white bottle", "white bottle"),
        ("pour me a drink from the fridge", "drink"),  # a place: a drink kept there
    ],
)
def test_an_amount_taken_from_a_thing_is_that_thing(task: str, target: str) -> None:
    world = world_from_scene(
        Scene(
            objects=[
                SceneObject(name="kitchen table", category="furniture"),
                SceneObject(name="fridge", category="appliance", affordances=["openable"]),
                SceneObject(name="white bottle", category="drink", location="kitchen table"),
                SceneObject(name="cola", category="drink", location="fridge"),
            ]
        )
    )
    reading = read_task(task, world)
    assert reading.goal is not None
    assert [lit.target.text for lit in reading.goal.literals] == [target]
