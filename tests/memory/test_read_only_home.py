"""A data home the file system will not let us write: reads work, writes are one line (probe
11f J1, J2, J4, J9)."""

from __future__ import annotations

import errno
import os
import stat
from pathlib import Path
from typing import Any

import pytest

from alignbot.errors import InputError, ReadOnlyHome
from alignbot.memory import store as store_module
from alignbot.memory.store import Store


@pytest.fixture
def home(tmp_path: Path) -> Path:
    home = tmp_path / "home"
    with Store.open(home) as store:
        store.start_dialogue("bob", "boil water")
    return home


def _as_read_only(monkeypatch: pytest.MonkeyPatch) -> None:
    real_open = os.open

    def read_only(path: Any, flags: int, mode: int = 0o777) -> int:
        if str(path).endswith(".setup.lock"):
            raise OSError(errno.EROFS, "Read-only file system", str(path))
        return real_open(path, flags, mode)

    monkeypatch.setattr(store_module.os, "open", read_only)


def test_a_lock_file_that_cannot_be_written_still_lets_the_home_be_read(
    home: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    _as_read_only(monkeypatch)
    with Store.open(home) as store:
        assert [d.task for d in store.dialogues()] == ["boil water"]


def test_a_lock_that_is_a_folder_is_one_line(tmp_path: Path) -> None:
    home = tmp_path / "home"
    (home / ".setup.lock").mkdir(parents=True)
    with pytest.raises(InputError, match="is a folder"):
        Store.open(home)


def test_a_write_to_a_read_only_database_is_one_line_and_reads_still_work(home: Path) -> None:
    with Store.open(home) as store:
        store.connection.execute("PRAGMA query_only = ON")  # SQLite's own "readonly database" error
        with pytest.raises(ReadOnlyHome, match="read-only"):
            store.start_dialogue("bob", "make tea")
        assert [d.task for d in store.dialogues("bob")] == ["boil water"]


def test_the_lock_file_and_folders_are_private(home: Path) -> None:
    mode = stat.S_IMODE((home / ".setup.lock").stat().st_mode)
    assert mode == 0o600


def test_a_read_only_home_shows_what_sits_in_the_write_ahead_log(
    home: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    # probe11h L1: a crash leaves the last changes in alignbot.db-wal, never checkpointed
    writer = Store.open(home)
    writer.connection.execute("PRAGMA wal_autocheckpoint = 0")
    writer.start_dialogue("bob", "make tea")
    assert (home / "alignbot.db-wal").stat().st_size > 0
    _as_read_only(monkeypatch)
    with Store.open(home) as store:
        assert sorted(d.task for d in store.dialogues()) == ["boil water", "make tea"]
    writer.close()


def test_a_log_that_cannot_be_read_is_said_not_hidden(
    home: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    writer = Store.open(home)
    writer.connection.execute("PRAGMA wal_autocheckpoint = 0")
    writer.start_dialogue("bob", "make tea")
    _as_read_only(monkeypatch)
    real_connect = store_module.sqlite3.connect

    def no_shared_memory(*args: Any, **kwargs: Any) -> Any:
        where = str(args[0])
        if where.startswith("file:") and "immutable" not in where:  # no -shm on a read-only mount
            raise store_module.sqlite3.OperationalError("unable to open database file")
        return real_connect(*args, **kwargs)

    monkeypatch.setattr(store_module.sqlite3, "connect", no_shared_memory)
    with pytest.raises(ReadOnlyHome, match=r"latest changes sit in alignbot\.db-wal"):
        Store.open(home)
    writer.close()
