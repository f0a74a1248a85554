"""Train/validation split by scenario (observation), never by row.

Scenarios are ordered by a seeded hash of their key and the first share goes to validation, so
the split is stable as data grows only a little and never puts one image on both sides. The
blank canvas is no observation: its rows always train.
"""

from __future__ import annotations

import hashlib
from collections.abc import Iterable

from alignbot.training.images import BLANK_KEY
from alignbot.training.samples import Sample, Split


def _rank(key: str, seed: int) -> str:
    return hashlib.sha256(f"{seed}:{key}".encode()).hexdigest()


def validation_scenarios(keys: Iterable[str], fraction: float, seed: int = 0) -> set[str]:
    """The scenarios held out: ``fraction`` of them (at least one when there are two or more)."""
    candidates = sorted({k for k in keys if k != BLANK_KEY}, key=lambda k: _rank(k, seed))
    if not 0.0 <= fraction < 1.0:
        raise ValueError(f"validation fraction must be in [0, 1), not {fraction}")
    if fraction == 0.0 or len(candidates) < 2:
        return set()
    count = min(max(1, round(fraction * len(candidates))), len(candidates) - 1)
    return set(candidates[:count])


def assign(rows: list[Sample], held_out: set[str]) -> list[Sample]:
    split: dict[bool, Split] = {True: "validation", False: "train"}
    return [row.model_copy(update={"split": split[row.scenario in held_out]}) for row in rows]
