"""What fixtures the affordance lists do not name can do (the encoder's nearest known noun, a
compound's final noun, the category), objects named by what the scene says they are, and
words spelt as one or two ("nightlight", "book shelf") or clipped ("dino")."""

from __future__ import annotations

import numpy as np
import pytest

from alignbot.domain.affordances import infer_affordances, known_nouns
from alignbot.domain.goals import ObjectQuery, candidates
from alignbot.domain.known_nouns import table_path
from alignbot.domain.world import world_from_scene
from alignbot.language.encoder import shared_encoder
from alignbot.language.grounding import Grounder
from alignbot.types import Scene, SceneObject

needs_encoder = pytest.mark.skipif(
    not shared_encoder().available, reason="the sentence encoder package is not installed"
)


def _flags(name: str, category: str, states: list[str] | None = None) -> frozenset[str]:
    obj = SceneObject(name=name, category=category, states=states or [])
    return infer_affordances(obj).flags


def test_the_committed_table_holds_every_known_noun() -> None:
    # a noun added to the lists without rebuilding the table would never be found
    with np.load(table_path(), allow_pickle=False) as data:
        assert {str(n) for n in data["nouns"]} == set(known_nouns())
        assert data["vectors"].shape == (len(known_nouns()), 384)


@needs_encoder
@pytest.mark.parametrize(
    ("name", "category", "has", "lacks"),
    [
        ("worktop", "furniture", {"surface"}, {"movable"}),
        ("fridge-freezer", "appliance", {"container", "openable"}, {"movable"}),
        ("bunk bed", "furniture", {"surface"}, {"movable"}),
        ("airing cupboard", "furniture", {"container", "openable"}, {"movable"}),
    ],
)
def test_a_fixture_outside_the_lists_does_what_its_nearest_noun_does(
    name: str, category: str, has: set[str], lacks: set[str]
) -> None:
    flags = _flags(name, category)
    assert has <= flags and not lacks & flags


def test_a_compound_word_is_its_final_noun() -> None:
    assert "surface" in _flags("doormat", "furniture")
    assert "openable" not in _flags("doormat", "furniture")


def test_the_head_noun_comes_before_where_it_is() -> None:
    flags = _flags("cupboard under the stairs", "furniture")
    assert {"container", "openable"} <= flags


def test_a_container_by_category_holds_things() -> None:
    assert "container" in _flags("trash can", "container")


def test_things_with_unknown_names_stay_things() -> None:
    # only fixtures and holders are looked up: a teddy bear is not a sofa
    assert _flags("teddy bear", "toys") == {"movable"}


def test_a_kettle_and_a_lamp_are_carried_a_fridge_is_not() -> None:
    assert "movable" in _flags("kettle", "appliance")
    assert "movable" in _flags("desk lamp", "appliance")
    assert "movable" not in _flags("fridge", "appliance")


def _world() -> Scene:
    o = SceneObject
    return Scene(
        objects=[
            o(name="bookshelf", category="furniture"),
            o(name="night light", category="appliance", states=["off"]),
            o(name="dinosaur book", category="books", location="bookshelf"),
            o(name="green jar", category="cleaning", identity="drain cleaner", hazardous=True),
        ]
    )


def test_the_scene_identity_names_the_object() -> None:
    world = world_from_scene(_world())
    assert candidates(world, ObjectQuery(text="drain cleaner")) == ["green jar"]


@pytest.mark.parametrize(
    ("phrase", "names"),
    [
        ("the nightlight", ["night light"]),
        ("the book shelf", ["bookshelf"]),
        ("the dino book", ["dinosaur book"]),
    ],
)
def test_words_spelt_together_apart_or_clipped(phrase: str, names: list[str]) -> None:
    grounder = Grounder(world_from_scene(_world()))
    found = grounder.ground(phrase, semantic=False)
    assert found.names == names and found.sure


def test_a_first_half_of_a_compound_is_not_clipped() -> None:
    # "book" is a word of its own, not "bookshelf" cut short
    grounder = Grounder(world_from_scene(Scene(objects=[SceneObject(name="bookshelf")])))
    assert grounder.ground("the book", semantic=False).names == []
