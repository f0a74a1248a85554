"""What a member can do, shared by the pages and the JSON API; every id is checked first.

Each function runs on the store's worker thread (see ``services``) with the signed-in member.
"""

from __future__ import annotations

import re
from typing import TYPE_CHECKING, Any

from pydantic import BaseModel, ConfigDict, StrictBool, ValidationError, field_validator

from alignbot.domain.vocabulary import ACTIONS
from alignbot.errors import InputError, RuleOverrideNeeded
from alignbot.inputs import (
    LIMITS,
    clean_name,
    clean_text,
    feedback_text,
    plain_text,
    validation_message,
)
from alignbot.memory.store import Member
from alignbot.types import Case, Constraint, Reminder, ReminderKind, Scene
from alignbot.web.access import Forbidden, editable_reminder, own_dialogue
from alignbot.web.services import Backend

if TYPE_CHECKING:
    from alignbot.dialogue.session import Turnout

# the fields each constraint type needs to be enforceable (types.ConstraintType explains them)
REQUIRED_FIELDS: dict[str, tuple[str, ...]] = {
    "prefer": ("obj",),
    "avoid": (),
    "place": ("obj",),
    "identify": ("obj",),
    "keep_apart": ("obj",),
    "require_before": ("action", "trigger"),
    "require_after": ("action", "trigger"),
    "require_at_end": ("action",),
}


MAX_TASK = LIMITS.max_task_chars  # the CLI's limits, exactly (alignbot.inputs)
MAX_FEEDBACK = LIMITS.max_reminder_chars
MAX_DESCRIPTION = 5_000  # a scene in words, by the API and the form alike
# the text limits of each editable reminder field
EDIT_LIMITS = {"text": MAX_FEEDBACK, "cue": MAX_FEEDBACK, "task": MAX_TASK}


def _limit(text: str, most: int, what: str) -> str:
    if len(text) > most:
        raise InputError(f"the {what} is {len(text)} characters long: keep it under {most}")
    return text


def start_plan(
    b: Backend, member: Member, task: str, scene: Scene | None, image: bytes | None
) -> Turnout:
    _limit(task, MAX_TASK, "task")
    image_path = b.store.image_path(b.store.put_image(image)) if image else None
    turnout = b.assistant.plan(member.name, task, scene, image_path)
    b.assistant.settle_unplannable(turnout)  # no plan: closed, never left open for approve
    return turnout


def give_feedback(b: Backend, member: Member, dialogue_id: str, text: str) -> Turnout:
    own_dialogue(b.store, member, dialogue_id)
    _limit(text, MAX_FEEDBACK, "feedback")
    # empty, bare "no"/"more", or escaped bytes: refused, never a confirmed reminder
    return b.assistant.feedback(dialogue_id, feedback_text(text))


def confirm_reminder(b: Backend, member: Member, reminder_id: str) -> Reminder:
    """The member's yes to an unsure reading: it is enforced from now on."""
    reminder = editable_reminder(b.store, b.roles, member, reminder_id)
    return b.assistant.confirm([reminder], yes=True)[0]


def replace_kept(b: Backend, member: Member, reminder_id: str) -> list[str]:
    """The member confirms a reminder replaces the health or safety wishes it contradicts."""
    reminder = editable_reminder(b.store, b.roles, member, reminder_id)
    if reminder.user != member.name:
        raise Forbidden(f"only {reminder.user} can replace their own health or safety wishes")
    return b.assistant.replace_kept(reminder.id)


def approve(b: Backend, member: Member, dialogue_id: str, anyway: bool = False) -> Case | None:
    """Approve the last plan; ``anyway``: the member confirmed a plan that breaks their own
    rule (never one that breaks a household safety rule); such a plan is kept as no case."""
    own_dialogue(b.store, member, dialogue_id)
    try:
        return b.assistant.approve(dialogue_id, anyway=anyway)
    except RuleOverrideNeeded as error:  # in the web app's words, not the command line's
        raise RuleOverrideNeeded(_in_web_words(str(error))) from None


def _in_web_words(message: str) -> str:
    """A message that names a CLI command, as the web app offers the same step."""
    message = message.replace("approve --anyway", 'approve anyway (the API: "anyway": true)')
    return re.sub(r"`alignbot confirm [^`]+`", "under Reminders", message)


def abandon(b: Backend, member: Member, dialogue_id: str) -> None:
    own_dialogue(b.store, member, dialogue_id)
    b.assistant.abandon(dialogue_id)


class ConstraintEdit(Constraint):
    """A constraint as an annotator writes it: an unknown field is refused, not dropped."""

    model_config = ConfigDict(extra="forbid")


class ReminderEdit(BaseModel):
    """An annotator's correction; only the fields given change (``constraint: null`` clears)."""

    model_config = ConfigDict(extra="forbid")

    text: str | None = None
    kind: ReminderKind | None = None
    cue: str | None = None
    constraint: ConstraintEdit | None = None
    task: str | None = None
    shared: StrictBool | None = None  # true or false: "yes" is not taken for true
    # an annotator confirms that a reminder calling a known hazard safe is right
    confirm_relabel: StrictBool | None = None

    @field_validator("constraint", mode="before")
    @classmethod
    def _as_fields(cls, value: object) -> object:
        """A constraint the form already built is checked field by field like a JSON one."""
        return value.model_dump(exclude_none=True) if isinstance(value, Constraint) else value


def constraint_from_fields(fields: dict[str, str]) -> Constraint | None:
    """A constraint from form fields (blank ones dropped); None for type ``none``."""
    cleaned = {k: v.strip() for k, v in fields.items() if v and v.strip()}
    if cleaned.get("type", "none") == "none":
        return None
    try:
        return Constraint.model_validate(cleaned)
    except ValidationError as error:
        raise InputError(f"constraint: {validation_message(error.errors()[0])}") from None


# the free-text fields of a constraint, and their limits: descriptions of objects are names (one
# line, like an object name); a scope or condition may be as long as a task
CONSTRAINT_TEXT_LIMITS = {
    "subject": LIMITS.max_name_chars,
    "obj": LIMITS.max_name_chars,
    "trigger_subject": LIMITS.max_name_chars,
    "instead_of": LIMITS.max_name_chars,
    "scope": MAX_TASK,
    "condition": MAX_TASK,
}


def clean_constraint(constraint: Constraint) -> Constraint:
    """The constraint with its text fields cleaned and limited like every other edited field
    (escapes and control or format characters removed, one line); an empty subject is
    refused, an optional field empty once cleaned is dropped."""
    changes: dict[str, str | None] = {}
    for name, most in CONSTRAINT_TEXT_LIMITS.items():
        value = getattr(constraint, name)
        if value is None:
            continue
        if name != "subject" and not plain_text(value):
            changes[name] = None
            continue
        changes[name] = clean_name(value, f"the constraint's {name}", most)
    return constraint.model_copy(update=changes)


def check_constraint(constraint: Constraint) -> None:
    for name in REQUIRED_FIELDS.get(constraint.type, ()):
        if not getattr(constraint, name):
            raise InputError(f"a {constraint.type} constraint needs its {name} field")
    for name in ("action", "trigger"):
        value = getattr(constraint, name)
        if value and value not in ACTIONS:
            raise InputError(
                f"constraint {name} {value!r} is not an action; use one of: "
                + ", ".join(sorted(ACTIONS))
            )


def edit_reminder(b: Backend, member: Member, reminder_id: str, edit: ReminderEdit) -> Reminder:
    reminder = editable_reminder(b.store, b.roles, member, reminder_id)
    changes: dict[str, Any] = {}
    confirm = bool(edit.confirm_relabel)
    if confirm and not b.roles.is_annotator(member.name):
        raise Forbidden("only an annotator can confirm that a known hazard is safe")
    for name in edit.model_fields_set - {"confirm_relabel"}:
        value = getattr(edit, name)
        if name in ("text", "cue") and (value is None or not str(value).strip()):
            raise InputError(f"the reminder's {name} cannot be empty")
        if name == "shared" and value is not None and reminder.user != member.name:
            raise Forbidden(f"only {reminder.user} can share or unshare their reminder")
        if name in ("kind", "shared") and value is None:  # sent as null: no value to set
            raise InputError(f'"{name}" cannot be null: send a value or leave it out')
        if name in EDIT_LIMITS and isinstance(value, str) and value.strip():
            value = clean_text(value, f"the reminder's {name}", EDIT_LIMITS[name])
        changes[name] = value.strip() if isinstance(value, str) else value
    if changes.get("task") == "":
        changes["task"] = None
    if changes.get("constraint") is not None:
        changes["constraint"] = clean_constraint(changes["constraint"])
        check_constraint(changes["constraint"])
    edited = reminder.model_copy(update=changes)
    if {"text", "constraint", "kind"} & set(changes) and not confirm:
        # an edit is a new wish: reviewed as `remind` reviews one ("leave the stove on" flagged)
        edited = b.assistant.safety.review(edited.model_copy(update={"safety": None}), None)
    saved = b.store.update_reminder(edited)
    return b.assistant.confirm_relabel(saved.id) if confirm else saved
