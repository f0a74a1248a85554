"""Task goals in the domain: literals over objects named by description, and their check.

A goal is a conjunction of literals such as ``at(<any drink>, dining table)`` or
``heated(<the pot>)``. Objects are given as queries: ``the`` (one definite object), ``any`` (the
planner chooses, and cues decide which), ``all`` (every matching movable object). Literals that
share a query variable bind to the same object.
"""

from __future__ import annotations

import itertools
from typing import Literal

from pydantic import BaseModel, ConfigDict, Field

from alignbot.domain.matching import match_score
from alignbot.domain.world import WorldState

Predicate = Literal[
    "at",
    "in",
    "on",
    "open",
    "closed",
    "switched_on",
    "switched_off",
    "heated",
    "boiled",
    "cut",
    "brewed",
    "filled",
    "held",
]


class ObjectQuery(BaseModel):
    model_config = ConfigDict(frozen=True)

    text: str
    quantifier: Literal["the", "any", "all"] = "the"
    var: str | None = None  # literals with the same var bind to the same object
    movable: bool = False  # only objects the robot can carry (what is fetched or put away)


class GoalLiteral(BaseModel):
    model_config = ConfigDict(frozen=True)

    predicate: Predicate
    target: ObjectQuery
    place: ObjectQuery | None = None


class Goal(BaseModel):
    literals: list[GoalLiteral] = Field(default_factory=list)
    description: str = ""


def q(
    text: str,
    quantifier: Literal["the", "any", "all"] = "the",
    var: str | None = None,
    movable: bool = False,
) -> ObjectQuery:
    return ObjectQuery(text=text, quantifier=quantifier, var=var, movable=movable)


def candidates(world: WorldState, query: ObjectQuery) -> list[str]:
    """Scene objects matching the query, best match first."""
    scored = []
    for name, obj in world.objects.items():
        if query.movable and "movable" not in obj.affordances:
            continue
        score = match_score(query.text, name, world.tokens_of(name))
        if score > 0:
            scored.append((score, name))
    scored.sort(key=lambda item: (-item[0], item[1]))
    if query.quantifier == "the" and scored:
        best = scored[0][0]
        return [name for score, name in scored if score == best]
    return [name for _, name in scored]


def literal_holds(world: WorldState, predicate: str, target: str, place: str | None) -> bool:
    if predicate == "at":
        return place is not None and world.is_at(target, place)
    if predicate == "in":
        return world.location.get(target) == ("in", place)
    if predicate == "on":
        return world.location.get(target) == ("on", place)
    if predicate == "open":
        return world.is_open(target)
    if predicate == "closed":
        return not world.is_open(target)
    if predicate == "switched_on":
        return target in world.switched_on
    if predicate == "switched_off":
        return target not in world.switched_on
    if predicate == "held":
        return world.held == target
    return world.has_fact(predicate, target)


Binding = dict[ObjectQuery, str]


def _query_key(query: ObjectQuery) -> ObjectQuery:
    return ObjectQuery(text=query.var, quantifier="any") if query.var else query


def bindings(world: WorldState, goal: Goal, limit: int = 200) -> list[Binding]:
    """Every way of choosing one object per ``the``/``any`` query (``all`` stays open)."""
    options: dict[ObjectQuery, list[str]] = {}
    for literal in goal.literals:
        for query in (literal.target, literal.place):
            if query is None or query.quantifier == "all":
                continue
            key = _query_key(query)
            found = candidates(world, query)
            options[key] = [n for n in options[key] if n in found] if key in options else found
    keys = list(options)
    result = []
    for combo in itertools.product(*(options[k] for k in keys)):
        result.append(dict(zip(keys, combo, strict=True)))
        if len(result) >= limit:
            break
    return result


def ground(world: WorldState, goal: Goal, binding: Binding) -> list[tuple[str, str, str | None]]:
    """Concrete facts ``(predicate, object, place)`` the goal asks for under one binding."""
    facts: list[tuple[str, str, str | None]] = []
    for literal in goal.literals:
        place = binding.get(_query_key(literal.place)) if literal.place else None
        if literal.place is not None and place is None:
            continue
        if literal.target.quantifier == "all":
            targets = [n for n in candidates(world, literal.target) if n != place]
        else:
            chosen = binding.get(_query_key(literal.target))
            targets = [chosen] if chosen else []
        facts.extend((literal.predicate, target, place) for target in targets)
    return facts


def unmet(world: WorldState, goal: Goal, initial: WorldState | None = None) -> list[str]:
    """What the goal still lacks in ``world`` (empty when some binding satisfies it).

    Queries are matched in the initial world (what was asked for), then checked in ``world``.
    """
    reference = initial or world
    options = bindings(reference, goal)
    if not options:
        missing = [
            lit.target.text for lit in goal.literals if not candidates(reference, lit.target)
        ]
        return [f'nothing in the scene matches "{text}"' for text in missing] or ["goal unmet"]
    best: list[str] | None = None
    for binding in options:
        facts = ground(reference, goal, binding)
        lacking = [describe_fact(*fact) for fact in facts if not literal_holds(world, *fact)]
        if not lacking:
            return []
        if best is None or len(lacking) < len(best):
            best = lacking
    return best or []


def describe_fact(predicate: str, target: str, place: str | None) -> str:
    if predicate in ("at", "in", "on"):
        relation = {"at": "in or on", "in": "in", "on": "on"}[predicate]
        return f'"{target}" is not {relation} "{place}"'
    readable = {"switched_on": "switched on", "switched_off": "switched off"}.get(
        predicate, predicate
    )
    return f'"{target}" is not {readable}'
