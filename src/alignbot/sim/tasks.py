"""Task specifications: what a member asks for, the goal in the domain, and how scenes vary.

A task names its room, a few phrasings of the request, a goal (literals over object queries,
``alignbot.domain.goals``), the fixtures it operates, groups of target objects to place and a
group of distractors, and the state variations of fixtures. The built-in 20 are in
``data/household.yaml``; ``docs/suite-format.md`` documents the fields.
"""

from __future__ import annotations

import math
from typing import Annotated, Literal

from pydantic import AfterValidator, BaseModel, ConfigDict, Field, StrictInt, field_validator

from alignbot.domain.goals import Goal, GoalLiteral, ObjectQuery, Predicate


def _check_weights(weights: dict[str, float]) -> dict[str, float]:
    """Weights are finite and >= 0, and at least one is above 0 (something can be drawn)."""
    for name, weight in weights.items():
        if not math.isfinite(weight) or weight < 0:
            raise ValueError(f"the weight of '{name}' must be a finite number >= 0, not {weight}")
    if sum(weights.values()) <= 0:
        raise ValueError("weights must add up to more than 0: give at least one a positive weight")
    return weights


Weighted = Annotated[dict[str, float], AfterValidator(_check_weights)]


class QuerySpec(BaseModel):
    model_config = ConfigDict(extra="forbid")

    text: str
    quantifier: Literal["the", "any", "all"] = "the"
    var: str | None = None
    movable: bool = False

    def query(self) -> ObjectQuery:
        return ObjectQuery(
            text=self.text, quantifier=self.quantifier, var=self.var, movable=self.movable
        )


def _as_query(value: object) -> object:
    """A bare string is the definite query ``the <text>``."""
    return {"text": value} if isinstance(value, str) else value


class LiteralSpec(BaseModel):
    model_config = ConfigDict(extra="forbid")

    predicate: Predicate
    target: QuerySpec
    place: QuerySpec | None = None

    _target = field_validator("target", mode="before")(_as_query)
    _place = field_validator("place", mode="before")(_as_query)

    def literal(self) -> GoalLiteral:
        return GoalLiteral(
            predicate=self.predicate,
            target=self.target.query(),
            place=self.place.query() if self.place else None,
        )


def _as_weights(value: object) -> object:
    """``[a, b]`` means equal weights; a mapping gives them."""
    if isinstance(value, list | tuple):
        return {str(item): 1.0 for item in value}
    return value


def _as_range(value: object) -> object:
    if isinstance(value, int) and not isinstance(value, bool):
        return (value, value)
    return value


# objects one group may draw: a room holds dozens, and a scene at most LIMITS.max_objects
MAX_GROUP_COUNT = 100


class ObjectGroup(BaseModel):
    """Objects drawn from ``pick`` (names, ``category:X`` or ``kind:X``), placed ``at`` places."""

    model_config = ConfigDict(extra="forbid")

    pick: list[str]
    count: tuple[StrictInt, StrictInt] = (1, 1)  # true/false are not counts
    at: Weighted
    condition: Weighted | None = None  # e.g. {dirty: 1, clean: 3}: an attribute and a state

    _count = field_validator("count", mode="before")(_as_range)
    _at = field_validator("at", "condition", mode="before")(_as_weights)

    @field_validator("count")
    @classmethod
    def _count_ok(cls, value: tuple[int, int]) -> tuple[int, int]:
        low, high = value
        if low < 0 or high < low or high > MAX_GROUP_COUNT:
            raise ValueError(
                f"count must be [low, high] with 0 <= low <= high <= {MAX_GROUP_COUNT}, "
                f"got {list(value)}"
            )
        return value


class TaskSpec(BaseModel):
    model_config = ConfigDict(extra="forbid")

    id: str
    scene: str
    family: str  # the task context reminders are scoped by ("cooking", "giving things"...)
    texts: list[str] = Field(min_length=1)
    goal: list[LiteralSpec] = Field(min_length=1)
    uses: list[str] = Field(default_factory=list)  # fixtures the plan operates on (targets)
    targets: list[ObjectGroup] = Field(min_length=1)
    distractors: list[ObjectGroup] = Field(min_length=1)
    fixtures: dict[str, Weighted] = Field(default_factory=dict)  # "closed, off": weight

    @field_validator("distractors", mode="before")
    @classmethod
    def _one_or_many(cls, value: object) -> object:
        return [value] if isinstance(value, dict) else value

    @field_validator("fixtures", mode="before")
    @classmethod
    def _fixture_weights(cls, value: object) -> object:
        if isinstance(value, dict):
            return {key: _as_weights(weights) for key, weights in value.items()}
        return value

    @property
    def text(self) -> str:
        return self.texts[0]

    def goal_model(self) -> Goal:
        return Goal(literals=[lit.literal() for lit in self.goal], description=self.text)


def split_states(key: str) -> list[str]:
    """A fixture-variation key ``"closed, off"`` as its states."""
    return [part.strip() for part in key.split(",") if part.strip()]
