"""The cue-generation set D_c: per (user, task, observation), all the user's reminders for it.

A group's reminders are those given in its dialogues, those given for its task, and the user's
task-less ones that the memory adapter would apply to it. They are consolidated into one
canonical cue list (``alignbot.cues.format``), so the adapter writes every cue in one answer and
its text parses back into cues. Reminders given outside any dialogue have no observation: they
are asked with the blank canvas, and with a few unrelated pictures whose answer is the same, so
the adapter learns that those cues do not hang on the image.
"""

from __future__ import annotations

import logging
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field

from alignbot.cues.base import CueRequest
from alignbot.memory.store import Store
from alignbot.training.images import BLANK_KEY
from alignbot.training.observations import Observation
from alignbot.types import Cue, Reminder, Scene

log = logging.getLogger(__name__)
MAX_REQUESTS = 8  # requests a task-less reminder is trained under (each adds rows)


@dataclass
class CueGroup:
    user: str
    task: str
    scenario: str  # the observation key (BLANK_KEY: none)
    scene: Scene | None = None
    reminders: list[Reminder] = field(default_factory=list)


def norm_task(task: str | None) -> str:
    return " ".join((task or "").lower().split())


def _turn_ids(store: Store, observation: Observation) -> dict[str, set[str]]:
    """Dialogue id -> the ids of its turns."""
    return {d.id: {t.id for t in store.turns(d.id)} for d in observation.dialogues}


def _applies_untasked(reminder: Reminder, user: str, task: str, scene: Scene | None) -> bool:
    """Would the memory adapter give this task-less reminder as a cue here?"""
    from alignbot.cues.memory import MemoryCueGenerator

    request = CueRequest(user=user, task=task, scene=scene, reminders=[reminder])
    return bool(MemoryCueGenerator().generate(request))


def _belongs(r: Reminder, turns: set[str], user: str, task: str, scene: Scene | None) -> bool:
    """Given in the group's dialogues, or for its task, or task-less and applicable to it."""
    if r.turn_id and r.turn_id in turns:
        return True
    if r.task:
        return norm_task(r.task) == norm_task(task)
    return not r.turn_id and _applies_untasked(r, user, task, scene)


def _members(
    reminders: Sequence[Reminder], turns: set[str], user: str, task: str, scene: Scene | None
) -> list[Reminder]:
    return [r for r in reminders if _belongs(r, turns, user, task, scene)]


def observed_groups(store: Store, observations: Iterable[Observation]) -> list[CueGroup]:
    """One group per (user, task) of each observation's dialogues."""
    groups: dict[tuple[str, str, str], CueGroup] = {}
    turns_of: dict[tuple[str, str, str], set[str]] = {}
    for obs in observations:
        turn_ids = _turn_ids(store, obs)
        for dialogue in obs.dialogues:
            key = (dialogue.user, norm_task(dialogue.task), obs.key)
            groups.setdefault(key, CueGroup(dialogue.user, dialogue.task, obs.key, obs.scene))
            turns_of.setdefault(key, set()).update(turn_ids[dialogue.id])
    for key, group in groups.items():
        active = store.reminders(group.user, include_shared=True)
        group.reminders = _members(active, turns_of[key], group.user, group.task, group.scene)
    return list(groups.values())


def requests_for(store: Store, reminder: Reminder) -> list[str]:
    """Requests to ask a reminder said outside any task under ("only sugar-free drinks for
    me"): the user's own past requests, else the household requests of the built-in suite,
    those its scope reaches. The adapter then learns it as a rule for every such request."""
    from alignbot.reminders.scope import applies, families
    from alignbot.sim.suite import load_suite

    scope = reminder.constraint.scope if reminder.constraint else None
    asked = [d.task for d in store.dialogues(user=reminder.user)]
    if not asked:
        suite = load_suite(None)
        asked = [suite.task(task_id).text for task_id in suite.tasks]
    tasks = [t for t in dict.fromkeys(asked) if applies(scope, t)]
    # a cue that names a kind of task ("give Bob ... drinks") is asked under those tasks
    kinds = families(reminder.cue or reminder.text)
    related = [t for t in tasks if families(t) & kinds] if kinds else []
    return (related or tasks)[:MAX_REQUESTS]


def unobserved_groups(store: Store, covered: Iterable[CueGroup]) -> list[CueGroup]:
    """Groups for reminders with a task that no stored dialogue of their user covers."""
    seen = {(g.user, norm_task(g.task)) for g in covered}
    groups: dict[tuple[str, str], CueGroup] = {}
    skipped = 0
    for r in store.all_reminders():
        if not r.active:
            continue
        if not r.task:
            if any(g.user == r.user for g in covered):
                continue  # it reaches the user's observed groups where it applies
            tasks = requests_for(store, r)
            skipped += not tasks
            for task in tasks:
                key = (r.user, norm_task(task))
                if key not in seen:
                    groups.setdefault(key, CueGroup(r.user, task, BLANK_KEY))
            continue
        key = (r.user, norm_task(r.task))
        if key not in seen:
            groups.setdefault(key, CueGroup(r.user, r.task.strip(), BLANK_KEY))
    for group in groups.values():
        active = store.reminders(group.user, include_shared=True)
        group.reminders = _members(active, set(), group.user, group.task, None)
    if skipped:
        log.warning(
            "%d reminder(s) have neither a task nor a dialogue: no D_c row asks for them", skipped
        )
    return list(groups.values())


def consolidate(reminders: Sequence[Reminder]) -> list[Cue]:
    """One cue per distinct rule, oldest first (cumulative reminders of many rounds)."""
    seen: set[object] = set()
    cues = []
    for r in sorted(reminders, key=lambda item: (item.created_at, item.id)):
        # an unsure reading nobody confirmed is taught as the member's words, not as a rule
        constraint = r.constraint if r.confirmed else None
        text = " ".join(((r.cue if r.confirmed else "") or r.text).split())
        key: object = constraint if constraint is not None else text.lower()
        if not text or key in seen:
            continue
        seen.add(key)
        cues.append(Cue(kind=r.kind, text=text, constraint=constraint, reminder_id=r.id))
    return cues


def answer_text(cues: Sequence[Cue], user: str) -> str:
    """The canonical cue list; warns when it does not read back as the same cues."""
    from alignbot.cues.format import format_cues, parse_cues

    text = format_cues(list(cues))
    back = parse_cues(text, user=user)
    if [c.text for c in back] != [c.text for c in cues]:
        log.warning("the cue list for %s does not parse back into the same cues: %.80r", user, text)
    return text
