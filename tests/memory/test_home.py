"""The data home: explicit value, then ALIGNBOT_HOME, then ~/.alignbot."""

from __future__ import annotations

from pathlib import Path

import pytest

from alignbot.errors import InputError
from alignbot.memory.home import resolve_home


def test_explicit_value_wins_and_is_created(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    monkeypatch.setenv("ALIGNBOT_HOME", str(tmp_path / "env"))
    home = resolve_home(tmp_path / "a" / "b")
    assert home == (tmp_path / "a" / "b").resolve() and home.is_dir()
    assert not (tmp_path / "env").exists()


def test_env_then_default(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setenv("HOME", str(tmp_path))
    monkeypatch.setenv("ALIGNBOT_HOME", "~/from-env")
    assert resolve_home(None) == (tmp_path / "from-env").resolve()
    monkeypatch.setenv("ALIGNBOT_HOME", "  ")  # set but empty: refused, like --home ''
    with pytest.raises(InputError, match="ALIGNBOT_HOME is empty"):
        resolve_home(None)
    monkeypatch.delenv("ALIGNBOT_HOME")
    assert resolve_home("") == (tmp_path / ".alignbot").resolve()
    assert resolve_home("~/explicit") == (tmp_path / "explicit").resolve()


def test_a_file_is_not_a_home(tmp_path: Path) -> None:
    target = tmp_path / "file"
    target.write_text("x")
    with pytest.raises(InputError, match="is a file, not a folder") as info:
        resolve_home(target)
    assert "\n" not in str(info.value)


def test_new_home_and_database_are_private(tmp_path: Path) -> None:
    import stat

    from alignbot.memory.store import Store

    home = tmp_path / "private-home"
    with Store.open(home):
        pass
    assert stat.S_IMODE(home.stat().st_mode) == 0o700
    assert stat.S_IMODE((home / "alignbot.db").stat().st_mode) == 0o600
