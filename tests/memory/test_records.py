"""Import of the authors' record files: both kinds, key variants, bad records, re-import."""

from __future__ import annotations

import hashlib
import shutil
from datetime import UTC, datetime
from pathlib import Path

import pytest

from alignbot.errors import InputError
from alignbot.memory.record_format import build_scene, find_fields, normalise_key, record_hash
from alignbot.memory.records import import_records
from alignbot.memory.store import Store
from alignbot.reminders.base import Interpretation
from alignbot.types import Action, Constraint, ReminderKind

from .helpers import png_bytes

DATA = Path(__file__).parent / "data"


@pytest.fixture
def records_dir(tmp_path: Path) -> Path:
    folder = tmp_path / "records"
    shutil.copytree(DATA, folder)
    (folder / "kitchen.png").write_bytes(png_bytes())
    return folder


def test_correction_records_become_dialogues_and_reminders(store: Store, records_dir: Path) -> None:
    report = import_records(store, records_dir / "corrections.json")
    assert (report.records, report.corrections, report.finals, report.errors) == (2, 2, 0, [])
    assert store.counts()["reminders"] == 3 and store.counts()["cases"] == 0

    (bob,) = store.reminders("Bob")
    assert bob.text == "Bob only drinks sugar-free drinks."
    assert bob.kind is ReminderKind.UNKNOWN and bob.cue == bob.text
    assert bob.task == "Give me something to drink"
    assert bob.created_at == datetime(2024, 5, 12, 14, 33, 21, tzinfo=UTC)

    dialogue = store.dialogues("Bob")[0]
    assert dialogue.status == "abandoned" and dialogue.final_plan == []
    robot, user = store.turns(dialogue.id)
    assert robot.role == "robot" and robot.plan[0] == Action(action="find", args=("orange juice",))
    assert robot.plan[-1].action == "done" and "def give_me_something_to_drink" in robot.text
    assert user.role == "user" and user.approved is False and user.text == bob.text
    assert bob.turn_id == user.id
    digest = hashlib.sha256((records_dir / "kitchen.png").read_bytes()).hexdigest()
    assert dialogue.image_hash == digest and store.image_path(digest).exists()
    scene = dialogue.scene
    assert scene is not None and scene.image == "kitchen.png"
    assert scene.object("fridge").states == ["closed"]  # type: ignore[union-attr]
    assert scene.object("sugar-free cola").attributes == {"color": "black"}  # type: ignore[union-attr]


def test_key_variants_url_image_and_several_instructions(store: Store, records_dir: Path) -> None:
    import_records(store, records_dir / "corrections.json")
    reminders = store.reminders("alice")
    assert [r.text for r in reminders] == [
        "Open the drawer before putting things in.",
        "Close it afterwards.",
    ]
    dialogue = store.dialogues("alice")[0]
    assert dialogue.image_hash is None  # a URL is never downloaded ...
    assert dialogue.scene is not None
    assert dialogue.scene.image == "https://example.org/photos/drawer.jpg"  # ... but kept
    assert dialogue.scene.object("pear").attributes == {"color": "green"}  # type: ignore[union-attr]
    assert dialogue.scene.object("drawer").states == ["closed"]  # type: ignore[union-attr]
    assert dialogue.scene.object("knife").states == ["on the table"]  # type: ignore[union-attr]
    robot, _ = store.turns(dialogue.id)
    assert [a.action for a in robot.plan] == ["find", "grab", "putin", "done"]


def test_final_records_bad_records_reported_good_ones_imported(
    store: Store, records_dir: Path
) -> None:
    report = import_records(store, records_dir / "finals.jsonl")
    assert report.records == 7 and report.finals == 3 and report.imported == 3
    problems = {problem.line or 0: problem for problem in report.errors}
    assert sorted(problems) == [4, 5, 7, 8]
    assert "no user name" in problems[4].reason and problems[4].index == 2
    assert "unknown action 'juggle'" in problems[5].reason
    assert "JSON object" in problems[7].reason
    assert "neither" in problems[8].reason
    assert any("done() added" in w.reason for w in report.warnings)

    cases = {case.task: case for case in store.cases(None)}
    assert set(cases) == {
        "Give me something to drink",
        "put the pear in the drawer",
        "cut the carrot",
    }
    drink = cases["Give me something to drink"]
    assert drink.user == "Bob" and drink.plan[1] == Action(action="open", args=("fridge",))
    assert [a.action for a in cases["put the pear in the drawer"].plan] == ["find", "grab", "done"]
    carrot = cases["cut the carrot"]
    assert carrot.scene == "kitchen" and carrot.plan[-1].action == "done"
    dialogue = store.dialogues("Bob", status="approved")[0]
    assert dialogue.final_plan == drink.plan
    robot, user = store.turns(dialogue.id)
    assert robot.plan == drink.plan and user.approved is True


def test_reimport_adds_nothing(store: Store, records_dir: Path) -> None:
    first = import_records(store, records_dir)  # the whole folder
    counts = store.counts()
    revision = store.case_revision()
    again = import_records(store, records_dir)
    assert again.imported == 0 and again.duplicates == first.imported
    assert store.counts() == counts and store.case_revision() == revision


def test_record_with_both_kinds_and_an_interpreter(store: Store, records_dir: Path) -> None:
    seen = []

    def interpret(text: str, user: str, task: str) -> Interpretation:
        seen.append((text, user, task))
        return Interpretation(
            kind=ReminderKind.CORRECTION,
            cue="After heating, switch the stove off.",
            constraint=Constraint(type="require_at_end", subject="stove", action="switchoff"),
        )

    report = import_records(store, records_dir / "single.json", interpret=interpret)
    assert report.corrections == 1 and report.finals == 1 and report.errors == []
    assert seen == [("Switch the stove off after cooking.", "Bob", "heat the pot")]
    (reminder,) = store.reminders("Bob")
    assert reminder.kind is ReminderKind.CORRECTION and reminder.constraint is not None
    dialogue = store.dialogues("Bob")[0]
    assert dialogue.status == "approved"
    assert [t.role.value for t in store.turns(dialogue.id)] == ["robot", "user", "robot", "user"]
    assert dialogue.created_at == datetime.fromtimestamp(1715500000, UTC)


def test_unreadable_files_are_input_errors(store: Store, tmp_path: Path) -> None:
    with pytest.raises(InputError, match="does not exist"):
        import_records(store, tmp_path / "missing.json")
    broken = tmp_path / "broken.json"
    broken.write_text('{"user": "bob",\n "goal": ')
    with pytest.raises(InputError, match="not valid JSON"):
        import_records(store, broken)
    lines = tmp_path / "lines.jsonl"
    lines.write_text('{"user": "bob", "goal": "x", "reminder": "y"}\n{oops\n')
    with pytest.raises(InputError, match="line 2: not valid JSON"):
        import_records(store, lines)
    scalar = tmp_path / "scalar.json"
    scalar.write_text("42")
    with pytest.raises(InputError, match="give records"):
        import_records(store, scalar)
    assert store.counts()["dialogues"] == 0


def test_missing_or_invalid_local_image_is_kept_as_text(store: Store, tmp_path: Path) -> None:
    (tmp_path / "bad.png").write_bytes(b"not an image")
    record = tmp_path / "r.json"
    record.write_text(
        '[{"user": "bob", "goal": "a", "image": "bad.png", "reminder": "close the fridge"},'
        ' {"user": "bob", "goal": "b", "image_path": "gone.png", "reminder": "no nuts for me"}]'
    )
    report = import_records(store, record)
    assert report.imported == 2 and len(report.warnings) == 2
    assert all(d.image_hash is None for d in store.dialogues())
    assert {d.scene.image for d in store.dialogues() if d.scene} == {"bad.png", "gone.png"}


def test_key_normalisation_and_stable_hash() -> None:
    assert normalise_key(" User Name ") == normalise_key("user-name") == "user_name"
    a = find_fields({"User Name": "bob", "Goal": "x", "Colour": "red"})
    b = find_fields({"user_name": "bob", "task": "x", "color": "red"})
    assert a == b and record_hash(*a) == record_hash(*b)
    assert record_hash(*a) != record_hash(*find_fields({"user": "bob", "goal": "y"}))


def test_build_scene_from_colour_and_state_phrases() -> None:
    known, _ = find_fields(
        {
            "items": ["red apple", "bowl", "fridge"],
            "colour": "shiny red apple; the bowl is blue",
            "state": "Fridge is OPEN, bowl: empty, something odd",
        }
    )
    scene = build_scene(known, None)
    assert scene is not None
    assert scene.object("red apple").attributes == {"color": "shiny"}  # type: ignore[union-attr]
    assert scene.object("bowl").attributes == {"color": "blue"}  # type: ignore[union-attr]
    assert scene.object("fridge").states == ["open"]  # type: ignore[union-attr]
    assert scene.object("bowl").states == ["empty"]  # type: ignore[union-attr]
    assert scene.description == "something odd"
    assert build_scene({}, None) is None
