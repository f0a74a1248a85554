"""Who may see and change what: every dialogue and reminder id is checked against the member.

A member sees their own dialogues and cases, their own reminders, and the reminders (and
cases) other members of their household marked shared. An annotator also sees and edits every
reminder of their household. Anything else is reported as not found, so ids of other
households' data cannot be probed; a shared reminder the member may see but not edit is
forbidden.
"""

from __future__ import annotations

from alignbot.errors import AlignbotError
from alignbot.memory.store import Member, Store
from alignbot.types import Case, Dialogue, Reminder
from alignbot.web.roles import Roles


class NotFound(AlignbotError):
    """The id does not exist, or belongs to someone the member may not see."""


class Forbidden(AlignbotError):
    """The member may see this but not change it."""


def own_dialogue(store: Store, member: Member, dialogue_id: str) -> Dialogue:
    dialogue = store.dialogue(dialogue_id)
    if dialogue is None or dialogue.user != member.name:
        raise NotFound(f"no dialogue {dialogue_id!r}")
    return dialogue


def household_names(store: Store, member: Member) -> set[str]:
    return {m.name for m in store.members(member.household)}


def can_see_reminder(store: Store, roles: Roles, member: Member, reminder: Reminder) -> bool:
    if reminder.user == member.name:
        return True
    if reminder.user not in household_names(store, member):
        return False
    return reminder.shared or roles.is_annotator(member.name)


def can_edit_reminder(roles: Roles, member: Member, reminder: Reminder) -> bool:
    """Own reminders, or (annotators) any the member can see: call after ``can_see_reminder``."""
    return reminder.user == member.name or roles.is_annotator(member.name)


def visible_reminder(store: Store, roles: Roles, member: Member, reminder_id: str) -> Reminder:
    reminder = store.reminder(reminder_id)
    if reminder is None or not can_see_reminder(store, roles, member, reminder):
        raise NotFound(f"no reminder {reminder_id!r}")
    return reminder


def editable_reminder(store: Store, roles: Roles, member: Member, reminder_id: str) -> Reminder:
    reminder = visible_reminder(store, roles, member, reminder_id)
    if not can_edit_reminder(roles, member, reminder):
        raise Forbidden(
            f"reminder {reminder_id} belongs to {reminder.user}; only they or an "
            "annotator can edit it"
        )
    return reminder


def visible_reminders(
    store: Store, roles: Roles, member: Member, *, active_only: bool = True
) -> list[Reminder]:
    """What the member may review, oldest first: the household's, for an annotator."""
    if not roles.is_annotator(member.name):
        return store.reminders(member.name, include_shared=True, active_only=active_only)
    found: list[Reminder] = []
    for name in sorted(household_names(store, member) | {member.name}):
        found.extend(store.reminders(name, include_shared=False, active_only=active_only))
    return sorted(found, key=lambda r: (r.created_at, r.id))


def visible_cases(store: Store, member: Member) -> list[Case]:
    return store.cases(member.name, include_shared=True)


def export_members(store: Store, roles: Roles, member: Member) -> list[str]:
    """Whose data the member may export: their own, or the household's for an annotator."""
    if roles.is_annotator(member.name):
        return sorted(household_names(store, member) | {member.name})
    return [member.name]
