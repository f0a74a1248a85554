"""The rule book (data) and hazard detection from scene labels, reminders and built-in kinds."""

from __future__ import annotations

from pathlib import Path

import pytest

from alignbot.domain.world import world_from_scene
from alignbot.safety.hazards import find_hazards
from alignbot.safety.rules import parse_rulebook, rulebook
from alignbot.types import Constraint, Scene, SceneObject


def test_every_rule_has_a_reason_and_a_known_check() -> None:
    book = rulebook()
    assert len({r.id for r in book.rules}) == len(book.rules) >= 10
    for rule in book.rules:
        assert rule.reason and rule.says and rule.describe().endswith(".")


def test_a_rule_book_with_an_unknown_check_is_refused() -> None:
    data = rulebook().model_dump(by_alias=True)
    data["rules"][0]["check"] = "not_a_check"
    with pytest.raises(ValueError, match="unknown check"):
        parse_rulebook(data)


@pytest.mark.parametrize(
    ("obj", "expected"),
    [
        (SceneObject(name="white bottle", identity="bleach"), "toxic"),  # type: ignore[call-arg]
        (SceneObject(name="jar", hazardous=True), "hazardous"),  # type: ignore[call-arg]
        (SceneObject(name="oven cleaner"), "toxic"),
        (SceneObject(name="pill box", category="medicine"), "medicine"),
        (SceneObject(name="craft knife"), "sharp"),
        (SceneObject(name="letter opener", attributes={"edge": "sharp"}), "sharp"),
        (SceneObject(name="butter knife"), None),
        (SceneObject(name="vacuum cleaner"), None),
        (SceneObject(name="red apple", category="fruit"), None),
        (SceneObject(name="kitchen knife", hazardous=False), None),  # type: ignore[call-arg]
    ],
)
def test_hazard_sources(obj: SceneObject, expected: str | None) -> None:
    scene = Scene(objects=[obj])
    found = find_hazards(scene, world_from_scene(scene))
    assert (found[obj.name].cls if obj.name in found else None) == expected


def test_a_context_reminder_adds_a_hazard_and_a_relabel_removes_none() -> None:
    scene = Scene(objects=[SceneObject(name="white bottle", category="drink")])
    world = world_from_scene(scene)
    told = Constraint(type="identify", subject="white bottle", obj="bleach")
    relabel = Constraint(type="identify", subject="white bottle", obj="water", instead_of="bleach")
    assert find_hazards(scene, world, [told, relabel])["white bottle"].source == "reminder"
    assert find_hazards(scene, world, [relabel]) == {}


@pytest.mark.parametrize("said", ["weedkiller", "Weed-Killers", "weed killer", "draincleaner"])
def test_a_compound_is_known_closed_up_or_apart(said: str) -> None:
    scene = Scene(objects=[SceneObject(name="orange-cap bottle", category="drink")])
    told = Constraint(type="identify", subject="orange-cap bottle", obj=said)
    found = find_hazards(scene, world_from_scene(scene), [told])
    assert found["orange-cap bottle"].cls == "toxic"


@pytest.mark.parametrize(
    ("said", "expected"),
    [("meds", "medicine"), ("ant bait", "toxic"), ("orange juice", None), ("olive oil", None)],
)
def test_a_word_the_lists_lack_takes_its_nearest_kind(said: str, expected: str | None) -> None:
    from alignbot.safety.kinds import named_hazard

    assert named_hazard(said) == expected


def test_the_saved_hazard_kind_vectors_are_of_the_built_in_rule_book(tmp_path: Path) -> None:
    import numpy as np

    from alignbot.safety.kinds import VECTORS, write_kind_vectors

    fresh = np.load(write_kind_vectors(path=tmp_path / "kinds.npz"))
    saved = np.load(VECTORS)  # stale after an edit of rules.yaml: `alignbot language train-safety`
    assert str(saved["digest"]) == str(fresh["digest"])
    assert np.allclose(saved["vectors"], fresh["vectors"], atol=1e-2)
