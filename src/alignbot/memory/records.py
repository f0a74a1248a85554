"""Import of the authors' record files, so that their users can bring their data along.

Their release keeps two kinds of JSON record, structured by GPT-4o from a dialogue:

- a *correction record*: user name, time, goal, image (path or URL), items, colour, state of
  items ("fridge is CLOSED"), the failure case (the rejected plan as program text) and the user
  instructions (the reminder);
- a *final record*: the same, with the final correct case (the accepted plan) in place of the
  failure case and instructions.

Key spellings vary between records; ``record_format`` finds each field whatever its spelling.
A correction record becomes a closed dialogue (the robot's rejected plan, the
member's instruction) plus a reminder per instruction; a final record becomes an approved
dialogue plus a case; a record with both becomes one dialogue with all four turns. Every record
is imported in its own transaction together with its stable hash, so a bad record is reported
and skipped, and importing the same file again adds nothing.
"""

from __future__ import annotations

import logging
import os
import sqlite3
from collections.abc import Callable
from dataclasses import dataclass, field
from datetime import datetime
from pathlib import Path
from typing import Any

from alignbot.errors import AlignbotError, InputError
from alignbot.inputs import LIMITS, clean_text, identifier, json_kind, reminder_text
from alignbot.memory import codec
from alignbot.memory.record_format import (
    RawRecord,
    build_scene,
    check_plan_size,
    check_record_text,
    field_text,
    field_texts,
    find_fields,
    find_image,
    parse_plan,
    parse_time,
    read_records,
    record_hash,
    unknown_fields,
)
from alignbot.memory.store import Store
from alignbot.reminders.base import Interpretation
from alignbot.types import Action, Case, Reminder, ReminderKind, Scene, utc_now

log = logging.getLogger(__name__)

Interpret = Callable[[str, str, str], Interpretation]


@dataclass
class RecordProblem:
    index: int  # 0-based position of the record in its file (shown 1-based, as "record 1")
    reason: str
    source: str = ""
    line: int | None = None  # for JSON lines files

    def __str__(self) -> str:
        where = f"line {self.line}" if self.line is not None else f"record {self.index + 1}"
        prefix = f"{self.source}: " if self.source else ""
        return f"{prefix}{where}: {self.reason}"


@dataclass
class ImportReport:
    source: str
    records: int = 0
    corrections: int = 0
    finals: int = 0
    duplicates: int = 0
    dialogue_ids: list[str] = field(default_factory=list)
    reminder_ids: list[str] = field(default_factory=list)
    case_ids: list[str] = field(default_factory=list)
    errors: list[RecordProblem] = field(default_factory=list)
    warnings: list[RecordProblem] = field(default_factory=list)

    @property
    def imported(self) -> int:
        return len(self.dialogue_ids)

    def as_json(self) -> dict[str, Any]:
        return {
            "source": self.source,
            "records": self.records,
            "imported": self.imported,
            "corrections": self.corrections,
            "finals": self.finals,
            "duplicates": self.duplicates,
            "reminders": len(self.reminder_ids),
            "cases": len(self.case_ids),
            "errors": [str(problem) for problem in self.errors],
            "warnings": [str(problem) for problem in self.warnings],
        }


@dataclass
class _Record:
    """A record with its fields found, parsed and checked."""

    digest: str
    user: str
    goal: str
    time: datetime
    scene: Scene | None
    image_file: Path | None
    failure_text: str
    failure: list[Action]
    instructions: list[str]
    final: list[Action]
    warnings: list[str]

    @property
    def kind(self) -> str:
        parts = (["correction"] if self.failure_text or self.instructions else []) + (
            ["final"] if self.final else []
        )
        return "+".join(parts)


# -- one record ------------------------------------------------------------------------------


def parse_record(raw: RawRecord) -> _Record:
    """Check one record and read its fields; ValueError says what is wrong with it."""
    if not isinstance(raw.data, dict):
        raise ValueError(f"a record must be a JSON object, not {json_kind(raw.data)}")
    check_record_text(raw.data)
    known, other = find_fields(raw.data)
    warnings = unknown_fields(other)
    required = (("user", "user name (user / user_name)"), ("goal", "goal (goal / task)"))
    for name, what in required:
        if name not in known or not field_text(known[name], name):
            raise ValueError(f"no {what}")
    image_text, image_file = find_image(known, raw.source.parent, warnings)
    for name, what in (("failure", "failure case"), ("final", "final correct case")):
        if name in known:
            check_plan_size(known[name], what)
    failure, failure_problems = parse_plan(known["failure"]) if "failure" in known else ([], [])
    warnings += [f"failure case: {problem}" for problem in failure_problems]
    final: list[Action] = []
    if "final" in known:
        final, problems = parse_plan(known["final"])
        if problems == ["the plan does not end with done()"]:
            final, problems = [*final, Action(action="done")], []
            warnings.append("final correct case: done() added at the end")
        if problems:
            raise ValueError("final correct case not readable: " + "; ".join(problems))
    failure_text = known.get("failure", "")
    if isinstance(failure_text, list) and all(isinstance(line, str) for line in failure_text):
        failure_text = "\n".join(failure_text)
    for key, what in (("user", "the user name"), ("goal", "the goal")):
        if not isinstance(known[key], str):  # a number as the goal is no task ("7")
            raise ValueError(f"{what} must be text, not {json_kind(known[key])}")
    try:  # the same names and text limits as `remind` and `plan` (alignbot.inputs)
        user = identifier(known["user"], "the user name")
        goal = clean_text(field_text(known["goal"], "goal"), "the goal", LIMITS.max_task_chars)
        # each becomes a reminder: the same check as `remind` ("ok" or "5" is no wish)
        instructions = [
            reminder_text(text)
            for text in field_texts(known.get("instructions", []), "a user instruction")
        ]
    except InputError as error:
        raise ValueError(str(error)) from None
    record = _Record(
        digest=record_hash(known, other),
        user=user,
        goal=goal,
        time=parse_time(known.get("time"), warnings),
        scene=build_scene(known, image_text),
        image_file=image_file,
        failure_text=failure_text if isinstance(failure_text, str) else codec.dumps(failure_text),
        failure=failure,
        instructions=list(dict.fromkeys(instructions)),
        final=final,
        warnings=warnings,
    )
    if not record.kind:
        raise ValueError("neither a failure case / user instructions nor a final correct case")
    return record


def _interpretations(
    record: _Record, interpret: Interpret | None
) -> list[tuple[str, Interpretation]]:
    result = []
    for text in record.instructions:
        if interpret is None:
            result.append((text, Interpretation(kind=ReminderKind.UNKNOWN, cue=text)))
            continue
        try:
            found = interpret(text, record.user, record.goal)
        except (AlignbotError, ValueError) as exc:
            raise ValueError(f"the instruction could not be interpreted ({exc})") from exc
        result.append((text, found if found.cue else found.model_copy(update={"cue": text})))
    return result


def _already_imported(store: Store, digest: str) -> bool:
    row = store.connection.execute("SELECT 1 FROM record_imports WHERE hash = ?", (digest,))
    return row.fetchone() is not None


def _mark_imported(
    conn: sqlite3.Connection, record: _Record, source: str, produced: dict[str, Any]
) -> None:
    conn.execute(
        "INSERT INTO record_imports (hash, kind, source, dialogue_id, produced_json, imported_at)"
        " VALUES (?, ?, ?, ?, ?, ?)",
        (
            record.digest,
            record.kind,
            source,
            produced["dialogue"],
            codec.dumps(produced),
            codec.ts(utc_now()),
        ),
    )


def _add_correction(
    store: Store, dialogue_id: str, record: _Record, found: list[tuple[str, Interpretation]]
) -> list[str]:
    """The robot's rejected plan, the member's instructions, one reminder per instruction;
    each reviewed for safety as `remind` reviews it (an imported "leave the stove on" is stored
    flagged, never as a cue)."""
    from alignbot.safety.household import HouseholdSafety  # the safety layer reads the store

    safety = HouseholdSafety(store)
    at = record.time
    store.add_turn(
        dialogue_id, "robot", text=record.failure_text, plan=record.failure, created_at=at
    )
    text = "\n".join(record.instructions)
    turn = store.add_turn(dialogue_id, "user", text=text, approved=False, created_at=at)
    reminders = []
    for instruction, meaning in found:
        reminder = Reminder(
            id="",
            user=record.user,
            text=instruction,
            kind=meaning.kind,
            cue=meaning.cue,
            constraint=meaning.constraint,
            task=record.goal,
            turn_id=turn.id,
            created_at=at,
        )
        reminders.append(store.add_reminder(safety.review(reminder, record.scene)).id)
    return reminders


def _add_final(store: Store, dialogue_id: str, record: _Record) -> str:
    """The accepted plan, the member's approval, and the case it becomes."""
    store.add_turn(dialogue_id, "robot", plan=record.final, created_at=record.time)
    store.add_turn(dialogue_id, "user", approved=True, created_at=record.time)
    scene_name = record.scene.scene if record.scene else None
    case = Case(
        id="",
        user=record.user,
        task=record.goal,
        plan=record.final,
        scene=scene_name,
        created_at=record.time,
    )
    return store.add_case(case).id


def _store_record(
    store: Store, record: _Record, found: list[tuple[str, Interpretation]], source: str
) -> dict[str, Any] | None:
    """Write one record in one transaction; what it produced, or None for a duplicate."""
    with store.transaction() as conn:
        if _already_imported(store, record.digest):
            return None
        dialogue = store.start_dialogue(
            record.user, record.goal, record.scene, record.image_file, created_at=record.time
        )
        produced: dict[str, Any] = {"dialogue": dialogue.id, "reminders": [], "case": None}
        if record.failure_text or record.instructions:
            produced["reminders"] = _add_correction(store, dialogue.id, record, found)
        if record.final:
            produced["case"] = _add_final(store, dialogue.id, record)
        status = "approved" if record.final else "abandoned"
        store.close_dialogue(dialogue.id, status, record.final)
        _mark_imported(conn, record, source, produced)
    return produced


def _check_image(store: Store, record: _Record) -> None:
    """Store the record's local image now; an unreadable one is kept as text with a warning."""
    if record.image_file is None:
        return
    try:
        store.images.put(record.image_file)
    except InputError as exc:
        record.warnings.append(f"{exc}; kept as text")
        record.image_file = None


def _note(report: ImportReport, raw: RawRecord, reasons: list[str], *, error: bool) -> None:
    target = report.errors if error else report.warnings
    for reason in reasons:
        target.append(RecordProblem(raw.index, reason, _path_text(raw.source), raw.line))


def _path_text(path: Path) -> str:
    """The path as storable text: bytes of a non-UTF-8 file name kept as escapes (\\xff)."""
    return os.fsencode(path).decode("utf-8", "backslashreplace")


def import_records(
    store: Store, path: str | Path, interpret: Interpret | None = None
) -> ImportReport:
    """Import a record file (or a folder of them); bad records are reported, not fatal.

    Every record is read and interpreted first; then all the good ones are written in one
    transaction, so a kill during an import leaves none of the file (run it again), and a
    second import of the same file adds nothing.
    """
    path = Path(path).expanduser()
    report = ImportReport(source=_path_text(path))
    ready: list[tuple[RawRecord, _Record, list[tuple[str, Interpretation]]]] = []
    for raw in list(read_records(path)):
        report.records += 1
        try:
            record = parse_record(raw)
            if _already_imported(store, record.digest):
                report.duplicates += 1
                continue
            _check_image(store, record)
            ready.append((raw, record, _interpretations(record, interpret)))
        except (ValueError, InputError) as exc:
            _note(report, raw, [str(exc)], error=True)
    with store.transaction():  # all the good records of the file, or none of them
        for raw, record, found in ready:
            try:
                produced = _store_record(store, record, found, _path_text(raw.source))
            except (ValueError, InputError) as exc:
                _note(report, raw, [str(exc)], error=True)
                continue
            if produced is None:
                report.duplicates += 1
                continue
            _note(report, raw, record.warnings, error=False)
            report.dialogue_ids.append(produced["dialogue"])
            report.reminder_ids += produced["reminders"]
            report.case_ids += [produced["case"]] if produced["case"] else []
            report.corrections += "correction" in record.kind
            report.finals += "final" in record.kind
    log.info("imported %d of %d records from %s", report.imported, report.records, path)
    return report
