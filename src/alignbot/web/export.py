"""The datasets an annotator takes away, as JSON Lines, limited to what the member may export.

``reminders``: each piece of feedback with its distilled form (kind, cue sentence, constraint),
the pairs the paper distils by hand. ``dialogues``: each interaction with its turns and final
plan. ``cases``: the approved plans with their priorities. (The training datasets D_s and D_c
are built from these by ``alignbot.training`` where it is installed.)
"""

from __future__ import annotations

import json
from collections.abc import Callable, Iterator
from typing import Any

from alignbot.memory.store import Store
from alignbot.types import Dialogue, Reminder

Row = dict[str, Any]


def _reminder_row(reminder: Reminder) -> Row:
    row = reminder.model_dump(mode="json")
    row["constraint"] = (
        reminder.constraint.model_dump(exclude_none=True) if reminder.constraint else None
    )
    return row


def _reminders(store: Store, users: list[str]) -> Iterator[Row]:
    for user in users:
        for reminder in store.reminders(user, include_shared=False, active_only=False):
            yield _reminder_row(reminder)


def _dialogue_row(store: Store, dialogue: Dialogue) -> Row:
    row = dialogue.model_dump(mode="json", exclude_none=True)
    row["turns"] = [
        turn.model_dump(mode="json", exclude={"dialogue_id"}) for turn in store.turns(dialogue.id)
    ]
    return row


def _dialogues(store: Store, users: list[str]) -> Iterator[Row]:
    for user in users:
        for dialogue in reversed(store.dialogues(user)):  # oldest first, like the rest
            yield _dialogue_row(store, dialogue)


def _cases(store: Store, users: list[str]) -> Iterator[Row]:
    for user in users:
        for case in store.cases(user):
            yield case.model_dump(mode="json")


DATASETS: dict[str, tuple[str, Callable[[Store, list[str]], Iterator[Row]]]] = {
    "reminders": ("feedback and its distilled reminder (kind, cue, constraint)", _reminders),
    "dialogues": ("interactions with their turns and final plans", _dialogues),
    "cases": ("approved plans with their retrieval priorities", _cases),
}


def export_jsonl(store: Store, dataset: str, users: list[str]) -> str:
    """The dataset's rows for ``users`` as JSON Lines text (an unknown name: KeyError)."""
    _, rows = DATASETS[dataset]
    return "".join(
        json.dumps(row, ensure_ascii=False, sort_keys=True) + "\n" for row in rows(store, users)
    )
