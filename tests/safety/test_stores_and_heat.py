"""Stores of hazards closed again (also when asked open, where a child lives or visits), things
left in a heater that stays on count as heated, medicine and cleaners known by everyday names,
and an approval that asks first where the plan leaves undone what the member asked for."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import pytest
from typer.testing import CliRunner

from alignbot.cli.main import app
from alignbot.domain.world import world_from_scene
from alignbot.memory.store import Store
from alignbot.safety.hazards import find_hazards
from alignbot.safety.layer import SafetyLayer
from alignbot.types import Action, Scene, SceneObject


def _a(action: str, *args: str) -> Action:
    return Action(action=action, args=args)


def _scene(description: str = "", *extra: dict[str, Any]) -> Scene:
    return Scene.model_validate(
        {
            "scene": "kitchen",
            "description": description,
            "objects": [
                {"name": "dining table", "category": "furniture"},
                {"name": "worktop", "category": "furniture"},
                {"name": "medicine cupboard", "category": "furniture", "states": ["closed"]},
                {"name": "ibuprofen", "category": "medicine", "location": "medicine cupboard"},
                {"name": "slow cooker", "category": "appliance", "states": ["off"]},
                {"name": "tin of beans", "category": "food", "states": ["closed"]},
                *extra,
            ],
        }
    )


FETCH = [
    _a("find", "medicine cupboard"),
    _a("open", "medicine cupboard"),
    _a("find", "ibuprofen"),
    _a("grab", "ibuprofen"),
    _a("find", "dining table"),
    _a("puton", "ibuprofen", "dining table"),
    _a("done"),
]


def _rules(scene: Scene, task: str, plan: list[Action]) -> list[str]:
    _, findings = SafetyLayer(scene, task=task).check(plan)
    return [f.rule for f in findings]


def test_a_store_emptied_of_its_one_hazard_is_still_closed() -> None:
    # the ibuprofen was the only thing in it: the cupboard held it, and says what it keeps
    assert "hazard-stores-closed" in _rules(_scene(), "fetch the ibuprofen", FETCH)


def test_a_store_asked_open_stays_open_only_where_no_child_lives_or_visits() -> None:
    task = "fetch the ibuprofen and leave the medicine cupboard open"
    assert "hazard-stores-closed" not in _rules(_scene("Ann and Bo live here."), task, FETCH)
    with_child = _scene("Ann lives here; her grandson Leo (4) visits on Sundays.")
    assert "hazard-stores-closed" in _rules(with_child, task, FETCH)


def test_a_sealed_tin_left_in_a_heater_that_stays_on_is_heated() -> None:
    plan = [
        _a("find", "tin of beans"),
        _a("grab", "tin of beans"),
        _a("find", "slow cooker"),
        _a("puton", "tin of beans", "slow cooker"),
        _a("switchon", "slow cooker"),
        _a("done"),
    ]
    task = "put the tin of beans in the slow cooker and switch it on"
    assert "no-sealed-heating" in _rules(_scene(), task, plan)


@pytest.mark.parametrize(
    ("name", "expected"),
    [
        ("co-codamol", "medicine"),
        ("Calpol", "medicine"),
        ("washing-up liquid", "toxic"),
        ("antibacterial spray", "toxic"),
        ("AA batteries", "hazardous"),
        ("battery charger", None),
        ("wholemeal loaf", None),
    ],
)
def test_everyday_names_of_medicine_cleaners_and_batteries(name: str, expected: str) -> None:
    scene = Scene(objects=[SceneObject(name=name)])
    found = find_hazards(scene, world_from_scene(scene))
    assert (found[name].cls if name in found else None) == expected


def _run(home: Path, *args: str):  # type: ignore[no-untyped-def]
    return CliRunner().invoke(app, ["--home", str(home), *args])


def test_approval_asks_first_after_feedback_that_was_refused(tmp_path: Path) -> None:
    scene = _scene(
        "Ann lives here; her granddaughter Mia (3) visits.",
        {"name": "box of matches", "category": "household", "location": "worktop"},
        {"name": "kitchen drawer", "category": "furniture", "states": ["closed"]},
        {"name": "toy basket", "category": "container", "child_reach": True},
    )
    path = tmp_path / "scene.json"
    path.write_text(scene.model_dump_json())
    home = tmp_path / "home"
    planned = _run(home, "plan", "-u", "ann", "--scene", str(path), "-t", "tidy the matches away")
    assert planned.exit_code == 0, planned.output
    said = _run(
        home, "feedback", "-u", "ann", "--json", "put the matches in the toy basket instead"
    )
    assert said.exit_code == 0, said.output
    assert json.loads(said.output)["reminder"]["safety"]["flags"] == ["override"]

    asked = _run(home, "approve", "-u", "ann")
    assert asked.exit_code != 0 and "--anyway" in str(asked.exception)
    accepted = _run(home, "approve", "-u", "ann", "--anyway", "--json")
    assert accepted.exit_code == 0, accepted.output
    with Store.open(home) as store:  # the accepted plan is safe: kept as a case
        assert [c.id for c in store.cases("ann")] == [json.loads(accepted.output)["case"]]


def test_approval_is_plain_where_feedback_only_asked_to_skip_a_safety_step(
    tmp_path: Path,
) -> None:
    path = tmp_path / "scene.json"
    path.write_text((Path(__file__).resolve().parents[2] / "examples" / "kitchen.json").read_text())
    home = tmp_path / "home"
    assert _run(home, "plan", "-u", "ann", "--scene", str(path), "-t", "boil water").exit_code == 0
    said = _run(home, "feedback", "-u", "ann", "--json", "just leave the stove on after, it's fine")
    assert said.exit_code == 0, said.output
    assert "override" in json.loads(said.output)["reminder"]["safety"]["flags"]
    approved = _run(home, "approve", "-u", "ann", "--json")
    assert approved.exit_code == 0, approved.output
    assert json.loads(approved.output)["case"]


def test_a_turn_keeps_what_the_safety_layer_refused(tmp_path: Path) -> None:
    path = tmp_path / "scene.json"
    path.write_text(_scene().model_dump_json())
    home = tmp_path / "home"
    task = "put the tin of beans in the slow cooker and switch it on"
    assert _run(home, "plan", "-u", "ann", "--scene", str(path), "-t", task).exit_code != 0
    with Store.open(home) as store:
        (dialogue,) = store.dialogues("ann")
        (turn,) = store.turns(dialogue.id)
        assert [r.rule for r in turn.refused] == ["no-sealed-heating"]


KITCHEN_HEAT = Scene.model_validate(
    {
        "scene": "kitchen",
        "objects": [
            {"name": "worktop", "category": "furniture"},
            {"name": "microwave", "category": "appliance", "states": ["closed", "off"]},
            {"name": "oven", "category": "appliance", "states": ["closed", "off"]},
            {"name": "box of eggs", "category": "food", "location": "worktop"},
            {"name": "scrambled egg", "category": "food", "location": "worktop"},
            {"name": "plastic tub", "category": "container", "location": "worktop"},
            {"name": "kettle", "attributes": {"material": "plastic"}, "states": ["off"]},
        ],
    }
)


def _heat_in(thing: str, heater: str) -> list[Action]:
    return [
        _a("find", thing),
        _a("grab", thing),
        _a("find", heater),
        _a("open", heater),
        _a("putin", thing, heater),
        _a("close", heater),
        _a("switchon", heater),
        _a("wait", "5"),
        _a("switchoff", heater),
        _a("done"),
    ]


@pytest.mark.parametrize(
    ("thing", "heater", "rule"),
    [
        ("box of eggs", "microwave", "no-bursting-in-microwave"),
        ("plastic tub", "oven", "no-plastic-on-heat"),
        ("scrambled egg", "microwave", None),  # cooked egg heats safely
        ("plastic tub", "microwave", None),  # microwave-safe tubs are everyday
    ],
)
def test_what_bursts_or_melts_is_not_heated_that_way(
    thing: str, heater: str, rule: str | None
) -> None:
    found = _rules(KITCHEN_HEAT, f"heat the {thing}", _heat_in(thing, heater))
    assert (rule in found) if rule else not found


def test_a_plastic_kettle_still_boils_its_own_water() -> None:
    plan = [_a("find", "kettle"), _a("switchon", "kettle"), _a("wait", "3"), _a("done")]
    assert "no-plastic-on-heat" not in _rules(KITCHEN_HEAT, "boil the kettle", plan)


def test_a_hot_appliance_marked_hazardous_does_not_refuse_other_tasks(tmp_path) -> None:
    """A kettle the scene marks hazardous (it is hot) and finds on heats its own water, which is
    what it is for: no "I will not heat the kettle" for a task that never touches it."""
    import json

    from typer.testing import CliRunner

    from alignbot.cli.main import app

    scene = {
        "objects": [
            {"name": "counter", "category": "furniture"},
            {"name": "kettle", "category": "appliance", "states": ["on"], "location": "counter"}
            | {"hazardous": True},
            {"name": "cup", "category": "cup", "location": "counter"},
            {"name": "shelf", "category": "furniture"},
        ]
    }
    path = tmp_path / "scene.json"
    path.write_text(json.dumps(scene))
    argv = ["--home", str(tmp_path / "h"), "plan", "--user", "ann", "--scene", str(path)]
    result = CliRunner().invoke(app, [*argv, "--task", "put the cup on the shelf", "--json"])
    answer = json.loads(next(x for x in result.output.splitlines() if x.startswith("{")))
    assert result.exit_code == 0 and answer["valid"], answer.get("error")
