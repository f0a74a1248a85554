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
