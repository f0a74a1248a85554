"""One test per finding of the third black-box probe (probe11c) that the CLI owns."""

from __future__ import annotations

from pathlib import Path

import pytest
from typer.testing import CliRunner

from alignbot.cli.main import app
from alignbot.errors import InputError


def run(home: Path, *args: str, stdin: str | None = None):  # type: ignore[no-untyped-def]
    return CliRunner().invoke(app, ["--home", str(home), *args], input=stdin)


def refused_with(result, match: str) -> None:  # type: ignore[no-untyped-def]
    """A one-line alignbot error (exit 2 through the entry point) containing ``match``."""
    assert isinstance(result.exception, InputError), result.output
    message = str(result.exception)
    assert "\n" not in message and "\x1b" not in message and match in message, message


@pytest.mark.parametrize(
    ("args", "match"),
    [
        (["--max-upload-mb", "nan"], "--max-upload-mb must be a finite number"),
        (["--max-upload-mb", "inf"], "--max-upload-mb must be a finite number"),
        (["--max-upload-mb", "1e400"], "--max-upload-mb must be a finite number"),
        (["--max-upload-mb", "0"], "--max-upload-mb"),
        (["--max-upload-mb", "100000"], "at most"),
        (["--port", "-1"], "--port must be 1 to 65535"),
        (["--port", "70000"], "--port must be 1 to 65535"),
        (["--planner", "bogus"], "--planner 'bogus': unknown planner"),
        (["--cues", "bogus"], "--cues 'bogus': unknown cue generator"),
        (["--interpreter", "bogus"], "--interpreter 'bogus': unknown reminder interpreter"),
        (["--trust-proxy", "not-an-ip"], "--trust-proxy 'not-an-ip' is not an IP"),
        (["--trust-proxy", ""], "--trust-proxy is empty"),
        (["--trust-proxy", "127.0.0.1,10.0.0.0/33"], "'10.0.0.0/33'"),
        (["--host", "999.1.1.1"], "--host '999.1.1.1' is not"),
        (["--host", "\x1b[31m"], "is not an IP address or host name"),
        (["--host", ""], "is not an IP address or host name"),
        (["--host", "bad_host!"], "is not an IP address or host name"),
    ],
)
def test_serve_options_are_checked_before_starting(
    tmp_path: Path, args: list[str], match: str
) -> None:
    refused_with(run(tmp_path, "serve", *args), match)


@pytest.mark.parametrize("host", ["127.0.0.1", "0.0.0.0", "::1", "localhost", "robot.local"])
def test_serve_accepts_hosts_ports_and_proxies(host: str) -> None:
    from alignbot.cli.web_cmds import _check_host, _check_port, _check_proxies

    assert _check_host(host) == host
    assert _check_port(0) == 0 and _check_port(65535) == 65535
    assert _check_proxies("127.0.0.1, 10.0.0.0/8,::1") == ["127.0.0.1", "10.0.0.0/8", "::1"]
    assert _check_proxies(None) == []


def test_member_names_one_rule_on_every_path(tmp_path: Path) -> None:
    """F7, F8: BOB is bob; a zero-width space or an escape in a name is refused, not dropped."""
    add = ("member", "add", "bob", "--household", "smith", "--password-stdin")
    assert run(tmp_path, *add, stdin="pw12345678\n").exit_code == 0
    for other in ("BOB", "Bob "):
        again = run(tmp_path, "member", "add", other, "--password-stdin", stdin="pw12345678\n")
        refused_with(again, "member 'bob' already exists")
    for name in ("b\u200bob", "\ufeffbob", "bob\x1b[31mred", "\u2066bob\u2069"):
        refused_with(run(tmp_path, "remind", "--user", name, "no cola"), "format character")
    refused_with(
        run(tmp_path, "member", "add", "zed", "--household", "sm\x1bith", "--password-stdin"),
        "format character",
    )
    assert run(tmp_path, "remind", "--user", "BOB", "--yes", "no cola").exit_code == 0
    listed = run(tmp_path, "reminders", "--user", "bob", "--json")
    assert listed.exit_code == 0 and "no cola" in listed.output


def test_epochs_have_an_upper_bound() -> None:
    """F6: a run of 1e20 epochs is refused before any work (TrainConfig.check runs first)."""
    from alignbot.training.schedule import MAX_EPOCHS, TrainConfig

    for epochs in (0, MAX_EPOCHS + 1, 10**20):
        with pytest.raises(InputError, match=f"--epochs must be 1 to {MAX_EPOCHS}"):
            TrainConfig(data=Path("d"), out=Path("o"), epochs=epochs).check()
    TrainConfig(data=Path("d"), out=Path("o"), epochs=MAX_EPOCHS).check()


def test_a_nul_only_chat_line_is_asked_again(tmp_path: Path) -> None:
    """F15: a line empty once cleaned does not end the chat with "feedback is empty"."""
    scene = str(Path(__file__).resolve().parents[2] / "examples" / "kitchen.json")
    result = run(
        tmp_path, "chat", "--user", "bob", "--scene", scene, "--task", "give me something to drink",
        stdin="\x00\nq\n",
    )  # fmt: skip
    assert result.exit_code == 0, result.output
    assert "dialogue closed without approval" in result.output


def test_requests_lines_with_unknown_keys_and_a_bom(tmp_path: Path) -> None:
    """F13: a typo such as "usr" fails that line; F18: a BOM starts a requests file fine."""
    import json

    scene = str(Path(__file__).resolve().parents[2] / "examples" / "kitchen.json")
    good = {"user": "bob", "task": "give me something to drink", "scene": scene}
    path = tmp_path / "r.jsonl"
    lines = [json.dumps(good), json.dumps({**good, "usr": "x", "planner": "openai"})]
    path.write_text("\ufeff" + "\n".join(lines) + "\n", encoding="utf-8")
    result = run(tmp_path / "h", "plan", "--requests", str(path), "--json")
    answers = [json.loads(line) for line in result.output.splitlines() if line.startswith("{")]
    assert "error" not in answers[0], answers[0]
    assert answers[1]["line"] == 2 and 'unknown key(s) "planner", "usr"' in answers[1]["error"]
    assert result.exit_code == 1


def test_a_bom_starts_a_scene_file_fine(tmp_path: Path) -> None:
    """F18: one policy: a UTF-8 BOM at the start of any file is accepted and dropped."""
    from alignbot.observation import load_scene

    path = tmp_path / "scene.json"
    path.write_text('\ufeff{"objects": [{"name": "cola"}]}', encoding="utf-8")
    assert [o.name for o in load_scene(path).objects] == ["cola"]


def test_import_messages_are_plain_and_numbered_from_one(tmp_path: Path) -> None:
    """F10, F11: a non-UTF-8 file name imports; no Python repr; record 1 in both outputs."""
    import json
    import os

    record = {
        "user": "bob",
        "goal": "t4",
        "user instructions": "no sugary drinks",
        "failure case": "gave cola",
        "image": "/etc/hostname",
    }
    name = os.fsdecode(b"\xff\xfe.json")
    (tmp_path / name).write_text(json.dumps(record), encoding="utf-8")
    text = run(tmp_path / "h", "import", str(tmp_path / name), "--no-interpret")
    assert "surrogates" not in text.output and "object at 0x" not in text.output
    as_json = run(tmp_path / "h2", "import", str(tmp_path / name), "--no-interpret", "--json")
    assert "record 0" not in as_json.output and "object at 0x" not in as_json.output
    assert text.exit_code == 0 and as_json.exit_code == 0, text.output
    assert "record 1" in text.output and "record 1" in as_json.output  # the image warning
