"""Rows of the SQLite store <-> the models of ``alignbot.types`` (JSON columns, UTC timestamps)."""

from __future__ import annotations

import json
import secrets
import sqlite3
import time
from collections.abc import Iterable, Sequence
from datetime import UTC, datetime
from typing import Any

from pydantic import BaseModel, Field

from alignbot.types import (
    Action,
    Case,
    Constraint,
    Cue,
    Dialogue,
    Reminder,
    ReminderKind,
    ReminderSafety,
    SafetyRefusal,
    Scene,
    Turn,
    TurnRole,
    utc_now,
)

CASE_COLUMNS = "id, user, task, plan_json, scene, priority, gradient, use_count, shared, created_at"
CASE_SELECT = f"SELECT {CASE_COLUMNS} FROM cases"
INSERT_CASE = f"INSERT INTO cases ({CASE_COLUMNS}) VALUES (?,?,?,?,?,?,?,?,?,?)"
INSERT_REMINDER = (
    "INSERT INTO reminders (id, user, text, kind, cue, constraint_json, task, turn_id, "
    "created_at, superseded_by, shared, confidence, confirmed, part_of) "
    "VALUES (?,?,?,?,?,?,?,?,?,?,?,?,?,?)"
)
INSERT_DIALOGUE = (
    "INSERT INTO dialogues (id, user, task, scene_json, image_hash, status, final_plan_json, "
    "case_ids_json, created_at) VALUES (?,?,?,?,?,?,?,?,?)"
)
INSERT_TURN = (
    "INSERT INTO turns (id, dialogue_id, idx, role, text, plan_json, cues_json, approved, "
    "created_at, refused_json) VALUES (?,?,?,?,?,?,?,?,?,?)"
)
_CROCKFORD = "0123456789abcdefghjkmnpqrstvwxyz"


def new_id(prefix: str) -> str:
    """A short, unique, time-sortable id: ``r-`` + 11 chars of microseconds + 5 random chars."""
    stamp = time.time_ns() // 1000
    chars = []
    for _ in range(11):  # 55 bits of microseconds: good until the year 3111
        chars.append(_CROCKFORD[stamp & 31])
        stamp >>= 5
    rand = secrets.randbits(25)
    tail = "".join(_CROCKFORD[(rand >> (5 * i)) & 31] for i in range(5))
    return f"{prefix.rstrip('-')}-{''.join(reversed(chars))}{tail}"


class Member(BaseModel):
    """A member of a household; the web app adds a password hash."""

    name: str
    household: str = "default"
    password_hash: str | None = None
    created_at: datetime = Field(default_factory=utc_now)
    child: bool = False  # a child: the safety layer hands them nothing hazardous


def ts(moment: datetime) -> str:
    """UTC ISO text with microseconds, so that text order is time order (naive = UTC)."""
    if moment.tzinfo is None:
        moment = moment.replace(tzinfo=UTC)
    return moment.astimezone(UTC).isoformat(timespec="microseconds")


def dt(text: str) -> datetime:
    return datetime.fromisoformat(text)


_ENCODER = json.JSONEncoder(ensure_ascii=False, separators=(",", ":"))


def dumps(value: Any) -> str:
    return _ENCODER.encode(value)


def plan_json(plan: Sequence[Action]) -> str:
    return dumps([{"action": a.action, "args": list(a.args)} for a in plan])


ActionCache = dict[tuple[str, tuple[str, ...]], Action]


def plan_from_json(text: str, cache: ActionCache | None = None) -> list[Action]:
    """Plan JSON -> actions; ``cache`` shares the (frozen) Action objects across many plans."""
    actions = []
    for item in json.loads(text):
        key = (item["action"], tuple(item.get("args") or ()))
        action = cache.get(key) if cache is not None else None
        if action is None:
            action = Action(action=key[0], args=key[1])
            if cache is not None:
                cache[key] = action
        actions.append(action)
    return actions


def _optional_bool(value: Any) -> bool | None:
    return None if value is None else bool(value)


# -- members ---------------------------------------------------------------------------------


def member_from_row(row: sqlite3.Row) -> Member:
    return Member(
        name=row["name"],
        household=row["household"],
        password_hash=row["password_hash"],
        created_at=dt(row["created_at"]),
        child=bool(row["child"]),
    )


# -- reminders -------------------------------------------------------------------------------


def constraint_json(reminder: Reminder) -> str | None:
    """The constraint column: the constraint's fields, plus the safety review's flags under
    ``"safety"`` (a reminder with flags and no constraint stores only those)."""
    data = (
        reminder.constraint.model_dump(mode="json", exclude_none=True)
        if reminder.constraint
        else {}
    )
    if reminder.safety is not None:
        data["safety"] = reminder.safety.model_dump(mode="json")
    return dumps(data) if data else None


def constraint_and_safety(text: str | None) -> tuple[Constraint | None, ReminderSafety | None]:
    if not text:
        return None, None
    data = json.loads(text)
    safety = data.pop("safety", None)
    return (
        Constraint.model_validate(data) if data else None,
        ReminderSafety.model_validate(safety) if safety is not None else None,
    )


def reminder_row(reminder: Reminder) -> tuple[Any, ...]:
    return (
        reminder.id,
        reminder.user,
        reminder.text,
        ReminderKind(reminder.kind).value,
        reminder.cue,
        constraint_json(reminder),
        reminder.task,
        reminder.turn_id,
        ts(reminder.created_at),
        reminder.superseded_by,
        int(reminder.shared),
        reminder.confidence,
        int(reminder.confirmed),
        reminder.part_of,
    )


def reminder_from_row(row: sqlite3.Row) -> Reminder:
    constraint, safety = constraint_and_safety(row["constraint_json"])
    return Reminder(
        id=row["id"],
        user=row["user"],
        text=row["text"],
        kind=ReminderKind(row["kind"]),
        cue=row["cue"],
        constraint=constraint,
        safety=safety,
        task=row["task"],
        turn_id=row["turn_id"],
        created_at=dt(row["created_at"]),
        superseded_by=row["superseded_by"],
        shared=bool(row["shared"]),
        confidence=row["confidence"],
        confirmed=bool(row["confirmed"]),
        part_of=row["part_of"],
    )


# -- dialogues and turns ---------------------------------------------------------------------


def dialogue_row(dialogue: Dialogue) -> tuple[Any, ...]:
    scene = dialogue.scene
    return (
        dialogue.id,
        dialogue.user,
        dialogue.task,
        dumps(scene.model_dump(mode="json")) if scene is not None else None,
        dialogue.image_hash,
        dialogue.status,
        plan_json(dialogue.final_plan),
        dumps(list(dialogue.case_ids)),
        ts(dialogue.created_at),
    )


def dialogue_from_row(row: sqlite3.Row) -> Dialogue:
    scene = row["scene_json"]
    return Dialogue(
        id=row["id"],
        user=row["user"],
        task=row["task"],
        scene=Scene.model_validate_json(scene) if scene else None,
        image_hash=row["image_hash"],
        status=row["status"],
        final_plan=plan_from_json(row["final_plan_json"]),
        case_ids=json.loads(row["case_ids_json"]),
        created_at=dt(row["created_at"]),
    )


def turn_row(turn: Turn) -> tuple[Any, ...]:
    return (
        turn.id,
        turn.dialogue_id,
        turn.index,
        TurnRole(turn.role).value,
        turn.text,
        plan_json(turn.plan),
        dumps([cue.model_dump(mode="json") for cue in turn.cues]),
        None if turn.approved is None else int(turn.approved),
        ts(turn.created_at),
        dumps([r.model_dump(mode="json", exclude_none=True) for r in turn.refused]),
    )


def turn_from_row(row: sqlite3.Row) -> Turn:
    return Turn(
        id=row["id"],
        dialogue_id=row["dialogue_id"],
        index=row["idx"],
        role=TurnRole(row["role"]),
        text=row["text"],
        plan=plan_from_json(row["plan_json"]),
        cues=[Cue.model_validate(cue) for cue in json.loads(row["cues_json"])],
        approved=_optional_bool(row["approved"]),
        created_at=dt(row["created_at"]),
        refused=[SafetyRefusal.model_validate(r) for r in json.loads(row["refused_json"])],
    )


# -- cases -----------------------------------------------------------------------------------


def case_row(case: Case) -> tuple[Any, ...]:
    return (
        case.id,
        case.user,
        case.task,
        plan_json(case.plan),
        case.scene,
        float(case.priority),
        float(case.gradient),
        int(case.use_count),
        int(case.shared),
        ts(case.created_at),
    )


def cases_from_rows(rows: Iterable[Sequence[Any]]) -> list[Case]:
    """Rows of ``CASE_SELECT`` -> cases: the hot path of retrieval over 100k cases, so plans
    decoded once per distinct plan text and Action objects (frozen) are shared."""
    actions: ActionCache = {}
    plans: dict[str, list[Action]] = {}
    cases = []
    for row in rows:
        plan = plans.get(row[3])
        if plan is None:
            plan = plans[row[3]] = plan_from_json(row[3], actions)
        cases.append(
            Case(
                id=row[0],
                user=row[1],
                task=row[2],
                plan=list(plan),
                scene=row[4],
                priority=row[5],
                gradient=row[6],
                use_count=row[7],
                shared=bool(row[8]),
                created_at=dt(row[9]),
            )
        )
    return cases
