"""The one input path: hostile and malformed inputs give one-line errors, never tracebacks."""

from __future__ import annotations

import contextlib
import json
from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from PIL import Image
from typer.testing import CliRunner

from alignbot.cli.main import app
from alignbot.errors import InputError
from alignbot.inputs import LIMITS, clean_text, jsonl_lines, parse_json, text_list
from alignbot.observation import check_image, load_scene, scene_from_data

EXAMPLES = Path(__file__).resolve().parents[1] / "examples"


@pytest.mark.parametrize(
    "text, message",
    [
        ("[" * 5000 + "]" * 5000, "nested more than"),
        ('{"a": ' * 40 + "1" + "}" * 40, "nested more than"),
        ('{"objects": [], "n": ' + "9" * 5000 + "}", "a number of 5000 characters"),
        ('{"x": 1e' + "9" * 60 + "}", "a number of"),
        ('{"x": NaN}', "NaN is not a JSON number"),
        ("{bad", "bad JSON at line 1 column 2"),
    ],
)
def test_hostile_json_is_refused_in_one_line(text: str, message: str) -> None:
    with pytest.raises(InputError, match=message) as caught:
        parse_json(text, "scene.json")
    assert "\n" not in str(caught.value) and str(caught.value).startswith("scene.json: ")


@settings(max_examples=200, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.text(max_size=300))
def test_any_text_parses_or_gives_an_input_error(text: str) -> None:
    try:
        data = parse_json(text, "x")
    except InputError:
        return
    with contextlib.suppress(InputError):
        scene_from_data(data, "x")


json_values = st.recursive(
    st.none() | st.booleans() | st.integers() | st.floats(allow_nan=False) | st.text(max_size=20),
    lambda children: (
        st.lists(children, max_size=4)
        | st.dictionaries(st.sampled_from(["name", "objects", "states", "x"]), children, max_size=4)
    ),
    max_leaves=30,
)


@settings(max_examples=300, deadline=None)
@given(json_values)
def test_any_json_value_is_a_scene_or_an_input_error(value: object) -> None:
    try:
        scene = scene_from_data(value, "x")
    except InputError:
        return
    assert len({obj.name.lower() for obj in scene.objects}) == len(scene.objects)


def test_too_many_objects_and_long_names_are_refused() -> None:
    many = {"objects": [{"name": f"cup {i}"} for i in range(LIMITS.max_objects + 1)]}
    with pytest.raises(InputError, match="at most"):
        scene_from_data(many, "s")
    with pytest.raises(InputError, match="name is over"):
        scene_from_data({"objects": [{"name": "x" * 1000}]}, "s")


def test_scene_file_that_is_not_utf8(tmp_path: Path) -> None:
    path = tmp_path / "s.json"
    path.write_bytes('{"objects": [{"name": "caf\xe9"}]}'.encode("latin-1"))
    with pytest.raises(InputError, match="not a UTF-8 text file"):
        load_scene(path)


def test_decompression_bomb_and_huge_images_are_refused(tmp_path: Path) -> None:
    big = tmp_path / "big.png"
    Image.new("1", (10_000, 10_000)).save(big)  # 100 megapixels, a few KB on disk
    with pytest.raises(InputError, match="megapixels"):
        check_image(big)
    small = tmp_path / "small.png"
    Image.new("RGB", (8, 8)).save(small)
    assert check_image(small) == small
    truncated = tmp_path / "cut.png"
    truncated.write_bytes(small.read_bytes()[:40])
    with pytest.raises(InputError, match="not a readable image"):
        check_image(truncated)


def test_text_is_cleaned_and_typed() -> None:
    assert clean_text("\x1b[31mno cola\x1b[0m\x07 ", "reminder", 100) == "no cola"
    with pytest.raises(InputError, match="must be text"):
        clean_text(5, '"remind"', 100)
    with pytest.raises(InputError, match="limit is 10"):
        clean_text("x" * 11, "reminder", 10)
    with pytest.raises(InputError, match="must be a list of texts"):
        text_list("no cola", '"remind"', 100)  # not the reminders "n", "o", ...
    assert text_list(["no cola"], '"remind"', 100) == ["no cola"]


def test_jsonl_lines_keep_going_past_bad_lines(tmp_path: Path) -> None:
    path = tmp_path / "r.jsonl"
    path.write_bytes(b'{"a": 1}\n\xe9t\xe9\n\n[[[[\n{"b": 2}\n')
    got = list(jsonl_lines(path))
    assert [n for n, _ in got] == [1, 2, 4, 5]
    assert got[0][1] == {"a": 1} and got[3][1] == {"b": 2}
    assert isinstance(got[1][1], InputError) and "UTF-8" in str(got[1][1])
    assert isinstance(got[2][1], InputError)


def test_batch_answers_every_line_and_fails_when_one_did(tmp_path: Path) -> None:
    scene = str(EXAMPLES / "kitchen.json")
    good = {"user": "bob", "task": "put the red apple in the blue bowl", "scene": scene}
    lines = [
        json.dumps(good).encode(),
        b"\xff\xfe not utf-8",
        json.dumps({**good, "image": 123}).encode(),
        json.dumps({**good, "remind": 5}).encode(),
        json.dumps({**good, "remind": "no cola"}).encode(),
        json.dumps({**good, "user": ["bob"]}).encode(),
        json.dumps(good).encode(),
    ]
    requests = tmp_path / "requests.jsonl"
    requests.write_bytes(b"\n".join(lines) + b"\n")
    result = CliRunner().invoke(
        app, ["--home", str(tmp_path / "home"), "plan", "--requests", str(requests)]
    )
    assert result.exit_code == 1, result.output
    assert result.exception is None or isinstance(result.exception, SystemExit)
    answers = [json.loads(line) for line in result.output.strip().splitlines()]
    assert len(answers) == 7
    assert answers[0]["valid"] is True and answers[6]["valid"] is True
    errors = {a["line"]: a["error"] for a in answers if "error" in a and "line" in a}
    assert set(errors) == {2, 3, 4, 5, 6}
    assert "UTF-8" in errors[2] and '"image"' in errors[3]
    assert "list of texts" in errors[4] and "list of texts" in errors[5]
    assert '"user" must be text' in errors[6]
    listed = CliRunner().invoke(
        app, ["--home", str(tmp_path / "home"), "reminders", "--user", "bob", "--json"]
    )
    assert json.loads(listed.output) == []  # nothing half-stored from the refused lines


def test_unknown_affordance_names_are_refused() -> None:
    with pytest.raises(InputError, match='unknown affordance "contianer"'):
        scene_from_data({"objects": [{"name": "bin", "affordances": ["contianer"]}]}, "s")
    with pytest.raises(InputError, match="must be a list of names"):
        scene_from_data({"objects": [{"name": "bin", "affordances": "container"}]}, "s")
    scene = scene_from_data({"objects": [{"name": "bin", "affordances": ["container"]}]}, "s")
    assert scene.objects[0].name == "bin"


def test_suite_files_are_read_within_the_limits(tmp_path: Path) -> None:
    from alignbot.sim.suite import load_suite

    laughs = tmp_path / "laughs.yaml"
    laughs.write_text('a: &a ["lol", "lol"]\nb: &b [*a, *a]\nc: [*b, *b]\n', encoding="utf-8")
    with pytest.raises(InputError, match="aliases"):
        load_suite(laughs)
    latin = tmp_path / "latin.yaml"
    latin.write_bytes("name: caf\xe9\n".encode("latin-1"))
    with pytest.raises(InputError, match="not a UTF-8 text file"):
        load_suite(latin)
    deep = tmp_path / "deep.json"
    deep.write_text("[" * 100 + "]" * 100, encoding="utf-8")
    with pytest.raises(InputError, match="nested more than"):
        load_suite(deep)
