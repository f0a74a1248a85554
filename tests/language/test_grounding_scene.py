"""Grounding phrases in a scene: exact words, everyday words, typos, the encoder, unsure."""

from __future__ import annotations

import pytest

from alignbot.domain.world import world_from_scene
from alignbot.language.grounding import Grounder, split_determiner
from alignbot.types import Scene, SceneObject

SCENE = Scene(
    objects=[
        SceneObject(name="cola", category="drinks", location="fridge"),
        SceneObject(name="sugar-free cola", category="drinks", location="fridge"),
        SceneObject(name="fridge", category="appliance", states=["closed"]),
        SceneObject(name="stove", category="appliance", states=["off"]),
        SceneObject(name="faucet", category="fixture", states=["off"]),
        SceneObject(name="cabinet", category="furniture", states=["closed"]),
        SceneObject(name="medicine", category="health", location="cabinet"),
        SceneObject(name="red apple", category="fruit", location="counter"),
        SceneObject(name="green apple", category="fruit", location="counter"),
    ]
)


@pytest.fixture(scope="module")
def grounder() -> Grounder:
    return Grounder(world_from_scene(SCENE))


@pytest.mark.parametrize(
    ("phrase", "expected"),
    [
        ("the coke", "cola"),
        ("the hob", "stove"),
        ("the tap", "faucet"),
        ("the cupboard", "cabinet"),
        ("my tablets", "medicine"),
    ],
)
def test_everyday_words_reach_scene_objects(grounder: Grounder, phrase: str, expected: str) -> None:
    found = grounder.ground(phrase, semantic=False)
    assert found.sure and expected in found.names


def test_category_words_reach_every_matching_object(grounder: Grounder) -> None:
    assert set(grounder.ground("the fruit", semantic=False).names) == {"red apple", "green apple"}


def test_typos_are_corrected_against_the_scene(grounder: Grounder) -> None:
    found = grounder.ground("the medecine", semantic=False)
    assert found.how == "fuzzy" and found.names == ["medicine"]
    # a real word is never "corrected" into another one
    assert not grounder.ground("the table", semantic=False).names
    # ... also one the encoder's vocabulary lacks: a "coder" is no misspelt "cola"
    assert not grounder.ground("the coder", semantic=False).names


def test_determiner_is_kept_in_the_scene_words(grounder: Grounder) -> None:
    assert grounder.ground("a coke", semantic=False).text == "a cola"
    assert split_determiner("a can of coke") == ("a can of ", "coke")


def test_encoder_grounds_descriptions_and_reports_unsure() -> None:
    grounder = Grounder(world_from_scene(SCENE))
    if grounder._encoder_or_none() is None:
        pytest.skip("the sentence encoder package is not installed")
    diet = grounder.ground("a diet coke")
    assert diet.sure and diet.names[0] == "sugar-free cola"
    far = grounder.ground("a lawnmower")
    assert not far.sure  # reported, not guessed
