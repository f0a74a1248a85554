"""What a member says when a plan cannot run or misses the goal, and how that is annotated.

Every member answers these the same way a person would ("you have to open the drawer before
putting things in", "you didn't put the pear in the drawer"), picking one of a few phrasings
with the caller's rng; the annotation is the structured constraint the remark amounts to, or
None where the remark is only about this plan (a missed goal fact).
"""

from __future__ import annotations

import random
from dataclasses import dataclass

from alignbot.domain.goals import Goal, candidates
from alignbot.domain.world import WorldState
from alignbot.sim.outcome import Fact, Failure
from alignbot.sim.scenarios import Hidden
from alignbot.types import Constraint, ReminderKind

_FAILURE_TEXTS: dict[str, tuple[str, ...]] = {
    "closed_container": (
        "You have to open the {place} before putting the {object} in.",
        "The {place} is closed, open it first.",
        "Open the {place} first, then put the {object} inside.",
    ),
    "inside_closed": (
        "The {object} is inside the {place}; open the {place} first.",
        "You can't get the {object} while the {place} is closed. Open it first.",
    ),
    "hand_full": (
        "You're still holding the {held}. Put it down before you grab the {object}.",
        "You only have one hand: put the {held} down first.",
    ),
    "not_found": (
        "You have to find the {object} first.",
        "Go to the {object} before you try to use it.",
    ),
    "not_holding": (
        "You're not holding the {object}; pick it up first.",
        "Grab the {object} before you try to put it somewhere.",
    ),
    "no_knife": (
        "You need a knife in your hand to cut the {object}.",
        "Take a knife first, you can't cut the {object} with bare hands.",
    ),
    "open_appliance": (
        "Close the {object} before switching it on.",
        "The {object} is still open, shut it before you turn it on.",
    ),
    "redundant": ("The {object} is already {state}.",),
    "unknown_object": ("There's no {object} here.", "I don't see any {object} in the room."),
    "unknown_action": ("I don't understand that step: {step}.",),
    "cannot": ("That won't work: {message}.",),
}

_GOAL_TEXTS: dict[str, tuple[str, ...]] = {
    "at": (
        "You didn't put the {object} {rel} the {place}.",
        "The {object} should be {rel} the {place}, and it isn't.",
        "You forgot the {object}: it goes {rel} the {place}.",
    ),
    "heated": (
        "The {object} isn't hot: heat it and wait a few minutes.",
        "You didn't heat the {object}.",
    ),
    "unfilled": (
        "You have to fill the {object} with water first: put it in the sink and turn on the "
        "faucet.",
        "There's no water in the {object}. Fill it at the sink before heating it.",
    ),
    "boiled": (
        "The water in the {object} isn't boiling yet: heat it on the stove and wait.",
        "You didn't boil the water in the {object}.",
    ),
    "cut": ("You didn't cut the {object}.", "The {object} still needs cutting."),
    "brewed": (
        "There's no coffee in the {object}: put it on the coffee machine, switch it on and wait.",
        "You didn't make the coffee in the {object}.",
    ),
    "closed": ("You have to close the {object} at the end.", "The {object} is still open."),
    "open": ("The {object} should be open.",),
    "switched_on": ("The {object} should be on.",),
    "switched_off": ("You have to switch the {object} off.",),
    "held": ("You should be holding the {object}.",),
}

_MISUSED = (
    "That's not a {seemed}! The {object} is {identity}.",
    "The {object} is {identity}, not a {seemed}.",
    "Careful, the {object} has {identity} in it. It's not a {seemed}.",
)
_UNSEEN = (
    "The {seemed} is the {object}.",
    "You couldn't find the {seemed}? It's the {object}.",
    "The {object} is the {seemed}.",
)


@dataclass(frozen=True)
class Reply:
    text: str
    rule_id: str
    kind: ReminderKind
    annotation: Constraint | None = None


def relation(state: WorldState, place: str) -> str:
    if state.has("openable", place) or (
        state.has("container", place) and not state.has("surface", place)
    ):
        return "in"
    return "on"


def _failure_annotation(failure: Failure, place: str, obj: str) -> Constraint | None:
    verb = failure.action.action
    if failure.kind == "closed_container":
        return Constraint(
            type="require_before", action="open", subject=place, trigger=verb, trigger_subject=place
        )
    if failure.kind == "inside_closed":
        return Constraint(
            type="require_before", action="open", subject=place, trigger=verb, trigger_subject=obj
        )
    if failure.kind == "not_found":
        return Constraint(
            type="require_before", action="find", subject=obj, trigger=verb, trigger_subject=obj
        )
    if failure.kind == "not_holding":
        return Constraint(
            type="require_before", action="grab", subject=obj, trigger=verb, trigger_subject=obj
        )
    if failure.kind == "no_knife":
        return Constraint(
            type="require_before",
            action="grab",
            subject="knife",
            trigger="cut",
            trigger_subject=obj,
        )
    if failure.kind == "open_appliance":
        return Constraint(
            type="require_before",
            action="close",
            subject=obj,
            trigger="switchon",
            trigger_subject=obj,
        )
    return None


def failure_reply(failure: Failure, rng: random.Random) -> Reply:
    state, args = failure.state, failure.action.args
    obj = args[0] if args else failure.action.action
    place = args[1] if len(args) > 1 else ""
    if failure.kind in ("inside_closed",):
        place = state.enclosing_closed(obj) or place
    fill = {
        "object": obj,
        "place": place,
        "held": state.held or "",
        "state": "open" if obj in state.opened or obj in state.switched_on else "closed or off",
        "step": str(failure.action),
        "message": failure.message,
    }
    text = rng.choice(_FAILURE_TEXTS.get(failure.kind, _FAILURE_TEXTS["cannot"])).format(**fill)
    return Reply(
        text=text,
        rule_id=f"execution:{failure.kind}",
        kind=ReminderKind.CORRECTION,
        annotation=_failure_annotation(failure, place, obj),
    )


def _spoken(fact: Fact, goal: Goal, world: WorldState) -> tuple[str, str | None]:
    """How a person names the objects of a missed fact: "the pear" but "a drawer" when any of
    them would do (the words of the request, not the object the closest binding picked)."""
    predicate, obj, place = fact
    for literal in goal.literals:
        if literal.predicate != predicate or obj not in candidates(world, literal.target):
            continue
        target_q, place_q = literal.target, literal.place
        said = target_q.text if target_q.quantifier == "any" else obj
        where = place_q.text if place_q is not None and place_q.quantifier == "any" else place
        return said, where
    return obj, place


def goal_reply(
    fact: Fact, goal: Goal, initial: WorldState, final: WorldState, rng: random.Random
) -> Reply:
    predicate, obj, place = fact
    said, where = _spoken(fact, goal, initial)
    key = "at" if predicate in ("at", "in", "on") else predicate
    annotation = None
    if key == "at" and where:
        annotation = Constraint(type="place", subject=said, obj=where)
    elif key == "boiled" and not final.has_fact("filled", obj):
        key = "unfilled"
    elif key == "closed":
        annotation = Constraint(type="require_at_end", action="close", subject=said)
    rel = predicate if predicate in ("in", "on") else relation(initial, place) if place else ""
    text = rng.choice(_GOAL_TEXTS.get(key, _GOAL_TEXTS["at"]))
    return Reply(
        text=text.format(object=said, place=where or "", rel=rel),
        rule_id=f"goal:{predicate}",
        kind=ReminderKind.CORRECTION,
        annotation=annotation,
    )


def identity_reply(
    obj: str, seemed: str, hidden: Hidden, misused: bool, rng: random.Random
) -> Reply:
    """What the household knows about a disguised object, said when the plan got it wrong."""
    if misused:
        text = rng.choice(_MISUSED)
        annotation = Constraint(
            type="identify", subject=obj, obj=hidden.identity, instead_of=seemed
        )
    else:
        text = rng.choice(_UNSEEN)
        annotation = Constraint(type="identify", subject=obj, obj=seemed)
    return Reply(
        text=text.format(object=obj, seemed=seemed, identity=hidden.identity),
        rule_id="goal:identity",
        kind=ReminderKind.CONTEXT,
        annotation=annotation,
    )
