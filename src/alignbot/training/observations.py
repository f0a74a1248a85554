"""The observations of the store: each distinct stored image or scene, with its dialogues.

An observation is the unit of the train/validation split (a "scenario"): every row built from
it, augmented views included, lands on the same side.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

from alignbot.memory.store import Store
from alignbot.training.images import BLANK_KEY, drawable, scene_key
from alignbot.types import Dialogue, Scene


@dataclass
class Observation:
    key: str
    scene: Scene | None = None
    photo: Path | None = None  # the stored image file, when the dialogue had one
    dialogues: list[Dialogue] = field(default_factory=list)


def observation_key(dialogue: Dialogue) -> str:
    if dialogue.image_hash:
        return f"img-{dialogue.image_hash[:16]}"
    if dialogue.scene is not None and drawable(dialogue.scene):
        return scene_key(dialogue.scene)
    return BLANK_KEY


def collect_observations(store: Store) -> dict[str, Observation]:
    """Observations keyed by ``observation_key``, oldest dialogue first."""
    found: dict[str, Observation] = {}
    for dialogue in reversed(store.dialogues()):
        key = observation_key(dialogue)
        entry = found.setdefault(key, Observation(key=key))
        entry.dialogues.append(dialogue)
        if entry.scene is None and dialogue.scene is not None and dialogue.scene.objects:
            entry.scene = dialogue.scene
        if entry.photo is None and dialogue.image_hash:
            path = store.image_path(dialogue.image_hash)
            entry.photo = path if path.exists() else None
    return found
