"""The store: round trips of every model, user isolation, supersession, dialogues, cases."""

from __future__ import annotations

import time
from datetime import UTC, datetime, timedelta, timezone
from pathlib import Path

import pytest

from alignbot.errors import InputError
from alignbot.memory.store import Store, new_id
from alignbot.types import (
    Action,
    Case,
    Constraint,
    Cue,
    Reminder,
    ReminderKind,
    Scene,
    SceneObject,
    TurnRole,
)

from .helpers import png_bytes

PLAN = [
    Action(action="find", args=("sugar-free cola",)),
    Action(action="grab", args=("sugar-free cola",)),
    Action(action="puton", args=("sugar-free cola", "dining table")),
    Action(action="done"),
]


def _reminder(user: str, text: str, **extra: object) -> Reminder:
    return Reminder(id="", user=user, text=text, **extra)


# -- connection ----------------------------------------------------------------------------


def test_open_sets_wal_foreign_keys_and_busy_timeout(store: Store, home: Path) -> None:
    conn = store.connection
    assert conn.execute("PRAGMA journal_mode").fetchone()[0] == "wal"
    assert conn.execute("PRAGMA foreign_keys").fetchone()[0] == 1
    assert conn.execute("PRAGMA busy_timeout").fetchone()[0] >= 1000
    assert store.path == home.resolve() / "alignbot.db"
    assert store.path.exists()


def test_context_manager_closes_and_data_persists(home: Path) -> None:
    with Store.open(home) as store:
        stored = store.add_reminder(_reminder("bob", "Bob only drinks sugar-free drinks."))
    with pytest.raises(Exception, match="closed"):
        store.counts()
    with Store.open(home) as again:
        assert again.reminder(stored.id) == stored


def test_open_uses_env_home(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setenv("ALIGNBOT_HOME", str(tmp_path / "envhome"))
    with Store.open() as store:
        assert store.home == (tmp_path / "envhome").resolve()


def test_new_id_is_prefixed_unique_and_time_sortable() -> None:
    ids = []
    for _ in range(5):
        ids.append(new_id("r"))
        time.sleep(0.002)
    assert all(i.startswith("r-") and len(i) == 18 for i in ids)
    assert ids == sorted(ids)
    assert new_id("d-").startswith("d-") and not new_id("d-").startswith("d--")
    assert len({new_id("t") for _ in range(20_000)}) == 20_000


# -- reminders -----------------------------------------------------------------------------


def test_reminder_round_trip_keeps_every_field(store: Store) -> None:
    created = datetime(2024, 5, 12, 14, 33, 21, 5, tzinfo=timezone(timedelta(hours=8)))
    reminder = Reminder(
        id="r-custom",
        user="bob",
        text="Switch the stove off after cooking.",
        kind=ReminderKind.CORRECTION,
        cue="After cooking, switch off the stove.",
        constraint=Constraint(
            type="require_after",
            subject="stove",
            action="switchoff",
            trigger="switchon",
            trigger_subject="stove",
            scope="cooking",
        ),
        task="heat the pot",
        turn_id="t-elsewhere",
        created_at=created,
        superseded_by=None,
        shared=True,
    )
    assert store.add_reminder(reminder) == reminder
    back = store.reminder("r-custom")
    assert back == reminder
    assert back is not None and back.created_at.utcoffset() == timedelta(0)  # stored as UTC
    assert store.reminder("r-missing") is None


def test_add_reminder_makes_id_and_rejects_duplicates(store: Store) -> None:
    stored = store.add_reminder(_reminder(" bob ", "no sugar"))
    assert stored.id.startswith("r-") and stored.user == "bob"
    with pytest.raises(InputError, match="already exists"):
        store.add_reminder(stored)
    with pytest.raises(InputError, match="user name is empty"):
        store.add_reminder(_reminder("  ", "x"))


def test_reminders_never_leak_another_users_unshared_reminder(store: Store) -> None:
    alice_private = store.add_reminder(_reminder("alice", "My mug is the red one."))
    alice_shared = store.add_reminder(_reminder("alice", "The blue cap is bleach.", shared=True))
    bob_own = store.add_reminder(_reminder("bob", "Bob only drinks sugar-free drinks."))
    store.add_member("zed", household="other")
    store.add_reminder(_reminder("zed", "Zed's shared note", shared=True))

    bob_sees = store.reminders("bob")
    assert [r.id for r in bob_sees] == [alice_shared.id, bob_own.id]  # oldest first
    assert alice_private.id not in {r.id for r in bob_sees}
    assert [r.id for r in store.reminders("bob", include_shared=False)] == [bob_own.id]
    assert [r.id for r in store.reminders("alice")] == [alice_private.id, alice_shared.id]
    # a member of another household never sees this household's shared reminders
    assert [r.text for r in store.reminders("zed")] == ["Zed's shared note"]
    # a user never seen before gets only the default household's shared reminders
    assert [r.id for r in store.reminders("newcomer")] == [alice_shared.id]


def test_reminders_oldest_first_and_task_filter(store: Store) -> None:
    base = datetime(2024, 1, 1, tzinfo=UTC)
    late = store.add_reminder(_reminder("bob", "late", created_at=base + timedelta(days=2)))
    early = store.add_reminder(
        _reminder("bob", "early", created_at=base, task="Give me something to drink")
    )
    assert [r.id for r in store.reminders("bob")] == [early.id, late.id]
    assert [r.id for r in store.reminders("bob", task=" give me something to DRINK ")] == [early.id]
    assert store.all_reminders() == [early, late]


def test_supersede_hides_old_reminder_from_active_list(store: Store) -> None:
    old = store.add_reminder(_reminder("bob", "Put fruit in the bowl."))
    new = store.add_reminder(_reminder("bob", "Put fruit in the fridge."))
    updated = store.supersede(old.id, new.id)
    assert updated.superseded_by == new.id and not updated.active
    assert [r.id for r in store.reminders("bob")] == [new.id]
    assert [r.id for r in store.reminders("bob", active_only=False)] == [old.id, new.id]
    with pytest.raises(InputError, match="no reminder"):
        store.supersede(old.id, "r-nothing")
    with pytest.raises(InputError, match="itself"):
        store.supersede(new.id, new.id)


def test_update_reminder_saves_annotator_edits(store: Store) -> None:
    stored = store.add_reminder(_reminder("bob", "bleach has the blue cap"))
    edited = stored.model_copy(
        update={
            "kind": ReminderKind.CONTEXT,
            "cue": "The bottle with the blue cap is bleach: keep it away from food.",
            "constraint": Constraint(type="identify", subject="blue cap bottle", obj="bleach"),
            "user": "mallory",  # not editable: ownership stays
        }
    )
    back = store.update_reminder(edited)
    assert back.kind is ReminderKind.CONTEXT and back.constraint == edited.constraint
    assert back.cue == edited.cue and back.user == "bob"
    with pytest.raises(InputError, match="no reminder"):
        store.update_reminder(edited.model_copy(update={"id": "r-none"}))


# -- dialogues and turns -------------------------------------------------------------------


def test_dialogue_turns_round_trip(store: Store, tmp_path: Path) -> None:
    image = tmp_path / "kitchen.png"
    image.write_bytes(png_bytes())
    scene = Scene(
        scene="kitchen",
        image=str(image),
        objects=[
            SceneObject(name="fridge", category="appliance", states=["closed"]),
            SceneObject(name="red apple", attributes={"color": "red"}, location="counter"),
        ],
        lighting="dim",  # unknown keys are kept
    )
    dialogue = store.start_dialogue("bob", "put the apple in the fridge", scene, image)
    assert dialogue.image_hash is not None and store.image_path(dialogue.image_hash).exists()
    cue = Cue(kind=ReminderKind.CORRECTION, text="Open the fridge first.", reminder_id="r-1")
    first = store.add_turn(dialogue.id, TurnRole.ROBOT, plan=PLAN, cues=[cue])
    second = store.add_turn(dialogue.id, "user", text="open the fridge first", approved=False)
    third = store.add_turn(dialogue.id, "robot", plan=PLAN[:1])
    assert [first.index, second.index, third.index] == [0, 1, 2]
    assert store.turns(dialogue.id) == [first, second, third]
    back = store.dialogue(dialogue.id)
    assert back == dialogue and back is not None
    assert back.scene is not None and back.scene.model_extra == {"lighting": "dim"}


def test_add_turn_checks_dialogue_and_role(store: Store) -> None:
    with pytest.raises(InputError, match="no dialogue"):
        store.add_turn("d-missing", "robot")
    dialogue = store.start_dialogue("bob", "tidy up")
    with pytest.raises(InputError, match="role"):
        store.add_turn(dialogue.id, "narrator")
    with pytest.raises(InputError, match="task is empty"):
        store.start_dialogue("bob", "  ")


def test_dialogue_listing_closing_and_cases(store: Store) -> None:
    first = store.start_dialogue("bob", "give me a drink")
    second = store.start_dialogue("bob", "tidy the table")
    store.start_dialogue("alice", "cut the carrot")
    assert store.latest_open_dialogue("bob") == second
    assert [d.id for d in store.dialogues("bob")] == [second.id, first.id]  # newest first
    assert len(store.dialogues(limit=2)) == 2 and len(store.dialogues()) == 3

    closed = store.close_dialogue(second.id, "approved", PLAN)
    assert closed.status == "approved" and closed.final_plan == PLAN
    assert store.latest_open_dialogue("bob") == first
    assert [d.id for d in store.dialogues(status="approved")] == [second.id]
    store.set_dialogue_cases(first.id, ["c-1", "c-2"])
    assert store.dialogue(first.id).case_ids == ["c-1", "c-2"]  # type: ignore[union-attr]
    with pytest.raises(InputError, match="already approved"):
        store.close_dialogue(second.id, "abandoned")
    with pytest.raises(InputError, match="status"):
        store.close_dialogue(first.id, "open")
    with pytest.raises(InputError, match="no dialogue"):
        store.set_dialogue_cases("d-none", [])
    assert store.latest_open_dialogue("carol") is None


# -- cases ---------------------------------------------------------------------------------


def test_case_round_trip_and_listing(store: Store) -> None:
    case = Case(
        id="c-one",
        user="bob",
        task="give me something to drink",
        plan=PLAN,
        scene="kitchen",
        priority=0.55,
        gradient=0.05,
        use_count=3,
        shared=True,
        created_at=datetime(2024, 3, 1, 9, 0, tzinfo=UTC),
    )
    assert store.add_case(case) == case
    assert store.case("c-one") == case and store.case("c-none") is None
    other = store.add_case(Case(id="", user="alice", task="cut carrot", plan=PLAN[:1]))
    assert other.id.startswith("c-")
    assert [c.id for c in store.cases(None)] == ["c-one", other.id]
    assert [c.id for c in store.cases("alice")] == [other.id]
    assert [c.id for c in store.cases("alice", include_shared=True)] == ["c-one", other.id]
    assert store.cases("bob", include_shared=True) == [case]


def test_update_case_stats_and_revision(store: Store) -> None:
    start = store.case_revision()
    a = store.add_case(Case(id="", user="bob", task="a", plan=PLAN))
    b = store.add_case(Case(id="", user="bob", task="b", plan=PLAN))
    after_add = store.case_revision()
    assert after_add != start
    store.cases(None)
    assert store.case_revision() == after_add  # reads do not change it
    store.update_case_stats([(a.id, 0.6, 0.05, 1), (b.id, 0.45, -0.05, 2)])
    assert store.case_revision() != after_add
    got = {c.id: (c.priority, c.gradient, c.use_count) for c in store.cases("bob")}
    assert got == {a.id: (0.6, 0.05, 1), b.id: (0.45, -0.05, 2)}
    revision = store.case_revision()
    with pytest.raises(InputError, match="no case"):
        store.update_case_stats([(a.id, 0.9, 0.1, 5), ("c-missing", 0.1, 0.0, 0)])
    assert store.case(a.id).priority == 0.6  # type: ignore[union-attr]
    assert store.case_revision() == revision
    with pytest.raises(InputError, match="bad statistics"):
        store.update_case_stats([(a.id, float("nan"), 0.0, 0)])


# -- members and counts --------------------------------------------------------------------


def test_members_created_implicitly_and_claimed(store: Store) -> None:
    store.add_reminder(_reminder("bob", "x"))
    bob = store.member("bob")
    assert bob is not None and bob.password_hash is None and bob.household == "default"
    claimed = store.add_member("bob", password_hash="hash-1", household="smiths")
    assert claimed.password_hash == "hash-1" and claimed.household == "smiths"
    with pytest.raises(InputError, match="already exists"):
        store.add_member("bob", password_hash="hash-2")
    store.add_member("alice")
    assert [m.name for m in store.members()] == ["alice", "bob"]
    assert [m.name for m in store.members("smiths")] == ["bob"]
    store.set_password("alice", "hash-3")
    assert store.member("alice").password_hash == "hash-3"  # type: ignore[union-attr]
    assert store.member("nobody") is None


def test_counts(store: Store) -> None:
    assert store.counts() == dict.fromkeys(
        ("reminders", "dialogues", "turns", "cases", "images", "members"), 0
    )
    store.add_reminder(_reminder("bob", "x"))
    dialogue = store.start_dialogue("alice", "task", image=png_bytes())
    store.add_turn(dialogue.id, "robot", plan=PLAN)
    store.add_case(Case(id="", user="bob", task="t", plan=PLAN))
    store.put_image(png_bytes())  # the same image again: still one
    assert store.counts() == {
        "reminders": 1,
        "dialogues": 1,
        "turns": 1,
        "cases": 1,
        "images": 1,
        "members": 2,
    }
