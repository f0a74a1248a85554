"""Cue text: writing cue lines and reading messy model output back into cues."""

from __future__ import annotations

import json
from pathlib import Path
from typing import ClassVar

from alignbot.cues.format import format_cues, parse_cues
from alignbot.reminders.base import Interpretation
from alignbot.reminders.offline import OfflineInterpreter
from alignbot.types import Constraint, Cue, ReminderKind, Scene

DEV = Path(__file__).parents[1] / "reminders" / "data" / "phrasings_dev.jsonl"


def _cue(text: str, user: str = "bob") -> Cue:
    reading = OfflineInterpreter().interpret(text, user=user)
    return Cue(kind=reading.kind, text=reading.cue, constraint=reading.constraint)


def test_format_writes_one_tagged_line_per_cue() -> None:
    cues = [
        _cue("only sugar-free drinks for me"),
        _cue("close the fridge after taking something out"),
    ]
    assert format_cues(cues) == (
        "- [preference] Give Bob only sugar-free drinks.\n"
        "- [correction] Close the fridge after opening it."
    )
    assert format_cues([]) == ""
    multi = Cue(kind=ReminderKind.CONTEXT, text="The kettle\nis broken.")
    assert format_cues([multi]) == "- [context] The kettle is broken."


def test_round_trip_is_identity_on_interpreted_cues() -> None:
    rows = [json.loads(line) for line in DEV.read_text().splitlines() if line.strip()]
    by_user: dict[str, list[Cue]] = {}
    for row in rows:
        cue = _cue(row["text"], row["user"])
        by_user.setdefault(row["user"], []).append(cue)
    checked = 0
    for user, cues in by_user.items():
        unique: list[Cue] = []
        for cue in cues:  # parse_cues merges repeats, so compare against distinct cues
            if all(
                c.text != cue.text and (c.constraint is None or c.constraint != cue.constraint)
                for c in unique
            ):
                unique.append(cue)
        parsed = parse_cues(format_cues(unique), user=user)
        assert [(c.kind, c.text, c.constraint) for c in parsed] == [
            (c.kind, c.text, c.constraint) for c in unique
        ]
        checked += len(unique)
    assert checked > 250


MESSY = """Sure! Here are some cues for the robot:

Let's think step by step.
1. **[preference]** Give Bob only sugar-free drinks.
2) [correction] Close the fridge after opening it.
- (context) The white bottle is bleach, not water: do not use it as water.
* Correction: Switch off the stove when you finish cooking.
• "Keep the blue-cap bottle away from food."
Cue 6: Give Bob only sugar-free drinks.
3. Never give Bob cola. 4. Put fruit in the blue bowl.
- [preference] give bob only sugar-free drinks
The robot should consider the following:
I hope these cues help!
"""


def test_parse_reads_messy_model_output() -> None:
    cues = parse_cues(MESSY, user="Bob")
    texts = [c.text for c in cues]
    assert texts == [
        "Give Bob only sugar-free drinks.",
        "Close the fridge after opening it.",
        "The white bottle is bleach, not water: do not use it as water.",
        "Switch off the stove when you finish cooking.",
        "Keep the blue-cap bottle away from food.",
        "Never give Bob cola.",
        "Put fruit in the blue bowl.",
    ]
    kinds = [c.kind for c in cues]
    assert kinds[:4] == [
        ReminderKind.PREFERENCE,
        ReminderKind.CORRECTION,
        ReminderKind.CONTEXT,
        ReminderKind.CORRECTION,
    ]
    untagged = OfflineInterpreter().interpret(texts[4], user="Bob").kind
    assert kinds[4] == untagged  # untagged: the interpreter's kind
    assert cues[0].constraint == Constraint(type="prefer", subject="sugar-free drink", obj="drink")
    assert cues[3].constraint == Constraint(
        type="require_at_end", subject="stove", action="switchoff", scope="cooking"
    )
    assert all(c.constraint is not None for c in cues)


def test_parse_keeps_plain_lines_and_unstructured_cues() -> None:
    text = "Give Bob only sugar-free drinks.\nBe gentle with the old dog.\n\n"
    cues = parse_cues(text, user="Bob")
    assert [c.text for c in cues] == [
        "Give Bob only sugar-free drinks.",
        "Be gentle with the old dog.",
    ]
    assert cues[1].constraint is None


def test_parse_empty_and_prose_only_answers() -> None:
    assert parse_cues("", user="bob") == []
    assert parse_cues("Let's think step by step.\nHere are the cues:\n", user="bob") == []


class _RecordingInterpreter:
    name: ClassVar[str] = "recording"

    def __init__(self) -> None:
        self.seen: list[str] = []

    def interpret(
        self, text: str, *, user: str, task: str | None = None, scene: Scene | None = None
    ) -> Interpretation:
        self.seen.append(text)
        return Interpretation(
            kind=ReminderKind.CONTEXT,
            cue=text,
            constraint=Constraint(type="avoid", subject="old dog"),
        )


def test_given_interpreter_reads_only_what_the_offline_one_cannot() -> None:
    other = _RecordingInterpreter()
    cues = parse_cues(
        "- Never give Bob cola.\n- Be gentle with the old dog.", user="bob", interpreter=other
    )
    assert other.seen == ["Be gentle with the old dog."]
    assert cues[0].constraint == Constraint(type="avoid", subject="cola")
    assert cues[1].constraint == Constraint(type="avoid", subject="old dog")
    assert cues[1].kind == ReminderKind.CONTEXT


class _BrokenInterpreter(_RecordingInterpreter):
    def interpret(
        self, text: str, *, user: str, task: str | None = None, scene: Scene | None = None
    ) -> Interpretation:
        raise RuntimeError("model server down")


def test_a_failing_interpreter_does_not_lose_the_cue() -> None:
    cues = parse_cues("Be gentle with the old dog.", user="bob", interpreter=_BrokenInterpreter())
    assert [(c.text, c.constraint) for c in cues] == [("Be gentle with the old dog.", None)]
