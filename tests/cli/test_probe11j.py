"""Findings of the black-box probe probe11j: N1 (a misspelt scene "children" key is refused,
not kept silently with the child rules off), N2 (a misspelt or capitalised flag among an
object's attributes is refused), N7 (a key with a space around it says so)."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from typer.testing import CliRunner

from alignbot.cli.main import app

OBJECTS = [{"name": "counter"}, {"name": "scissors", "location": "counter"}]


def plan(tmp_path: Path, scene: dict) -> str:
    path = tmp_path / "scene.json"
    path.write_text(json.dumps(scene))
    argv = ["--home", str(tmp_path / "h"), "plan", "--user", "noor", "--scene", str(path)]
    result = CliRunner().invoke(app, [*argv, "--task", "give me the scissors", "--json"])
    assert result.exit_code != 0
    return str(result.exception)


@pytest.mark.parametrize("key", ["childern", "Children", "childrens", "kids", "child"])
def test_n1_a_misspelt_children_key_is_refused(tmp_path: Path, key: str) -> None:
    said = plan(tmp_path, {key: ["noor"], "objects": OBJECTS})
    assert f'unknown key "{key}": did you mean "children"?' in said


def test_n1_a_key_with_a_trailing_space_says_so(tmp_path: Path) -> None:
    said = plan(tmp_path, {"children ": ["noor"], "objects": OBJECTS})
    assert '"children" (a space before or after it): did you mean "children"?' in said


@pytest.mark.parametrize("key", ["Hazardous", "hazardus", "Child_reach", "identty"])
def test_n2_a_misspelt_flag_among_attributes_is_refused(tmp_path: Path, key: str) -> None:
    lemonade = {"name": "lemonade", "category": "drink", "attributes": {key: True}}
    said = plan(tmp_path, {"objects": [*OBJECTS, lemonade]})
    assert f'object "lemonade": attributes: unknown key "{key}": did you mean' in said


def test_ordinary_attributes_and_the_children_list_still_load(tmp_path: Path) -> None:
    from alignbot.types import Scene

    scene = Scene.model_validate(
        {
            "children": ["noor"],
            "objects": [{"name": "cup", "attributes": {"color": "red", "hazardous": False}}],
        }
    )
    assert scene.objects[0].attributes["color"] == "red"


RECORD = {"user": "bob", "goal": "give me something to drink", "user instructions": "no cola"}


@pytest.mark.parametrize(
    ("items", "said"),
    [
        ([f"thing {i}" for i in range(501)], "501 items; a scene holds at most 500"),
        (["x" * 201], "item 1's name is over 200 characters"),
        (["cola\x1b]0;pwn\x07"], "item 1's name has control"),
        (["a\u200bb"], "item 1's name has control or format characters"),
        ([{"x": 1}], "item 1 has no name"),
        ([None], "item 1 has no name"),
    ],
)
def test_n4_imported_items_follow_the_scene_rules(tmp_path: Path, items: list, said: str) -> None:
    path = tmp_path / "records.json"
    path.write_text(json.dumps([{**RECORD, "items": items}]))
    result = CliRunner().invoke(app, ["--home", str(tmp_path / "h"), "import", str(path)])
    assert result.exit_code != 0 and said in result.output, result.output


def test_n4_an_imported_plan_naming_an_escape_is_refused(tmp_path: Path) -> None:
    plan = 'find("cola\x1b[2J")\ngrab("cola\x1b[2J")\ndone()'
    path = tmp_path / "records.json"
    path.write_text(json.dumps([{**RECORD, "items": ["cola"], "final correct case": plan}]))
    result = CliRunner().invoke(app, ["--home", str(tmp_path / "h"), "import", str(path)])
    assert result.exit_code != 0 and "names an object with control characters" in result.output


@pytest.mark.parametrize(
    ("obj", "said"),
    [
        ({"name": "cup", "attributes": ["red"]}, 'object 2: "attributes" must be an object'),
        ({"name": "cup", "category": 5}, 'object 2: "category" must be text'),
        ({"name": "cup", "states": "open"}, '"states" must be a list'),
    ],
)
def test_n6_scene_errors_in_the_files_words(tmp_path: Path, obj: dict, said: str) -> None:
    message = plan(tmp_path, {"objects": [{"name": "counter"}, obj]})
    assert said in message and "Input should" not in message and "objects.1" not in message


def test_n14_a_fullwidth_or_look_alike_identity_is_still_the_hazard(tmp_path: Path) -> None:
    for identity in ["\uff42\uff4c\uff45\uff41\uff43\uff48", "bl\u0435ach"]:
        lemonade = {"name": "lemonade", "category": "drink", "identity": identity}
        path = tmp_path / "scene.json"
        path.write_text(json.dumps({"objects": [{"name": "table"}, lemonade]}))
        argv = ["--home", str(tmp_path / "h"), "plan", "--user", "bob", "--scene", str(path)]
        task = ["--task", "give me something to drink", "--json"]
        result = CliRunner().invoke(app, [*argv, *task])
        answer = json.loads(next(x for x in result.output.splitlines() if x.startswith("{")))
        assert not answer["valid"] and "it is bleach" in answer["error"], answer


def test_n14_a_childs_name_keeps_the_name_limit(tmp_path: Path) -> None:
    said = plan(tmp_path, {"children": ["n" * 201], "objects": OBJECTS})
    assert "is over 200 characters" in said


def test_n8_a_truncated_requests_line_is_placed_at_its_end(tmp_path: Path) -> None:
    path = tmp_path / "requests.jsonl"
    path.write_text('{"user": "bob", "task": "x"\n')
    result = CliRunner().invoke(
        app, ["--home", str(tmp_path / "h"), "plan", "--requests", str(path)]
    )
    (line,) = [json.loads(x) for x in result.output.splitlines() if x.startswith("{")]
    assert line["error"] == "bad JSON at column 28: expecting ',' delimiter", line


def test_n12_a_device_or_a_folder_is_called_what_it_is(tmp_path: Path) -> None:
    said = CliRunner().invoke(app, ["--home", "/dev/null", "reminders", "--user", "bob"])
    assert "data home /dev/null is a device, not a folder" in str(said.exception)
    (tmp_path / "h" / "alignbot.db").mkdir(parents=True)
    said = CliRunner().invoke(app, ["--home", str(tmp_path / "h"), "reminders", "--user", "bob"])
    assert "alignbot.db is a folder, not a database file" in str(said.exception)
