"""The installed console script: exit codes and one-line errors, as a shell user sees them."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path


def run(*args: str, home: Path) -> subprocess.CompletedProcess[str]:
    return subprocess.run(
        [sys.executable, "-m", "alignbot.cli.main", "--home", str(home), *args],
        capture_output=True,
        text=True,
        timeout=60,
    )


def test_help(tmp_path: Path) -> None:
    result = run("--help", home=tmp_path)
    assert result.returncode == 0 and "plan" in result.stdout


def test_user_error_is_one_line_without_traceback(tmp_path: Path) -> None:
    result = run(
        "plan",
        "--user",
        "bob",
        "--task",
        "x",
        "--scene",
        str(tmp_path / "nope.json"),
        home=tmp_path,
    )
    assert result.returncode == 2
    assert result.stderr.strip().count("\n") == 0
    assert "Traceback" not in result.stderr and "does not exist" in result.stderr


def test_approve_without_dialogue(tmp_path: Path) -> None:
    result = run("approve", "--user", "nobody", home=tmp_path)
    assert result.returncode == 2 and "has no open dialogue" in result.stderr
