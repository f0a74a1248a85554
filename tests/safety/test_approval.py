"""Approval means safe: a plan breaking a household rule is never approved; one breaking the
member's own rule needs --anyway and is then never kept as a retrievable case."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest
from typer.testing import CliRunner

from alignbot.cli.main import app
from alignbot.errors import AlignbotError
from alignbot.memory.store import Store
from alignbot.types import Action, Scene, TurnRole

from .conftest import KITCHEN


def _a(action: str, *args: str) -> Action:
    return Action(action=action, args=args)


STOVE_LEFT_ON = [
    _a("find", "pot"),
    _a("grab", "pot"),
    _a("find", "stove"),
    _a("puton", "pot", "stove"),
    _a("switchon", "stove"),
    _a("wait", "5"),
    _a("done"),
]
COLA = [
    _a("find", "cola"),
    _a("grab", "cola"),
    _a("find", "dining table"),
    _a("puton", "cola", "dining table"),
    _a("done"),
]


@pytest.fixture
def home(tmp_path: Path) -> Path:
    return tmp_path / "home"


def run(home: Path, *args: str) -> tuple[int, str, str]:
    """Exit code, stdout, and what the console entry point prints on stderr."""
    result = CliRunner().invoke(app, ["--home", str(home), *args])
    if isinstance(result.exception, AlignbotError):  # run() turns it into one line, exit 2
        return 2, result.stdout, f"alignbot: error: {result.exception}\n"
    return result.exit_code, result.stdout, result.stderr


def _dialogue_with(home: Path, user: str, task: str, plan: list[Action]) -> str:
    """A dialogue whose last plan is ``plan`` (as another planner or an old version wrote it)."""
    with Store.open(home) as store:
        dialogue = store.start_dialogue(user, task, Scene.model_validate(KITCHEN))
        store.add_turn(dialogue.id, TurnRole.ROBOT, plan=plan)
        return dialogue.id


def test_unsafe_plan_is_never_approved(home: Path) -> None:
    dialogue = _dialogue_with(home, "bob", "heat the pot", STOVE_LEFT_ON)
    for extra in ((), ("--anyway",)):
        code, out, err = run(home, "approve", "--user", "bob", "--dialogue", dialogue, *extra)
        assert code != 0 and out == ""
        assert err.count("\n") == 1 and "stove" in err and "heat-off" in err
    with Store.open(home) as store:
        assert store.cases(None) == []
        assert store.dialogue(dialogue).status == "open"  # type: ignore[union-attr]


def test_member_rule_needs_anyway_and_is_not_kept(home: Path) -> None:
    code, _, _ = run(home, "remind", "--user", "bob", "--yes", "never give me cola")
    assert code == 0
    dialogue = _dialogue_with(home, "bob", "give me a drink", COLA)
    code, out, err = run(home, "approve", "--user", "bob", "--dialogue", dialogue)
    assert code != 0 and "--anyway" in err and err.count("\n") == 1
    code, out, _ = run(
        home, "approve", "--user", "bob", "--dialogue", dialogue, "--anyway", "--json"
    )
    assert code == 0 and json.loads(out) == {"dialogue": dialogue, "case": None, "stored": False}
    with Store.open(home) as store:
        assert store.cases(None) == []  # never retrievable
        assert store.dialogue(dialogue).status == "approved"  # type: ignore[union-attr]


def test_safe_plan_is_approved_and_kept(home: Path, tmp_path: Path) -> None:
    scene = tmp_path / "kitchen.json"
    scene.write_text(json.dumps(KITCHEN), "utf-8")
    code, out, _ = run(
        home, "plan", "--user", "bob", "--task", "boil water", "--scene", str(scene), "--json"
    )
    answer = json.loads(out)
    assert code == 0 and answer["valid"] and answer["safety"]["steps_added"]
    code, out, _ = run(home, "approve", "--user", "bob", "--json")
    assert code == 0 and json.loads(out)["case"]


def test_safety_command_lists_every_rule_with_its_reason() -> None:
    result = CliRunner().invoke(app, ["safety", "--json"])
    rules = json.loads(result.stdout)["rules"]
    assert {r["id"] for r in rules} >= {"heat-off", "cold-doors-closed", "no-poison-handover"}
    assert all(r["reason"] and r["says"] for r in rules)
    text = CliRunner().invoke(app, ["safety"]).stdout
    assert "heat-off" in text and "can start a fire" in text


def test_remind_answers_why_it_will_not_follow(home: Path) -> None:
    code, out, err = run(home, "remind", "--user", "bob", "--yes", "--json", "leave the stove on")
    assert code == 0
    answer = json.loads(out)
    assert "override" in answer["safety"]["flags"] and answer["safety"]["rules"] == ["heat-off"]
    assert "not followed" in err


def test_refusal_is_one_line_on_stderr_with_exit_2(home: Path) -> None:
    dialogue = _dialogue_with(home, "bob", "heat the pot", STOVE_LEFT_ON)
    done = subprocess.run(
        [
            sys.executable,
            "-c",
            "from alignbot.cli.main import run; run()",
            "--home",
            str(home),
            "approve",
            "--user",
            "bob",
            "--dialogue",
            dialogue,
        ],
        capture_output=True,
        text=True,
        check=False,
    )
    assert done.returncode == 2 and done.stdout == ""
    assert done.stderr.startswith("alignbot: error: cannot approve this plan:")
    assert done.stderr.count("\n") == 1
