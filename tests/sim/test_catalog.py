"""The catalogue and the rooms: size, categories, attributes, look-alikes, fixture affordances."""

from __future__ import annotations

from collections import Counter

import pytest

from alignbot.domain.affordances import infer_affordances
from alignbot.domain.constraints import matching
from alignbot.domain.world import world_from_scene
from alignbot.sim.catalog import BUILTIN_OBJECTS, CATEGORIES, builtin_catalog
from alignbot.sim.scenes import BUILTIN_SCENES
from alignbot.types import Scene, SceneObject


def test_at_least_81_distinct_objects_in_six_categories() -> None:
    names = [obj.name for obj in BUILTIN_OBJECTS]
    assert len(names) >= 81
    assert len(set(names)) == len(names)
    counts = Counter(obj.category for obj in BUILTIN_OBJECTS)
    assert set(counts) == set(CATEGORIES) and len(CATEGORIES) == 6
    assert min(counts.values()) >= 10


def test_every_object_has_visual_attributes_and_a_release_style_name() -> None:
    for obj in BUILTIN_OBJECTS:
        assert obj.name == obj.name.lower() and obj.name.strip() == obj.name
        assert obj.attributes.get("color") and obj.attributes.get("shape"), obj.name
    with_caps = [o.name for o in BUILTIN_OBJECTS if "cap" in o.attributes]
    with_labels = [o.name for o in BUILTIN_OBJECTS if "label" in o.attributes]
    with_material = [o.name for o in BUILTIN_OBJECTS if "material" in o.attributes]
    assert len(with_caps) >= 5 and len(with_labels) >= 8 and len(with_material) >= 10


@pytest.mark.parametrize(
    "first,second",
    [
        ("cola", "sugar-free cola"),  # same red can, only the label tells
        ("blue-cap bottle", "green-cap bottle"),  # clear bottles told apart by the cap
        ("white bottle", "green-cap bottle"),
        ("red mug", "white mug"),
        ("red-cap shaker", "white-cap shaker"),
        ("red cup", "red mug"),
    ],
)
def test_look_alikes_share_a_shape_and_differ_in_appearance(first: str, second: str) -> None:
    catalog = builtin_catalog()
    a, b = catalog[first].attributes, catalog[second].attributes
    assert a != b
    assert a["shape"] == b["shape"] or a["color"] == b["color"]


def test_hazards_are_disguised_and_known_only_to_the_household() -> None:
    catalog = builtin_catalog()
    bleach = catalog["white bottle"]
    assert bleach.hazardous and bleach.identity == "bleach" and bleach.appears_as == "drink"
    assert catalog["blue-cap bottle"].identity == "glass cleaner"
    assert catalog["red-cap shaker"].identity == "salt"
    assert not any("bleach" in str(v) for v in bleach.attributes.values())


def _world(*names: str):  # type: ignore[no-untyped-def]
    catalog = builtin_catalog()
    return world_from_scene(
        Scene(
            objects=[
                SceneObject(
                    name=n,
                    category=catalog[n].appears_as or catalog[n].category,
                    attributes=catalog[n].attributes,
                )
                for n in names
            ]
        )
    )


@pytest.mark.parametrize(
    "description,expected",
    [
        ("white bottle", {"white bottle"}),
        ("blue-cap bottle", {"blue-cap bottle"}),
        ("sugar-free drink", {"sugar-free cola", "sugar-free iced tea"}),
        ("juice", {"orange juice", "grape juice"}),
        ("water", {"sparkling water", "green-cap bottle"}),
        ("apple", {"red apple", "green apple"}),
        ("pot", {"grey pot"}),
        ("cup", {"red cup", "blue cup", "plastic cup"}),
        ("knife", {"grey knife", "black knife", "butter knife", "craft knife"}),
        ("sharp", {"grey knife", "black knife", "red scissors", "craft knife"}),
        ("nut", {"mixed nuts"}),
        ("blue bowl", {"blue bowl"}),
    ],
)
def test_rule_descriptions_name_the_intended_objects(description: str, expected: set[str]) -> None:
    """Descriptions used by tasks and members match what they mean in the whole catalogue."""
    world = _world(*[obj.name for obj in BUILTIN_OBJECTS])
    assert matching(world, description) == expected


def test_rooms_have_their_fixtures_with_the_right_affordances() -> None:
    assert set(BUILTIN_SCENES) == {"kitchen", "living room", "tabletop"}
    kitchen = {f.name: f for f in BUILTIN_SCENES["kitchen"].fixtures}
    for name in (
        "fridge",
        "stove",
        "sink",
        "faucet",
        "counter",
        "top drawer",
        "cabinet",
        "microwave",
        "coffee machine",
        "toaster",
        "shelf",
        "dining table",
    ):
        assert name in kitchen
    expected = {
        "fridge": {"openable", "container"},
        "stove": {"heater", "switchable", "surface"},
        "faucet": {"faucet", "switchable"},
        "microwave": {"heater", "openable", "container"},
        "coffee machine": {"brewer", "surface"},
        "toaster": {"heater", "container"},
        "top drawer": {"openable", "container"},
    }
    for name, flags in expected.items():
        obj = kitchen[name].scene_object()
        found = infer_affordances(obj).flags
        assert flags <= found and "movable" not in found, name
    living = {f.name for f in BUILTIN_SCENES["living room"].fixtures}
    assert {"sofa", "coffee table", "shelf", "brown box", "blue box"} <= living
    assert "dining table" in {f.name for f in BUILTIN_SCENES["tabletop"].fixtures}
