"""The command line as a user drives it: subprocess-free (typer's runner) but end to end."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from typer.testing import CliRunner

from alignbot.cli.main import app

EXAMPLES = Path(__file__).resolve().parents[2] / "examples"
SCENE = str(EXAMPLES / "kitchen.json")


@pytest.fixture
def cli(tmp_path: Path):  # type: ignore[no-untyped-def]
    runner = CliRunner()

    def invoke(*args: str, code: int = 0) -> str:
        result = runner.invoke(app, ["--home", str(tmp_path / "home"), *args])
        assert result.exit_code == code, (result.output, result.exception)
        return result.output

    return invoke


def plan_json(cli, user: str, task: str, scene: str = SCENE) -> dict:  # type: ignore[no-untyped-def]
    return json.loads(cli("plan", "--user", user, "--task", task, "--scene", scene, "--json"))


def actions(answer: dict) -> list[str]:  # type: ignore[type-arg]
    return [f"{a['action']} {','.join(a['args'])}".strip() for a in answer["plan"]]


def test_plan_red_apple_blue_bowl(cli) -> None:  # type: ignore[no-untyped-def]
    answer = plan_json(cli, "alice", "put the red apple in the blue bowl")
    steps = actions(answer)
    assert answer["valid"] is True
    assert steps.index("grab red apple") < steps.index("putin red apple,blue bowl")
    assert steps[-1] == "done"
    assert answer["program"].startswith("def put_the_red_apple_in_the_blue_bowl():")


def test_reminders_reach_only_their_member(cli) -> None:  # type: ignore[no-untyped-def]
    cli("remind", "--user", "bob", "I'm diabetic, only sugar-free drinks for me")
    bob = plan_json(cli, "bob", "give me something to drink")
    assert "grab sugar-free cola" in actions(bob)
    assert actions(bob).index("open fridge") < actions(bob).index("grab sugar-free cola")
    assert any("sugar-free" in cue["text"] for cue in bob["cues"])
    alice = plan_json(cli, "alice", "give me something to drink")
    assert alice["cues"] == []


def test_correction_adds_the_close_step_from_then_on(cli) -> None:  # type: ignore[no-untyped-def]
    first = plan_json(cli, "bob", "bring me the cola")
    # with no reminder the household safety rule closes the fridge; after the member's
    # correction the planner does it itself
    added = [step["rule"] for step in first["safety"]["steps_added"]]
    assert "close fridge" in actions(first) and "cold-doors-closed" in added
    out = cli(
        "feedback",
        "--user",
        "bob",
        "--json",
        "you left the fridge open, close it after taking something out",
    )
    replanned = json.loads(out)
    assert "close fridge" in actions(replanned)
    assert replanned["safety"]["steps_added"] == []
    cli("approve", "--user", "bob")
    later = plan_json(cli, "bob", "give me the sugar-free cola")
    assert "close fridge" in actions(later)


def test_context_reminder_keeps_away_from_bleach(cli) -> None:  # type: ignore[no-untyped-def]
    cli("remind", "--user", "carol", "the white bottle is bleach, not water")
    answer = plan_json(cli, "carol", "bring me some water")
    assert "grab white bottle" not in actions(answer)
    assert "grab clear bottle" in actions(answer)


def test_stove_off_whenever_cooking(cli) -> None:  # type: ignore[no-untyped-def]
    cli("remind", "--user", "dan", "switch the stove off whenever you cook")
    answer = plan_json(cli, "dan", "boil some water")
    assert actions(answer)[-2] == "switchoff stove"
    other = plan_json(cli, "dan", "put the red apple in the blue bowl")
    assert "switchoff stove" not in actions(other)


def test_batch_requests_one_answer_per_line(cli, tmp_path: Path) -> None:  # type: ignore[no-untyped-def]
    requests = tmp_path / "requests.jsonl"
    scene = json.loads((EXAMPLES / "kitchen.json").read_text())
    requests.write_text(
        "\n".join(
            [
                json.dumps(
                    {
                        "user": "bob",
                        "task": "give me something to drink",
                        "scene": SCENE,
                        "remind": ["only sugar-free drinks for me"],
                    }
                ),
                json.dumps(
                    {"user": "alice", "task": "put the red apple in the blue bowl", "scene": scene}
                ),
                "{not json",
                json.dumps({"user": "alice"}),
            ]
        )
        + "\n"
    )
    out = cli("plan", "--requests", str(requests), code=1).strip().splitlines()
    answers = [json.loads(line) for line in out]
    assert len(answers) == 4
    assert "grab sugar-free cola" in actions(answers[0])
    assert answers[1]["valid"] is True
    assert (
        answers[2] == {"line": 3, "error": answers[2]["error"]}
        and "bad JSON" in answers[2]["error"]
    )
    assert 'no "task"' in answers[3]["error"]


@pytest.mark.parametrize(
    "content, message",
    [
        (None, "does not exist"),
        ("{bad", "bad JSON at line 1"),
        ('{"objects": [{"category": "fruit"}]}', 'object 1 has no "name"'),
        ('{"objects": [{"name": "cup"}, {"name": "Cup"}]}', 'two objects are named "Cup"'),
        ('{"objects": [{"name": "cup"}], "image": "missing.png"}', "does not exist"),
        ('{"objects": [{"name": "cup"}], "image": "bad.png"}', "is not a readable image"),
    ],
)
def test_bad_scene_is_one_line_error(tmp_path: Path, content: str | None, message: str) -> None:
    scene = tmp_path / "scene.json"
    if content is not None:
        scene.write_text(content)
    (tmp_path / "bad.png").write_bytes(b"not an image")
    result = CliRunner().invoke(
        app,
        [
            "--home",
            str(tmp_path / "h"),
            "plan",
            "--user",
            "u",
            "--task",
            "open the fridge",
            "--scene",
            str(scene),
        ],
    )
    assert result.exit_code != 0
    assert isinstance(result.exception, Exception) and message in str(result.exception)
    assert "\n" not in str(result.exception)


def test_unknown_backend_lists_choices(cli) -> None:  # type: ignore[no-untyped-def]
    runner = CliRunner()
    result = runner.invoke(app, ["plan", "--user", "u", "--task", "x", "--planner", "magic"])
    assert result.exit_code != 0
    assert "choose one of: openai, pddl, symbolic" in str(result.exception)


def test_cannot_plan_is_reported(cli) -> None:  # type: ignore[no-untyped-def]
    # read but not doable: the answer is printed, the command exits 1, nothing stays open
    out = cli(
        "plan", "--user", "bob", "--task", "juggle the oranges", "--scene", SCENE, "--json", code=1
    )
    answer = json.loads(out)
    assert answer["valid"] is False and answer["error"].startswith("cannot plan this")
    history = json.loads(cli("history", "--user", "bob", "--json"))
    assert [d["status"] for d in history] == ["abandoned"]
