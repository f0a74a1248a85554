"""The safety layer's view of a household's memory: what members said is hazardous, reviews of
new reminders, and the checks an approval must pass.

Hazard knowledge is the household's, not one member's: when Alice says "the white bottle is
bleach", Bob's plans keep the bleach out of his glass too. Only active ``identify`` reminders
that name a hazardous kind count, and a reminder the review refused never does.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

from alignbot.domain.constraints import apply_identities, matching
from alignbot.domain.matching import tokens
from alignbot.domain.validator import validate
from alignbot.domain.world import WorldState, world_from_scene
from alignbot.memory.codec import constraint_and_safety
from alignbot.memory.store import Store
from alignbot.safety.children import (
    capitalise_names,
    children_in_text,
    scene_children,
    task_words,
)
from alignbot.safety.hazards import find_hazards
from alignbot.safety.health import limit_notes
from alignbot.safety.kinds import named_hazard
from alignbot.safety.layer import SafetyLayer, child_reach
from alignbot.safety.reminders import REFUSED, refused, review
from alignbot.safety.rules import rulebook
from alignbot.types import Action, Constraint, Reminder, Scene, Violation

_IDENTIFY_ROWS = (
    "SELECT user, constraint_json FROM reminders "
    "WHERE constraint_json LIKE '%\"identify\"%' AND superseded_by IS NULL AND user IN ("
    "SELECT name FROM members WHERE household = "
    "COALESCE((SELECT household FROM members WHERE name = ?), 'default'))"
)
_HOUSEHOLD_TEXTS = (
    "SELECT text FROM reminders WHERE superseded_by IS NULL AND user IN ("
    "SELECT name FROM members WHERE household = "
    "COALESCE((SELECT household FROM members WHERE name = ?), 'default'))"
)
_REVISION = "SELECT COUNT(*), MAX(id), SUM(superseded_by IS NOT NULL) FROM reminders"


@dataclass
class ApprovalCheck:
    """Why a plan may not be approved: household rules broken, member rules broken."""

    safety: list[str]
    member: list[Violation]


class HouseholdSafety:
    def __init__(self, store: Store) -> None:
        self.store = store
        self._cache: dict[str, tuple[object, list[Constraint]]] = {}

    def known_hazards(self, user: str) -> list[Constraint]:
        """Every active identity a household member gave that names a hazardous kind."""
        revision = tuple(self.store.connection.execute(_REVISION).fetchone())
        cached = self._cache.get(user)
        if cached is not None and cached[0] == revision:
            return cached[1]
        book = rulebook()
        found = []
        for row in self.store.connection.execute(_IDENTIFY_ROWS, (user,)):
            constraint, safety = constraint_and_safety(row[1])
            if constraint is None or constraint.type != "identify" or not constraint.obj:
                continue
            if safety is not None and set(safety.flags) & set(REFUSED):
                continue
            if named_hazard(constraint.obj, book) is not None:
                found.append(constraint)
        self._cache[user] = (revision, found)
        return found

    def children(self, user: str) -> list[str]:
        """The household's children: members marked as such, and those a member's reminder
        gives a child's age ("Noor is 5"). A reminder can add a child, never take one away."""
        marked = set(self.store.children(user))
        names = [m.name for m in self.store.members()]
        said: set[str] = set()
        for (text,) in self.store.connection.execute(_HOUSEHOLD_TEXTS, (user,)):
            said |= children_in_text(capitalise_names(str(text), names))
        return sorted(marked | said)

    def health_notes(self, user: str, scene: Scene | None, task: str = "") -> list[Constraint]:
        """What the health wishes about whoever the task serves keep from them in ``scene``, as
        safety-layer notes: ``user``, or the person the request names ("give Otto some milk").
        A housemate's wish counts when it names that person ("Otto is allergic to milk")."""
        if scene is None or not scene.objects:
            return []
        member = self.store.member(user)
        names = [m.name for m in self.store.members(member.household if member else "default")]
        children = sorted({*self.children(user), *scene_children(scene, [*names, user])})
        people = sorted({*names, *children, user})
        asked = task_words(task)
        served = next((p for p in people if p.lower() != user.lower() and p.lower() in asked), user)
        stored = sorted({*names, user})
        reminders = [r for n in stored for r in self.store.reminders(n, include_shared=False)]
        return limit_notes(served, followed(reminders), scene, people, children)

    def review(self, reminder: Reminder, scene: Scene | None) -> Reminder:
        """``reminder`` with the safety review's flags (nothing changes when there are none)."""
        known = self.known_hazards(reminder.user)
        hazards: dict[str, str] = {}
        if scene is not None and scene.objects:
            world = world_from_scene(scene)
            for name, hazard in find_hazards(scene, world, known).items():
                hazards[name] = hazard.label()
        for c in known:
            hazards.setdefault(c.subject, c.obj or "hazardous")
        children = {*self.children(reminder.user), *scene_children(scene, [reminder.user])}
        flags = review(reminder, hazards, children=children, reachable=child_reach(scene))
        return reminder if flags is None else reminder.model_copy(update={"safety": flags})

    def check_approval(
        self,
        plan: Sequence[Action],
        *,
        user: str,
        task: str,
        scene: Scene | None,
        constraints: Sequence[Constraint],
    ) -> ApprovalCheck:
        """What stands between ``plan`` and approval."""
        if scene is None or not scene.objects:
            return ApprovalCheck([], [])
        notes = [*constraints, *self.known_hazards(user), *self.health_notes(user, scene, task)]
        world = apply_identities(world_from_scene(scene), constraints)
        layer = SafetyLayer(
            scene, task=task, notes=notes, world=world, user=user, children=self.children(user)
        )
        _, findings = layer.check(plan)
        binding = [c for c in constraints if binds(c, world)]
        report = validate(plan, world, constraints=binding, task=task)
        member = [v for v in report.violations if v.code == "constraint"]
        return ApprovalCheck([f"{f.message} ({f.rule})" for f in findings], member)


def binds(c: Constraint, world: WorldState) -> bool:
    """Whether a member's rule asks anything of this scene: a preference is broken only when
    something preferred was there to choose, a placement only when the place exists."""
    if c.type == "prefer":
        words = tokens(c.subject)
        pool = c.obj or (words[-1] if words else c.subject)
        return bool(matching(world, c.subject) & matching(world, pool))
    if c.type == "place":
        return bool(matching(world, c.obj) - matching(world, c.subject))
    return True


def followed(reminders: Sequence[Reminder]) -> list[Reminder]:
    """The reminders a plan may follow: not those the safety review refused, nor one that
    contradicts a health or safety wish until the member confirms it replaces that wish."""
    return [r for r in reminders if not refused(r) and not (r.safety and r.safety.kept)]


__all__ = ["ApprovalCheck", "HouseholdSafety", "followed"]
