"""``alignbot import``: a file that is not a record file fails, with the reason per record."""

from __future__ import annotations

import json
from pathlib import Path

from typer.testing import CliRunner

from alignbot.cli.main import app

DATA = Path(__file__).resolve().parents[1] / "memory" / "data"


def _import(tmp_path: Path, *args: str) -> tuple[int, str, str]:
    result = CliRunner().invoke(app, ["--home", str(tmp_path / "home"), "import", *args])
    return result.exit_code, result.stdout, result.stderr


def test_wrong_file_exits_non_zero_and_says_why(tmp_path: Path) -> None:
    wrong = tmp_path / "wrong.jsonl"
    wrong.write_text('{"a": 1}\n', encoding="utf-8")
    code, out, err = _import(tmp_path, str(wrong))
    assert code == 1
    assert "imported 0 dialogues" in out and "1 records refused" in out
    assert "record 1: no user name" in err


def test_record_files_import_and_exit_zero(tmp_path: Path) -> None:
    code, out, _ = _import(tmp_path, str(DATA / "corrections.json"), "--json")
    assert code == 0, out
    assert json.loads(out)[0]["errors"] == []
