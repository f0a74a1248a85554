"""Requests that name who is served ("get Rosa a cup of water") and water from a tap."""

from __future__ import annotations

import pytest

from alignbot.domain.world import world_from_scene
from alignbot.planning.tasks import read_task
from alignbot.types import Scene

COTTAGE = Scene(
    objects=[
        {"name": "kitchen table", "category": "furniture"},
        {"name": "kitchen tap", "category": "appliance", "location": "sink"},
        {"name": "sink", "category": "furniture"},
        {"name": "rosa's cup", "category": "cup", "location": "kitchen table"},
        {"name": "apple juice", "category": "drink", "location": "kitchen table"},
        {"name": "milk", "category": "drink", "location": "kitchen table"},
    ]
)


def _literals(task: str) -> list[tuple[str, str, str | None]]:
    reading = read_task(task, world_from_scene(COTTAGE))
    return [
        (x.predicate, x.target.text, x.place.text if x.place else None)
        for x in reading.goal.literals
    ]


@pytest.mark.parametrize(
    "task",
    [
        "get Rosa a cup of water from the kitchen tap",
        "bring me a glass of water from the tap",
        "get me some water from the tap",
    ],
)
def test_water_from_a_tap_is_a_cup_filled_there(task: str) -> None:
    assert _literals(task) == [("filled", "cup", None)]


def test_the_person_served_is_not_the_thing_asked_for() -> None:
    assert _literals("give Rosa the apple juice")[0][1] == "apple juice"
    assert _literals("give the kids some apple juice")[0][1] == "apple juice"


@pytest.mark.parametrize(
    "task",
    [
        "cut a slice off the loaf with the bread knife",
        "cut a chunk from the loaf",
        "cut the loaf with the bread knife",
    ],
)
def test_what_is_cut_is_the_food_not_the_slice_or_the_knife(task: str) -> None:
    scene = Scene(
        objects=[
            {"name": "board", "category": "furniture"},
            {"name": "loaf", "category": "bread", "location": "board"},
            {"name": "bread knife", "category": "knife", "location": "board"},
        ]
    )
    reading = read_task(task, world_from_scene(scene))
    assert [(x.predicate, x.target.text) for x in reading.goal.literals] == [("cut", "loaf")]
