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


@pytest.mark.parametrize(
    ("scene", "match"),
    [
        ({"objects": [{"name": "box", "location": "table", "relation": "under"}]}, 'write "in"'),
        ({"objects": [{"name": "box", "relation": 3}]}, '"relation" is 3'),
        ({"objects": [{"name": "box", "location": "box"}]}, '"box" is located in itself'),
        ({"objects": [{"name": "box", "location": "in the Box"}]}, "located in itself"),
        (
            {"objects": [{"name": "a", "location": "b"}, {"name": "b", "location": "on the a"}]},
            'containment cycle: "a" -> "b" -> "a"',
        ),
        (
            {
                "objects": [
                    {"name": "shelf"},
                    {"name": "a", "location": "c"},
                    {"name": "b", "location": "a"},
                    {"name": "c", "location": "b"},
                ]
            },
            "containment cycle",
        ),
        ({"objects": [{"name": "bottle", "hazardous": "yes"}]}, '"hazardous" is "yes"'),
        ({"objects": [{"name": "bottle", "attributes": {"hazardous": 1}}]}, "attributes.hazard"),
        ({"objects": [{"name": "bottle", "identity": 3}]}, '"identity" is 3; write it as text'),
        ({"objects": [{"name": "bottle", "identity": ["bleach"]}]}, "identity"),
        ({"objects": [{"name": "shelf", "child_reach": "no"}]}, '"child_reach" is "no"'),
    ],
)
def test_scene_fields_are_typed_and_locations_acyclic(scene: object, match: str) -> None:
    with pytest.raises(InputError, match=match) as error:
        scene_from_data(scene, "s.json")
    assert "\n" not in str(error.value) and str(error.value).startswith("s.json: ")
    assert 'object "' in str(error.value) or "cycle" in str(error.value)


def test_valid_relations_flags_and_nested_locations_still_load() -> None:
    scene = scene_from_data(
        {
            "description": "a kitchen\n\twith a \x1b]0;owned\x07bin\x1b[2J",
            "objects": [
                {"name": "table"},
                {"name": "bowl", "location": "on the table", "relation": "on"},
                {"name": "apple", "location": "bowl", "relation": "in"},
                {"name": "box", "location": "counter", "relation": None},
                {"name": "bottle", "hazardous": True, "identity": "bleach"},
                {"name": "shelf", "child_reach": False, "attributes": {"hazardous": False}},
            ],
        }
    )
    assert scene.description == "a kitchen\n\twith a bin"
    assert scene.object("apple") is not None
    assert scene_from_data({"description": "\x1b[31m\x07", "objects": []}).description is None


def test_location_words_match_the_world_model() -> None:
    from alignbot.domain import world
    from alignbot.types import IN_WORDS, ON_WORDS

    assert (IN_WORDS, ON_WORDS) == (world._IN_WORDS, world._ON_WORDS)


@pytest.mark.parametrize(
    "text",
    [
        '{"objects":[{"name":"a"}],"objects":[{"name":"b"}]}',
        '{"objects":[{"name":"a","name":"b"}]}',
        '[{"task": "x", "task": "y"}]',
    ],
)
def test_duplicate_json_keys_are_refused_in_one_line(text: str, tmp_path: Path) -> None:
    with pytest.raises(InputError, match="appears twice in one object: keep one") as error:
        parse_json(text, "f.json")
    assert "\n" not in str(error.value)
    path = tmp_path / "dup.json"
    path.write_text(text, encoding="utf-8")
    answer = CliRunner().invoke(
        app,
        [
            "--home",
            str(tmp_path / "h"),
            "plan",
            "--user",
            "bob",
            "--task",
            "x",
            "--scene",
            str(path),
        ],
    )
    assert answer.exit_code != 0


def test_every_state_of_the_simulated_scenes_is_a_known_one() -> None:
    from alignbot.observation import KNOWN_STATES
    from alignbot.sim import load_suite

    suite = load_suite()
    states = {s for sc in suite.scenarios("eval") for o in sc.scene.objects for s in o.states}
    assert states and states <= set(KNOWN_STATES)  # a scene the simulator wrote reads back


def test_lone_surrogates_are_refused_with_their_place() -> None:
    """probe11d G1/G2/G7: a broken \\u escape is refused where the JSON is read, naming it."""
    from alignbot.inputs import check_no_surrogates

    with pytest.raises(InputError, match=r"f\.json: the text at a\.1 holds a lone surrogate"):
        parse_json(r'{"a": ["ok", "x\udfff"]}', "f.json")
    with pytest.raises(InputError, match=r"a key in a holds a lone surrogate .U\+D800"):
        check_no_surrogates({"a": {"\ud800": 1}}, "body")
    assert parse_json(r'"\ud83d\ude00"', "f.json") == "\U0001f600"  # a pair is one character
    assert parse_json(r'"\ud800"', "f.json", surrogates=True) == "\ud800"


def test_h18_a_size_just_over_the_limit_reads_different(tmp_path: Path) -> None:
    from alignbot.inputs import MIB, read_text_file

    path = tmp_path / "big.json"
    path.write_bytes(b" " * (MIB + 10))
    exact = r"is 1,048,586 bytes; the limit is 1,048,576 bytes \(1 MiB\)"
    with pytest.raises(InputError, match=exact):
        read_text_file(path, "scene")
