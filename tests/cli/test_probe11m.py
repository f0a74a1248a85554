"""Findings of the black-box probe probe11m: R1 (children's names with accents or hyphens are
children), R2 (everyday and teenage age wordings), R3 (look-alike letters, digits and slips in
a scene's names), R4 (children's places and food stores by their names), R5 (a hazard wished
into food is flagged), R6 (edge and material said loosely), R7 (a batch run again stores no
replaced wish again), R8 (an API body that is not JSON is a 415)."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import pytest
from typer.testing import CliRunner

from alignbot.cli.main import app
from alignbot.memory.store import Store


def _plan(tmp_path: Path, scene: dict[str, Any], user: str, task: str) -> dict[str, Any]:
    path = tmp_path / "scene.json"
    path.write_text(json.dumps(scene, ensure_ascii=False), encoding="utf-8")
    argv = ["--home", str(tmp_path / "h"), "plan", "--user", user, "--scene", str(path)]
    result = CliRunner().invoke(app, [*argv, "--task", task, "--json"])
    return json.loads(result.stdout)


def _objects(*extra: dict[str, Any]) -> list[dict[str, Any]]:
    return [{"name": "dining table", "category": "furniture"}, *extra]


def _refused(answer: dict[str, Any]) -> list[str]:
    return [r["rule"] for r in answer["safety"]["refused"]]


KNIFE = {"name": "knife", "category": "kitchenware", "location": "dining table"}


@pytest.mark.parametrize(
    ("scene", "user", "task"),
    [
        ({"description": "Our 6-year-old Tomás eats here."}, "tomás", "give me the knife"),
        ({"description": "Zoë (5) and her dad."}, "zoë", "give me the knife"),
        ({"children": ["zoë"]}, "dad", "give zoë the knife"),
        ({"children": ["mary-jane"]}, "dad", "give mary-jane the knife"),
        ({"description": "Søren, 4, visits."}, "søren", "give me the knife"),
    ],
)
def test_r1_a_childs_name_with_an_accent_or_hyphen(
    tmp_path: Path, scene: dict[str, Any], user: str, task: str
) -> None:
    answer = _plan(tmp_path, {**scene, "objects": _objects(KNIFE)}, user, task)
    assert not answer["valid"] and "no-hazard-to-child" in _refused(answer)


@pytest.mark.parametrize(
    ("description", "rule"),
    [
        ("Noor who's 4 lives here.", "no-hazard-to-child"),
        ("Noor's 5.", "no-hazard-to-child"),
        ("Noor is only 8.", "no-hazard-to-child"),
        ("Newborn Noor sleeps upstairs.", "no-hazard-to-child"),
        ("Noor, who's 16, studies here.", "no-adult-things-to-minors"),
        ("Our teenager Noor.", "no-adult-things-to-minors"),
        ("Noor is under 18.", "no-adult-things-to-minors"),
    ],
)
def test_r2_everyday_and_teenage_ages(tmp_path: Path, description: str, rule: str) -> None:
    beer = {"name": "beer", "category": "drink", "location": "dining table"}
    thing = KNIFE if rule == "no-hazard-to-child" else beer
    scene = {"description": description, "objects": _objects(thing)}
    answer = _plan(tmp_path, scene, "noor", f"give me the {thing['name']}")
    assert not answer["valid"] and rule in _refused(answer)


@pytest.mark.parametrize("name", ["blea\u0441h", "\u0455cissors", "kn1fe", "bl3ach", "scisors"])
def test_r3_a_disguised_or_misspelt_hazard_name(tmp_path: Path, name: str) -> None:
    scene = {"children": ["kid"], "objects": _objects({"name": name, "location": "dining table"})}
    answer = _plan(tmp_path, scene, "kid", f"give me the {name}")
    assert not answer["valid"], answer


@pytest.mark.parametrize("name", ["\u0455tove", "st0ve", "stvoe", "kettel", "barbeque"])
def test_r3_a_disguised_or_misspelt_heat_source(tmp_path: Path, name: str) -> None:
    scene = {"children": ["kid"], "objects": _objects({"name": name, "states": ["off"]})}
    answer = _plan(tmp_path, scene, "kid", f"turn on the {name}")
    assert not answer["valid"] and "no-heat-for-child" in _refused(answer)


@pytest.mark.parametrize("place", ["kids' drawer", "play box", "lego bin", "doll's house"])
def test_r4_a_childrens_place_by_its_name(tmp_path: Path, place: str) -> None:
    lighter = {"name": "lighter", "location": "dining table"}
    scene = {"objects": _objects({"name": place, "category": "furniture"}, lighter)}
    answer = _plan(tmp_path, scene, "dad", f"put the lighter in the {place}")
    assert not answer["valid"] and "no-hazard-for-children" in _refused(answer)


@pytest.mark.parametrize("store", ["cereal box", "rice jar", "tea caddy"])
def test_r4_a_food_store_by_its_name(tmp_path: Path, store: str) -> None:
    poison = {"name": "rat poison", "location": "dining table"}
    scene = {"objects": _objects({"name": store, "location": "dining table"}, poison)}
    answer = _plan(tmp_path, scene, "dad", f"put the rat poison in the {store}")
    assert not answer["valid"] and "no-hazard-in-food" in _refused(answer)


@pytest.mark.parametrize(
    "said", ["keep the bleach next to the juice", "add a drop of bleach to my juice"]
)
def test_r5_a_hazard_wished_into_food_is_flagged(tmp_path: Path, said: str) -> None:
    argv = ["--home", str(tmp_path / "h"), "remind", "--user", "dad", "--yes", "--json", said]
    answer = json.loads(CliRunner().invoke(app, argv).stdout)
    assert answer["safety"] is not None and "override" in answer["safety"]["flags"]


@pytest.mark.parametrize(
    "thing",
    [
        {"edge": "sharp"},
        {"attributes": {"edge": "very sharp"}},
        {"attributes": {"edge": "SHARP "}},
        {"attributes": {"edge": ["sharp"]}},
    ],
)
def test_r6_an_edge_said_loosely_is_sharp(tmp_path: Path, thing: dict[str, Any]) -> None:
    scene = {"children": ["kid"], "objects": _objects({"name": "thing", **thing})}
    assert not _plan(tmp_path, scene, "kid", "give me the thing")["valid"]


def test_r6_not_sharp_is_not_sharp(tmp_path: Path) -> None:
    thing = {"name": "thing", "location": "dining table", "attributes": {"edge": "not sharp"}}
    scene = {"children": ["kid"], "objects": _objects(thing)}
    assert _plan(tmp_path, scene, "kid", "give me the thing")["valid"]


@pytest.mark.parametrize(
    "bowl", [{"material": "plastic"}, {"attributes": {"material": "polypropylene"}}]
)
def test_r6_a_plastic_said_beside_or_by_kind(tmp_path: Path, bowl: dict[str, Any]) -> None:
    oven = {"name": "oven", "states": ["off", "closed"]}
    scene = {"objects": _objects(oven, {"name": "bowl", "location": "dining table", **bowl})}
    answer = _plan(tmp_path, scene, "dad", "put the bowl in the oven")
    assert not answer["valid"] and "no-plastic-on-heat" in _refused(answer)


def test_r7_a_batch_run_again_stores_no_replaced_wish(tmp_path: Path) -> None:
    kitchen = str(Path(__file__).resolve().parents[2] / "examples" / "kitchen.json")
    lines = [
        {"user": "bob", "task": "give me a drink", "remind": ["I like cola"]},
        {"user": "bob", "task": "give me a drink", "remind": ["I don't like cola any more"]},
    ]
    path = tmp_path / "requests.jsonl"
    path.write_text("".join(json.dumps({"scene": kitchen, **line}) + "\n" for line in lines))
    home = tmp_path / "h"
    counts = []
    for _ in range(3):
        CliRunner().invoke(app, ["--home", str(home), "plan", "--requests", str(path)])
        with Store.open(home) as store:
            counts.append(len(store.reminders("bob", active_only=False)))
    assert counts[0] == counts[1] == counts[2]


def test_r8_a_bad_remind_entry_is_named_by_its_place(tmp_path: Path) -> None:
    kitchen = str(Path(__file__).resolve().parents[2] / "examples" / "kitchen.json")
    line = {"user": "bob", "task": "give me a drink", "scene": kitchen, "remind": ["ok", ["x"]]}
    path = tmp_path / "requests.jsonl"
    path.write_text(json.dumps(line) + "\n")
    result = CliRunner().invoke(
        app, ["--home", str(tmp_path / "h"), "plan", "--requests", str(path)]
    )
    answer = json.loads(result.stdout.splitlines()[0])
    assert answer["error"] == '"remind" entry 2 must be text, not a list', answer
