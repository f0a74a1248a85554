"""``alignbot member ...`` and ``alignbot serve --help``."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest
from typer.testing import CliRunner

from alignbot.cli.main import app
from alignbot.memory.store import Store
from alignbot.web.passwords import verify_password
from alignbot.web.roles import Roles

runner = CliRunner()


def cli(home: Path, *args: str, stdin: str | None = None) -> tuple[int, str]:
    result = runner.invoke(app, ["--home", str(home), *args], input=stdin)
    return result.exit_code, result.output


def test_member_add_with_stdin_hashes_with_scrypt(tmp_path: Path) -> None:
    code, out = cli(
        tmp_path,
        "member",
        "add",
        "bob",
        "--household",
        "smith",
        "--password-stdin",
        "--annotator",
        "--json",
        stdin="hunter2hunter2\n",
    )
    assert code == 0, out
    assert json.loads(out) == {
        "name": "bob",
        "household": "smith",
        "annotator": True,
        "child": False,
    }
    with Store.open(tmp_path) as store:
        member = store.member("bob")
    assert member is not None and member.household == "smith"
    assert member.password_hash is not None and member.password_hash.startswith("scrypt$")
    assert verify_password("hunter2hunter2", member.password_hash)
    assert Roles(tmp_path).is_annotator("bob")


def test_member_add_prompts_twice(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    # the runner answers the hidden prompt itself; a real run needs a terminal (H14)
    monkeypatch.setattr("alignbot.cli.web_cmds._terminal_available", lambda: True)
    code, out = cli(tmp_path, "member", "add", "ann", stdin="longpassword\nlongpassword\n")
    assert code == 0 and "added ann (household default)" in out
    assert "longpassword" not in out


def test_member_add_refuses_duplicates_and_short_passwords(tmp_path: Path) -> None:
    assert cli(tmp_path, "member", "add", "cy", "--password-stdin", stdin="pw\n")[0] != 0
    assert cli(tmp_path, "member", "add", "cy", "--password-stdin", stdin="longenough\n")[0] == 0
    code, _ = cli(tmp_path, "member", "add", "cy", "--password-stdin", stdin="longenough\n")
    assert code != 0


def test_passwd_annotator_and_list(tmp_path: Path) -> None:
    cli(tmp_path, "member", "add", "dee", "--password-stdin", stdin="first-password\n")
    code, out = cli(
        tmp_path, "member", "passwd", "dee", "--password-stdin", stdin="second-password\n"
    )
    assert code == 0, out
    with Store.open(tmp_path) as store:
        stored = store.member("dee").password_hash  # type: ignore[union-attr]
    assert verify_password("second-password", stored)
    assert not verify_password("first-password", stored)
    assert cli(tmp_path, "member", "passwd", "nobody", "--password-stdin", stdin="x" * 9)[0] != 0
    assert cli(tmp_path, "member", "annotator", "dee")[0] == 0
    code, out = cli(tmp_path, "member", "list", "--json")
    rows = json.loads(out)
    assert rows == [
        {
            "name": "dee",
            "household": "default",
            "can_sign_in": True,
            "annotator": True,
            "child": False,
        }
    ]
    assert "scrypt" not in out
    assert cli(tmp_path, "member", "annotator", "dee", "--off")[0] == 0
    assert not Roles(tmp_path).is_annotator("dee")


def test_help_stays_light() -> None:
    code = (
        "import sys, alignbot.cli.main; "
        "print(sorted(m for m in ('fastapi', 'uvicorn', 'starlette') if m in sys.modules))"
    )
    out = subprocess.run(
        [sys.executable, "-c", code], capture_output=True, text=True, check=True
    ).stdout
    assert out.strip() == "[]"
    result = runner.invoke(app, ["serve", "--help"])
    assert result.exit_code == 0 and "--port" in result.output


def test_serve_answers_on_the_port_it_was_given(tmp_path: Path) -> None:
    import socket
    import time
    import urllib.error
    import urllib.request

    with socket.socket() as probe:
        probe.bind(("127.0.0.1", 0))
        port = probe.getsockname()[1]
    command = [
        sys.executable,
        "-m",
        "alignbot.cli.main",
        "--home",
        str(tmp_path),
        "serve",
        "--port",
        str(port),
    ]
    server = subprocess.Popen(command, stdout=subprocess.PIPE, stderr=subprocess.STDOUT)
    try:
        deadline, page = time.monotonic() + 30, ""
        while time.monotonic() < deadline and server.poll() is None:
            try:
                with urllib.request.urlopen(f"http://127.0.0.1:{port}/login", timeout=2) as r:
                    page = r.read().decode()
                break
            except (urllib.error.URLError, ConnectionError):
                time.sleep(0.1)
        assert "Sign in" in page
        try:
            urllib.request.urlopen(f"http://127.0.0.1:{port}/api/history", timeout=2)
            raise AssertionError("the API answered without a session")
        except urllib.error.HTTPError as error:
            assert error.code == 401
    finally:
        server.terminate()
        output = server.communicate(timeout=10)[0].decode()
    assert (tmp_path / "web" / "secret").exists()
    assert (tmp_path / "web" / "secret").read_text().strip() not in output
