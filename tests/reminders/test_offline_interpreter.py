"""The offline reminder interpreter: phrasing tables, cue round trips, contract examples."""

from __future__ import annotations

import subprocess
import sys
import time

import pytest

from alignbot.errors import InputError
from alignbot.reminders.base import INTERPRETERS
from alignbot.reminders.offline import OfflineInterpreter, clean_text
from alignbot.reminders.realize import realize
from alignbot.types import Constraint, ReminderKind, Scene, SceneObject

from .phrasings import DATA, load, score

DEV = DATA / "phrasings_dev.jsonl"
HELDOUT = DATA / "heldout_phrasings.jsonl"


@pytest.fixture(scope="module")
def interpreter() -> OfflineInterpreter:
    return OfflineInterpreter()


def test_dev_file_covers_the_contract() -> None:
    rows = load(DEV)
    assert len(rows) >= 150
    assert {r["kind"] for r in rows} == {"preference", "correction", "context", "unknown"}
    types = {r["type"] for r in rows}
    assert types >= {
        "prefer",
        "avoid",
        "place",
        "require_before",
        "require_after",
        "require_at_end",
        "identify",
        "keep_apart",
        None,
    }
    assert len({r["user"] for r in rows}) >= 20


def test_dev_phrasings_accuracy(interpreter: OfflineInterpreter) -> None:
    result = score(load(DEV), interpreter)
    print(f"\ndev phrasings: {result.summary()}")
    shown = "\n".join(result.misses[:40])
    assert result.rate("kind") >= 0.95, f"{result.summary()}\n{shown}"
    assert result.rate("type") >= 0.95, f"{result.summary()}\n{shown}"
    assert result.rate("full") >= 0.92, f"{result.summary()}\n{shown}"


@pytest.mark.skipif(not HELDOUT.exists(), reason="no held-out phrasing file")
def test_heldout_phrasings_accuracy(interpreter: OfflineInterpreter) -> None:
    # only figures in the message: the held-out sentences are not for tuning on
    result = score(load(HELDOUT), interpreter, keep_misses=False)
    print(f"\nheld-out phrasings: {result.summary()}")
    assert result.rate("kind") >= 0.8, result.summary()
    assert result.rate("type") >= 0.75, result.summary()


def test_every_dev_cue_reads_back_to_its_constraint(interpreter: OfflineInterpreter) -> None:
    failures, templated, structured = [], 0, 0
    for row in load(DEV):
        got = interpreter.interpret(row["text"], user=row["user"], task=row.get("task"))
        if got.constraint is None:
            continue
        structured += 1
        back = interpreter.interpret(got.cue, user=row["user"])
        if back.constraint != got.constraint:
            failures.append(f"{row['text']!r}: cue {got.cue!r} -> {back.constraint}")
        sentence = realize(got.constraint, row["user"], got.kind)
        templated += sentence is not None and sentence == got.cue
    assert not failures, "\n".join(failures)
    print(f"\n{templated}/{structured} cues written from templates")
    assert templated / structured >= 0.97


CONTRACT = [
    (
        "I'm diabetic, only sugar-free drinks for me",
        "bob",
        ReminderKind.PREFERENCE,
        Constraint(type="prefer", subject="sugar-free drink", obj="drink"),
    ),
    (
        "never give me the cola",
        "bob",
        ReminderKind.PREFERENCE,
        Constraint(type="avoid", subject="cola"),
    ),
    (
        "fruit goes in the blue bowl",
        "alice",
        ReminderKind.PREFERENCE,
        Constraint(type="place", subject="fruit", obj="blue bowl"),
    ),
    (
        "put my mugs on the shelf, not in the cabinet",
        "alice",
        ReminderKind.PREFERENCE,
        Constraint(type="place", subject="mug", obj="shelf", instead_of="cabinet"),
    ),
    (
        "open the drawer before putting things in",
        "carol",
        ReminderKind.CORRECTION,
        Constraint(
            type="require_before",
            subject="drawer",
            action="open",
            trigger="putin",
            trigger_subject="drawer",
        ),
    ),
    (
        "close the fridge after taking something out",
        "carol",
        ReminderKind.CORRECTION,
        Constraint(
            type="require_after",
            subject="fridge",
            action="close",
            trigger="open",
            trigger_subject="fridge",
        ),
    ),
    (
        "switch the stove off whenever you cook",
        "dave",
        ReminderKind.CORRECTION,
        Constraint(type="require_at_end", subject="stove", action="switchoff", scope="cooking"),
    ),
    (
        "the white bottle is bleach, not water",
        "emma",
        ReminderKind.CONTEXT,
        Constraint(type="identify", subject="white bottle", obj="bleach", instead_of="water"),
    ),
    (
        "the blue-cap bottle is cleaner, keep it away from food",
        "emma",
        ReminderKind.CONTEXT,
        Constraint(type="keep_apart", subject="blue-cap bottle", obj="food"),
    ),
]


@pytest.mark.parametrize(("text", "user", "kind", "constraint"), CONTRACT)
def test_contract_examples(
    interpreter: OfflineInterpreter,
    text: str,
    user: str,
    kind: ReminderKind,
    constraint: Constraint,
) -> None:
    got = interpreter.interpret(text, user=user)
    assert got.constraint == constraint
    assert got.kind == kind


@pytest.mark.parametrize(
    ("text", "cue"),
    [
        ("I'm diabetic, only sugar-free drinks for me", "Give Bob only sugar-free drinks."),
        ("close the fridge after taking something out", "Close the fridge after opening it."),
        (
            "Whenever you finish cooking, switch off the stove.",
            "Switch off the stove when you finish cooking.",
        ),
        (
            "the white bottle is bleach, not water",
            "The white bottle is bleach, not water: do not use it as water.",
        ),
        (
            "the bottle with the blue cap is cleaner, keep it away from food",
            "Keep the blue-cap bottle away from food.",
        ),
        ("no cola for me!", "Never give Bob cola."),
    ],
)
def test_cue_sentences(interpreter: OfflineInterpreter, text: str, cue: str) -> None:
    assert interpreter.interpret(text, user="bob").cue == cue


def test_cue_names_the_member_instead_of_pronouns(interpreter: OfflineInterpreter) -> None:
    for text in ("only decaf for me please", "I only drink decaf", "give me decaf, not coffee"):
        cue = interpreter.interpret(text, user="carol").cue
        assert "Carol" in cue
        assert not {"me", "i", "my"} & set(cue.lower().rstrip(".").split()), cue


def test_empty_text_is_an_input_error(interpreter: OfflineInterpreter) -> None:
    for text in ("", "   ", "\n\t"):
        with pytest.raises(InputError, match="empty"):
            interpreter.interpret(text, user="bob")


@pytest.mark.parametrize(
    "text",
    [
        "?!",
        "...",
        "🙂🙂",
        "not not not",
        "the the the",
        "1234",
        "no",
        "don't",
        "put",
        "keep it",
        "is",
        "you",
        "give me",
        "x" * 500,
        "close the" + " and" * 50,
        "when",
        "after before",
        "Put in on at the of",
        "is not, but",
        "'''",
        "never never never give",
        "the red one",
    ],
)
def test_odd_text_never_raises(interpreter: OfflineInterpreter, text: str) -> None:
    got = interpreter.interpret(text, user="bob")
    assert got.cue
    if got.constraint is None:
        assert got.cue == clean_text(text)


def test_uninterpretable_text_keeps_the_cleaned_words(interpreter: OfflineInterpreter) -> None:
    got = interpreter.interpret("Hey robot,   can you sing me a song?", user="bob")
    assert got.constraint is None
    assert got.kind == ReminderKind.UNKNOWN
    assert got.cue == "Can you sing me a song?"


def test_kind_is_kept_when_nothing_is_structured(interpreter: OfflineInterpreter) -> None:
    got = interpreter.interpret("You should have washed the apple first.", user="bob")
    assert got.constraint is None
    assert got.kind == ReminderKind.CORRECTION


def test_task_resolves_pronouns(interpreter: OfflineInterpreter) -> None:
    got = interpreter.interpret(
        "You forgot to open it first.", user="bob", task="put the pear in the drawer"
    )
    assert got.constraint == Constraint(
        type="require_before",
        subject="drawer",
        action="open",
        trigger="putin",
        trigger_subject="drawer",
    )
    assert "drawer" in got.cue


@pytest.fixture
def pantry() -> Scene:
    return Scene(
        objects=[
            SceneObject(name="red apple", category="fruit", attributes={"color": "red"}),
            SceneObject(name="green apple", category="fruit", attributes={"color": "green"}),
            SceneObject(name="blue-cap bottle", category="cleaning product"),
            SceneObject(name="white bottle", category="drinks", attributes={"color": "white"}),
            SceneObject(name="wooden bowl", category="tableware"),
            SceneObject(name="shelf", category="furniture"),
        ]
    )


def test_scene_grounds_descriptions_but_keeps_categories(
    interpreter: OfflineInterpreter, pantry: Scene
) -> None:
    red = interpreter.interpret("the red one goes in the bowl", user="bob", scene=pantry)
    assert red.constraint is not None
    assert (red.constraint.subject, red.constraint.obj) == ("red apple", "wooden bowl")
    fruit = interpreter.interpret("fruit goes on the shelf", user="bob", scene=pantry)
    assert fruit.constraint is not None and fruit.constraint.subject == "fruit"
    apples = interpreter.interpret("apples go in the bowl", user="bob", scene=pantry)
    assert apples.constraint is not None and apples.constraint.subject == "apple"
    only_red = Scene(objects=[o for o in pantry.objects if o.name != "green apple"])
    apple = interpreter.interpret("the apples go on the shelf", user="bob", scene=only_red)
    assert apple.constraint is not None and apple.constraint.subject == "apple"
    cap = interpreter.interpret(
        "the bottle with the blue cap is cleaner, keep it away from the apples",
        user="bob",
        scene=pantry,
    )
    assert cap.constraint is not None and cap.constraint.subject == "blue-cap bottle"
    assert interpreter.interpret(red.cue, user="bob", scene=pantry).constraint == red.constraint


def test_registered_as_grammar() -> None:
    # the trained reader took the name "offline" (issue 9); the grammar stays as "grammar"
    assert isinstance(INTERPRETERS.create("grammar"), OfflineInterpreter)


def test_fast_enough(interpreter: OfflineInterpreter) -> None:
    texts = [row["text"] for row in load(DEV)]
    start = time.perf_counter()
    for text in texts:
        interpreter.interpret(text, user="bob")
    mean_ms = (time.perf_counter() - start) / len(texts) * 1000
    print(f"\n{mean_ms:.3f} ms a reminder (interpretation, cue and its read-back)")
    assert mean_ms < 5.0  # ~0.3 ms on an idle core; generous for a loaded CI machine


def test_no_heavy_imports() -> None:
    code = (
        "import sys, alignbot.reminders.offline, alignbot.cues.format; "
        "print(','.join(m for m in ('torch', 'openai', 'sklearn', 'transformers') "
        "if m in sys.modules))"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == ""


def test_scene_picks_the_object_a_look_names(
    interpreter: OfflineInterpreter, kitchen: Scene
) -> None:
    black = interpreter.interpret("give me the black one", user="bob", scene=kitchen)
    assert black.constraint == Constraint(type="prefer", subject="sugar-free cola", obj="cola")
    back = interpreter.interpret(black.cue, user="bob", scene=kitchen)
    assert back.constraint == black.constraint
    bleach = interpreter.interpret(
        "that white bottle is bleach, not water", user="bob", scene=kitchen
    )
    assert bleach.constraint is not None and bleach.constraint.obj == "bleach"
    stove = interpreter.interpret(
        "switch it off when you finish cooking",
        user="bob",
        task="heat the pot on the stove",
        scene=kitchen,
    )
    assert stove.constraint == Constraint(
        type="require_at_end", subject="stove", action="switchoff", scope="cooking"
    )
