"""Plans as program text (``def task():`` / ``find ("red cup")`` / ``done()``) and back.

The parser reads what language models actually write: code fences, prose around the code,
numbered or bulleted lines, either quote style, capitalised action names, several calls on one
line, arguments without quotes. Whatever it cannot read is reported, never silently dropped.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field

from alignbot.domain.vocabulary import ACTIONS
from alignbot.types import Action

_FENCE = re.compile(r"^\s*```")
_DEF = re.compile(r"^\s*def\s+([A-Za-z_][A-Za-z0-9_]*)\s*\(.*\)\s*(->\s*\w+\s*)?:")
_PREFIX = re.compile(r"^\s*(?:(?:step\s*)?\d+\s*[.):-]\s*|[-*\u2022]\s+|>+\s*)", re.IGNORECASE)
# a call's name starts where a word starts: without the look-behind, a long word that is no
# call would be tried again from each of its letters (quadratic; probe 11f J3)
_CALL = re.compile(r"(?<![A-Za-z0-9_])([A-Za-z_][A-Za-z0-9_]*)\s*\(([^()]*)\)")
_BARE = re.compile(r"^([A-Za-z_]+)\b\s*(.*)$")
_QUOTES = "\"'`\u201c\u201d\u2018\u2019<>"


@dataclass
class ParsedProgram:
    """The result of reading program text: the steps, the function name, what was unreadable."""

    actions: list[Action] = field(default_factory=list)
    name: str | None = None
    problems: list[str] = field(default_factory=list)

    @property
    def ok(self) -> bool:
        return not self.problems


def task_function_name(task: str) -> str:
    """``"Put the red apple in the bowl!"`` -> ``put_the_red_apple_in_the_bowl``."""
    words = re.findall(r"[a-z0-9]+", task.lower())
    name = "_".join(words)[:60].rstrip("_") or "task"
    return f"task_{name}" if name[0].isdigit() else name


def format_program(task: str, actions: list[Action]) -> str:
    lines = [f"def {task_function_name(task)}():"]
    for action in actions:
        lines.append(f"    {action}")
    if not actions or actions[-1].action != "done":
        lines.append("    done()")
    return "\n".join(lines)


def _split_args(raw: str) -> list[str]:
    args: list[str] = []
    current: list[str] = []
    quote: str | None = None
    for char in raw:
        if quote:
            if char == quote or (quote in "\u201c\u2018" and char in "\u201d\u2019"):
                quote = None
            else:
                current.append(char)
        elif char in "\"'\u201c\u2018":
            quote = char
        elif char == ",":
            args.append("".join(current))
            current = []
        else:
            current.append(char)
    args.append("".join(current))
    cleaned = [" ".join(arg.strip().strip(_QUOTES).split()) for arg in args]
    return [arg for arg in cleaned if arg]


def _make_action(name: str, raw_args: str, problems: list[str], line_no: int) -> Action | None:
    key = name.lower()
    spec = ACTIONS.get(key)
    if spec is None:
        problems.append(f"line {line_no}: unknown action '{name}'")
        return None
    args = _split_args(raw_args)
    if spec.numeric:
        numbers = re.findall(r"\d+(?:\.\d+)?", raw_args)
        args = numbers[:1] or ["1"]
    if len(args) != spec.arity:
        problems.append(
            f"line {line_no}: {key} takes {spec.arity} argument(s), got {len(args)}: {raw_args!r}"
        )
        return None
    return Action(action=key, args=tuple(args))


def _bare_step(text: str, problems: list[str], line_no: int) -> Action | None:
    """``grab red cup`` or ``putin apple, bowl``: a line that starts with an action name."""
    match = _BARE.match(text)
    if not match or match.group(1).lower() not in ACTIONS:
        return None
    rest = match.group(2).strip().rstrip(".;")
    spec = ACTIONS[match.group(1).lower()]
    if spec.arity == 2 and "," not in rest:
        for joiner in (" into ", " in ", " onto ", " on ", " to "):
            if joiner in rest:
                rest = rest.replace(joiner, ",", 1)
                break
    return _make_action(match.group(1), rest, problems, line_no)


def parse_program(text: str) -> ParsedProgram:
    """Read program text into actions, reporting each line it could not use."""
    result = ParsedProgram()
    after_done = False
    for line_no, raw_line in enumerate(text.splitlines(), start=1):
        line = raw_line.split("#", 1)[0] if '"' not in raw_line else raw_line
        if _FENCE.match(line) or not line.strip():
            continue
        if (match := _DEF.match(line)) is not None:
            result.name = result.name or match.group(1)
            continue
        body = _PREFIX.sub("", line).strip()
        calls = list(_CALL.finditer(body))
        steps: list[Action | None]
        if calls:
            steps = [_make_action(c.group(1), c.group(2), result.problems, line_no) for c in calls]
        else:
            steps = [_bare_step(body, result.problems, line_no)]
        for step in steps:
            if step is None:
                continue
            if after_done:
                result.problems.append(f"line {line_no}: step after done(): {step}")
                continue
            result.actions.append(step)
            after_done = step.action == "done"
    if result.actions and result.actions[-1].action != "done":
        result.problems.append("the plan does not end with done()")
    if not result.actions:
        result.problems.append("no plan steps found")
    return result


def actions_from_json(items: list[dict[str, object]]) -> list[Action]:
    """The plan JSON form (``[{"action": ..., "args": [...]}]``) into actions."""
    actions = []
    for number, item in enumerate(items, start=1):
        name = item.get("action") if isinstance(item, dict) else None
        if not isinstance(name, str):
            raise ValueError(f'step {number} must be an object with an "action" name')
        args = item.get("args") or []
        if not isinstance(args, list | tuple):
            raise ValueError(f"args of {name!r} must be a list")
        actions.append(Action(action=name.lower(), args=tuple(str(a) for a in args)))
    return actions


def actions_to_json(actions: list[Action]) -> list[dict[str, object]]:
    return [{"action": a.action, "args": list(a.args)} for a in actions]
