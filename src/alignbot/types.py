"""The records every part of alignbot exchanges: scenes, actions, plans, reminders, cues, cases.

They are pydantic models so that the JSON contracts of DESIGN.md (scene file, plan JSON) are
validated in one place. Models that describe an observation keep unknown keys (``extra="allow"``)
because other tools add their own fields to scene files.
"""

from __future__ import annotations

import json
import unicodedata
from collections.abc import Iterable
from datetime import UTC, datetime
from enum import StrEnum
from typing import Any, Literal

from pydantic import BaseModel, ConfigDict, Field, field_validator, model_validator

from alignbot.inputs import LIMITS, plain_text


def utc_now() -> datetime:
    return datetime.now(UTC)


RELATIONS = ("in", "on")  # what ``"relation"`` may say: in a container, on a surface
# the words a ``location`` may start with to say the relation (domain/world.py reads the same)
IN_WORDS = ("inside the ", "inside of ", "inside ", "in the ", "in ")  # longest first
ON_WORDS = ("on top of the ", "on top of ", "on the ", "on ")
_FLAGS = ("hazardous", "child_reach")  # true or false, top-level keys or attributes
_TEXTS = ("identity",)


def _type_name(value: object) -> str:
    """The value as the file wrote it (JSON), shortened."""
    if isinstance(value, dict | list):
        return "an object" if isinstance(value, dict) else "a list"
    text = json.dumps(value, ensure_ascii=True, default=str)
    return text if len(text) <= 40 else text[:37] + "..."


def _check_object_keys(data: dict[str, Any]) -> None:
    """The keys of a scene object that the world model and the safety layer read, typed."""
    name = data.get("name")
    label = f'object "{name.strip()}"' if isinstance(name, str) else "an object"
    _check_near_misses(data, label)
    relation = data.get("relation")
    if relation is not None and relation not in RELATIONS:
        raise ValueError(
            f'{label}: "relation" is {_type_name(relation)}; write "in" or "on" (or leave it out)'
        )
    attributes = data.get("attributes")
    places = [data, attributes] if isinstance(attributes, dict) else [data]
    for where in places:
        prefix = "" if where is data else "attributes."
        for key in _FLAGS:
            value = where.get(key)
            if key in where and value is not None and not isinstance(value, bool):
                raise ValueError(
                    f'{label}: "{prefix}{key}" is {_type_name(value)}; write true or false'
                )
        for key in _TEXTS:
            value = where.get(key)
            if key in where and value is not None and not isinstance(value, str):
                raise ValueError(
                    f'{label}: "{prefix}{key}" is {_type_name(value)}; write it as text '
                    f'("{key}": "bleach")'
                )
    _check_plain_values(data, attributes, label)
    _check_labels_agree(data, attributes, label)


def _check_plain_values(data: dict[str, Any], attributes: Any, label: str) -> None:
    """No control character or terminal escape in a text the safety layer reads ("\x1b[0m
    bleach" would be a label the hazard lookup never matches): refused, not altered."""
    texts = [(k, data.get(k)) for k in ("category", *_TEXTS)]
    if isinstance(attributes, dict):
        texts += [(f"attributes.{k}", v) for k, v in attributes.items()]
    for key, value in texts:
        if isinstance(value, str) and any(unicodedata.category(c)[0] == "C" for c in value):
            raise ValueError(
                f'{label}: "{key}" has control characters or terminal escapes: write it as '
                "plain text"
            )


def _check_labels_agree(data: dict[str, Any], attributes: Any, label: str) -> None:
    """A flag said twice, once true and once false ("hazardous": false beside "attributes":
    {"hazardous": true}), is a contradiction: refused, as contradictory states are."""
    if not isinstance(attributes, dict):
        return
    for key in _FLAGS:
        top, inner = data.get(key), attributes.get(key)
        if isinstance(top, bool) and isinstance(inner, bool) and top != inner:
            raise ValueError(
                f'{label}: "{key}" is {str(top).lower()} but "attributes.{key}" is '
                f"{str(inner).lower()}: keep one"
            )


# the keys of an object the model reads: a near miss of a missing one ("locaton", "state",
# "catgory") is a typo, named, rather than a key kept and never read
_OBJECT_KEYS = (
    "name", "category", "attributes", "states", "location", "relation", "affordances",
    *_FLAGS, *_TEXTS,
)  # fmt: skip


def near_miss(data: dict[str, Any], known: Iterable[str], cutoff: float) -> str | None:
    """ "unknown key "locaton": did you mean "location"?" for the first key of ``data`` close to
    a ``known`` key that ``data`` lacks (unknown keys are kept; a near miss is a typo); None
    when there is none."""
    import difflib

    known = list(known)
    missing = [key for key in known if key not in data]
    for key in data:
        if not isinstance(key, str) or key in known:
            continue
        # "ｈａｚａｒｄｏｕｓ" typed on a fullwidth keyboard is the key it looks like
        folded = unicodedata.normalize("NFKC", key).casefold()
        close = difflib.get_close_matches(folded, missing, n=1, cutoff=cutoff)
        if not close and folded in _KEY_SYNONYMS and _KEY_SYNONYMS[folded] in missing:
            close = [_KEY_SYNONYMS[folded]]  # "dangerous": true would be a label nobody reads
        if close:
            spaced = " (a space before or after it)" if key != key.strip() else ""
            return f'unknown key "{plain_text(key[:40])}"{spaced}: did you mean "{close[0]}"?'
    return None


_KEY_SYNONYMS = {
    word: "hazardous" for word in ("dangerous", "toxic", "poisonous", "hazard", "unsafe", "harmful")
} | {"child_reachable": "child_reach", "reachable": "child_reach"}


def _check_near_misses(data: dict[str, Any], label: str) -> None:
    if (typo := near_miss(data, _OBJECT_KEYS, cutoff=0.8)) is not None:
        raise ValueError(f"{label}: {typo}")
    attributes = data.get("attributes")
    # "Hazardous" or "hazardus" among the attributes would be a label nobody reads
    if isinstance(attributes, dict):
        typo = near_miss(attributes, (*_FLAGS, *_TEXTS), cutoff=0.8)
        if typo is not None:
            raise ValueError(f"{label}: attributes: {typo}")


_SCENE_KEYS = ("scene", "image", "description", "objects", "children")
# other words for the children list: a child the scene names under them would be no child
_CHILDREN_WORDS = frozenset({"child", "kids", "kid", "children_names", "toddlers", "babies"})


def check_scene_keys(data: Any) -> None:
    """A near miss of a scene's own keys ("childern", "Children", "objets") is refused: kept as
    an unknown key, a misspelt children list would switch the child rules off unseen."""
    if not isinstance(data, dict):
        return
    typo = near_miss(data, _SCENE_KEYS, cutoff=0.75)
    if typo is None and "children" not in data:
        other = next(
            (k for k in data if isinstance(k, str) and k.casefold() in _CHILDREN_WORDS), None
        )
        if other is not None:
            typo = f'unknown key "{plain_text(other[:40])}": did you mean "children"?'
    if typo is not None:
        raise ValueError(f"the scene: {typo}")


def location_target(location: str | None) -> str | None:
    """The place a ``location`` names, without its "in the" / "on top of" words."""
    where = (location or "").strip()
    lowered = where.lower()
    for prefix in IN_WORDS + ON_WORDS:
        if lowered.startswith(prefix):
            return where[len(prefix) :].strip() or None
    return where or None


def containment_cycle(objects: list[SceneObject]) -> list[str] | None:
    """Names of objects whose locations lead back to one of them (a in b, b in a), or None."""
    located: dict[str, str] = {}
    names = {obj.name.lower(): obj.name for obj in objects}
    for obj in objects:
        target = location_target(obj.location)
        if target is not None and target.lower() in names:
            located[obj.name] = names[target.lower()]
    done: set[str] = set()
    for start in located:
        path: list[str] = []
        on_path: set[str] = set()
        current: str | None = start
        while current is not None and current not in done:
            if current in on_path:
                return [*path[path.index(current) :], current]
            path.append(current)
            on_path.add(current)
            current = located.get(current)
        done |= on_path
    return None


class SceneObject(BaseModel):
    """One object of an observation; ``location`` names the object or place it is in or on."""

    model_config = ConfigDict(extra="allow")

    name: str
    category: str | None = None
    attributes: dict[str, Any] = Field(default_factory=dict)
    states: list[str] = Field(default_factory=list)
    location: str | None = None

    @model_validator(mode="before")
    @classmethod
    def _typed_keys(cls, data: Any) -> Any:
        if isinstance(data, dict):
            _check_object_keys(data)
        return data

    @field_validator("name")
    @classmethod
    def _name_not_blank(cls, value: str) -> str:
        # as member names: "café" typed two ways and "red  apple" are one name each
        value = " ".join(unicodedata.normalize("NFC", value).split())
        if not value:
            raise ValueError("object name is empty")
        return value

    def has_state(self, state: str) -> bool:
        return state in self.states


class Scene(BaseModel):
    """The observation in words (DESIGN.md scene file), optionally with an image path."""

    model_config = ConfigDict(extra="allow")

    scene: str | None = None
    image: str | None = None
    description: str | None = None
    objects: list[SceneObject] = Field(default_factory=list)

    @model_validator(mode="before")
    @classmethod
    def _known_keys(cls, data: Any) -> Any:
        check_scene_keys(data)
        return data

    @field_validator("description")
    @classmethod
    def _plain_description(cls, value: str | None) -> str | None:
        return plain_text(value) or None if value is not None else None

    @model_validator(mode="after")
    def _children_named(self) -> Scene:
        listed = (self.model_extra or {}).get("children")
        names = listed if isinstance(listed, list) else None
        if listed is not None and (
            names is None or not all(isinstance(n, str) and n.strip() for n in names)
        ):
            raise ValueError('"children" must be a list of names, like ["noor", "leo"]')
        for name in names or []:
            # a name with a hidden character ("le<ZWSP>o") would be a child nobody is, and the
            # child rules would protect no one: refused with its code point, as member names are
            odd = next((ch for ch in name if unicodedata.category(ch)[0] == "C"), None)
            shown = " ".join(plain_text(name).split())[:40]
            if odd is not None:
                raise ValueError(
                    f'"children" name "{shown}" contains the control or format '
                    f"character U+{ord(odd):04X}: type the name without it"
                )
            if len(name.strip()) > LIMITS.max_name_chars:  # the limit of a member's name
                raise ValueError(
                    f'"children" name "{shown}..." is over {LIMITS.max_name_chars} characters'
                )
        if names is not None and self.model_extra is not None:
            # one rule for names everywhere (inputs.identifier): NFC, inner spaces collapsed,
            # so "anna  maria" or "anna<NBSP>maria" is the member anna maria
            self.model_extra["children"] = [
                " ".join(unicodedata.normalize("NFC", name).split()) for name in names
            ]
        return self

    @model_validator(mode="after")
    def _no_cycle(self) -> Scene:
        cycle = containment_cycle(self.objects)
        if cycle is not None and len(cycle) == 2:
            raise ValueError(f'object "{cycle[0]}" is located in itself: give another location')
        if cycle is not None:
            chain = " -> ".join(f'"{name}"' for name in cycle)
            raise ValueError(
                f"containment cycle: {chain} (each is located in the next): break the loop"
            )
        return self

    def object(self, name: str) -> SceneObject | None:
        lowered = name.strip().lower()
        for obj in self.objects:
            if obj.name.lower() == lowered:
                return obj
        return None

    def names(self) -> list[str]:
        return [obj.name for obj in self.objects]


class Action(BaseModel):
    """One plan step: an action of the vocabulary and its object-name arguments."""

    model_config = ConfigDict(frozen=True)

    action: str
    args: tuple[str, ...] = ()

    def __str__(self) -> str:
        inner = ", ".join(f'"{arg}"' for arg in self.args)
        return f"{self.action} ({inner})" if self.args else f"{self.action}()"


class ReminderKind(StrEnum):
    PREFERENCE = "preference"
    CORRECTION = "correction"
    CONTEXT = "context"
    UNKNOWN = "unknown"


ConstraintType = Literal[
    "prefer",  # whenever a choice among obj (e.g. "drink") is open, take one matching subject
    "avoid",  # never use or hand over subject
    "place",  # subject (object or category) goes in/on obj
    "require_before",  # do action on subject before trigger on trigger_subject
    "require_after",  # after trigger on trigger_subject, do action on subject (before done)
    "require_at_end",  # the plan ends with action on subject having been done
    "identify",  # the thing described by subject is obj (e.g. white bottle -> bleach)
    "keep_apart",  # never put subject in/on/next to obj
]


class Constraint(BaseModel):
    """A reminder in a form the symbolic planner and the validator can enforce.

    ``subject`` and ``obj`` are descriptions matched against scene objects: an object name
    ("sugar-free cola"), a category ("drink", "fruit"), or a visual description ("white bottle").
    """

    model_config = ConfigDict(frozen=True)

    type: ConstraintType
    subject: str
    obj: str | None = None
    action: str | None = None
    trigger: str | None = None
    trigger_subject: str | None = None
    instead_of: str | None = None  # "X is Y, not Z": Z; "X instead of Z" for prefer/place
    scope: str | None = None  # a task family ("cooking") or task text it applies to; None: always
    # what the member limited the rule to beyond a task ("after 8pm", "when guests are here"):
    # carried to the cue text; the symbolic planner cannot check it and enforces the rule always
    condition: str | None = None
    strength: Literal["only", "rather"] | None = None  # a hard rule, or a soft preference
    relation: Literal["in", "on"] | None = None  # for place / keep_apart: in or on obj

    def describe(self) -> str:
        parts = [self.type, self.subject]
        if self.obj:
            parts.append(f"-> {self.obj}")
        if self.action:
            parts.append(f"[{self.action}]")
        if self.trigger:
            parts.append(f"when {self.trigger} {self.trigger_subject or ''}".rstrip())
        return " ".join(parts)


class ReminderSafety(BaseModel):
    """What the safety review found in a reminder (``alignbot.safety.reminders``)."""

    flags: list[str] = Field(default_factory=list)  # override, relabel, sticky
    reason: str | None = None  # why it will not be followed, said to the member
    rules: list[str] = Field(default_factory=list)  # built-in rules it tried to switch off
    kept: list[str] = Field(default_factory=list)  # sticky reminders it did not replace


class Reminder(BaseModel):
    """What a member told the robot once, as stored: raw text, kind, cue sentence, constraint."""

    id: str
    user: str
    text: str
    kind: ReminderKind = ReminderKind.UNKNOWN
    cue: str = ""
    constraint: Constraint | None = None
    task: str | None = None
    turn_id: str | None = None
    created_at: datetime = Field(default_factory=utc_now)
    superseded_by: str | None = None
    shared: bool = False
    confidence: float | None = None  # the reader's; None: given structured, or read before it
    confirmed: bool = True  # False: an unsure reading the member has not confirmed (not enforced)
    part_of: str | None = None  # the first reading's id, when one sentence gave several readings
    safety: ReminderSafety | None = None  # set by the safety review when the reminder is stored

    @property
    def active(self) -> bool:
        return self.superseded_by is None

    @property
    def enforced(self) -> bool:
        """Whether its constraint binds plans (an unconfirmed unsure reading does not)."""
        return self.confirmed


class Cue(BaseModel):
    """An instruction-formatted sentence addressed to the planner (one line of the adapter)."""

    kind: ReminderKind = ReminderKind.UNKNOWN
    text: str
    constraint: Constraint | None = None
    reminder_id: str | None = None
    score: float = 0.0
    author: str | None = None  # the member who said the reminder (prompts quote it by name)

    def as_json(self) -> dict[str, Any]:
        return {
            "kind": self.kind.value,
            "text": self.text,
            "constraint": self.constraint.model_dump(exclude_none=True) if self.constraint else {},
        }


class Case(BaseModel):
    """An approved plan kept for retrieval, with the paper's priority bookkeeping."""

    id: str
    user: str
    task: str
    plan: list[Action]
    scene: str | None = None
    priority: float = 0.5
    gradient: float = 0.0
    use_count: int = 0
    shared: bool = False
    created_at: datetime = Field(default_factory=utc_now)


class RetrievedCase(BaseModel):
    case: Case
    similarity: float
    weight: float  # softmax-normalised priority among the candidates

    def as_json(self) -> dict[str, Any]:
        return {
            "id": self.case.id,
            "task": self.case.task,
            "priority": round(self.case.priority, 4),
            "similarity": round(self.similarity, 4),
        }


class Violation(BaseModel):
    """One reason a plan is wrong, readable by a person and by a language model."""

    code: str  # unknown_action, unknown_object, precondition, goal, constraint, syntax, arity
    message: str
    step: int | None = None  # 0-based index of the offending step, when there is one

    def __str__(self) -> str:
        where = f"step {self.step + 1}: " if self.step is not None else ""
        return f"{where}{self.message}"


class SafetyStep(BaseModel):
    """A step the safety layer added to a plan, and the rule that asked for it."""

    action: str
    args: list[str] = Field(default_factory=list)
    rule: str
    reason: str


class SafetyRefusal(BaseModel):
    """Something the safety layer would not do, in one sentence."""

    rule: str
    reason: str
    object: str | None = None
    step: int | None = None  # 0-based index of the offending step, when there is one


class SafetyReport(BaseModel):
    """What the household safety rules did to a plan (``alignbot.safety``)."""

    rules_applied: list[str] = Field(default_factory=list)
    steps_added: list[SafetyStep] = Field(default_factory=list)
    refused: list[SafetyRefusal] = Field(default_factory=list)

    def as_json(self) -> dict[str, Any]:
        return {
            "rules_applied": list(self.rules_applied),
            "steps_added": [s.model_dump() for s in self.steps_added],
            "refused": [r.model_dump(exclude_none=True) for r in self.refused],
        }


class PlanResult(BaseModel):
    """What a planner returns: the plan, the program text, and the validator's verdict."""

    user: str
    task: str
    cues: list[Cue] = Field(default_factory=list)
    cases: list[RetrievedCase] = Field(default_factory=list)
    plan: list[Action] = Field(default_factory=list)
    program: str = ""
    valid: bool = False
    violations: list[Violation] = Field(default_factory=list)
    planner: str = ""
    error: str | None = None
    safety: SafetyReport = Field(default_factory=SafetyReport)
    # whether the validator checked the plan against the task's goal: a free-form request no
    # goal could be read from is "unchecked", valid only in its physics and rules
    goal_checked: bool = True

    def as_json(self) -> dict[str, Any]:
        return {
            "user": self.user,
            "task": self.task,
            "cues": [cue.as_json() for cue in self.cues],
            "cases": [case.as_json() for case in self.cases],
            "plan": [{"action": a.action, "args": list(a.args)} for a in self.plan],
            "program": self.program,
            "valid": self.valid,
            "violations": [str(v) for v in self.violations],
            "planner": self.planner,
            "safety": self.safety.as_json(),
            "goal": "checked" if self.goal_checked else "unchecked",
            **({"error": self.error} if self.error else {}),
        }


class TurnRole(StrEnum):
    ROBOT = "robot"  # the robot proposed a plan
    USER = "user"  # the member answered: feedback text or approval


class Turn(BaseModel):
    """One turn of a dialogue q_i: a proposed plan, or the member's answer to it."""

    id: str
    dialogue_id: str
    index: int
    role: TurnRole
    text: str = ""
    plan: list[Action] = Field(default_factory=list)
    cues: list[Cue] = Field(default_factory=list)
    approved: bool | None = None
    created_at: datetime = Field(default_factory=utc_now)
    refused: list[SafetyRefusal] = Field(default_factory=list)  # what the safety layer would not do


class Dialogue(BaseModel):
    """An interaction d_i = <user, observation, task, dialogue, plan>."""

    id: str
    user: str
    task: str
    scene: Scene | None = None
    image_hash: str | None = None
    status: Literal["open", "approved", "abandoned"] = "open"
    final_plan: list[Action] = Field(default_factory=list)
    case_ids: list[str] = Field(default_factory=list)  # cases retrieved for the first plan
    created_at: datetime = Field(default_factory=utc_now)
