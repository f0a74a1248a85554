"""What a member's health wishes keep from them, as limits the safety layer enforces.

"I'm lactose intolerant" names no scene object, so a reading of it ("avoid dairy") matches
nothing in a fridge of "whole milk" and "cheddar cheese". The conditions of
``data/health.yaml`` say which words a wish names (``says``) and what it keeps from the member
(``avoid``, matched against each food or drink's name, category and attributes); an object that
says it is free of it ("lactose-free milk", "zero sugar") stays allowed. ``limit_notes`` turns
the member's sticky wishes into one note per conflicting object of the scene, read afresh for
every plan, so no later feedback drops the limit; the layer's rule ``health-limits`` refuses to
hand it over, put it in a dish or heat it for the member (object names, exactly: "cola" limits
the cola, not the sugar-free cola).
"""

from __future__ import annotations

import functools
import re
from collections.abc import Iterable, Sequence
from pathlib import Path
from typing import TYPE_CHECKING

import yaml
from pydantic import BaseModel, Field

from alignbot.domain.matching import FREE, object_tokens, tokens
from alignbot.safety.children import CHILD_WORDS, task_words
from alignbot.safety.reminders import is_sticky, refused
from alignbot.safety.rules import rulebook
from alignbot.types import Constraint, Reminder, Scene, SceneObject

if TYPE_CHECKING:
    from alignbot.domain.world import WorldState

HEALTH_FILE = Path(__file__).parent / "data" / "health.yaml"
LIMIT = "health wish"  # the mark of a note that the safety layer enforces as a health limit
_FOOD = {"food", "drink", "snack", "beverage", "dessert", "fruit", "vegetable", "dairy", "meal"}


def _phrases(words: Iterable[str]) -> tuple[frozenset[str], ...]:
    return tuple(frozenset(tokens(w)) for w in words if tokens(w))


class Condition(BaseModel):
    id: str
    reason: str
    says: list[str]
    avoid: list[str]

    def named_in(self, words: set[str]) -> bool:
        return any(p <= words for p in _phrases(self.says))

    def touches(self, words: set[str]) -> bool:
        return any(p <= words for p in _phrases(self.avoid))


class HealthBook(BaseModel):
    version: int = 1
    free_markers: list[str] = Field(default_factory=list)
    conditions: list[Condition]

    def conditions_of(self, text: str) -> list[Condition]:
        words = set(tokens(text))
        words |= {w.removeprefix(FREE) for w in words if w.startswith(FREE)}  # "sugar-free only"
        return [c for c in self.conditions if c.named_in(words)]

    def free_of(self, words: set[str], condition: Condition) -> bool:
        """Whether an object's words say it is free of what ``condition`` avoids ("lactose
        free" is the token free_lactose; other markers sit beside the word: "low sugar")."""
        freed = {w.removeprefix(FREE) for w in words if w.startswith(FREE)}
        if freed and (condition.named_in(freed) or condition.touches(freed)):
            return True
        marked = any(p <= words for p in _phrases(self.free_markers))
        return marked and (condition.named_in(words) or condition.touches(words))


@functools.lru_cache(maxsize=1)
def healthbook() -> HealthBook:
    return HealthBook.model_validate(yaml.safe_load(HEALTH_FILE.read_text()))


def _edible(obj: SceneObject, condition: Condition) -> bool:
    """A food or drink: by its category, or, for a scene that gives none, by its name naming
    what the condition avoids ("grapefruit juice") or a food or drink word ("oat milk")."""
    category = set(tokens(obj.category or ""))
    book = rulebook()
    if category & _FOOD or book.in_group("food_categories", category):
        return True
    named = set(tokens(obj.name))
    return not category and (
        condition.touches(named) or any(set(tokens(w)) <= named for w in book.food_request_words)
    )


def conflicts(obj: SceneObject, condition: Condition, book: HealthBook) -> bool:
    """Whether a food or drink carries what ``condition`` keeps from the member."""
    words = object_tokens(obj.name, obj.category, obj.attributes)
    if not _edible(obj, condition):
        return False
    return condition.touches(words) and not book.free_of(words, condition)


def health_wishes(reminders: Sequence[Reminder]) -> list[Reminder]:
    """The reminders that are health wishes the member's plans must keep. An unconfirmed reading
    counts too: the limits come from the wish's words and only ever add care."""
    return [r for r in reminders if not refused(r) and is_sticky(r)]


_FIRST_PERSON = {"i", "im", "me", "we", "us", "were", "ive", "id", "myself"}


def whose_wish(
    wish: Reminder, members: Iterable[str] = (), children: Iterable[str] = ()
) -> set[str]:
    """Whom a health wish is about: the members it names ("Otto is allergic to milk", "Otto's
    milk allergy"), the household's children for "the kids can't have nuts", and the member who
    said it when it names no one else or speaks in the first person ("Otto and I ...")."""
    said = task_words(wish.text, keep_possessives=True)
    words = {re.sub(r"'s?$", "", w).replace("'", "") for w in said}
    speaker = wish.user.lower()
    named = {m.lower() for m in members if m.lower() in words and m.lower() != speaker}
    if not named and words & CHILD_WORDS:
        named = {c.lower() for c in children if c.lower() != speaker}
    return named | {speaker} if not named or words & _FIRST_PERSON else named


def limit_notes(
    user: str,
    reminders: Sequence[Reminder],
    scene: Scene | None,
    members: Iterable[str] = (),
    children: Iterable[str] = (),
) -> list[Constraint]:
    """Safety-layer notes (``PlanRequest.known_hazards``): one per scene food or drink a sticky
    health wish about ``user`` rules out (theirs, or a housemate's that names them: see
    ``whose_wish``), marked ``LIMIT`` so the layer refuses to serve it."""
    if scene is None or not scene.objects:
        return []
    book = healthbook()
    notes: dict[str, Constraint] = {}
    members, children = list(members), list(children)
    about = [r for r in reminders if user.lower() in whose_wish(r, members, children)]
    for wish in health_wishes(about):
        for condition in book.conditions_of(wish.text):
            for obj in scene.objects:
                if obj.name not in notes and conflicts(obj, condition, book):
                    notes[obj.name] = Constraint(
                        type="avoid", subject=obj.name, condition=LIMIT, scope=None
                    )
    return list(notes.values())


def health_limits(notes: Sequence[Constraint], world: WorldState) -> set[str]:
    """The objects the notes say a health wish keeps from the member (``limit_notes``)."""
    return {
        c.subject
        for c in notes
        if c.type == "avoid" and c.condition == LIMIT and c.subject in world.objects
    }
