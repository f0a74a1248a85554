"""The memory adapter: the member's reminders, ranked for this task and grounded in this scene.

It plays the fine-tuned adapter's role offline. A reminder becomes a cue when it applies to the
task (its scope) and to the observation (the objects it talks about are in the scene); the cue
sentence then names the scene's objects and the state they are in now ("The stove is on now:
switch it off when you finish."). A rule about a category ("fruit", "drink") reaches every object
of that category; a placement shown for some objects reaches their unseen look-alikes through
the objects' categories and the similarity of their names.
Reminders nobody could structure still reach language-model planners as raw text cues.
"""

from __future__ import annotations

import math
from collections import Counter
from collections.abc import Sequence
from pathlib import Path
from typing import ClassVar

import numpy as np

from alignbot.cues.base import CueRequest
from alignbot.cues.similarity import NameSimilarity
from alignbot.domain.constraints import apply_identities, end_state, matching
from alignbot.domain.matching import content_tokens, tokens
from alignbot.domain.world import WorldState, world_from_scene
from alignbot.reminders.scope import applies, families
from alignbot.types import Constraint, Cue, Reminder

_STATE_WORDS = {"switchoff": "on", "close": "open"}


def _described(world: WorldState, names: set[str]) -> str:
    listed = sorted(names)[:4]
    text = ", ".join(f'"{n}"' for n in listed)
    return text + (" ..." if len(names) > 4 else "")


def _relevance(c: Constraint, world: WorldState, task: str) -> tuple[float, str]:
    """How much this constraint bears on the scene, and a grounding note for the cue."""
    subjects = matching(world, c.subject)
    others = matching(world, c.obj) if c.obj else set()
    task_words = set(task.lower().split())
    if c.type in ("prefer", "avoid", "identify", "keep_apart"):
        if not subjects and not (c.type == "prefer" and others):
            return 0.0, ""
        note = f"here: {_described(world, subjects)}" if subjects else ""
        if c.type == "prefer" and not subjects:
            note = f"none of {_described(world, others)} qualifies"
        return 1.0 + 0.5 * bool(task_words & set(c.subject.split())), note
    if c.type == "place":
        if not others or not subjects:
            return 0.0, ""
        return 1.0, f"here: {_described(world, subjects)}"
    # ordering / end-state rules: the appliance or container must be in the scene
    if not subjects:
        return 0.0, ""
    live = {
        n
        for n in subjects
        if (c.action == "switchoff" and n in world.switched_on)
        or (c.action == "close" and world.is_open(n))
    }
    if live:
        state = _STATE_WORDS.get(c.action or "", "")
        return 1.5, f"{_described(world, live)} {'is' if len(live) == 1 else 'are'} {state} now"
    return 1.0, ""


def _task_affinity(reminder: Reminder, c: Constraint, task: str) -> float:
    """How near the task a reminder was given in is to this one (1.0 when said in general).

    A reminder with an explicit scope has already passed ``applies``; one said during a task
    without a scope ranks higher for similar tasks, placements most of all.
    """
    if c.scope is not None or not reminder.task:
        return 1.0
    said, now = content_tokens(reminder.task), content_tokens(task)
    overlap = len(said & now) / max(len(said | now), 1)
    floor = 0.4 if c.type == "place" else 0.7
    return floor + (1.0 - floor) * overlap


def _grounded_text(reminder: Reminder, note: str) -> str:
    text = (reminder.cue or reminder.text).strip()
    if note:
        text = text.rstrip(".") + f" ({note})."
    return text


class MemoryCueGenerator:
    name: ClassVar[str] = "memory"

    def __init__(
        self,
        max_cues: int = 12,
        include_unstructured: bool = True,
        cache_dir: Path | None = None,
        semantic: bool = True,
        **_: object,
    ) -> None:
        self.max_cues = max_cues
        self.include_unstructured = include_unstructured
        self.similarity = NameSimilarity(cache_dir) if semantic else None

    def generate(self, request: CueRequest) -> list[Cue]:
        # an unsure reading the member has not confirmed reaches the planner as a note only
        reminders = [_enforceable(r) for r in request.reminders if r.active]
        world = world_from_scene(request.scene) if request.scene and request.scene.objects else None
        if world is not None:
            identities = [
                r.constraint for r in reminders if r.constraint and r.constraint.type == "identify"
            ]
            world = apply_identities(world, identities)
        support = Counter(rule_key(r.constraint) for r in reminders if r.constraint)
        cues: list[Cue] = []
        for order, reminder in enumerate(reminders):
            cue = self._cue(reminder, request.task, world, order, len(reminders))
            if cue is not None:
                if reminder.constraint is not None:
                    # a rule the member has had to repeat matters to them: rank it higher
                    cue.score += 0.25 * math.log(support[rule_key(reminder.constraint)])
                cues.append(cue)
        if world is not None and families(request.task) & {"tidying", "storing"}:
            cues += self._extended_placements(reminders, world, request.task)
        cues.sort(key=lambda cue: -cue.score)
        return _within_budget(_dedupe(cues), self.max_cues, world, request.task)

    def _extended_placements(
        self, reminders: Sequence[Reminder], world: WorldState, task: str
    ) -> list[Cue]:
        """Placements shown for some objects, extended to similar objects no rule names."""
        rules = [
            r
            for r in reminders
            if r.constraint is not None
            and r.constraint.type == "place"
            and r.constraint.obj
            and applies(r.constraint.scope, task)
            and matching(world, r.constraint.obj)
        ]
        if not rules or self.similarity is None or not self.similarity.available:
            return []
        places = [r.constraint for r in rules if r.constraint is not None]
        covered = set().union(*(matching(world, c.subject) for c in places))
        homes = set().union(*(matching(world, c.obj) for c in places))
        categories = {world.objects[n].category for n in covered}
        strays = sorted(
            n
            for n, o in world.objects.items()
            if "movable" in o.affordances
            and n not in covered | homes
            and o.category not in categories
        )
        if not strays:
            return []
        subjects = [c.subject for c in places]
        scores = self.similarity.similarity([_label_of(world, n) for n in strays], subjects)
        cues = []
        for row, name in enumerate(strays):
            best = _best_home(scores[row], rules)
            if best is None:
                continue
            rule, score = best
            assert rule.constraint is not None
            cues.append(
                Cue(
                    kind=rule.kind,
                    text=f"Put the {name} in the {rule.constraint.obj} too, as with the "
                    f"{rule.constraint.subject}.",
                    constraint=Constraint(type="place", subject=name, obj=rule.constraint.obj),
                    reminder_id=rule.id,
                    author=rule.user,
                    score=0.8 * score,
                )
            )
        return cues

    def _cue(
        self, reminder: Reminder, task: str, world: WorldState | None, order: int, total: int
    ) -> Cue | None:
        recency = 0.1 * (order + 1) / max(total, 1)  # later reminders rank a little higher
        c = reminder.constraint
        if c is None:
            if not self.include_unstructured or (
                reminder.task and not applies(reminder.task, task)
            ):
                return None
            return Cue(
                kind=reminder.kind,
                text=reminder.cue or reminder.text,
                reminder_id=reminder.id,
                author=reminder.user,
                score=0.2 + recency,
            )
        if not applies(c.scope, task):
            return None
        if world is None:  # no observation: rank by the task alone
            return Cue(
                kind=reminder.kind,
                text=reminder.cue or reminder.text,
                constraint=c,
                reminder_id=reminder.id,
                author=reminder.user,
                score=_task_affinity(reminder, c, task) + recency,
            )
        relevance, note = _relevance(c, world, task)
        if relevance <= 0:
            return None
        score = relevance * _task_affinity(reminder, c, task) + recency
        return Cue(
            kind=reminder.kind,
            text=_grounded_text(reminder, note),
            constraint=c,
            reminder_id=reminder.id,
            author=reminder.user,
            score=score,
        )


def _enforceable(reminder: Reminder) -> Reminder:
    if reminder.confirmed or reminder.constraint is None:
        return reminder
    return reminder.model_copy(update={"constraint": None, "cue": reminder.text})


def rule_key(c: Constraint) -> tuple[object, ...]:
    """What a rule asks, whatever words or scope said it (repetitions count together)."""
    end = end_state(c)
    if end is not None:
        return ("end", end[0], " ".join(tokens(end[1])))
    subject, other = " ".join(tokens(c.subject)), " ".join(tokens(c.obj or ""))
    return (c.type, subject, other, c.action, c.trigger, c.trigger_subject)


SIMILAR_ENOUGH = 0.45  # cosine of all-MiniLM-L6-v2 name embeddings
CLEAR_MARGIN = 0.05  # over the best other destination


def _label_of(world: WorldState, name: str) -> str:
    category = world.objects[name].category
    return f"{name} ({category})" if category and category not in name else name


def _best_home(scores: np.ndarray, rules: Sequence[Reminder]) -> tuple[Reminder, float] | None:
    """The rule whose subject is most like the object, if clearly more than other homes."""
    by_home: dict[str, tuple[float, Reminder]] = {}
    for score, rule in zip(scores.tolist(), rules, strict=True):
        home = (rule.constraint.obj or "") if rule.constraint else ""
        if home not in by_home or score > by_home[home][0]:
            by_home[home] = (score, rule)
    ranked = sorted(by_home.values(), key=lambda item: -item[0])
    best_score, best_rule = ranked[0]
    runner_up = ranked[1][0] if len(ranked) > 1 else -1.0
    if best_score < SIMILAR_ENOUGH or best_score - runner_up < CLEAR_MARGIN:
        return None
    return best_rule, best_score


def _within_budget(cues: list[Cue], budget: int, world: WorldState | None, task: str) -> list[Cue]:
    """The best ``budget`` cues, but never without a placement or identity the plan may need.

    Which objects the plan touches is only known after planning, so these are kept beyond the
    budget: identities of scene objects, placements of objects the request names, and when
    the request tidies or stores things, placements of every scene object. The budget drops
    only the others.
    """
    if world is None:
        return cues[:budget]
    storing = bool(families(task) & {"tidying", "storing"})
    named = content_tokens(task)

    def protected(cue: Cue) -> bool:
        return _names_scene_object(cue, world, storing, named)

    kept = [c for c in cues if protected(c)]
    others = [c for c in cues if not protected(c)]
    chosen = {id(c) for c in kept} | {id(c) for c in others[: max(budget - len(kept), 0)]}
    return [c for c in cues if id(c) in chosen]


def _names_scene_object(cue: Cue, world: WorldState, storing: bool, named: set[str]) -> bool:
    c = cue.constraint
    if c is None or c.type not in ("place", "identify"):
        return False
    subjects = matching(world, c.subject)
    if not subjects:
        return False
    if c.type == "identify":
        return True
    asked = bool(named & (content_tokens(c.subject) | {t for n in subjects for t in tokens(n)}))
    return (storing or asked) and bool(c.obj and matching(world, c.obj))


def _dedupe(cues: Sequence[Cue]) -> list[Cue]:
    seen: set[object] = set()
    kept = []
    for cue in cues:
        key: object = rule_key(cue.constraint) if cue.constraint else cue.text.lower()
        if key in seen:
            continue
        seen.add(key)
        kept.append(cue)
    return kept
