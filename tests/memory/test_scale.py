"""100,000 cases: one bulk insert, one query back; the per-user queries use their indexes."""

from __future__ import annotations

import logging
import time

from alignbot.memory.store import Store
from alignbot.types import Action, Case

log = logging.getLogger(__name__)

N = 100_000
USERS = 7


def test_hundred_thousand_cases(store: Store) -> None:
    plans = [
        [
            Action(action="find", args=(f"cup {k}",)),
            Action(action="grab", args=(f"cup {k}",)),
            Action(action="done"),
        ]
        for k in range(50)
    ]
    cases = [
        Case(id=f"c-{i:07d}", user=f"user{i % USERS}", task=f"task {i}", plan=plans[i % 50])
        for i in range(N)
    ]
    started = time.perf_counter()
    store.add_cases(cases)
    inserted = time.perf_counter()
    everything = store.cases(None)
    read_all = time.perf_counter()
    mine = store.cases("user3")
    read_one = time.perf_counter()
    log.info(
        "100k cases: insert %.2fs, cases(None) %.2fs, cases(user) %.2fs",
        inserted - started,
        read_all - inserted,
        read_one - read_all,
    )
    assert len(everything) == N and everything[12345] == cases[12345]
    assert len(mine) == len(range(3, N, USERS)) and all(c.user == "user3" for c in mine)
    assert [c.task for c in mine[:2]] == ["task 3", "task 10"]  # oldest first
    # generous bounds: a shared 2-core machine measures ~1-2 s for each step
    assert inserted - started < 20 and read_all - inserted < 20


def _plan(store: Store, sql: str, *args: object) -> str:
    rows = store.connection.execute(f"EXPLAIN QUERY PLAN {sql}", args).fetchall()
    return " | ".join(str(row[-1]) for row in rows)


def test_per_user_queries_use_indexes(store: Store) -> None:
    assert "cases_user" in _plan(
        store, "SELECT * FROM cases WHERE user = ? ORDER BY created_at, id", "bob"
    )
    assert "reminders_user" in _plan(
        store, "SELECT * FROM reminders WHERE user = ? ORDER BY created_at, id", "bob"
    )
    assert "dialogues_user" in _plan(
        store,
        "SELECT * FROM dialogues WHERE user = ? AND status = ? ORDER BY created_at DESC",
        "bob",
        "open",
    )
    assert "sqlite_autoindex_turns" in _plan(
        store, "SELECT * FROM turns WHERE dialogue_id = ? ORDER BY idx", "d-1"
    )
