"""One training row of D_s or D_c, and the JSON Lines files that hold them.

A row is one question about one image and its answer. ``scenario`` names the observation the
image comes from (an augmented crop keeps its source's scenario): the train/validation split is
made over scenarios, never over rows, so a validation image is never seen in training.
"""

from __future__ import annotations

import json
from collections.abc import Iterable
from pathlib import Path
from typing import Literal

from pydantic import BaseModel, ConfigDict

from alignbot.errors import InputError

Phase = Literal["grounding", "cues"]
Split = Literal["train", "validation"]
PHASES: tuple[Phase, ...] = ("grounding", "cues")
SPLITS: tuple[Split, ...] = ("train", "validation")


class Sample(BaseModel):
    model_config = ConfigDict(extra="ignore")

    id: str
    phase: Phase
    scenario: str  # the observation this row is about: the unit of the split
    image: str  # path of the image, relative to the dataset folder
    prompt: str  # the question, without the image placeholder
    answer: str
    kind: str = ""  # objects, colour, location, state, category, cues ...
    view: str = "original"  # original, crop, occlusion, blank
    user: str | None = None
    task: str | None = None
    split: Split = "train"


def rows_file(root: Path, phase: Phase, split: Split) -> Path:
    return root / f"{phase}_{split}.jsonl"


def write_rows(path: Path, rows: Iterable[Sample]) -> int:
    count = 0
    with path.open("w", encoding="utf-8") as handle:
        for row in rows:
            handle.write(row.model_dump_json() + "\n")
            count += 1
    return count


def read_rows(path: Path) -> list[Sample]:
    """The rows of one file; a missing file is an empty list (e.g. no validation scenarios)."""
    if not path.exists():
        return []
    rows = []
    for number, line in enumerate(path.read_text(encoding="utf-8").splitlines(), start=1):
        if not line.strip():
            continue
        try:
            rows.append(Sample.model_validate(json.loads(line)))
        except ValueError as exc:
            raise InputError(f"{path}:{number} is not a dataset row ({exc})") from exc
    return rows


def load_phase(root: Path, phase: Phase, split: Split) -> list[Sample]:
    return read_rows(rows_file(root, phase, split))
