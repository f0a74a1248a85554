"""Scoring the offline interpreter against a phrasing file (one JSON reminder a line).

Schema of a line: ``text``, ``user``, optional ``task``, ``kind``, ``type`` (constraint type or
null), ``subject_has`` / ``obj_has`` (words that must appear in the constraint's subject / obj),
optional ``action`` and ``trigger`` (vocabulary verbs).
"""

from __future__ import annotations

import json
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from alignbot.domain.matching import tokens
from alignbot.reminders.base import Interpretation
from alignbot.reminders.offline import OfflineInterpreter

DATA = Path(__file__).parent / "data"


def load(path: Path) -> list[dict[str, Any]]:
    rows = []
    for number, line in enumerate(path.read_text(encoding="utf-8").splitlines(), start=1):
        if line.strip():
            row = json.loads(line)
            row["_line"] = number
            rows.append(row)
    return rows


def has_words(words: list[str] | None, text: str | None) -> bool:
    """Every word (singular or plural, any case, hyphens split) appears in ``text``."""
    have = set(tokens(text or ""))
    return all(set(tokens(word)) <= have for word in words or [])


def words_ok(row: dict[str, Any], got: Interpretation) -> bool:
    c = got.constraint
    if c is None:
        return row.get("type") is None
    checks = [
        has_words(row.get("subject_has"), c.subject),
        has_words(row.get("obj_has"), c.obj),
        row.get("action") in (None, c.action),
        row.get("trigger") in (None, c.trigger),
    ]
    return all(checks)


@dataclass
class Score:
    total: int = 0
    kind: int = 0
    type: int = 0
    full: int = 0
    misses: list[str] = field(default_factory=list)

    def rate(self, name: str) -> float:
        return getattr(self, name) / self.total if self.total else 0.0

    def summary(self) -> str:
        return (
            f"n={self.total} kind={self.rate('kind'):.3f} type={self.rate('type'):.3f} "
            f"kind+type+words={self.rate('full'):.3f}"
        )


def score(
    rows: list[dict[str, Any]],
    interpreter: OfflineInterpreter | None = None,
    keep_misses: bool = True,
) -> Score:
    interpreter = interpreter or OfflineInterpreter()
    result = Score()
    for row in rows:
        got = interpreter.interpret(row["text"], user=row["user"], task=row.get("task"))
        got_type = got.constraint.type if got.constraint else None
        kind_ok = got.kind.value == row.get("kind")
        type_ok = got_type == row.get("type")
        full_ok = kind_ok and type_ok and words_ok(row, got)
        result.total += 1
        result.kind += kind_ok
        result.type += type_ok
        result.full += full_ok
        if not full_ok and keep_misses:
            found = got.constraint.model_dump(exclude_none=True) if got.constraint else None
            result.misses.append(
                f"line {row['_line']}: {row['text']!r} -> {got.kind.value} {found}"
            )
    return result
