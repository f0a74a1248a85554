"""probe11e H7 (bench): a method named twice in --methods is refused, not run twice."""

from __future__ import annotations

from pathlib import Path

from typer.testing import CliRunner

from alignbot.cli.main import app
from alignbot.errors import InputError


def test_h7_a_method_named_twice_is_refused(tmp_path: Path) -> None:
    args = ["--home", str(tmp_path / "h"), "bench", "--out", str(tmp_path / "b")]
    args += ["--methods", "alignbot, alignbot", "--repetitions", "1"]
    result = CliRunner().invoke(app, args)
    assert isinstance(result.exception, InputError), result.output
    assert str(result.exception) == "--methods names alignbot twice: give each method once"
