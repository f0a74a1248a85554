"""One test per class of finding of the black-box probe (probe11): numbers clamped, imports
through the input path, names and escapes, unknown states, exits, messages."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from typer.testing import CliRunner

from alignbot.cli.main import app
from alignbot.errors import AlignbotError
from alignbot.memory.store import Store

EXAMPLES = Path(__file__).resolve().parents[2] / "examples"
SCENE = str(EXAMPLES / "kitchen.json")


@pytest.fixture
def home(tmp_path: Path) -> Path:
    return tmp_path / "home"


def run(home: Path, *args: str, env: dict[str, str] | None = None):  # type: ignore[no-untyped-def]
    return CliRunner().invoke(app, ["--home", str(home), *args], env=env)


def refused(result, match: str) -> None:  # type: ignore[no-untyped-def]
    """Exit non-zero with a one-line reason (an alignbot error or a usage error), no crash."""
    assert result.exit_code != 0, result.output
    if result.exit_code == 2:  # typer's usage error: a range or a missing option
        assert match in result.output, result.output
        return
    error = result.exception
    assert isinstance(error, AlignbotError), repr(error)
    assert match in str(error) and "\n" not in str(error), str(error)


@pytest.mark.parametrize("limit", ["99999999999999999999", "-1", "0"])
def test_history_limit_is_a_range(home: Path, limit: str) -> None:
    refused(run(home, "history", "--user", "bob", "--limit", limit), "--limit")


def _write(path: Path, text: str) -> str:
    path.write_text(text)
    return str(path)


def test_imports_go_through_the_input_path(home: Path, tmp_path: Path) -> None:
    deep = _write(tmp_path / "deep.json", "[" * 5000 + "]" * 5000)
    refused(run(home, "import", deep), "nested more than 32 levels")
    refused(run(home, "import", _write(tmp_path / "empty.json", "")), "is empty")
    refused(run(home, "import", "/dev/zero"), "is a device")
    (tmp_path / "nothing").mkdir()
    refused(
        run(home, "import", str(tmp_path / "nothing")), "is a folder"
    )  # never walked (docs/formats.md)
    record = {"user": "bob", "goal": "g" * 600, "instructions": ["no cola"]}
    result = run(home, "import", _write(tmp_path / "goal.json", json.dumps([record])))
    assert result.exit_code == 1
    bad_user = {"user": "\x1b[31mmallory\x1b[0m\nroot", "goal": "x", "instructions": ["a"]}
    as_int = {"user": 5, "goal": "x", "instructions": ["a"]}
    result = run(home, "import", _write(tmp_path / "u.json", json.dumps([bad_user, as_int])))
    assert result.exit_code == 1
    with Store.open(home) as store:
        assert store.counts()["dialogues"] == 0 and store.counts()["members"] == 0


def test_an_import_is_one_transaction(
    home: Path, tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    from alignbot.memory import records

    good = [{"user": "bob", "goal": f"task {i}", "instructions": ["no cola"]} for i in range(3)]
    path = _write(tmp_path / "good.json", json.dumps(good))
    calls = {"n": 0}
    real = records._store_record

    def dies_on_the_third(*args, **kwargs):  # type: ignore[no-untyped-def]
        calls["n"] += 1
        if calls["n"] == 3:
            raise KeyboardInterrupt  # a kill midway
        return real(*args, **kwargs)

    monkeypatch.setattr(records, "_store_record", dies_on_the_third)
    with Store.open(home) as store:
        with pytest.raises(KeyboardInterrupt):
            records.import_records(store, path, None)
        assert store.counts()["dialogues"] == 0  # none of the file, not two records of three
    monkeypatch.undo()
    assert run(home, "import", path, "--no-interpret").exit_code == 0


def test_bench_out_that_is_a_file(home: Path, tmp_path: Path) -> None:
    out = _write(tmp_path / "results", "x")
    refused(run(home, "bench", "--methods", "vanilla", "--out", out), "is a file")
    refused(run(home, "bench", "--cue-budget", "-1"), "--cue-budget")


def test_names_and_texts_are_one_line_without_escapes(home: Path) -> None:
    refused(run(home, "remind", "--user", "bob\nalice", "no cola", "--yes"), "one line")
    refused(run(home, "remind", "--user", "bob", "no cola", "--task", "t" * 501, "--yes"), "500")
    result = run(home, "remind", "--user", "bob", "\x1b]0;owned\x07no cola", "--yes", "--json")
    assert result.exit_code == 0, result.output
    assert json.loads(result.output)["text"] == "no cola"  # the whole sequence is gone


def _scene(tmp_path: Path, objects: list[dict[str, object]]) -> str:
    return _write(tmp_path / "scene.json", json.dumps({"objects": objects}))


@pytest.mark.parametrize(
    ("objects", "match"),
    [
        ([{"name": "\x1b[31mred\x1b[0m cola"}, {"name": "fridge"}], "control characters"),
        ([{"name": "red\u202ecola"}], "control characters"),
        ([{"name": "cola", "states": ["exploded"]}], 'unknown state "exploded"'),
        ([{"name": "fridge", "states": ["open", "closed"]}], "contradict"),
    ],
)
def test_scene_names_and_states_are_checked(
    home: Path, tmp_path: Path, objects: list[dict[str, object]], match: str
) -> None:
    scene = _scene(tmp_path, objects)
    refused(
        run(home, "plan", "--user", "bob", "--task", "give me a drink", "--scene", scene), match
    )


def test_a_state_in_another_spelling_is_read(tmp_path: Path) -> None:
    from alignbot.observation import scene_from_data

    scene = scene_from_data({"objects": [{"name": "lamp", "states": ["Switched_On"]}]})
    assert scene.objects[0].states == ["switched on"]


def test_plan_without_a_usable_scene_fails_and_opens_nothing(home: Path, tmp_path: Path) -> None:
    refused(run(home, "plan", "--user", "bob", "--task", "x"), "needs a scene")
    empty = _scene(tmp_path, [])
    refused(run(home, "plan", "--user", "bob", "--task", "x", "--scene", empty), "needs a scene")
    with Store.open(home) as store:
        assert store.counts()["dialogues"] == 0


def test_requests_take_no_user_or_task_flags(home: Path, tmp_path: Path) -> None:
    lines = _write(tmp_path / "r.jsonl", json.dumps({"user": "bob", "task": "x"}) + "\n")
    refused(run(home, "plan", "--requests", lines, "--user", "alice"), "drop --user")


def test_a_requests_line_bounds_its_reminders(home: Path, tmp_path: Path) -> None:
    line = {"user": "bob", "task": "give me a drink", "scene": SCENE, "remind": ["no cola"] * 50}
    lines = _write(tmp_path / "r.jsonl", json.dumps(line) + "\n")
    result = run(home, "plan", "--requests", lines)
    assert result.exit_code == 1
    assert "at most 20" in json.loads(result.output.splitlines()[0])["error"]


def test_confirm_checks_the_owner(home: Path) -> None:
    made = run(home, "remind", "--user", "alice", "no cola", "--yes", "--json")
    rid = json.loads(made.output)["id"]
    refused(run(home, "confirm", "--user", "bob", "--no", rid), "bob has no reminder")
    assert run(home, "confirm", "--user", "alice", "--no", rid).exit_code == 0
    assert run(home, "confirm", rid).exit_code == 0  # the old form, for the owner's ids


def test_files_are_named_for_what_they_are(home: Path, tmp_path: Path) -> None:
    args = ("plan", "--user", "bob", "--task", "x", "--scene")
    refused(run(home, *args, str(tmp_path)), "is a folder")
    refused(run(home, "plan", "--user", "bob", "--task", "x", "--image", "/dev/zero"), "device")


def test_image_formats_are_the_web_apps(home: Path, tmp_path: Path) -> None:
    from PIL import Image

    Image.new("RGB", (4, 4)).save(tmp_path / "i.tif", format="TIFF")
    result = run(
        home,
        "plan",
        "--user",
        "b",
        "--task",
        "x",
        "--scene",
        SCENE,
        "--image",
        str(tmp_path / "i.tif"),
    )
    refused(result, "TIFF")


def test_an_empty_home_variable_is_refused_like_the_flag(tmp_path: Path) -> None:
    result = CliRunner().invoke(app, ["reminders", "--user", "bob"], env={"ALIGNBOT_HOME": ""})
    refused(result, "ALIGNBOT_HOME is empty")


def test_base_url_must_be_a_url(home: Path) -> None:
    args = ("plan", "--user", "b", "--task", "x", "--scene", SCENE, "--planner", "openai")
    refused(run(home, *args, "--base-url", "not a url"), "is not a URL")
