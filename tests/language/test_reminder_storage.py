"""Readings as stored and enforced: one row per reading, unsure ones wait for the member."""

from __future__ import annotations

import json
import sqlite3
from pathlib import Path

import pytest
from typer.testing import CliRunner

from alignbot.cli.main import app
from alignbot.cues.base import CueRequest
from alignbot.cues.memory import MemoryCueGenerator
from alignbot.dialogue.session import Assistant, AssistantConfig
from alignbot.memory.migrations import MIGRATIONS, migrate
from alignbot.memory.store import Store
from alignbot.types import Constraint, Reminder, Scene

TWO = "put the pears in the fruit bowl and also close the fridge when you're done"


def _assistant(store: Store, threshold: float | None = None) -> Assistant:
    options = {"interpreter": {"threshold": threshold}} if threshold is not None else {}
    return Assistant(store, AssistantConfig(backend_options=options, use_cases=False))


def test_one_row_per_reading_sharing_the_sentence(tmp_path: Path) -> None:
    with Store.open(tmp_path) as store:
        assistant = _assistant(store)
        readings = assistant.remind_readings("sam", TWO)
        assert len(readings) == 2
        assert {r.text for r in readings} == {TWO}
        assert readings[1].part_of == readings[0].id
        stored = store.reminders("sam")
        assert [r.id for r in stored] == [r.id for r in readings]
        assert [r.id for r in assistant.readings_of(stored[1])] == [r.id for r in readings]
        assert all(r.superseded_by is None for r in stored)  # siblings never replace each other


def test_an_unsure_reading_is_stored_but_not_enforced(tmp_path: Path, kitchen: Scene) -> None:
    with Store.open(tmp_path) as store:
        assistant = _assistant(store, threshold=1.01)  # nothing is sure enough
        reminder = assistant.remind("sam", "never give me the cola")
        assert reminder.constraint is not None and not reminder.confirmed
        assert reminder.confidence is not None and reminder.confidence < 1.01
        cues = MemoryCueGenerator(semantic=False).generate(
            CueRequest(user="sam", task="bring me a drink", scene=kitchen, reminders=[reminder])
        )
        assert all(c.constraint is None for c in cues)  # a note at most, never a rule
        [confirmed] = assistant.confirm([reminder])
        assert confirmed.confirmed and store.reminder(reminder.id).confirmed  # type: ignore[union-attr]
        cues = MemoryCueGenerator(semantic=False).generate(
            CueRequest(user="sam", task="bring me a drink", scene=kitchen, reminders=[confirmed])
        )
        assert any(c.constraint is not None for c in cues)


def test_an_unsure_reading_does_not_replace_an_enforced_one(tmp_path: Path) -> None:
    with Store.open(tmp_path) as store:
        sure = _assistant(store).remind("sam", "the pears go in the fruit bowl")
        unsure = _assistant(store, threshold=1.01).remind("sam", "the pears go in the top drawer")
        assert store.reminder(sure.id).superseded_by is None  # type: ignore[union-attr]
        _assistant(store).confirm([unsure])
        assert store.reminder(sure.id).superseded_by == unsure.id  # type: ignore[union-attr]


def test_migration_2_keeps_old_reminders_enforced(tmp_path: Path) -> None:
    path = tmp_path / "old.db"
    conn = sqlite3.connect(path, isolation_level=None)
    migrate(conn, MIGRATIONS[:1])
    conn.execute("INSERT INTO members (name, created_at) VALUES ('sam', '2026-01-01T00:00:00')")
    old = Constraint(type="avoid", subject="cola").model_dump_json(exclude_none=True)
    conn.execute(
        "INSERT INTO reminders (id, user, text, kind, constraint_json, created_at) "
        "VALUES ('r-1', 'sam', 'no cola', 'preference', ?, '2026-01-01T00:00:00')",
        (old,),
    )
    assert migrate(conn) == [m.version for m in MIGRATIONS[1:]]
    row = conn.execute("SELECT confidence, confirmed, part_of FROM reminders").fetchone()
    assert row == (None, 1, None)


@pytest.fixture
def cli(tmp_path: Path):  # type: ignore[no-untyped-def]
    runner = CliRunner()

    def invoke(*args: str) -> str:
        result = runner.invoke(app, ["--home", str(tmp_path / "home"), *args])
        assert result.exit_code == 0, (result.output, result.exception)
        return result.output

    return invoke


def test_remind_json_lists_every_reading(cli) -> None:  # type: ignore[no-untyped-def]
    answer = json.loads(cli("remind", "--user", "sam", "--json", TWO))
    for key in ("id", "user", "text", "kind", "cue", "constraint", "supersedes"):
        assert key in answer  # the fields of the first reading, as before
    assert 0.0 <= answer["confidence"] <= 1.0
    assert len(answer["readings"]) == 2
    assert answer["readings"][0]["constraint"]["type"] == answer["constraint"]["type"]
    assert {"cue", "constraint", "confidence", "confirmed"} <= set(answer["readings"][1])


def test_without_a_terminal_nothing_is_asked(cli) -> None:  # type: ignore[no-untyped-def]
    out = cli("remind", "--user", "sam", "put the pears in the fruit bowl")
    assert "Did I get that right" not in out and "remembered for sam" in out


def test_confirm_command(cli, tmp_path: Path) -> None:  # type: ignore[no-untyped-def]
    first = json.loads(cli("remind", "--user", "sam", "--json", "no cola for me"))
    assert json.loads(cli("confirm", "--no", "--json", first["id"]))[0]["confirmed"] is False
    assert "enforced" in cli("confirm", first["id"])
    assert "unconfirmed" not in cli("reminders", "--user", "sam")


def test_on_a_terminal_the_reading_is_asked_back(  # type: ignore[no-untyped-def]
    cli, tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    from alignbot.cli import memory_cmds

    monkeypatch.setattr(memory_cmds, "_interactive", lambda: True)
    runner = CliRunner()
    home = str(tmp_path / "home")
    said_no = runner.invoke(
        app, ["--home", home, "remind", "--user", "sam", "no cola"], input="n\n"
    )
    assert "Did I get that right?" in said_no.output and "not enforced" in said_no.output
    said_yes = runner.invoke(
        app, ["--home", home, "remind", "--user", "sam", "no tea"], input="y\n"
    )
    assert said_yes.exit_code == 0
    with Store.open(tmp_path / "home") as store:
        by_text = {r.text: r.confirmed for r in store.reminders("sam")}
    assert by_text == {"no cola": False, "no tea": True}


def test_cue_datasets_teach_an_unsure_reading_as_words_only() -> None:
    from alignbot.training.dataset_dc import consolidate

    unsure = Reminder(
        id="r-1",
        user="sam",
        text="no cola pls",
        cue="Never give Sam cola.",
        constraint=Constraint(type="avoid", subject="cola"),
        confirmed=False,
    )
    [cue] = consolidate([unsure])
    assert cue.constraint is None and cue.text == "no cola pls"
    [cue] = consolidate([unsure.model_copy(update={"confirmed": True})])
    assert cue.constraint is not None and cue.text == "Never give Sam cola."
