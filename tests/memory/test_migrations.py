"""Migrations: numbered, recorded, each in its own transaction, idempotent on re-open."""

from __future__ import annotations

import sqlite3
import threading
from pathlib import Path

import pytest

from alignbot.errors import InputError
from alignbot.memory.migrations import (
    LATEST_VERSION,
    MIGRATIONS,
    Migration,
    migrate,
    schema_version,
    split_statements,
)
from alignbot.memory.store import Store


def _rows(path: Path) -> list[tuple[int, str, str]]:
    with sqlite3.connect(path) as conn:
        return conn.execute("SELECT version, name, applied_at FROM schema_migrations").fetchall()


def test_migrations_recorded_and_reopen_is_idempotent(home: Path) -> None:
    with Store.open(home) as store:
        assert schema_version(store.connection) == LATEST_VERSION
        path = store.path
    first = _rows(path)
    assert [row[:2] for row in first] == [(m.version, m.name) for m in MIGRATIONS]
    assert all(row[2] for row in first)
    with Store.open(home) as store:
        assert migrate(store.connection) == []
    assert _rows(path) == first  # nothing re-applied, applied_at unchanged


def test_migrations_apply_in_order_and_a_failing_one_rolls_back(tmp_path: Path) -> None:
    conn = sqlite3.connect(tmp_path / "x.db", isolation_level=None)
    good = Migration(1, "one", "CREATE TABLE a (x INTEGER); INSERT INTO a VALUES (1);")
    bad = Migration(2, "two", "CREATE TABLE b (y INTEGER); INSERT INTO nowhere VALUES (1);")
    with pytest.raises(sqlite3.OperationalError):
        migrate(conn, (good, bad))
    assert schema_version(conn) == 1
    tables = {row[0] for row in conn.execute("SELECT name FROM sqlite_master WHERE type='table'")}
    assert "a" in tables and "b" not in tables  # migration 2 left nothing behind
    fixed = Migration(2, "two", "CREATE TABLE b (y INTEGER);")
    third = Migration(3, "three", "INSERT INTO b VALUES (7);")
    assert migrate(conn, (third, good, fixed)) == [2, 3]
    assert conn.execute("SELECT y FROM b").fetchall() == [(7,)]


def test_newer_database_is_refused(home: Path) -> None:
    with Store.open(home) as store:
        path = store.path
    with sqlite3.connect(path) as conn:
        conn.execute(
            "INSERT INTO schema_migrations VALUES (?, 'from the future', '2030-01-01')",
            (LATEST_VERSION + 1,),
        )
    with pytest.raises(InputError, match="newer than this alignbot") as info:
        Store.open(home)
    assert "upgrade alignbot" in str(info.value) and "\n" not in str(info.value)


def test_not_a_database_is_an_input_error(home: Path) -> None:
    home.mkdir(parents=True)
    (home / "alignbot.db").write_bytes(b"this is not sqlite" * 100)
    with pytest.raises(InputError, match="not a usable alignbot database"):
        Store.open(home)


def test_split_statements_keeps_trigger_bodies_and_quoted_semicolons() -> None:
    script = """
    CREATE TABLE t (x TEXT);
    INSERT INTO t VALUES ('a;b');
    CREATE TRIGGER tr AFTER INSERT ON t BEGIN UPDATE t SET x = x || ';'; END;
    """
    statements = split_statements(script)
    assert len(statements) == 3
    assert "'a;b'" in statements[1] and statements[2].endswith("END;")


def test_concurrent_first_opens_migrate_once(home: Path) -> None:
    errors: list[BaseException] = []

    def open_and_write(n: int) -> None:
        try:
            with Store.open(home) as store:
                store.add_member(f"member{n}")
        except BaseException as exc:  # collected for the assertion below
            errors.append(exc)

    threads = [threading.Thread(target=open_and_write, args=(n,)) for n in range(6)]
    for thread in threads:
        thread.start()
    for thread in threads:
        thread.join()
    assert errors == []
    # every migration recorded exactly once, however many openers raced
    applied = [row[0] for row in _rows(home.resolve() / "alignbot.db")]
    assert applied == [m.version for m in MIGRATIONS]
    with Store.open(home) as store:
        assert len(store.members()) == 6
