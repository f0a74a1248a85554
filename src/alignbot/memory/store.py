"""The household's memory: reminders, dialogues and their turns, cases, members, in SQLite.

One file, ``HOME/alignbot.db``, in WAL mode with foreign keys on, plus content-addressed image
files under ``HOME/images``. Every write runs in one ``BEGIN IMMEDIATE`` transaction (nested
writes become savepoints), so a crash mid-write loses nothing committed before and leaves no half
record. Models go in and come back as the pydantic models of ``alignbot.types``; nested parts
(plans, cues, constraints, scenes) are JSON columns. Users are referenced by name and created on
first use (household ``default``). Timestamps are stored as UTC ISO text (a naive datetime is
taken as UTC), which sorts in time order.
"""

from __future__ import annotations

import errno
import logging
import math
import os
import sqlite3
import time
from collections.abc import Iterable, Iterator, Sequence
from contextlib import contextmanager
from datetime import datetime
from pathlib import Path
from types import TracebackType
from typing import Any, Self, cast
from urllib.parse import quote

from alignbot.errors import AlignbotError, InputError, ReadOnlyHome
from alignbot.inputs import check_utf8, identifier, mode_kind
from alignbot.memory import codec
from alignbot.memory.codec import Member, new_id
from alignbot.memory.home import make_private, resolve_home
from alignbot.memory.images import ImageStore
from alignbot.memory.migrations import LATEST_VERSION, migrate, schema_version
from alignbot.types import (
    Action,
    Case,
    Cue,
    Dialogue,
    Reminder,
    SafetyRefusal,
    Scene,
    Turn,
    TurnRole,
    utc_now,
)

__all__ = ["Member", "Store", "new_id"]

log = logging.getLogger(__name__)

DB_NAME = "alignbot.db"
IMAGES_DIR = "images"
DIALOGUE_STATUSES = ("open", "approved", "abandoned")
# the names of the household of the member bound to the one ``?`` (unknown member: 'default')
_HOUSEHOLD = (
    "SELECT name FROM members WHERE household = "
    "COALESCE((SELECT household FROM members WHERE name = ?), 'default')"
)


def _clean_user(name: str) -> str:
    """A member name through the one input path (``inputs.identifier``)."""
    if isinstance(name, str) and not name.strip():
        raise InputError("the user name is empty: pass --user NAME")
    return identifier(name, "the user name")


_READ_ONLY = (errno.EROFS, errno.EACCES, errno.EPERM)


@contextmanager
def _setup_lock(home: Path) -> Iterator[bool]:
    """One opener at a time sets up a data home (WAL switch, migrations), across processes:
    SQLite reports such races as "locked" without waiting. A home we may not write to has
    nothing to set up: it is opened without the lock, for reading."""
    import fcntl

    path = home / ".setup.lock"
    try:
        fd = os.open(path, os.O_WRONLY | os.O_CREAT | os.O_APPEND, 0o600)
    except IsADirectoryError as exc:
        raise InputError(f"{path} is a folder, not the store's lock file: remove it") from exc
    except OSError as exc:
        if exc.errno not in _READ_ONLY:
            raise InputError(f"cannot open {path} ({exc.strerror or exc})") from exc
        yield False
        return
    with os.fdopen(fd, "a") as handle:
        fcntl.flock(handle, fcntl.LOCK_EX)
        try:
            yield True
        finally:
            fcntl.flock(handle, fcntl.LOCK_UN)


def _is_read_only(exc: sqlite3.Error) -> bool:
    return "readonly" in str(exc) or "read-only" in str(exc)


def _is_busy(exc: sqlite3.OperationalError) -> bool:
    return "locked" in str(exc) or "busy" in str(exc)


class Store:
    """The SQLite store under a data home. Use ``with Store.open(home) as store:``."""

    def __init__(
        self, home: Path, *, busy_timeout_ms: int = 10_000, check_same_thread: bool = True
    ) -> None:
        """Open the store of ``home``; ``check_same_thread=False`` lets a caller that serialises
        access itself (a web app's lock) use the store from several threads."""
        self.home = Path(home)
        self.path = self.home / DB_NAME
        self.images = ImageStore(self.home / IMAGES_DIR)
        self._depth = 0
        try:
            self._conn = sqlite3.connect(
                self.path,
                isolation_level=None,
                timeout=busy_timeout_ms / 1000,
                check_same_thread=check_same_thread,
            )
        except sqlite3.Error as exc:
            if self.path.exists() and not self.path.is_file():  # a folder where the file goes
                kind = mode_kind(self.path.stat().st_mode)
                raise InputError(f"the store {self.path} is {kind}, not a database file") from exc
            raise InputError(f"cannot open the store {self.path} ({exc})") from exc
        self._conn.row_factory = sqlite3.Row
        try:
            with _setup_lock(self.home) as writable:
                if writable:
                    self._configure(busy_timeout_ms)
                    migrate(self._conn, where=str(self.path))
                else:
                    self._reopen_read_only(check_same_thread)
            for suffix in ("", "-wal", "-shm"):
                make_private(Path(f"{self.path}{suffix}"), 0o600)
        except sqlite3.DatabaseError as exc:
            self._conn.close()
            if _is_read_only(exc):
                raise self._read_only() from exc
            raise InputError(f"{self.path} is not a usable alignbot database ({exc})") from exc
        except BaseException:
            self._conn.close()
            raise

    def _reopen_read_only(self, check_same_thread: bool) -> None:
        """A home on a read-only file system, read as it is: read-only with its write-ahead log
        (what the last session committed may sit there, never checkpointed after a crash), or,
        where SQLite cannot read the log there, immutable, and only when there is no log to
        miss; every write is then refused in one line."""
        self._conn.close()
        path = quote(str(self.path))
        conn = self._connect_read_only(f"file:{path}?mode=ro", check_same_thread)
        if conn is None:
            wal = Path(f"{self.path}-wal")
            if wal.exists() and wal.stat().st_size > 0:
                raise ReadOnlyHome(
                    f"the data home {self.home} is read-only and its latest changes sit in "
                    f"{wal.name}, which SQLite cannot read there: make it writable once (the "
                    "changes are folded in), then it can be read-only again"
                )
            conn = self._connect_read_only(f"file:{path}?mode=ro&immutable=1", check_same_thread)
        if conn is None:
            raise self._read_only()
        self._conn = conn
        if schema_version(self._conn) != LATEST_VERSION:
            raise ReadOnlyHome(
                f"the data home {self.home} is read-only and its store needs an upgrade: "
                "make it writable once, then it can be read-only again"
            )

    @staticmethod
    def _connect_read_only(uri: str, check_same_thread: bool) -> sqlite3.Connection | None:
        """A read-only connection that can read the database (None where SQLite cannot)."""
        try:
            conn = sqlite3.connect(
                uri, uri=True, isolation_level=None, check_same_thread=check_same_thread
            )
            conn.execute("SELECT count(*) FROM sqlite_master").fetchone()
        except sqlite3.Error:
            return None
        conn.row_factory = sqlite3.Row
        return conn

    @classmethod
    def open(cls, home: str | Path | None = None, **options: Any) -> Self:
        """Open (creating and migrating if needed) the store of a data home."""
        return cls(resolve_home(home), **options)

    def _enter_wal(self, busy_timeout_ms: int) -> str:
        """Switch to WAL. SQLite answers "locked" at once, without the busy handler, while
        another connection is setting up the same new file: wait and try again."""
        deadline = time.monotonic() + busy_timeout_ms / 1000
        while True:
            try:
                return str(self._conn.execute("PRAGMA journal_mode = WAL").fetchone()[0])
            except sqlite3.OperationalError as exc:
                if not _is_busy(exc) or time.monotonic() > deadline:
                    raise
                time.sleep(0.02)

    def _configure(self, busy_timeout_ms: int) -> None:
        conn = self._conn
        conn.execute(f"PRAGMA busy_timeout = {int(busy_timeout_ms)}")
        mode = self._enter_wal(busy_timeout_ms)
        if str(mode).lower() != "wal":
            log.warning("journal mode is %s, not WAL, for %s", mode, self.path)
        conn.execute("PRAGMA foreign_keys = ON")
        # FULL: a commit survives a power cut too, not only a crash of this process
        conn.execute("PRAGMA synchronous = FULL")

    # -- lifecycle and transactions ----------------------------------------------------------

    def close(self) -> None:
        self._conn.close()

    def __enter__(self) -> Self:
        return self

    def __exit__(
        self, kind: type[BaseException] | None, exc: BaseException | None, tb: TracebackType | None
    ) -> None:
        self.close()

    @property
    def connection(self) -> sqlite3.Connection:
        """The raw connection, for read-only inspection (PRAGMAs, ad-hoc queries)."""
        return self._conn

    @contextmanager
    def transaction(self) -> Iterator[sqlite3.Connection]:
        """One write transaction; nested uses are savepoints that roll back on their own."""
        conn, depth = self._conn, self._depth
        try:
            conn.execute("BEGIN IMMEDIATE" if depth == 0 else f"SAVEPOINT sp{depth}")
        except sqlite3.OperationalError as exc:
            if _is_busy(exc):
                raise AlignbotError(f"{self.path} is busy (another writer): retry") from exc
            if _is_read_only(exc):
                raise self._read_only() from exc
            raise
        self._depth += 1
        try:
            yield conn
        except BaseException as exc:
            self._depth = depth
            if depth == 0:
                if conn.in_transaction:
                    conn.execute("ROLLBACK")
            elif conn.in_transaction:  # SQLite may already have rolled everything back
                conn.execute(f"ROLLBACK TO sp{depth}")
                conn.execute(f"RELEASE sp{depth}")
            if isinstance(exc, sqlite3.OperationalError) and _is_read_only(exc):
                raise self._read_only() from exc
            raise
        self._depth = depth
        try:
            conn.execute("COMMIT" if depth == 0 else f"RELEASE sp{depth}")
        except sqlite3.Error:
            if depth == 0 and conn.in_transaction:
                conn.execute("ROLLBACK")
            raise

    def _read_only(self) -> ReadOnlyHome:
        return ReadOnlyHome.of(self.home)

    def user_name(self, name: str) -> str:
        """The stored name of the member ``name`` means (see ``_user_name``)."""
        return self._user_name(name)

    def _user_name(self, name: str) -> str:
        """The stored name of the member ``name`` means: names differing only by case are one
        member (``BOB`` is ``bob``); an exact match wins, so older homes that hold both keep
        working. A new name is returned cleaned."""
        name = _clean_user(name)
        conn = self._conn
        if conn.execute("SELECT 1 FROM members WHERE name = ?", (name,)).fetchone():
            return name
        folded = name.casefold()
        rows = conn.execute("SELECT name FROM members WHERE lower(name) = lower(?)", (name,))
        matches = [row["name"] for row in rows if row["name"].casefold() == folded]
        if not matches and not name.isascii():  # lower() in SQLite folds ASCII only
            rows = conn.execute("SELECT name FROM members")
            matches = [row["name"] for row in rows if row["name"].casefold() == folded]
        return min(matches) if matches else name

    def _ensure_member(self, conn: sqlite3.Connection, name: str) -> str:
        name = self._user_name(name)
        conn.execute(
            "INSERT OR IGNORE INTO members (name, household, created_at) VALUES (?, 'default', ?)",
            (name, codec.ts(utc_now())),
        )
        return name

    # -- members -----------------------------------------------------------------------------

    def add_member(
        self, name: str, password_hash: str | None = None, household: str = "default"
    ) -> Member:
        """Add a member, or claim one created implicitly (no password yet)."""
        name, household = self._user_name(name), identifier(household, "the household")
        with self.transaction() as conn:
            sql = "SELECT password_hash FROM members WHERE name = ?"
            row = conn.execute(sql, (name,)).fetchone()
            if row is None:
                conn.execute(
                    "INSERT INTO members (name, password_hash, household, created_at) "
                    "VALUES (?, ?, ?, ?)",
                    (name, password_hash, household, codec.ts(utc_now())),
                )
            elif row["password_hash"] is not None:
                raise InputError(f"member '{name}' already exists: choose another name")
            else:
                conn.execute(
                    "UPDATE members SET password_hash = ?, household = ? WHERE name = ?",
                    (password_hash, household, name),
                )
        member = self.member(name)
        assert member is not None
        return member

    def set_password(self, name: str, password_hash: str | None) -> None:
        name = self._user_name(name)
        with self.transaction() as conn:
            cursor = conn.execute(
                "UPDATE members SET password_hash = ? WHERE name = ?", (password_hash, name)
            )
            if cursor.rowcount == 0:
                raise InputError(f"no member '{name}'")

    def set_child(self, name: str, child: bool) -> Member:
        """Mark a member as a child (or not); a name not seen yet becomes a member."""
        with self.transaction() as conn:
            name = self._ensure_member(conn, name)
            conn.execute("UPDATE members SET child = ? WHERE name = ?", (int(child), name))
        member = self.member(name)
        assert member is not None
        return member

    def children(self, user: str) -> list[str]:
        """The members of ``user``'s household marked as children."""
        sql = (
            "SELECT name FROM members WHERE child = 1 AND household = COALESCE("
            "(SELECT household FROM members WHERE name = ?), 'default') ORDER BY name"
        )
        try:
            user = self._user_name(user)
        except InputError:
            return []
        return [str(row[0]) for row in self._conn.execute(sql, (user,))]

    def member(self, name: str) -> Member | None:
        """The member ``name`` means (case aside, see ``_user_name``); None for no such member
        or a name no member can have."""
        try:
            name = self._user_name(name)
        except InputError:
            return None
        row = self._conn.execute("SELECT * FROM members WHERE name = ?", (name,)).fetchone()
        return codec.member_from_row(row) if row else None

    def members(self, household: str | None = None) -> list[Member]:
        sql, args = "SELECT * FROM members", []
        if household is not None:
            check_utf8(household, "the household")
            sql, args = sql + " WHERE household = ?", [household]
        rows = self._conn.execute(sql + " ORDER BY name", args).fetchall()
        return [codec.member_from_row(row) for row in rows]

    # -- images ------------------------------------------------------------------------------

    def put_image(self, source: str | Path | bytes) -> str:
        """Store an image file (or bytes) once by content hash; the hash."""
        stored = self.images.put(source)
        with self.transaction() as conn:
            self._record_image(conn, stored.hash, stored.suffix, stored.size)
        return stored.hash

    def _record_image(self, conn: sqlite3.Connection, digest: str, suffix: str, size: int) -> None:
        conn.execute(
            "INSERT OR IGNORE INTO images (hash, suffix, size, created_at) VALUES (?, ?, ?, ?)",
            (digest, suffix, size, codec.ts(utc_now())),
        )

    def image_path(self, digest: str) -> Path:
        return self.images.image_path(digest)

    # -- reminders ---------------------------------------------------------------------------

    def add_reminder(self, reminder: Reminder) -> Reminder:
        """Store a reminder (a new id is made when ``reminder.id`` is empty); the stored one."""
        stored = reminder.model_copy(
            update={"id": reminder.id or new_id("r"), "user": self._user_name(reminder.user)}
        )
        with self.transaction() as conn:
            self._ensure_member(conn, stored.user)
            try:
                conn.execute(codec.INSERT_REMINDER, codec.reminder_row(stored))
            except sqlite3.IntegrityError as exc:
                raise InputError(f"reminder id '{stored.id}' already exists") from exc
        return stored

    def reminder(self, reminder_id: str) -> Reminder | None:
        check_utf8(reminder_id, "the reminder id")  # a typed id: one line, not a traceback
        row = self._conn.execute("SELECT * FROM reminders WHERE id = ?", (reminder_id,)).fetchone()
        return codec.reminder_from_row(row) if row else None

    def reminders(
        self,
        user: str,
        *,
        include_shared: bool = True,
        active_only: bool = True,
        task: str | None = None,
    ) -> list[Reminder]:
        """``user``'s reminders, oldest first, plus other household members' shared ones.

        ``task`` keeps only reminders given for that task (case and outer spaces ignored).
        Another user's reminder is returned only when it is marked shared.
        """
        user = self._user_name(user)
        where, args = ["user = ?"], [user]
        if include_shared:
            where = [f"(user = ? OR (shared = 1 AND user IN ({_HOUSEHOLD})))"]
            args = [user, user]
        if active_only:
            where.append("superseded_by IS NULL")
        if task is not None:
            where.append("lower(trim(task)) = lower(trim(?))")
            args.append(task)
        sql = f"SELECT * FROM reminders WHERE {' AND '.join(where)} ORDER BY created_at, id"
        return [codec.reminder_from_row(row) for row in self._conn.execute(sql, args)]

    def all_reminders(self) -> list[Reminder]:
        rows = self._conn.execute("SELECT * FROM reminders ORDER BY created_at, id")
        return [codec.reminder_from_row(row) for row in rows]

    def supersede(self, old_id: str, new_id: str) -> Reminder:
        """Mark reminder ``old_id`` replaced by ``new_id`` (it stops being active)."""
        if old_id == new_id:
            raise InputError(f"reminder '{old_id}' cannot supersede itself")
        with self.transaction() as conn:
            for rid in (old_id, new_id):
                if conn.execute("SELECT 1 FROM reminders WHERE id = ?", (rid,)).fetchone() is None:
                    raise InputError(f"no reminder '{rid}': check the id")
            conn.execute("UPDATE reminders SET superseded_by = ? WHERE id = ?", (new_id, old_id))
        updated = self.reminder(old_id)
        assert updated is not None
        return updated

    def update_reminder(self, reminder: Reminder) -> Reminder:
        """Save edits to a reminder's text, kind, cue, constraint, task, shared flag and
        confirmation (a confirmed reading is enforced)."""
        row = codec.reminder_row(reminder)
        text, kind, cue, constraint, task, shared, confirmed = (*row[2:7], row[10], row[12])
        with self.transaction() as conn:
            cursor = conn.execute(
                "UPDATE reminders SET text = ?, kind = ?, cue = ?, constraint_json = ?, task = ?, "
                "shared = ?, confirmed = ? WHERE id = ?",
                (text, kind, cue, constraint, task, shared, confirmed, reminder.id),
            )
            if cursor.rowcount == 0:
                raise InputError(f"no reminder '{reminder.id}' to update")
        updated = self.reminder(reminder.id)
        assert updated is not None
        return updated

    # -- dialogues and turns -----------------------------------------------------------------

    def start_dialogue(
        self,
        user: str,
        task: str,
        scene: Scene | None = None,
        image: Path | str | bytes | None = None,
        *,
        created_at: datetime | None = None,
    ) -> Dialogue:
        """Open a dialogue for ``user`` and ``task``; the image is stored by content hash."""
        if not (task or "").strip():
            raise InputError("the task is empty: pass --task TEXT")
        stored_image = self.images.put(image) if image is not None else None
        dialogue = Dialogue(
            id=new_id("d"),
            user=self._user_name(user),
            task=task.strip(),
            scene=scene,
            image_hash=stored_image.hash if stored_image else None,
            created_at=created_at or utc_now(),
        )
        with self.transaction() as conn:
            self._ensure_member(conn, dialogue.user)
            if stored_image is not None:
                self._record_image(conn, stored_image.hash, stored_image.suffix, stored_image.size)
            conn.execute(codec.INSERT_DIALOGUE, codec.dialogue_row(dialogue))
        return dialogue

    def add_turn(
        self,
        dialogue_id: str,
        role: TurnRole | str,
        *,
        text: str = "",
        plan: Sequence[Action] = (),
        cues: Sequence[Cue] = (),
        approved: bool | None = None,
        created_at: datetime | None = None,
        refused: Sequence[SafetyRefusal] = (),
    ) -> Turn:
        """Append a turn; its index is the next one within the dialogue (0, 1, ...)."""
        try:
            role = TurnRole(role)
        except ValueError as exc:
            raise InputError(f"turn role must be 'robot' or 'user', not {role!r}") from exc
        with self.transaction() as conn:
            if not conn.execute("SELECT 1 FROM dialogues WHERE id = ?", (dialogue_id,)).fetchone():
                raise InputError(f"no dialogue '{dialogue_id}'")
            (index,) = conn.execute(
                "SELECT COALESCE(MAX(idx) + 1, 0) FROM turns WHERE dialogue_id = ?", (dialogue_id,)
            ).fetchone()
            turn = Turn(
                id=new_id("t"),
                dialogue_id=dialogue_id,
                index=index,
                role=role,
                text=text,
                plan=list(plan),
                cues=list(cues),
                approved=approved,
                created_at=created_at or utc_now(),
                refused=list(refused),
            )
            conn.execute(codec.INSERT_TURN, codec.turn_row(turn))
        return turn

    def turns(self, dialogue_id: str) -> list[Turn]:
        rows = self._conn.execute(
            "SELECT * FROM turns WHERE dialogue_id = ? ORDER BY idx", (dialogue_id,)
        )
        return [codec.turn_from_row(row) for row in rows]

    def dialogue(self, dialogue_id: str) -> Dialogue | None:
        check_utf8(dialogue_id, "the dialogue id")
        row = self._conn.execute("SELECT * FROM dialogues WHERE id = ?", (dialogue_id,)).fetchone()
        return codec.dialogue_from_row(row) if row else None

    def dialogues(
        self, user: str | None = None, status: str | None = None, limit: int | None = None
    ) -> list[Dialogue]:
        """Dialogues, newest first, optionally of one user and/or one status."""
        where, args = [], []
        if user is not None:
            where.append("user = ?")
            args.append(self._user_name(user))
        if status is not None:
            where.append("status = ?")
            args.append(self._check_status(status, allow_open=True))
        sql = "SELECT * FROM dialogues" + (f" WHERE {' AND '.join(where)}" if where else "")
        sql += " ORDER BY created_at DESC, id DESC"
        if limit is not None:
            sql += f" LIMIT {max(int(limit), 0)}"
        return [codec.dialogue_from_row(row) for row in self._conn.execute(sql, args)]

    def latest_open_dialogue(self, user: str) -> Dialogue | None:
        found = self.dialogues(user, "open", limit=1)
        return found[0] if found else None

    @staticmethod
    def _check_status(status: str, *, allow_open: bool) -> str:
        allowed = DIALOGUE_STATUSES if allow_open else DIALOGUE_STATUSES[1:]
        if status not in allowed:
            raise InputError(f"dialogue status must be one of {', '.join(allowed)}, not {status!r}")
        return status

    def close_dialogue(
        self, dialogue_id: str, status: str, final_plan: Sequence[Action] = ()
    ) -> Dialogue:
        """Close an open dialogue as ``approved`` or ``abandoned`` with its final plan."""
        self._check_status(status, allow_open=False)
        with self.transaction() as conn:
            sql = "SELECT status FROM dialogues WHERE id = ?"
            row = conn.execute(sql, (dialogue_id,)).fetchone()
            if row is None:
                raise InputError(f"no dialogue '{dialogue_id}'")
            if row["status"] != "open":
                raise InputError(f"dialogue '{dialogue_id}' is already {row['status']}")
            conn.execute(
                "UPDATE dialogues SET status = ?, final_plan_json = ? WHERE id = ?",
                (status, codec.plan_json(final_plan), dialogue_id),
            )
        closed = self.dialogue(dialogue_id)
        assert closed is not None
        return closed

    def set_dialogue_cases(self, dialogue_id: str, case_ids: Sequence[str]) -> None:
        """Record the cases retrieved for the dialogue's first plan."""
        with self.transaction() as conn:
            cursor = conn.execute(
                "UPDATE dialogues SET case_ids_json = ? WHERE id = ?",
                (codec.dumps(list(case_ids)), dialogue_id),
            )
            if cursor.rowcount == 0:
                raise InputError(f"no dialogue '{dialogue_id}'")

    # -- cases -------------------------------------------------------------------------------

    def add_case(self, case: Case) -> Case:
        """Store an approved plan as a case (a new id is made when ``case.id`` is empty)."""
        return self.add_cases([case])[0]

    def add_cases(self, cases: Iterable[Case]) -> list[Case]:
        """Store many cases in one transaction (all or none)."""
        stored = []
        for case in cases:
            user = self._user_name(case.user)
            if not case.id or user != case.user:
                case = case.model_copy(update={"id": case.id or new_id("c"), "user": user})
            stored.append(case)
        if not stored:
            return stored
        with self.transaction() as conn:
            for user in {case.user for case in stored}:
                self._ensure_member(conn, user)
            try:
                conn.executemany(codec.INSERT_CASE, (codec.case_row(case) for case in stored))
            except sqlite3.IntegrityError as exc:
                raise InputError(f"a case id already exists ({exc})") from exc
            self._bump(conn, "case_revision")
        return stored

    def case(self, case_id: str) -> Case | None:
        check_utf8(case_id, "the case id")
        row = self._conn.execute(f"{codec.CASE_SELECT} WHERE id = ?", (case_id,)).fetchone()
        return codec.cases_from_rows([row])[0] if row else None

    def cases(self, user: str | None, *, include_shared: bool = False) -> list[Case]:
        """Cases of ``user`` (None: everyone's), oldest first; optionally household-shared ones.

        One query; rows come back as plain tuples (no Row objects) for speed at 100k cases.
        """
        sql, args = codec.CASE_SELECT, cast(tuple[str, ...], ())
        if user is not None:
            user = self._user_name(user)
            sql, args = sql + " WHERE user = ?", (user,)
            if include_shared:
                sql, args = sql + f" OR (shared = 1 AND user IN ({_HOUSEHOLD}))", (user, user)
        cursor = self._conn.cursor()
        cursor.row_factory = None
        return codec.cases_from_rows(cursor.execute(sql + " ORDER BY created_at, id", args))

    def update_case_stats(self, updates: Sequence[tuple[str, float, float, int]]) -> None:
        """Set (id, priority, gradient, use_count) of several cases, all in one transaction."""
        if not updates:
            return
        with self.transaction() as conn:
            for update in updates:
                self._update_case_row(conn, update)
            self._bump(conn, "case_revision")

    def _update_case_row(
        self, conn: sqlite3.Connection, update: tuple[str, float, float, int]
    ) -> None:
        case_id, priority, gradient, use_count = update
        if not (math.isfinite(priority) and math.isfinite(gradient)) or int(use_count) < 0:
            raise InputError(f"bad statistics for case '{case_id}': {update}")
        cursor = conn.execute(
            "UPDATE cases SET priority = ?, gradient = ?, use_count = ? WHERE id = ?",
            (float(priority), float(gradient), int(use_count), case_id),
        )
        if cursor.rowcount == 0:
            raise InputError(f"no case '{case_id}': nothing was updated")

    def case_revision(self) -> int:
        """A number that changes whenever a case is added or its statistics change."""
        sql = "SELECT value FROM counters WHERE name = 'case_revision'"
        row = self._conn.execute(sql).fetchone()
        return int(row[0]) if row else 0

    @staticmethod
    def _bump(conn: sqlite3.Connection, counter: str) -> None:
        conn.execute("UPDATE counters SET value = value + 1 WHERE name = ?", (counter,))

    # -- overview ----------------------------------------------------------------------------

    def counts(self) -> dict[str, int]:
        tables = ("reminders", "dialogues", "turns", "cases", "images", "members")
        sql = " UNION ALL ".join(f"SELECT '{t}', COUNT(*) FROM {t}" for t in tables)
        return {str(name): int(count) for name, count in self._conn.execute(sql)}

    def integrity_check(self) -> str:
        """SQLite's ``PRAGMA integrity_check`` verdict (``ok`` when the file is sound)."""
        return str(self._conn.execute("PRAGMA integrity_check").fetchone()[0])
