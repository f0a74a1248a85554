"""Crash safety: a write that fails or a process that dies mid-write loses nothing committed
before and leaves no half record."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import textwrap
import time
from pathlib import Path

import pytest

from alignbot.errors import InputError
from alignbot.memory.store import Store
from alignbot.types import Action, Case

PLAN = [Action(action="find", args=("cup",)), Action(action="done")]


def _run_child(home: Path, body: str) -> subprocess.CompletedProcess[str]:
    script = textwrap.dedent(
        """
        import os, sys
        from alignbot.memory.store import Store
        from alignbot.types import Action, Case
        PLAN = [Action(action="find", args=("cup",)), Action(action="done")]
        store = Store.open(sys.argv[1])
        store.connection.execute("PRAGMA cache_size = 5")  # spill pages to the WAL mid-write
        """
    ) + textwrap.dedent(body)
    return subprocess.run(
        [sys.executable, "-c", script, str(home)], capture_output=True, text=True, timeout=120
    )


def _check_sound(home: Path) -> Store:
    store = Store.open(home)
    assert store.integrity_check() == "ok"
    assert store.connection.execute("PRAGMA foreign_key_check").fetchall() == []
    return store


def test_failure_inside_update_case_stats_keeps_previous_state(
    store: Store, monkeypatch: pytest.MonkeyPatch
) -> None:
    cases = store.add_cases(
        Case(id="", user="bob", task=f"task {i}", plan=PLAN, priority=0.5) for i in range(3)
    )
    before = store.cases(None)
    revision = store.case_revision()
    original = Store._update_case_row
    calls: list[tuple[str, float, float, int]] = []

    def fail_after_first(self: Store, conn: object, update: tuple[str, float, float, int]) -> None:
        if calls:
            raise RuntimeError("power cut")
        calls.append(update)
        original(self, conn, update)  # type: ignore[arg-type]

    monkeypatch.setattr(Store, "_update_case_row", fail_after_first)
    with pytest.raises(RuntimeError, match="power cut"):
        store.update_case_stats([(c.id, 0.9, 0.1, 4) for c in cases])
    assert calls  # the first row was written inside the transaction ...
    assert store.cases(None) == before  # ... and rolled back with the rest
    assert store.case_revision() == revision
    assert not store.connection.in_transaction


def test_nested_failure_rolls_back_only_the_inner_write(store: Store) -> None:
    with store.transaction():
        kept = store.add_case(Case(id="", user="bob", task="kept", plan=PLAN))
        with pytest.raises(InputError):
            store.add_cases([Case(id="c-dup", user="bob", task="a", plan=PLAN)] * 2)
    assert [c.id for c in store.cases(None)] == [kept.id]


def test_process_killed_mid_transaction_loses_nothing_committed(home: Path) -> None:
    child = _run_child(
        home,
        """
        committed = store.add_cases(
            Case(id="", user="bob", task=f"kept {i}", plan=PLAN) for i in range(10)
        )
        with store.transaction():
            for i in range(3000):
                store.add_case(Case(id="", user="eve", task=f"lost {i}", plan=PLAN * 20))
                if i == 2500:
                    os._exit(7)
        """,
    )
    assert child.returncode == 7, child.stderr
    with _check_sound(home) as store:
        assert [c.task for c in store.cases(None)] == [f"kept {i}" for i in range(10)]
        assert store.member("eve") is None  # the implicit member went with the transaction


def test_process_killed_inside_update_case_stats(home: Path) -> None:
    child = _run_child(
        home,
        """
        cases = store.add_cases(
            Case(id="", user="bob", task=f"t{i}", plan=PLAN) for i in range(2000)
        )
        store.update_case_stats([(c.id, 0.7, 0.05, 1) for c in cases])  # committed
        original = Store._update_case_row
        seen = []
        def dying(self, conn, update):
            seen.append(update)
            if len(seen) == 1500:
                os._exit(9)
            original(self, conn, update)
        Store._update_case_row = dying
        store.update_case_stats([(c.id, 0.2, -0.05, 2) for c in cases])
        """,
    )
    assert child.returncode == 9, child.stderr
    with _check_sound(home) as store:
        stats = {(c.priority, c.gradient, c.use_count) for c in store.cases("bob")}
        assert stats == {(0.7, 0.05, 1)}


def test_sigkill_during_a_stream_of_writes_leaves_whole_records(home: Path) -> None:
    script = textwrap.dedent(
        """
        import sys
        from alignbot.memory.store import Store
        from alignbot.types import Action
        store = Store.open(sys.argv[1])
        i = 0
        while True:
            with store.transaction():
                d = store.start_dialogue("bob", f"task {i}")
                store.add_turn(d.id, "robot", plan=[Action(action="done")])
                store.add_turn(d.id, "user", text="fine", approved=True)
            print(d.id, flush=True)
            i += 1
        """
    )
    child = subprocess.Popen(
        [sys.executable, "-c", script, str(home)], stdout=subprocess.PIPE, text=True
    )
    assert child.stdout is not None
    acknowledged = [child.stdout.readline().strip() for _ in range(40)]
    assert all(acknowledged), "the writer died before committing 40 dialogues"
    time.sleep(0.05)
    os.kill(child.pid, signal.SIGKILL)
    child.wait(timeout=30)
    child.stdout.close()
    with _check_sound(home) as store:
        ids = {d.id for d in store.dialogues()}
        assert set(acknowledged) <= ids  # everything committed survived
        for dialogue_id in ids:  # and no dialogue lost a turn
            assert [t.index for t in store.turns(dialogue_id)] == [0, 1]
