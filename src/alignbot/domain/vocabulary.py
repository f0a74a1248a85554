"""The 24-action vocabulary of the authors' release, with each action's arguments.

Arity is what the program text writes: ``putin ("apple", "bowl")`` has two object arguments;
``wait`` takes a number of minutes (kept as a string argument); the turn/walk steps take none.
"""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class ActionSpec:
    name: str
    arity: int
    physical: bool  # changes or depends on the world state in the PDDL domain
    summary: str
    numeric: bool = False  # the argument is a number of minutes, not an object


ACTIONS: dict[str, ActionSpec] = {
    spec.name: spec
    for spec in (
        ActionSpec("turnright", 0, False, "turn the robot to the right"),
        ActionSpec("turnleft", 0, False, "turn the robot to the left"),
        ActionSpec("walkforward", 0, False, "walk one step forward"),
        ActionSpec("walktowards", 1, True, "walk to an object"),
        ActionSpec("grab", 1, True, "pick an object up (the hand must be empty)"),
        ActionSpec("switchon", 1, True, "switch an appliance on"),
        ActionSpec("switchoff", 1, True, "switch an appliance off"),
        ActionSpec("open", 1, True, "open a door, drawer or lid"),
        ActionSpec("close", 1, True, "close a door, drawer or lid"),
        ActionSpec("lookat", 1, False, "look at an object"),
        ActionSpec("find", 1, True, "locate an object and go to it"),
        ActionSpec("turnto", 1, False, "turn towards an object"),
        ActionSpec("pointat", 1, False, "point at an object"),
        ActionSpec("putin", 2, True, "put the held object into a container"),
        ActionSpec("puton", 2, True, "put the held object onto a surface"),
        ActionSpec("putback", 2, True, "put the held object back where it belongs"),
        ActionSpec("push", 1, False, "push an object"),
        ActionSpec("pull", 1, False, "pull an object"),
        ActionSpec("rotate", 1, False, "rotate an object"),
        ActionSpec(
            "tilt", 1, True, "tilt an object (a held jug or kettle pours into the cup it is at)"
        ),
        ActionSpec("cut", 1, True, "cut an object (a knife must be held)"),
        ActionSpec("flip", 1, False, "flip an object"),
        ActionSpec("wait", 1, True, "wait a number of minutes", numeric=True),
        ActionSpec("done", 0, True, "the task is finished"),
    )
}

ACTION_NAMES: tuple[str, ...] = tuple(ACTIONS)


def action_list_text() -> str:
    """The vocabulary as a planner prompt shows it, one action per line."""
    lines = []
    for spec in ACTIONS.values():
        if spec.numeric:
            args = "<minutes>"
        else:
            args = " ".join(
                f"<obj{i + 1}>" if spec.arity > 1 else "<obj>" for i in range(spec.arity)
            )
        lines.append(f"{spec.name} {args}".rstrip() + f"  # {spec.summary}")
    return "\n".join(lines)
