"""The labelled reminder corpus the heads are trained from (``language/data/reminders/*.jsonl``).

Also every line of ``frames/*.jsonl`` (the readings format of language/frame_labels.py), as
its first reading. One JSON object a line: ``text``, ``user``, ``kind`` (preference,
correction, context, unknown), ``type`` (a constraint type or null), ``strength`` (only,
rather or null), ``condition`` (true when the sentence limits the rule to a time, a person
present or a task) and ``source``.
scripts/language_corpus.py rebuilds the files from their sources.
"""

from __future__ import annotations

import json
from dataclasses import dataclass
from importlib import resources
from pathlib import Path
from typing import Any

from alignbot.errors import InputError
from alignbot.language.heads import NONE

DONT_TYPES = frozenset({"avoid", "keep_apart"})
DO_TYPES = frozenset({"prefer", "place", "require_before", "require_after", "require_at_end"})


@dataclass(frozen=True)
class Example:
    text: str
    user: str
    kind: str
    type: str  # NONE when the sentence gives no constraint
    strength: str  # NONE when unsaid
    condition: bool
    source: str
    mixed: bool = False  # its readings wish for one thing and rule out another

    @property
    def polarity(self) -> str | None:
        """do / dont for rules that say what to do; None for facts, chatter and sentences
        that say both ("oat milk, not cow's milk")."""
        if self.mixed:
            return None
        if self.type in DONT_TYPES:
            return "dont"
        return "do" if self.type in DO_TYPES else None

    def label(self, head: str) -> str | None:
        if head == "polarity":
            return self.polarity
        if head == "condition":
            return "yes" if self.condition else "no"
        return str(getattr(self, head))


def _flat(item: dict[str, Any]) -> dict[str, Any]:
    """A line of the readings format (frames/*.jsonl) as one example: the first reading's
    type and strength; a condition when any reading has one."""
    readings = item.get("readings")
    if not isinstance(readings, list):
        return item
    first = readings[0] if readings else {}
    types = {r.get("type") for r in readings}
    return {
        **item,
        "type": first.get("type"),
        "strength": first.get("strength"),
        "condition": any(r.get("condition_has") for r in readings),
        "mixed": bool(types & DONT_TYPES) and bool(types & DO_TYPES),
    }


def data_folder() -> Path:
    return Path(str(resources.files("alignbot.language") / "data" / "reminders"))


def load_corpus(folder: Path | None = None) -> list[Example]:
    """Every example of every ``*.jsonl`` file of ``folder`` (default: the package's)."""
    folder = folder or data_folder()
    files = sorted(folder.glob("*.jsonl")) + sorted((folder / "frames").glob("*.jsonl"))
    if not files:
        raise InputError(f"no labelled *.jsonl files in {folder}")
    examples = []
    for path in files:
        for number, line in enumerate(path.read_text().splitlines(), 1):
            if not line.strip():
                continue
            try:
                item = _flat(json.loads(line))
                examples.append(
                    Example(
                        text=item["text"],
                        user=item.get("user") or "sam",
                        kind=item["kind"],
                        type=item.get("type") or NONE,
                        strength=item.get("strength") or NONE,
                        condition=bool(item.get("condition")),
                        source=item.get("source") or path.stem,
                        mixed=bool(item.get("mixed")),
                    )
                )
            except (ValueError, KeyError) as exc:
                raise InputError(f"{path}:{number}: not a labelled example ({exc})") from None
    return examples
