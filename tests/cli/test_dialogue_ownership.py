"""``--dialogue`` must be the member's own: nobody writes into another member's memory."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from typer.testing import CliRunner

from alignbot.cli.main import app
from alignbot.errors import InputError

SCENE = str(Path(__file__).resolve().parents[2] / "examples" / "kitchen.json")


def _run(home: Path, *args: str) -> object:
    return CliRunner().invoke(app, ["--home", str(home), *args])


@pytest.mark.parametrize("command", [["feedback", "close the fridge"], ["approve"]])
def test_another_members_dialogue_is_refused(tmp_path: Path, command: list[str]) -> None:
    home = tmp_path / "home"
    planned = _run(
        home, "plan", "--user", "alice", "--task", "bring me a drink", "--scene", SCENE, "--json"
    )
    alices = json.loads(planned.output)["dialogue"]  # type: ignore[attr-defined]
    refused = _run(home, *command, "--user", "bob", "--dialogue", alices)
    assert isinstance(refused.exception, InputError)  # type: ignore[attr-defined]
    assert "bob has no dialogue" in str(refused.exception)  # type: ignore[attr-defined]
    listed = _run(home, "reminders", "--user", "alice", "--json")
    assert json.loads(listed.output) == []  # type: ignore[attr-defined]
    history = _run(home, "history", "--user", "bob", "--json")
    assert "alice" not in history.output  # type: ignore[attr-defined]
