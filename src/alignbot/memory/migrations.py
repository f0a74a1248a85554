"""Numbered, recorded schema migrations for the SQLite store.

Each migration runs in its own ``BEGIN IMMEDIATE`` transaction together with the row that records
it in ``schema_migrations``, so a crash leaves the schema at a whole version. Re-opening applies
nothing; a second process racing to migrate waits for the lock and then finds the work done.
Add a migration by appending to ``MIGRATIONS`` with the next version number; never edit one that
has shipped.
"""

from __future__ import annotations

import logging
import sqlite3
from dataclasses import dataclass
from datetime import UTC, datetime

from alignbot.errors import InputError

log = logging.getLogger(__name__)


@dataclass(frozen=True)
class Migration:
    version: int
    name: str
    sql: str


_SCHEMA_V1 = """
CREATE TABLE members (
    name          TEXT PRIMARY KEY,
    password_hash TEXT,
    household     TEXT NOT NULL DEFAULT 'default',
    created_at    TEXT NOT NULL
);
CREATE INDEX members_household ON members (household);

CREATE TABLE images (
    hash       TEXT PRIMARY KEY,
    suffix     TEXT NOT NULL,
    size       INTEGER NOT NULL,
    created_at TEXT NOT NULL
);

-- turn_id and superseded_by are soft links (no foreign key): a reminder may name a turn or a
-- reminder of another store it was imported from; supersede() checks ids itself.
CREATE TABLE reminders (
    id              TEXT PRIMARY KEY,
    user            TEXT NOT NULL REFERENCES members (name),
    text            TEXT NOT NULL,
    kind            TEXT NOT NULL,
    cue             TEXT NOT NULL DEFAULT '',
    constraint_json TEXT,
    task            TEXT,
    turn_id         TEXT,
    created_at      TEXT NOT NULL,
    superseded_by   TEXT,
    shared          INTEGER NOT NULL DEFAULT 0
);
CREATE INDEX reminders_user ON reminders (user, created_at);
CREATE INDEX reminders_shared ON reminders (shared, user) WHERE shared = 1;

CREATE TABLE dialogues (
    id              TEXT PRIMARY KEY,
    user            TEXT NOT NULL REFERENCES members (name),
    task            TEXT NOT NULL,
    scene_json      TEXT,
    image_hash      TEXT REFERENCES images (hash),
    status          TEXT NOT NULL DEFAULT 'open'
                    CHECK (status IN ('open', 'approved', 'abandoned')),
    final_plan_json TEXT NOT NULL DEFAULT '[]',
    case_ids_json   TEXT NOT NULL DEFAULT '[]',
    created_at      TEXT NOT NULL
);
CREATE INDEX dialogues_user ON dialogues (user, status, created_at);
CREATE INDEX dialogues_created ON dialogues (created_at);

CREATE TABLE turns (
    id          TEXT PRIMARY KEY,
    dialogue_id TEXT NOT NULL REFERENCES dialogues (id),
    idx         INTEGER NOT NULL,
    role        TEXT NOT NULL CHECK (role IN ('robot', 'user')),
    text        TEXT NOT NULL DEFAULT '',
    plan_json   TEXT NOT NULL DEFAULT '[]',
    cues_json   TEXT NOT NULL DEFAULT '[]',
    approved    INTEGER,
    created_at  TEXT NOT NULL,
    UNIQUE (dialogue_id, idx)
);

CREATE TABLE cases (
    id         TEXT PRIMARY KEY,
    user       TEXT NOT NULL REFERENCES members (name),
    task       TEXT NOT NULL,
    plan_json  TEXT NOT NULL,
    scene      TEXT,
    priority   REAL NOT NULL,
    gradient   REAL NOT NULL,
    use_count  INTEGER NOT NULL,
    shared     INTEGER NOT NULL DEFAULT 0,
    created_at TEXT NOT NULL
);
CREATE INDEX cases_user ON cases (user, created_at);
CREATE INDEX cases_shared ON cases (shared, user) WHERE shared = 1;

-- monotonically increasing counters (case_revision), bumped in the writing transaction
CREATE TABLE counters (
    name  TEXT PRIMARY KEY,
    value INTEGER NOT NULL
);
INSERT INTO counters (name, value) VALUES ('case_revision', 0);

-- one row per imported authors' record (stable content hash), written in the same transaction
-- as what the record produced, so re-importing a file skips what is already there
CREATE TABLE record_imports (
    hash          TEXT PRIMARY KEY,
    kind          TEXT NOT NULL,
    source        TEXT NOT NULL,
    dialogue_id   TEXT REFERENCES dialogues (id),
    produced_json TEXT NOT NULL DEFAULT '{}',
    imported_at   TEXT NOT NULL
);
"""

# issue 9: a reading's confidence, whether it is enforced (an unsure reading waits for the
# member's yes), and the first reading of the sentence it came from (one row per reading)
_READINGS_V2 = """
ALTER TABLE reminders ADD COLUMN confidence REAL;
ALTER TABLE reminders ADD COLUMN confirmed INTEGER NOT NULL DEFAULT 1;
ALTER TABLE reminders ADD COLUMN part_of TEXT;
"""

# issue 10: members known to be children (nothing hazardous is handed to them)
_CHILDREN_V3 = """
ALTER TABLE members ADD COLUMN child INTEGER NOT NULL DEFAULT 0;
"""

# issue 10: what the safety layer would not do for a plan turn (approval asks the member first)
_TURN_REFUSALS_V4 = """
ALTER TABLE turns ADD COLUMN refused_json TEXT NOT NULL DEFAULT '[]';
"""

MIGRATIONS: tuple[Migration, ...] = (
    Migration(1, "initial schema", _SCHEMA_V1),
    Migration(2, "reminder readings: confidence, confirmed, part_of", _READINGS_V2),
    Migration(3, "members: child", _CHILDREN_V3),
    Migration(4, "turns: safety refusals", _TURN_REFUSALS_V4),
)

LATEST_VERSION = MIGRATIONS[-1].version

_BOOKKEEPING = """
CREATE TABLE IF NOT EXISTS schema_migrations (
    version    INTEGER PRIMARY KEY,
    name       TEXT NOT NULL,
    applied_at TEXT NOT NULL
)
"""


def split_statements(script: str) -> list[str]:
    """Split a SQL script into whole statements (trigger bodies and quoted ``;`` kept intact)."""
    statements: list[str] = []
    buffer = ""
    for piece in script.split(";"):
        buffer += piece + ";"
        if sqlite3.complete_statement(buffer):
            if buffer.strip(" \t\r\n;"):
                statements.append(buffer.strip())
            buffer = ""
    if buffer.strip(" \t\r\n;"):
        statements.append(buffer.strip())
    return statements


def applied_versions(conn: sqlite3.Connection) -> list[int]:
    rows = conn.execute("SELECT version FROM schema_migrations ORDER BY version").fetchall()
    return [int(row[0]) for row in rows]


def schema_version(conn: sqlite3.Connection) -> int:
    versions = applied_versions(conn)
    return versions[-1] if versions else 0


def _apply_one(conn: sqlite3.Connection, migration: Migration) -> bool:
    """Apply ``migration`` in its own transaction; False when another process already did."""
    conn.execute("BEGIN IMMEDIATE")
    try:
        done = conn.execute(
            "SELECT 1 FROM schema_migrations WHERE version = ?", (migration.version,)
        ).fetchone()
        if done:
            conn.execute("ROLLBACK")
            return False
        for statement in split_statements(migration.sql):
            conn.execute(statement)
        conn.execute(
            "INSERT INTO schema_migrations (version, name, applied_at) VALUES (?, ?, ?)",
            (migration.version, migration.name, datetime.now(UTC).isoformat()),
        )
        conn.execute("COMMIT")
    except BaseException:
        if conn.in_transaction:
            conn.execute("ROLLBACK")
        raise
    return True


# the tables every alignbot schema from version 1 on has (a dropped one makes the store unusable)
TABLES = (
    "members",
    "images",
    "reminders",
    "dialogues",
    "turns",
    "cases",
    "counters",
    "record_imports",
)


def _tables(conn: sqlite3.Connection) -> set[str]:
    rows = conn.execute(
        "SELECT name FROM sqlite_master WHERE type = 'table' AND name NOT LIKE 'sqlite_%'"
    ).fetchall()
    return {str(row[0]) for row in rows}


def _check_ours(conn: sqlite3.Connection, migrations: tuple[Migration, ...], label: str) -> None:
    """Refuse a database that is not alignbot's: one with tables but no ``schema_migrations``
    (every alignbot store has it from its first opening), or whose recorded migrations are not
    ours. Alignbot's own homes are recognised by that table, so they open as before."""
    tables = _tables(conn)
    if not tables:
        return  # a new, empty file: it becomes a store
    if "schema_migrations" not in tables:
        shown = ", ".join(sorted(tables)[:5])
        raise InputError(
            f"{label} is another SQLite database (tables {shown}), not alignbot's: "
            "use another --home, or move that file away"
        )
    ours = {m.version: m.name for m in migrations}
    try:
        rows = conn.execute("SELECT version, name FROM schema_migrations").fetchall()
    except sqlite3.DatabaseError as exc:
        raise InputError(f"{label} is not a usable alignbot database ({exc})") from exc
    for version, name in rows:
        if version in ours and ours[version] != name:
            raise InputError(
                f"{label} records migration {version} as {name!r}, which is not alignbot's: "
                "use another --home"
            )


def check_tables(conn: sqlite3.Connection, where: str = "") -> None:
    """After migrating: every table of the schema is there, else one line naming the missing."""
    if schema_version(conn) < 1:
        return
    missing = [name for name in TABLES if name not in _tables(conn)]
    if missing:
        label = where or "the database"
        raise InputError(
            f"{label} is not a usable alignbot database (missing table {', '.join(missing)}): "
            "restore it from a backup, or use another --home"
        )


def migrate(
    conn: sqlite3.Connection, migrations: tuple[Migration, ...] = MIGRATIONS, *, where: str = ""
) -> list[int]:
    """Bring the schema up to date; the versions applied now. ``conn`` must be in autocommit."""
    label = f"the database {where}" if where else "the database"
    _check_ours(conn, migrations, label)
    conn.execute(_BOOKKEEPING)
    latest = migrations[-1].version if migrations else 0
    current = schema_version(conn)
    if current > latest:
        raise InputError(
            f"{label} has schema version {current}, newer than this alignbot "
            f"(version {latest}): upgrade alignbot or use another --home"
        )
    done = set(applied_versions(conn))
    applied: list[int] = []
    for migration in sorted(migrations, key=lambda m: m.version):
        if migration.version in done:
            continue
        if _apply_one(conn, migration):
            log.info("applied migration %d (%s)", migration.version, migration.name)
            applied.append(migration.version)
    if migrations is MIGRATIONS:
        check_tables(conn, label)
    return applied
