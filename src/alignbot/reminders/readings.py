"""What one clause means before the clauses of a reminder are combined into one constraint.

A ``Reading`` is a candidate constraint read from a main clause; a ``Modifier`` is what a
subordinate clause adds ("whenever you cook": a scope; "after opening it": a trigger; "when you
are done": the end of the task). ``Context`` carries what every clause may need: the member,
other people's names, the task's nouns and the scene.
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace
from typing import Any, cast

from alignbot.types import Constraint, ConstraintType, Scene


@dataclass
class Reading:
    type: str
    subject: str
    obj: str | None = None
    action: str | None = None
    trigger: str | None = None
    trigger_subject: str | None = None
    instead_of: str | None = None
    scope: str | None = None
    strength: int = 2  # 1: weak (a bare mention, a complaint), 2: a rule, 3: explicit
    hint: str | None = None  # the frame's own idea of the kind: "context", "correction"...
    reason: bool = False  # read from a "because ..." clause: never the main constraint

    def with_(self, **changes: Any) -> Reading:
        return replace(self, **changes)

    def constraint(self) -> Constraint:
        trigger = self.trigger
        same_thing = not self.trigger_subject or self.trigger_subject == self.subject
        if self.action == "switchoff" and trigger == "grab" and same_thing:
            trigger = "switchon"  # "switch it off after using it": using an appliance is running it
        return Constraint(
            type=cast(ConstraintType, self.type),
            subject=self.subject,
            obj=self.obj or None,
            action=self.action,
            trigger=trigger,
            trigger_subject=self.trigger_subject or None,
            instead_of=self.instead_of or None,
            scope=self.scope or None,
        )


@dataclass
class Modifier:
    connective: str  # before | after | when | end | first
    end: bool = False
    scope: str | None = None
    trigger: str | None = None
    trigger_np: str | None = None  # what the trigger acts on; "" when unnamed ("put things in")
    dest: str | None = None  # where the trigger puts things ("in the drawer")
    container: str | None = None  # what things are taken out of ("out of the fridge")
    want: str | None = None  # "when I ask for a drink" -> "drink"
    verb: str | None = None  # the verb the clause was built on
    mentions: list[str] = field(default_factory=list)

    @property
    def is_before(self) -> bool:
        return self.connective in {"before", "first", "until", "till"}


@dataclass
class Context:
    user: str
    names: frozenset[str] = frozenset()  # other people named in the text
    task: str | None = None
    task_nouns: tuple[str, ...] = ()
    scene: Scene | None = None
    referent: str | None = None  # what "it" means now: the last thing talked about
    flags: set[str] = field(default_factory=set)  # kind evidence collected while reading
    clause: set[str] = field(default_factory=set)  # the lead-in flags of the clause being read
