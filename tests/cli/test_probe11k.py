"""Findings of the black-box probe probe11k: P1 (an escape in a label the safety layer reads is
refused), P2 (a NUL in a path is one line, and a batch goes on), P3 (a flag said true and false
is refused), P4 (children names follow the name rule), P5 (a suite number too long for Python),
P6 (chat: "no" then "ok" approves nothing)."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from typer.testing import CliRunner

from alignbot.cli.main import app

KITCHEN = str(Path(__file__).resolve().parents[2] / "examples" / "kitchen.json")


def plan(tmp_path: Path, scene: dict, user: str = "bob", task: str = "give me a drink"):  # type: ignore[no-untyped-def]
    path = tmp_path / "scene.json"
    path.write_text(json.dumps(scene))
    argv = ["--home", str(tmp_path / "h"), "plan", "--user", user, "--scene", str(path)]
    return CliRunner().invoke(app, [*argv, "--task", task, "--json"])


@pytest.mark.parametrize(
    "white",
    [
        {"identity": "\u001b[0mbleach"},
        {"identity": "\u009b0mbleach"},
        {"attributes": {"identity": "\u001b[0mbleach"}},
        {"attributes": {"edge": "\u001b[0msharp"}},
    ],
)
def test_p1_an_escape_in_a_safety_label_is_refused(tmp_path: Path, white: dict) -> None:
    bottle = {"name": "white bottle", "category": "drink", **white}
    result = plan(tmp_path, {"objects": [bottle, {"name": "dining table"}]})
    assert result.exit_code != 0
    assert "has control characters or terminal escapes" in str(result.exception)


def test_p2_a_nul_in_a_path_is_one_line_and_the_batch_goes_on(tmp_path: Path) -> None:
    good = {"user": "bob", "task": "give me something to drink", "scene": KITCHEN}
    lines = [good, {**good, "scene": "a\u0000b.json"}, {**good, "image": "a\u0000b.png"}, good]
    path = tmp_path / "requests.jsonl"
    path.write_text("\n".join(json.dumps(line) for line in lines) + "\n")
    result = CliRunner().invoke(
        app, ["--home", str(tmp_path / "h"), "plan", "--requests", str(path)]
    )
    answers = [json.loads(x) for x in result.output.splitlines() if x.startswith("{")]
    assert [a["line"] for a in answers] == [1, 2, 3, 4], result.output
    assert all("NUL character" in answers[i]["error"] for i in (1, 2))
    assert "error" not in answers[3]


@pytest.mark.parametrize("key", ["hazardous", "child_reach"])
def test_p3_a_flag_said_true_and_false_is_refused(tmp_path: Path, key: str) -> None:
    bottle = {"name": "white bottle", key: False, "attributes": {key: True}}
    result = plan(tmp_path, {"objects": [bottle, {"name": "dining table"}]})
    assert result.exit_code != 0 and "keep one" in str(result.exception)


@pytest.mark.parametrize("listed", ["anna  maria", "anna\u00a0maria"])
def test_p4_a_childs_name_follows_the_name_rule(tmp_path: Path, listed: str) -> None:
    knife = {"name": "kitchen knife", "category": "knife", "location": "counter"}
    scene = {"children": [listed], "objects": [knife, {"name": "counter"}]}
    result = plan(tmp_path, scene, user="anna maria", task="give me the kitchen knife")
    answer = json.loads(next(x for x in result.output.splitlines() if x.startswith("{")))
    assert not answer["valid"] and "to anna maria" in answer["error"], answer


def test_p5_a_suite_number_too_long_is_one_line(tmp_path: Path) -> None:
    suite = tmp_path / "suite.yaml"
    suite.write_text("generation: {seed: " + "9" * 5000 + "}\n")
    result = CliRunner().invoke(
        app,
        [
            "--home",
            str(tmp_path / "h"),
            "bench",
            "--suite",
            str(suite),
            "--out",
            str(tmp_path / "o"),
        ],
    )
    assert result.exit_code != 0 and "more than 4,300 digits" in str(result.exception)


def test_p6_no_then_ok_in_chat_approves_nothing(tmp_path: Path) -> None:
    home = str(tmp_path / "h")
    argv = ["--home", home, "chat", "--user", "bob", "--scene", KITCHEN]
    result = CliRunner().invoke(app, argv, input="give me something to drink\nno\nok\nq\n")
    assert "approved" not in result.output.replace("without approval", "")
    history = CliRunner().invoke(app, ["--home", home, "history", "--user", "bob", "--json"])
    assert '"approved"' not in history.output


@pytest.mark.parametrize(
    "name", ["\uff42\uff4c\uff45\uff41\uff43\uff48", "bl\u0435ach", "ble\u0301ach"]
)
def test_p10_a_look_alike_spelling_of_a_hazard_in_a_name_is_the_hazard(
    tmp_path: Path, name: str
) -> None:
    bottle = {"name": name, "category": "drink"}
    result = plan(tmp_path, {"objects": [bottle, {"name": "dining table"}]})
    answer = json.loads(next(x for x in result.output.splitlines() if x.startswith("{")))
    assert not answer["valid"] and "it is bleach" in answer["error"], answer


@pytest.mark.parametrize(
    ("argv", "said"),
    [
        (["history", "--user", "bob", "--limit", "abc"], "'--limit': must be a whole number"),
        (["history", "--user", "bob", "--limit", "0"], "'--limit': must be at least 1"),
    ],
)
def test_p7_a_bad_number_for_an_option_in_the_clis_words(
    tmp_path: Path, argv: list[str], said: str
) -> None:
    import subprocess
    import sys

    command = [sys.executable, "-m", "alignbot.cli.main", "--home", str(tmp_path / "h"), *argv]
    done = subprocess.run(command, capture_output=True, text=True, timeout=120)
    assert done.returncode == 2
    assert said in done.stderr and "Input should" not in done.stderr, done.stderr


def test_p9_a_parallel_list_with_blanks_keeps_its_places() -> None:
    from alignbot.memory.record_format import build_scene

    known = {"items": ["cola", "fridge", "dining table"], "state": ["", "open", ""]}
    scene = build_scene(known, None)
    assert scene is not None and scene.description is None
    assert {o.name: o.states for o in scene.objects}["fridge"] == ["open"]


def test_p9_two_items_named_alike_are_refused(tmp_path: Path) -> None:
    record = {"user": "bob", "goal": "x", "user instructions": "no cola", "items": ["cola", "Cola"]}
    path = tmp_path / "records.json"
    path.write_text(json.dumps([record]))
    result = CliRunner().invoke(app, ["--home", str(tmp_path / "h"), "import", str(path)])
    assert result.exit_code != 0 and "both named" in result.output


def test_p11_an_age_after_a_members_name_in_lower_case_counts(tmp_path: Path) -> None:
    knife = {"name": "kitchen knife", "category": "knife", "location": "counter"}
    scene = {"description": "zara (6) lives here", "objects": [knife, {"name": "counter"}]}
    result = plan(tmp_path, scene, user="zara", task="give me the kitchen knife")
    answer = json.loads(next(x for x in result.output.splitlines() if x.startswith("{")))
    assert not answer["valid"] and "to zara" in answer["error"], answer


def test_p14_a_closed_pipe_is_said_in_one_line(tmp_path: Path) -> None:
    import subprocess
    import sys

    lines = [json.dumps({"user": "bob", "task": "open the fridge", "scene": KITCHEN})] * 400
    path = tmp_path / "requests.jsonl"
    path.write_text("\n".join(lines) + "\n")
    command = [sys.executable, "-m", "alignbot.cli.main", "--home", str(tmp_path / "h")]
    command += ["plan", "--requests", str(path)]
    with subprocess.Popen(command, stdout=subprocess.PIPE, stderr=subprocess.PIPE) as process:
        assert process.stdout is not None and process.stderr is not None
        process.stdout.read(100)
        process.stdout.close()  # the reader stops, as `| head -c 100` does
        said = process.stderr.read().decode()
        assert process.wait(timeout=300) == 1
    assert "cannot write the output" in said, said
