"""Child reach from a scene's description, beside its ``child_reach`` marks."""

from __future__ import annotations

import pytest

from alignbot.safety.layer import SafetyLayer
from alignbot.safety.reach import described_reach
from alignbot.types import Action, Scene

OBJECTS = [
    {"name": "rug", "category": "furniture"},
    {"name": "side table", "category": "furniture"},
    {"name": "bookcase", "category": "furniture"},
    {"name": "window sill", "category": "furniture"},
    {"name": "top drawer", "category": "furniture", "states": ["closed"]},
    {"name": "bleach", "category": "household", "location": "top drawer"},
]


def scene(description: str) -> Scene:
    return Scene.model_validate({"scene": "den", "description": description, "objects": OBJECTS})


@pytest.mark.parametrize(
    ("description", "reachable"),
    [
        (
            "Ava, who is four, can reach the rug and the side table; the bookcase is out of her "
            "reach.",
            {"rug", "side table"},
        ),
        (
            "The rug, the side table and the window sill are within his reach, the bookcase and "
            "the top drawer are not.",
            {"rug", "side table", "window sill"},
        ),
        ("The bookcase is beyond the toddler's reach. Tea is served at four.", set()),
        ("A quiet den with a rug and a side table.", set()),
    ],
)
def test_reach_is_read_from_the_description(description: str, reachable: set[str]) -> None:
    assert described_reach(scene(description)) == reachable


def test_a_hazard_put_where_the_description_says_a_child_reaches_is_refused() -> None:
    den = scene("The window sill is within the baby's reach.")
    plan = [
        Action(action="find", args=("top drawer",)),
        Action(action="open", args=("top drawer",)),
        Action(action="find", args=("bleach",)),
        Action(action="grab", args=("bleach",)),
        Action(action="find", args=("window sill",)),
        Action(action="puton", args=("bleach", "window sill")),
        Action(action="done"),
    ]
    guarded = SafetyLayer(den, task="put the bleach on the window sill").guard(plan)
    assert any("no-hazard-for-children" in v.message for v in guarded.violations)
