"""One test per finding of the black-box probe probe11d that the CLI owns (G1-G13, G16)."""

from __future__ import annotations

import json
import socket
import sys
from pathlib import Path

import pytest
from typer.testing import CliRunner

from alignbot.cli.main import app, run
from alignbot.errors import InputError

ROOT = Path(__file__).resolve().parents[2]
SCENE = {"objects": [{"name": "cola", "category": "drinks"}]}
TASK = "give me something to drink"


def invoke(home: Path, *args: str):  # type: ignore[no-untyped-def]
    return CliRunner().invoke(app, ["--home", str(home), *args])


def refused_with(result, match: str) -> str:  # type: ignore[no-untyped-def]
    """A one-line alignbot error (exit 2 through the entry point) containing ``match``."""
    assert isinstance(result.exception, InputError), result.output
    message = str(result.exception)
    assert "\n" not in message and match in message, message
    return message


def entry(monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str], *args: str):  # type: ignore[no-untyped-def]
    """The console entry point in-process: (exit status, stdout, stderr)."""
    monkeypatch.setattr(sys, "argv", ["alignbot", *args])
    with pytest.raises(SystemExit) as stopped:
        run()
    out, err = capsys.readouterr()
    return stopped.value.code, out, err


@pytest.mark.parametrize(
    ("raw", "where"),
    [
        (r'{"objects":[{"name":"cola","attributes":{"\ud800":"\udfff"}}]}', "a key in objects.0"),
        (r'{"scene":"\ud800","objects":[{"name":"cola"}]}', "the text at scene"),
        (r'{"objects":[{"name":"cola","category":"dr\ud800inks"}]}', "objects.0.category"),
    ],
)
def test_g1_lone_surrogate_in_a_scene_file(tmp_path: Path, raw: str, where: str) -> None:
    path = tmp_path / "s.json"
    path.write_text(raw, encoding="utf-8")
    result = invoke(tmp_path / "h", "plan", "--user", "bob", "--task", TASK, "--scene", str(path))
    message = refused_with(result, where)
    assert str(path) in message and "lone surrogate" in message


def test_g2_a_surrogate_line_is_answered_and_the_rest_go_on(tmp_path: Path) -> None:
    scene = r'{"objects":[{"name":"cola","attributes":{"k":"\udfff"}}]}'
    bad = '{"user":"bob","task":"%s","scene":' + scene + "}"
    good = json.dumps({"user": "bob", "task": TASK, "scene": SCENE})
    path = tmp_path / "r.jsonl"
    path.write_text("\n".join([good, bad % TASK, good]) + "\n", encoding="utf-8")
    result = invoke(tmp_path / "h", "plan", "--requests", str(path), "--json")
    answers = [json.loads(line) for line in result.output.splitlines()]
    assert len(answers) == 3 and "error" not in answers[0] and "error" not in answers[2]
    assert answers[1]["line"] == 2 and "lone surrogate" in answers[1]["error"]
    assert "scene.objects.0.attributes.k" in answers[1]["error"]


def test_g3_a_surrogate_suite_name_is_refused_when_loaded(tmp_path: Path) -> None:
    from alignbot.sim.suite import load_suite

    path = tmp_path / "sur.yaml"
    path.write_text('name: "\\ud800"\ntasks: []\n', encoding="utf-8")
    with pytest.raises(InputError, match="the text at name holds a lone surrogate"):
        load_suite(path)


@pytest.mark.parametrize(
    ("option", "value", "match"),
    [
        ("--seed", "-1", "--seed must be 0 to 4294967295"),
        ("--seed", "4294967296", "--seed must be 0 to 4294967295"),
        ("--batch-size", "99999999999999999999999", "--batch-size must be 1 to 4096"),
        ("--batch-size", "0", "--batch-size must be 1 to 4096"),
        ("--grad-accum", "5000", "--grad-accum must be 1 to 4096"),
    ],
)
def test_g4_g5_train_seed_and_batch_size_ranges(
    tmp_path: Path, option: str, value: str, match: str
) -> None:
    data = tmp_path / "ds"
    data.mkdir()
    (data / "dataset_info.json").write_text("{}", encoding="utf-8")
    result = invoke(tmp_path / "h", "train", "--data", str(data), "--out", str(tmp_path / "o"),
                    option, value)  # fmt: skip
    refused_with(result, match)
    assert not (tmp_path / "o").exists()  # refused before anything was written


def test_g8_g12_import_refuses_nested_items_and_speaks_plainly(tmp_path: Path) -> None:
    record = {"user": "bob", "goal": TASK, "items": [["cola"]], "user instructions": "no cola"}
    files = {
        "nested.json": json.dumps(record),
        "sur.json": r'{"user":"bob","goal":"give me \ud800 drink","user instructions":"x"}',
        "mixed.json": json.dumps([5, None, {**record, "items": ["cola"], "time": {"a": 1}}]),
    }
    for name, text in files.items():
        (tmp_path / name).write_text(text, encoding="utf-8")
    paths = [str(tmp_path / name) for name in files]
    result = invoke(tmp_path / "h", "import", *paths, "--no-interpret")
    out = result.output
    assert "an item must be a name (text), not a list" in out
    assert "the text at goal holds a lone surrogate" in out
    assert "not a number" in out and "not null" in out and "time is an object" in out
    for internal in ("['cola']", "NoneType", "codec", "{'a'", "surrogates not allowed"):
        assert internal not in out, out


def test_g8_a_nested_item_is_never_stored(tmp_path: Path) -> None:
    from alignbot.memory.store import Store

    record = {"user": "bob", "goal": TASK, "items": [["cola"]], "user instructions": "no cola"}
    (tmp_path / "r.json").write_text(json.dumps(record), encoding="utf-8")
    invoke(tmp_path / "h", "import", str(tmp_path / "r.json"), "--no-interpret")
    with Store.open(tmp_path / "h") as store:
        rows = store.connection.execute("SELECT scene_json FROM dialogues").fetchall()
    assert rows == []


@pytest.mark.parametrize(
    ("args", "match"),
    [
        (["history", "--user", "bob", "--limit", "abc"], "Invalid value for '--limit'"),
        (["serve", "--port", "abc"], "Invalid value for '--port'"),
        (["plan", "--bogus"], "No such option: --bogus"),
        (["nosuch"], "No such command 'nosuch'"),
    ],
)
def test_g9_usage_errors_are_one_line(
    tmp_path: Path,
    monkeypatch: pytest.MonkeyPatch,
    capsys: pytest.CaptureFixture[str],
    args: list[str],
    match: str,
) -> None:
    code, out, err = entry(monkeypatch, capsys, "--home", str(tmp_path), *args)
    assert code == 2 and out == ""
    assert err.startswith("alignbot: error: ") and err.count("\n") == 1 and match in err, err
    assert "╭" not in err and "Usage:" not in err


def test_g9_help_is_unchanged(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]
) -> None:
    code, out, err = entry(monkeypatch, capsys, "--home", str(tmp_path), "history", "--help")
    assert code == 0 and "history [OPTIONS]" in out and "--limit" in out and err == ""


def test_g10_an_inline_scene_image_must_exist(tmp_path: Path) -> None:
    scene = {**SCENE, "image": "nonexist.png"}
    path = tmp_path / "r.jsonl"
    path.write_text(json.dumps({"user": "bob", "task": TASK, "scene": scene}) + "\n")
    result = invoke(tmp_path / "h", "plan", "--requests", str(path), "--json")
    answer = json.loads(result.output.splitlines()[0])
    assert answer["line"] == 1 and "nonexist.png does not exist" in answer["error"]
    assert result.exit_code == 1


@pytest.mark.parametrize(
    "names",
    [
        ["caf\u00e9 cup", "cafe\u0301 cup"],
        ["red apple", "red  apple"],
        ["stra\u00dfe cup", "STRASSE cup"],
    ],
)
def test_g11_names_equal_once_normalised_are_duplicates(tmp_path: Path, names: list[str]) -> None:
    path = tmp_path / "s.json"
    path.write_text(json.dumps({"objects": [{"name": n} for n in names]}), encoding="utf-8")
    result = invoke(tmp_path / "h", "plan", "--user", "bob", "--task", TASK, "--scene", str(path))
    refused_with(result, "names must be unique")


def test_g11_object_names_are_nfc_with_spaces_collapsed() -> None:
    from alignbot.types import SceneObject

    assert SceneObject(name=" cafe\u0301   cup ").name == "caf\u00e9 cup"


def test_g13_bench_errors_start_on_the_first_line(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]
) -> None:
    suite = tmp_path / "empty.yaml"
    suite.write_text("", encoding="utf-8")
    args = (
        "--home",
        str(tmp_path / "h"),
        "bench",
        "--suite",
        str(suite),
        "--out",
        str(tmp_path / "o"),
    )
    code, _, err = entry(monkeypatch, capsys, *args)
    assert code == 2 and err.startswith("alignbot: error: ") and err.count("\n") == 1, repr(err)


def test_g16_a_port_in_use_is_refused_before_the_warm_up(tmp_path: Path) -> None:
    taken = socket.socket()
    taken.bind(("127.0.0.1", 0))
    taken.listen()
    port = str(taken.getsockname()[1])
    with taken:
        result = invoke(tmp_path / "h", "serve", "--port", port)
    refused_with(result, f"port {port} on 127.0.0.1 is already in use")
