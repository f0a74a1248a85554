"""CLI findings of the black-box probe probe11h: L2 (a reminder on two lines is two sentences),
L3/L4 (import refuses values that do not fit the items, a number as the goal; warns of a time
in the future), L5 (a reminder with no words is refused), L6 (a tab is named as a tab), L10
(`--kind unknown` refused), L11 (a dataset is private)."""

from __future__ import annotations

import json
import os
import stat
from pathlib import Path

import pytest
from typer.testing import CliRunner

from alignbot.cli.main import app


def invoke(home: Path, *args: str):  # type: ignore[no-untyped-def]
    return CliRunner().invoke(app, ["--home", str(home), *args])


def said(result) -> str:  # type: ignore[no-untyped-def]
    """What the user reads: the output, and the one-line error the CLI prints for an error."""
    return result.output + (str(result.exception) if result.exception else "")


def test_l2_a_reminder_on_two_lines_is_two_sentences(tmp_path: Path) -> None:
    text = "never give me cola\nalso close the fridge after you open it"
    result = invoke(tmp_path, "remind", "--user", "bob", "--yes", "--json", text)
    assert result.exit_code == 0, result.output
    types = {r["constraint"]["type"] for r in json.loads(result.output)["readings"]}
    assert {"avoid", "require_after"} <= types


@pytest.mark.parametrize("text", ["-", "!!!!!!!!", "12345678", "\U0001f964\U0001f964"])
def test_l5_a_reminder_with_no_words_is_refused(tmp_path: Path, text: str) -> None:
    result = invoke(tmp_path, "remind", "--user", "bob", "--yes", text)
    assert result.exit_code != 0 and "no words" in said(result)
    assert json.loads(invoke(tmp_path, "reminders", "--user", "bob", "--json").output) == []


def test_l6_a_tab_in_a_name_is_named_as_a_tab(tmp_path: Path) -> None:
    result = invoke(tmp_path, "remind", "--user", "bo\tb", "--yes", "never give me cola")
    assert result.exit_code != 0 and "U+0009 (a tab)" in said(result)
    assert "line break" not in said(result)


def test_l10_kind_unknown_is_refused(tmp_path: Path) -> None:
    result = invoke(tmp_path, "remind", "--user", "bob", "--kind", "unknown", "no cola for me")
    assert result.exit_code != 0 and "preference, correction or context" in said(result)


RECORD = {
    "user": "dan",
    "time": "2024-03-01 10:00",
    "goal": "put the apple in the bowl",
    "items": ["red apple"],
    "failure case": 'find("red apple")\ndone()',
    "user instructions": "put it in the blue bowl next time",
}


@pytest.mark.parametrize(
    ("extra", "why"),
    [
        ({"colour": ["red", "blue"]}, "2 values for 1 item"),
        ({"state of items": ["", "open"]}, "2 values for 1 item"),
        ({"colour": {"a": 1}}, "not one of the items"),
        ({"goal": 7}, "the goal must be text"),
    ],
)
def test_l3_l4_values_that_do_not_fit_a_record_are_refused(
    tmp_path: Path, extra: dict[str, object], why: str
) -> None:
    file = tmp_path / "records.json"
    file.write_text(json.dumps([{**RECORD, **extra}]), encoding="utf-8")
    result = invoke(tmp_path / "home", "import", str(file))
    assert result.exit_code != 0 and why in said(result)
    history = invoke(tmp_path / "home", "history", "--user", "dan", "--json")
    assert json.loads(history.output) == []


def test_l4_a_time_in_the_future_is_warned_of(tmp_path: Path) -> None:
    file = tmp_path / "records.json"
    file.write_text(json.dumps([{**RECORD, "time": "9999-12-31"}]), encoding="utf-8")
    result = invoke(tmp_path / "home", "import", str(file))
    assert result.exit_code == 0 and "in the future" in result.output


def test_l11_a_dataset_is_private_whatever_the_umask(tmp_path: Path) -> None:
    home = tmp_path / "home"
    assert invoke(home, "remind", "--user", "bob", "--yes", "never give me cola").exit_code == 0
    old = os.umask(0)
    try:
        result = invoke(home, "dataset", "build", "--out", str(tmp_path / "ds"))
    finally:
        os.umask(old)
    assert result.exit_code == 0, result.output
    for path in [tmp_path / "ds", *(tmp_path / "ds").rglob("*")]:
        mode = stat.S_IMODE(path.stat().st_mode)
        assert mode & 0o077 == 0, (path, oct(mode))


@pytest.mark.parametrize("newline", ["\r\n", "\r", "\v", "\u2028"])
def test_m4_every_kind_of_line_break_ends_a_sentence(tmp_path: Path, newline: str) -> None:
    text = f"never give me cola{newline}close the fridge when done"
    result = invoke(tmp_path, "remind", "--user", "bob", "--yes", "--json", text)
    assert result.exit_code == 0, result.output
    types = {r["constraint"]["type"] for r in json.loads(result.output)["readings"]}
    assert {"avoid", "require_at_end"} <= types


def test_m1_a_child_name_with_a_hidden_character_is_refused(tmp_path: Path) -> None:
    scene = tmp_path / "scene.json"
    objects = [{"name": "bleach bottle", "identity": "bleach", "location": "counter"}]
    scene.write_text(
        json.dumps({"children": ["le\u200bo"], "objects": [*objects, {"name": "counter"}]}),
        encoding="utf-8",
    )
    args = ["plan", "--user", "leo", "--task", "give me the bleach bottle", "--scene", str(scene)]
    result = invoke(tmp_path / "home", *args)
    assert result.exit_code != 0 and "U+200B" in said(result)


@pytest.mark.parametrize("name", ["b\u200bob", "bo\x1b[31mb", "\ufeffbob", "bo\x7fb"])
def test_m2_a_user_name_with_a_hidden_character_is_refused_not_cleaned(
    tmp_path: Path, name: str
) -> None:
    result = invoke(tmp_path, "remind", "--user", name, "--yes", "never give me cola")
    assert result.exit_code != 0 and "control or format character" in said(result)
    assert json.loads(invoke(tmp_path, "reminders", "--user", "bob", "--json").output) == []


def test_m8_a_reminder_of_one_endless_word_is_refused(tmp_path: Path) -> None:
    result = invoke(tmp_path, "remind", "--user", "bob", "--yes", "x" * 1999)
    assert result.exit_code != 0 and "1999-letter word" in said(result)


@pytest.mark.parametrize(("typo", "meant"), [("state", "states"), ("locaton", "location")])
def test_m6_a_misspelt_key_of_a_scene_object_is_named(
    tmp_path: Path, typo: str, meant: str
) -> None:
    scene = tmp_path / "scene.json"
    objects = [{"name": "cup", typo: "open"}, {"name": "table"}]
    scene.write_text(json.dumps({"objects": objects}), encoding="utf-8")
    result = invoke(
        tmp_path / "home",
        "plan",
        "--user",
        "bob",
        "--task",
        "give me the cup",
        "--scene",
        str(scene),
    )
    assert result.exit_code != 0 and f'did you mean "{meant}"' in said(result)


def test_m5_chat_asks_again_after_an_empty_first_line(tmp_path: Path) -> None:
    kitchen = str(Path(__file__).resolve().parents[2] / "examples" / "kitchen.json")
    args = ["chat", "--user", "dan", "--scene", kitchen, "--max-rounds", "2"]
    result = CliRunner().invoke(
        app, ["--home", str(tmp_path), *args], input="\n\x00\ngive me a drink\nq\n"
    )
    assert "say what the robot should do" in result.output
    assert "task is empty" not in said(result)
    history = json.loads(invoke(tmp_path, "history", "--user", "dan", "--json").output)
    assert [d["task"] for d in history] == ["give me a drink"]
