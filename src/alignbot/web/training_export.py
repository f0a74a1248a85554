"""The training datasets (D_s and D_c) of what a member may export, as one zip file.

``alignbot.training.build.build_datasets`` reads a whole store, so the member's share of the
store (their own data, or their household's for an annotator) is first copied into a
throw-away store, with the links between reminders and turns kept, and the builder runs on
that copy. Nobody else's data can reach the files.
"""

from __future__ import annotations

import importlib.util
import io
import tempfile
import zipfile
from pathlib import Path

from alignbot.memory.store import Store


def training_available() -> bool:
    """Whether the dataset builder is installed (it is part of the package, but optional)."""
    try:
        return importlib.util.find_spec("alignbot.training.build") is not None
    except ImportError:
        return False


def _copy_dialogues(source: Store, copy: Store, user: str, turns: dict[str, str]) -> None:
    for dialogue in reversed(source.dialogues(user)):  # oldest first
        image = source.image_path(dialogue.image_hash) if dialogue.image_hash else None
        new = copy.start_dialogue(
            dialogue.user, dialogue.task, dialogue.scene, image, created_at=dialogue.created_at
        )
        for turn in source.turns(dialogue.id):
            made = copy.add_turn(
                new.id,
                turn.role,
                text=turn.text,
                plan=turn.plan,
                cues=turn.cues,
                approved=turn.approved,
                created_at=turn.created_at,
            )
            turns[turn.id] = made.id
        copy.set_dialogue_cases(new.id, dialogue.case_ids)
        if dialogue.status != "open":
            copy.close_dialogue(new.id, dialogue.status, dialogue.final_plan)


def copy_scope(source: Store, copy: Store, users: list[str]) -> None:
    """Copy ``users``' members (no passwords), dialogues, reminders and cases into ``copy``."""
    for name in users:
        member = source.member(name)
        copy.add_member(name, None, member.household if member else "default")
    turns: dict[str, str] = {}
    for name in users:
        _copy_dialogues(source, copy, name, turns)
    for name in users:
        for reminder in source.reminders(name, include_shared=False, active_only=False):
            linked = turns.get(reminder.turn_id) if reminder.turn_id else None
            copy.add_reminder(reminder.model_copy(update={"turn_id": linked}))
        copy.add_cases(source.cases(name))


def training_zip(source: Store, users: list[str]) -> bytes:
    """Build D_s and D_c from ``users``' data; the dataset folder as zip bytes."""
    from alignbot.training.build import build_datasets

    with tempfile.TemporaryDirectory(prefix="alignbot-export-") as scratch:
        root = Path(scratch)
        with Store.open(root / "store") as copy:
            copy_scope(source, copy, users)
            build_datasets(copy, root / "dataset")
        buffer = io.BytesIO()
        with zipfile.ZipFile(buffer, "w", zipfile.ZIP_DEFLATED) as archive:
            for path in sorted((root / "dataset").rglob("*")):
                if path.is_file():
                    archive.write(
                        path, Path("alignbot-training") / path.relative_to(root / "dataset")
                    )
        return buffer.getvalue()
