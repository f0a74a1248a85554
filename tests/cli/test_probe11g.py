"""CLI findings of the black-box probe probe11g: K9 (a member named in another case is shown and
cued under their stored name) and K10 (chat takes "yes" and "no" in words at its yes/no
questions)."""

from __future__ import annotations

import json
from pathlib import Path

from typer.testing import CliRunner

from alignbot.cli.main import app

ROOT = Path(__file__).resolve().parents[2]
KITCHEN = str(ROOT / "examples" / "kitchen.json")


def invoke(home: Path, *args: str, stdin: str | None = None):  # type: ignore[no-untyped-def]
    return CliRunner().invoke(app, ["--home", str(home), *args], input=stdin)


def test_k9_a_member_in_capitals_is_cued_by_the_stored_name(tmp_path: Path) -> None:
    assert (
        invoke(tmp_path, "remind", "--user", "bob", "--yes", "no cola for me please").exit_code == 0
    )
    result = invoke(tmp_path, "remind", "--user", "BOB", "--yes", "no tea for me please")
    assert result.exit_code == 0, result.output
    assert "BOB" not in result.output
    listed = json.loads(invoke(tmp_path, "reminders", "--user", "bob", "--json").output)
    assert len(listed) == 2
    assert all(r["user"] == "bob" and "BOB" not in r["cue"] for r in listed)


def test_k10_chat_takes_yes_in_words_at_did_i_get_that_right(tmp_path: Path) -> None:
    args = ["chat", "--user", "dan", "--task", "give me a drink", "--scene", KITCHEN]
    # unsure feedback, then "perhaps" (asked again), "yes" (confirmed), then approval
    result = invoke(tmp_path, *args, stdin="hmm i guess the red cup maybe\nperhaps\nyes\nyes\n")
    assert result.exit_code == 0, result.output
    assert "please answer yes or no" in result.output
    assert "Please enter Y or N" not in result.output
    listed = json.loads(invoke(tmp_path, "reminders", "--user", "dan", "--json").output)
    assert listed and all(r["confirmed"] for r in listed)
