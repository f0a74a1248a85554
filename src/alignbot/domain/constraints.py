"""What each structured constraint demands of a plan, checked over its execution trace.

Scope is not checked here: callers pass only the constraints that apply to the task (the cue
generator and the simulated members each decide that). ``identify`` constraints change how
descriptions match objects (``apply_identities``) and are never violated by themselves.
"""

from __future__ import annotations

from collections.abc import Sequence

from alignbot.domain.matching import match_score, tokens
from alignbot.domain.world import WorldState
from alignbot.types import Action, Constraint, Violation

_PUT = ("putin", "puton", "putback")
_USE = (
    "grab",
    "cut",
    "switchon",
    "putin",
    "puton",
    "putback",
    "open",
    "push",
    "pull",
    "rotate",
    "tilt",
    "flip",
    "pointat",
)


def matching(world: WorldState, description: str | None) -> set[str]:
    """The objects of ``world`` a description names."""
    if not description:
        return set()
    return {
        name for name in world.objects if match_score(description, name, world.tokens_of(name)) > 0
    }


def apply_identities(world: WorldState, constraints: Sequence[Constraint]) -> WorldState:
    """A copy of ``world`` in which "X is Y, not Z" makes X match Y and no longer Z."""
    identities = [c for c in constraints if c.type == "identify" and c.obj]
    if not identities:
        return world
    result = world.copy()
    added = dict(world.added_tokens)
    removed = dict(world.removed_tokens)
    for identity in identities:
        for name in matching(world, identity.subject):
            added[name] = added.get(name, frozenset()) | frozenset(tokens(identity.obj or ""))
            if identity.instead_of:
                extra = frozenset(tokens(identity.instead_of)) - frozenset(
                    tokens(identity.obj or "")
                )
                removed[name] = removed.get(name, frozenset()) | extra
    result.added_tokens = added
    result.removed_tokens = removed
    return result


def effect_holds(state: WorldState, action: str, name: str, initial: WorldState) -> bool | None:
    """Whether ``action``'s lasting effect holds for ``name``; None if it has no such effect."""
    if action == "switchoff":
        return name not in state.switched_on
    if action == "switchon":
        return name in state.switched_on
    if action == "close":
        return not state.is_open(name) if state.has("openable", name) else True
    if action == "open":
        return state.is_open(name)
    if action == "putback":
        return state.location.get(name) == (initial.origin or initial.location).get(name)
    return None


_UNDO = {"open": "close", "switchon": "switchoff"}


def end_state(c: Constraint) -> tuple[str, str] | None:
    """(action, subject) when a rule asks for an end state: "close the fridge after opening
    it" and "close the fridge when you are done" ask the same thing."""
    if c.type == "require_at_end" and c.action:
        return c.action, c.subject
    undoes = c.action is not None and c.action == _UNDO.get(c.trigger or "")
    same = c.trigger_subject is None or tokens(c.trigger_subject) == tokens(c.subject)
    if c.type == "require_after" and undoes and same and c.action:
        return c.action, c.subject
    return None


def _trigger_objects(world: WorldState, c: Constraint) -> set[str] | None:
    """The objects whose ``trigger`` step sets the rule off; None: any ("before cutting")."""
    return matching(world, c.trigger_subject) if c.trigger_subject else None


def _label(constraint: Constraint) -> str:
    """The rule in brackets, so a reader sees which reminder a violation comes from."""
    return f"({constraint.describe()})"


def _prefer(c: Constraint, world: WorldState, steps: Sequence[Action]) -> list[Violation]:
    if c.strength == "rather":  # a soft wish: the planner leans to it, nothing is refused
        return []
    wanted = matching(world, c.subject)
    pool_text = c.obj or (tokens(c.subject)[-1] if tokens(c.subject) else c.subject)
    pool = matching(world, pool_text)
    out = []
    for index, step in enumerate(steps):
        if step.action == "grab" and step.args[0] in pool and step.args[0] not in wanted:
            out.append(
                Violation(
                    code="constraint",
                    step=index,
                    message=(
                        f'"{step.args[0]}" is not {c.subject}; choose {c.subject} {_label(c)}'
                    ),
                )
            )
    return out


def _avoid(c: Constraint, world: WorldState, steps: Sequence[Action]) -> list[Violation]:
    banned = matching(world, c.subject)
    return [
        Violation(
            code="constraint",
            step=i,
            message=f'"{s.args[0]}" must not be used ({c.subject}) {_label(c)}',
        )
        for i, s in enumerate(steps)
        if s.action in _USE
        and s.args
        and (s.args[0] in banned or (s.action in _PUT and s.args[1] in banned))
    ]


def _place(
    c: Constraint, world: WorldState, steps: Sequence[Action], final: WorldState
) -> list[Violation]:
    """Where each moved object finally rests (a stop on the way there is no breach)."""
    movers = matching(world, c.subject)
    homes = matching(world, c.obj)
    last_put: dict[str, int] = {}
    for index, step in enumerate(steps):
        if step.action in _PUT and step.args[0] in movers:
            last_put[step.args[0]] = index
    out = []
    for item, index in sorted(last_put.items(), key=lambda pair: pair[1]):
        rest = final.place_of(item)
        if rest not in homes:
            out.append(
                Violation(
                    code="constraint",
                    step=index,
                    message=(f'"{item}" belongs in or on {c.obj}, not "{rest}" {_label(c)}'),
                )
            )
    return out


def _prepared(
    c: Constraint,
    state: WorldState,
    earlier: Sequence[Action],
    subjects: set[str],
    initial: WorldState,
) -> bool:
    """Whether the required step was done earlier, or its effect already holds."""
    if c.action in ("puton", "putin") and c.obj:
        places = matching(initial, c.obj)
        return any(state.place_of(name) in places for name in subjects)
    if any(s.action == c.action and set(s.args) & subjects for s in earlier):
        return True
    return any(effect_holds(state, c.action or "", name, initial) is True for name in subjects)


def _before(
    c: Constraint, trace: Sequence[WorldState], steps: Sequence[Action], initial: WorldState
) -> list[Violation]:
    subjects = matching(initial, c.subject)
    triggers = _trigger_objects(initial, c)
    out = []
    for index, step in enumerate(steps):
        if step.action != c.trigger or (triggers is not None and not set(step.args) & triggers):
            continue
        done_before = _prepared(c, trace[index], steps[:index], subjects, initial)
        if not done_before:
            out.append(
                Violation(
                    code="constraint",
                    step=index,
                    message=(
                        f"{c.action} {c.subject} before {c.trigger} "
                        f"{c.trigger_subject or ''}".rstrip()
                        + f" {_label(c)}"
                    ),
                )
            )
    return out


def _after(
    c: Constraint, steps: Sequence[Action], final: WorldState, initial: WorldState
) -> list[Violation]:
    subjects = matching(initial, c.subject)
    triggers = _trigger_objects(initial, c)
    last = max(
        (
            i
            for i, s in enumerate(steps)
            if s.action == c.trigger and (triggers is None or set(s.args) & triggers)
        ),
        default=None,
    )
    if last is None:
        return []
    later = any(s.action == c.action and set(s.args) & subjects for s in steps[last + 1 :])
    held = [effect_holds(final, c.action or "", name, initial) for name in subjects]
    if later or (held and all(h is True for h in held)):
        return []
    return [
        Violation(
            code="constraint",
            step=last,
            message=(
                f"after {c.trigger} {c.trigger_subject or c.subject}, {c.action} {c.subject} "
                f"{_label(c)}"
            ),
        )
    ]


def _at_end(
    c: Constraint, steps: Sequence[Action], final: WorldState, initial: WorldState
) -> list[Violation]:
    out = []
    for name in sorted(matching(initial, c.subject)):
        holds = effect_holds(final, c.action or "", name, initial)
        if holds is None:
            holds = any(s.action == c.action and name in s.args for s in steps)
        if not holds:
            out.append(
                Violation(
                    code="constraint", message=(f'at the end, {c.action} "{name}" {_label(c)}')
                )
            )
    return out


def _apart(
    c: Constraint, world: WorldState, steps: Sequence[Action], final: WorldState
) -> list[Violation]:
    first, second = matching(world, c.subject), matching(world, c.obj)
    out = []
    for index, step in enumerate(steps):
        if step.action not in _PUT:
            continue
        item, place = step.args
        for mine, other in ((first, second), (second, first)):
            if item not in mine:
                continue
            neighbours = set(final.contents(place)) - {item}
            if place in other or neighbours & other:
                out.append(
                    Violation(
                        code="constraint",
                        step=index,
                        message=(
                            f'keep "{item}" away from {c.obj if mine is first else c.subject} '
                            f"{_label(c)}"
                        ),
                    )
                )
    return out


def check(
    constraints: Sequence[Constraint],
    initial: WorldState,
    steps: Sequence[Action],
    final: WorldState,
    task: str | None = None,
    trace: Sequence[WorldState] | None = None,
) -> list[Violation]:
    """Violations of the constraints by a plan whose resolved steps ran from initial to final.

    ``trace[i]`` is the state before step i (needed for require_before; rebuilt when absent).
    """
    del task  # scope is the caller's business; kept for a stable signature
    world = apply_identities(initial, constraints)
    if trace is None:
        from alignbot.domain.world import apply

        trace, state = [], world
        for step in steps:
            trace.append(state)
            state, _ = apply(state, step)
    violations: list[Violation] = []
    for c in constraints:
        if c.type == "prefer":
            violations += _prefer(c, world, steps)
        elif c.type == "avoid":
            violations += _avoid(c, world, steps)
        elif c.type == "place":
            violations += _place(c, world, steps, final)
        elif c.type == "require_before":
            violations += _before(c, trace, steps, world)
        elif c.type == "require_after":
            violations += _after(c, steps, final, world)
        elif c.type == "require_at_end":
            violations += _at_end(c, steps, final, world)
        elif c.type == "keep_apart":
            violations += _apart(c, world, steps, final)
    return violations
