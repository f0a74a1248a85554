"""One test per input-hardening finding of the black-box probe probe11f (J3, J8, J13, J14)."""

from __future__ import annotations

import json
import subprocess
import sys
import time
from pathlib import Path

import pytest
from typer.testing import CliRunner

from alignbot.cli.main import app
from alignbot.domain.program import parse_program
from alignbot.errors import InputError
from alignbot.inputs import LIMITS, clean_name, clean_text, parse_json, reminder_text
from alignbot.observation import scene_from_data


def invoke(home: Path, *args: str):  # type: ignore[no-untyped-def]
    return CliRunner().invoke(app, ["--home", str(home), *args])


def console(home: Path, *args: str | bytes) -> subprocess.CompletedProcess[bytes]:
    """The real command line: an argument that is not UTF-8 reaches Python as surrogates."""
    command = [sys.executable, "-m", "alignbot.cli.main", "--home", str(home), *args]
    return subprocess.run(command, capture_output=True, timeout=120, check=False)


def reminders(home: Path, user: str) -> list[dict]:  # type: ignore[type-arg]
    result = invoke(home, "reminders", "--user", user, "--json")
    return json.loads(result.output)  # type: ignore[no-any-return]


def _record_file(tmp_path: Path, failure: str) -> Path:
    record = {"user": "bob", "goal": "give me a drink", "failure case": failure}
    path = tmp_path / "record.json"
    path.write_text(json.dumps([record]), encoding="utf-8")
    return path


# -- J3: plan text parsed in linear time; a plan field has a limit -------------------------


@pytest.mark.parametrize("line", ["x" * 300_000, "a_1" * 100_000, "grab " * 60_000])
def test_j3_a_long_line_of_plan_text_is_read_in_linear_time(line: str) -> None:
    started = time.perf_counter()
    parsed = parse_program(line)
    assert time.perf_counter() - started < 2.0  # quadratic: minutes for 300,000 letters
    assert parsed.problems


def test_j3_calls_are_still_found_where_words_start() -> None:
    parsed = parse_program("grab('cola') xgrab('milk'); done()")
    assert [(a.action, a.args) for a in parsed.actions] == [("grab", ("cola",)), ("done", ())]
    assert any("unknown action 'xgrab'" in p for p in parsed.problems)


def test_j3_a_long_failure_case_within_the_limit_imports_quickly(tmp_path: Path) -> None:
    path = _record_file(tmp_path, "x" * (LIMITS.max_plan_chars - 1))
    started = time.perf_counter()
    result = invoke(tmp_path / "home", "import", str(path))
    assert time.perf_counter() - started < 10.0
    assert result.exit_code == 0, result.output
    assert "failure case: no plan steps found" in result.stderr


def test_j3_a_failure_case_over_the_limit_is_refused_in_one_line(tmp_path: Path) -> None:
    path = _record_file(tmp_path, "x" * (LIMITS.max_plan_chars + 1))
    result = invoke(tmp_path / "home", "import", str(path))
    assert result.exit_code == 1
    limit = f"{LIMITS.max_plan_chars:,}"
    assert f"record 1: the failure case is {LIMITS.max_plan_chars + 1:,} characters" in (
        result.stderr
    )
    assert f"the limit is {limit}" in result.stderr and "Traceback" not in result.stderr


# -- J8: a byte that is not UTF-8 in free text is refused, never dropped -------------------


@pytest.mark.parametrize("value", ["caf\udce9", "caf\ud800 au lait"])
def test_j8_clean_text_refuses_text_that_is_not_utf8(value: str) -> None:
    with pytest.raises(InputError, match=r"the task (is not UTF-8|holds a lone surrogate)"):
        clean_text(value, "the task", 100)


def test_j8_a_reminder_that_is_not_utf8_is_refused_and_not_stored(tmp_path: Path) -> None:
    done = console(tmp_path, "remind", "--user", "bob", "--yes", b"close the fridge caf\xe9")
    err = done.stderr.decode()
    assert done.returncode != 0 and "Traceback" not in err, err
    assert err.count("\n") == 1 and "not UTF-8 text (the byte 0xE9)" in err
    assert reminders(tmp_path, "bob") == []


def test_j8_a_task_that_is_not_utf8_is_refused(tmp_path: Path) -> None:
    done = console(tmp_path, "plan", "--user", "bob", "--task", b"get me a caf\xe9")
    err = done.stderr.decode()
    assert done.returncode != 0 and err.count("\n") == 1, err
    assert "not UTF-8 text (the byte 0xE9)" in err


# -- J13: error wording ----------------------------------------------------------------------


@pytest.mark.parametrize(("name", "kind"), [(5, "a number"), ([], "a list"), (True, "true")])
def test_j13_a_name_that_is_not_text_says_so(name: object, kind: str) -> None:
    with pytest.raises(InputError, match=f'object 1: "name" must be text, not {kind}'):
        scene_from_data({"objects": [{"name": name}]})


def test_j13_a_missing_name_is_still_missing() -> None:
    with pytest.raises(InputError, match='object 1 has no "name"'):
        scene_from_data({"objects": [{"name": None}]})


def test_j13_a_raw_control_character_is_named_with_its_place() -> None:
    with pytest.raises(InputError) as caught:
        parse_json('{"objects": [{"name": "co\x01la"}]}', "scene.json")
    assert str(caught.value) == (
        "scene.json: bad JSON: invalid control character U+0001 at line 1 column 26: "
        "remove it or write it as the escape \\u0001"
    )


def test_j13_a_message_ending_in_at_is_completed_with_the_place() -> None:
    with pytest.raises(InputError) as caught:
        parse_json('{"a": "open', "f")
    assert str(caught.value) == "f: bad JSON: unterminated string starting at line 1 column 7"


@pytest.mark.parametrize(
    ("value", "shown"),
    [("co\nla", '"co"'), ("\x1b[31mred\nx", '"red"'), ("y" * 60 + "\n", '"' + "y" * 37 + '..."')],
)
def test_j13_a_name_on_two_lines_is_quoted_plainly(value: str, shown: str) -> None:
    with pytest.raises(InputError) as caught:
        clean_name(value, "the name")
    message = str(caught.value)
    assert message == f"the name must be one line: {shown} is followed by a line break"
    assert "'" not in message and "\x1b" not in message


# -- J14: a bare one-word answer is no reminder -------------------------------------------


@pytest.mark.parametrize("text", ["no", "OK", "k", "  more  "])
def test_j14_reminder_text_refuses_a_bare_answer(text: str) -> None:
    with pytest.raises(InputError, match="too short to remember"):
        reminder_text(text)


def test_j14_remind_refuses_no_and_stores_nothing(tmp_path: Path) -> None:
    done = console(tmp_path, "remind", "--user", "bob", "--yes", "no")
    err = done.stderr.decode()
    assert done.returncode != 0 and err.count("\n") == 1, err
    assert 'the reminder "no" is too short to remember' in err
    assert reminders(tmp_path, "bob") == []
    kept = invoke(tmp_path, "remind", "--user", "bob", "--yes", "decaf")
    assert kept.exit_code == 0, kept.output
    assert len(reminders(tmp_path, "bob")) == 1
