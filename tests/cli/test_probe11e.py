"""One test per finding of the black-box probe probe11e that the CLI owns."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest
from typer.testing import CliRunner

from alignbot.cli.main import app
from alignbot.errors import InputError

ROOT = Path(__file__).resolve().parents[2]
KITCHEN = str(ROOT / "examples" / "kitchen.json")
TASK = "give me something to drink"


def invoke(home: Path, *args: str, stdin: bytes | str | None = None):  # type: ignore[no-untyped-def]
    return CliRunner().invoke(app, ["--home", str(home), *args], input=stdin)


def console(home: Path, *args: str, **kwargs: object) -> subprocess.CompletedProcess[bytes]:
    streams = {"stdout": subprocess.PIPE, "stderr": subprocess.PIPE, **kwargs}
    return subprocess.run(  # type: ignore[call-overload,no-any-return]
        [sys.executable, "-m", "alignbot.cli.main", "--home", str(home), *args],
        timeout=120,
        check=False,
        **streams,
    )


def reminders(home: Path, user: str) -> list[dict]:  # type: ignore[type-arg]
    result = invoke(home, "reminders", "--user", user, "--json")
    return json.loads(result.output)  # type: ignore[no-any-return]


@pytest.mark.parametrize("args", [("safety",), ("--help",)])
def test_h1_a_full_device_is_one_line(tmp_path: Path, args: tuple[str, ...]) -> None:
    with open("/dev/full", "wb") as full:
        done = console(tmp_path, *args, stdout=full)
    err = done.stderr.decode()
    assert done.returncode == 1 and "Traceback" not in err, err
    assert err == "alignbot: error: cannot write the output: No space left on device\n"


def _chat(home: Path, answers: bytes) -> str:
    args = ["chat", "--user", "dan", "--task", TASK, "--scene", KITCHEN, "--max-rounds", "3"]
    return invoke(home, *args, stdin=answers).output


def test_h2_a_line_that_is_not_utf8_is_asked_again(tmp_path: Path) -> None:
    out = _chat(tmp_path, b"\xe9t\xe9\nq\n")
    assert "not UTF-8 text: type it again" in out
    assert reminders(tmp_path, "dan") == []


def test_h3_a_plain_no_declines_and_stores_nothing(tmp_path: Path) -> None:
    out = _chat(tmp_path, b"no\nmore\nq\n")
    assert "What should I change?" in out and "remembered" not in out
    assert '"more" is too short to act on' in out
    assert reminders(tmp_path, "dan") == []


@pytest.mark.parametrize("text", ["more", "no", "OK!", "yes", "t"])
def test_h3_content_free_feedback_is_refused(tmp_path: Path, text: str) -> None:
    invoke(tmp_path, "plan", "--user", "bob", "--task", TASK, "--scene", KITCHEN)
    result = invoke(tmp_path, "feedback", "--user", "bob", text)
    assert isinstance(result.exception, InputError)
    assert "too short to act on" in str(result.exception)
    assert reminders(tmp_path, "bob") == []


def test_h17_closed_stdin_in_chat_is_one_line(tmp_path: Path) -> None:
    args = ("chat", "--user", "dan", "--task", TASK, "--scene", KITCHEN)
    done = console(tmp_path, *args, stdin=subprocess.DEVNULL)
    err = done.stderr.decode()
    assert done.returncode == 1 and "Aborted" not in err
    assert err.startswith("alignbot: error: no more input: the dialogue stays open;")
    assert err.count("\n") == 1


def _import(tmp_path: Path, record: dict) -> tuple[int, str, str]:  # type: ignore[type-arg]
    path = tmp_path / "records.json"
    path.write_text(json.dumps([record]), encoding="utf-8")
    result = CliRunner().invoke(app, ["--home", str(tmp_path / "h"), "import", str(path)])
    return result.exit_code, result.stdout, result.stderr


def test_h4_keys_differing_only_by_case_refuse_the_record(tmp_path: Path) -> None:
    record = {"user": "carol", "User": "dave", "goal": "bring me a drink", "instructions": "no"}
    code, out, err = _import(tmp_path, record)
    assert code == 1 and "1 records refused" in out
    assert 'record 1: the keys "user" and "User" differ only by case' in err
    assert err.count("\n") == 1


@pytest.mark.parametrize("time", [-1, 0, "1999-12-31T23:59:59Z"])
def test_h16_a_time_before_2000_is_a_one_line_warning(tmp_path: Path, time: object) -> None:
    record = {"user": "bob", "goal": "drink", "instructions": ["no cola"], "time": time}
    code, out, err = _import(tmp_path, record)
    assert code == 0, out + err
    lines = [line for line in (out + err).splitlines() if "before 2000" in line]
    assert len(lines) == 1 and "the import time was used" in lines[0]


@pytest.mark.parametrize("adapter", ["missing", "empty"])
def test_h13_serve_refuses_an_unusable_adapter_at_start(tmp_path: Path, adapter: str) -> None:
    (tmp_path / "empty").mkdir()
    folder = str(tmp_path / adapter)
    result = invoke(tmp_path / "h", "serve", "--port", "1", "--cues", "llava", "--adapter", folder)
    assert isinstance(result.exception, InputError), result.output
    assert str(result.exception).startswith(f"--adapter {folder} ")


def test_h14_member_add_without_a_terminal_says_use_password_stdin(tmp_path: Path) -> None:
    no_tty = {"stdin": subprocess.DEVNULL, "start_new_session": True}  # as under setsid
    done = console(tmp_path, "member", "add", "tty", **no_tty)
    assert done.returncode == 2
    assert done.stderr.decode() == (
        "alignbot: error: no terminal to ask for a password: pipe it with --password-stdin\n"
    )


def test_h15_member_child_refuses_a_name_that_is_no_member(tmp_path: Path) -> None:
    result = invoke(tmp_path, "member", "child", "noorr")
    assert isinstance(result.exception, InputError)
    assert str(result.exception) == "no member 'noorr': add them with `alignbot member add noorr`"
    assert invoke(tmp_path, "member", "list", "--json").output.strip() == "[]"
