"""CLI findings of the black-box probe probe11i: M7 (record import says what is wrong with
the items, a state or a key, and that an image path is a folder) and M9 (requests JSONL errors
in the file's own words: no Python type names, quotes or codec advice, no second "line")."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from typer.testing import CliRunner

from alignbot.cli.main import app

GOOD = {
    "user": "bob",
    "time": "2024-05-01 10:00",
    "goal": "give me something to drink",
    "items": ["cola", "fridge"],
    "colour": ["red", "white"],
    "state of items": ["", "closed"],
    "user instructions": "I'm diabetic, only sugar-free drinks for me",
}


def invoke(home: Path, *args: str):  # type: ignore[no-untyped-def]
    return CliRunner().invoke(app, ["--home", str(home), *args])


def import_one(tmp_path: Path, **fields: object):  # type: ignore[no-untyped-def]
    path = tmp_path / "records.json"
    path.write_text(json.dumps([{**GOOD, **fields}]), encoding="utf-8")
    return invoke(tmp_path / "h", "import", str(path))


@pytest.mark.parametrize(
    ("fields", "said"),
    [
        ({"items": {"a": 1}}, "the items must be a list of names or one text"),
        ({"items": 5}, "the items must be a list of names or one text"),
        ({"state of items": 5}, "the state of items must be text, a list or an object"),
        ({"colour": 7}, "the colour must be text, a list or an object"),
        ({"items": "cola"}, 'the colour has 2 values for 1 item(s) ("cola")'),
    ],
)
def test_m7_wrong_shape_fields_are_named(tmp_path: Path, fields: dict, said: str) -> None:
    result = import_one(tmp_path, **fields)
    assert result.exit_code != 0 and said in result.output, result.output
    assert "Traceback" not in result.output


def test_m7_an_unknown_key_is_warned_with_the_spelling_meant(tmp_path: Path) -> None:
    result = import_one(tmp_path, colr=["red"])
    assert result.exit_code == 0, result.output
    assert 'unknown field "colr" kept unread: did you mean "color"?' in result.output


def test_m7_the_papers_fields_give_no_warning(tmp_path: Path) -> None:
    result = import_one(tmp_path)
    assert result.exit_code == 0 and "warning" not in result.output, result.output


def test_m7_an_image_that_is_a_folder_is_named_a_folder(tmp_path: Path) -> None:
    result = import_one(tmp_path, image=str(tmp_path))
    assert result.exit_code == 0, result.output
    assert "is a folder, not an image file" in result.output


def batch(tmp_path: Path, text: str) -> list[dict]:
    path = tmp_path / "requests.jsonl"
    path.write_bytes(text.encode("utf-8"))
    result = invoke(tmp_path / "h", "plan", "--requests", str(path), "--json")
    return [json.loads(line) for line in result.output.splitlines() if line.startswith("{")]


@pytest.mark.parametrize(
    ("line", "said"),
    [
        ({"user": "bob", "task": "x", "remind": "no cola"}, '"remind" must be a list of texts'),
        ({"user": "bob", "task": 7}, '"task" must be text, not a number'),
        ({"user": "bob", "task": ["x"]}, '"task" must be text, not a list'),
        ({"usr": "bob", "task": "x"}, 'unknown key(s) "usr"'),
    ],
)  # fmt: skip
def test_m9_request_errors_in_the_files_words(tmp_path: Path, line: dict, said: str) -> None:
    (answer,) = batch(tmp_path, json.dumps(line) + "\n")
    assert said in answer["error"], answer
    assert not any(word in answer["error"] for word in ("str", "int", "'usr'"))


def test_m9_bad_json_is_placed_by_column_on_its_line(tmp_path: Path) -> None:
    good = json.dumps({"user": "bob", "task": "open the fridge"})
    answers = batch(tmp_path, good + "\n{bad\n")
    assert answers[1]["line"] == 2
    assert answers[1]["error"].startswith("bad JSON at column 2"), answers[1]


def test_m9_a_byte_order_mark_on_a_later_line_is_dropped(tmp_path: Path) -> None:
    """Files joined with `cat` keep each one's BOM; it is no content (as at the file's start)."""
    scene = str(Path(__file__).resolve().parents[2] / "examples" / "kitchen.json")
    good = json.dumps({"user": "bob", "task": "open the fridge", "scene": scene})
    answers = batch(tmp_path, "\ufeff" + good + "\n\ufeff" + good + "\n")
    assert [answer.get("error") for answer in answers] == [None, None], answers
