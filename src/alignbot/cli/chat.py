"""``alignbot chat``: the multi-round dialogue at a terminal, until the member approves."""

from __future__ import annotations

import contextlib
import io
import sys
from pathlib import Path
from typing import TYPE_CHECKING, Annotated, NoReturn

import typer

from alignbot.cli.common import make_assistant, open_store, read_scene, safe_console
from alignbot.errors import InputError
from alignbot.inputs import feedback_text, plain_text, terminal_safe

if TYPE_CHECKING:
    from rich.console import Console

    from alignbot.dialogue.session import Assistant, Turnout

_APPROVE = {"y", "yes", "ok", "okay", "approve", "good", "fine", "looks good", "lgtm", ""}
_QUIT = {"q", "quit", "exit", "stop", "abandon"}
_DECLINE = {"n", "no", "nope", "nah", "not yet", "no thanks"}
_APPROVE_QUESTION = "Approve this plan, or tell me what to change (q to stop)"
_CHANGE_QUESTION = "What should I change? (q to stop)"


def chat(
    ctx: typer.Context,
    user: Annotated[str, typer.Option("--user", "-u", help="The household member.")],
    task: Annotated[str | None, typer.Option("--task", "-t", help="What to do.")] = None,
    scene: Annotated[Path | None, typer.Option("--scene", help="Scene JSON file.")] = None,
    cues: Annotated[str, typer.Option("--cues")] = "memory",
    planner: Annotated[str, typer.Option("--planner")] = "symbolic",
    max_rounds: Annotated[int, typer.Option("--max-rounds", min=1, max=1000)] = 10,
) -> None:
    """Plan, then take feedback round after round until the plan is approved."""
    console = safe_console()
    observed = read_scene(scene)
    _escape_bad_bytes()
    with open_store(ctx.obj.home) as store:
        assistant = make_assistant(store, cues=cues, planner=planner)
        try:
            task = task or _ask_task(console, user)
        except EOFError:
            _input_ended(None)
        turnout = assistant.plan(user, task, observed)
        try:
            _rounds(console, assistant, turnout, max_rounds)
        except EOFError:
            _input_ended(user)


def _rounds(console: Console, assistant: Assistant, turnout: Turnout, max_rounds: int) -> None:
    from alignbot.cli.display import show_result

    question = _APPROVE_QUESTION
    for _ in range(max_rounds):
        if question is _APPROVE_QUESTION:
            show_result(console, turnout.result)
        answer = _ask(console, question, "y" if question is _APPROVE_QUESTION else None)
        asked, question = question, _APPROVE_QUESTION
        if not answer:
            console.print("[dim]say y to approve, q to stop, or what to change[/]")
            continue
        word = answer.lower().rstrip(".!")
        if asked is _CHANGE_QUESTION and word in _APPROVE | _DECLINE:
            # "no", then "ok": not an approval of the plan just declined; ask that again
            console.print("[dim]back to the plan: y approves it, or say what to change[/]")
            continue
        if word in _QUIT:
            assistant.abandon(turnout.dialogue.id)
            console.print("[dim]dialogue closed without approval[/]")
            return
        if word in _DECLINE:  # a plain no: not approved, and no reminder "no"
            question = _CHANGE_QUESTION
            continue
        if word in _APPROVE:
            if not turnout.result.plan:
                console.print("[red]there is no plan to approve; tell me what to change[/]")
                continue
            if _approve(console, assistant, turnout):
                return
            continue
        turnout = _feedback(console, assistant, turnout, answer)
    console.print("[yellow]stopping after the maximum number of rounds[/]")


def _feedback(console: Console, assistant: Assistant, turnout: Turnout, answer: str) -> Turnout:
    """One round of feedback; a content-free answer ("more", "ok?") is asked again."""
    try:
        text = feedback_text(answer)
    except InputError as error:
        console.print(f"[red]{error}[/]")
        return turnout
    turnout = assistant.feedback(turnout.dialogue.id, text)
    if turnout.reminder is not None:
        turnout = _check_safety(console, assistant, turnout)
        turnout = _check_reading(console, assistant, turnout)
    return turnout


def _escape_bad_bytes() -> None:
    """Read stdin so that bytes that are not UTF-8 arrive escaped (and are refused by
    ``_ask``) instead of a decode error or silently dropped letters."""
    if isinstance(sys.stdin, io.TextIOWrapper):
        # already read from (or not reconfigurable): keep it as it is
        with contextlib.suppress(ValueError, io.UnsupportedOperation):
            sys.stdin.reconfigure(errors="surrogateescape")


def _ask(console: Console, question: str, default: str | None) -> str:
    """One answer, cleaned; a line that is not UTF-8 is asked again, never cut down to the
    letters that happened to decode."""
    from rich.prompt import Prompt

    while True:
        if default is None:
            answer = Prompt.ask(question, console=console)
        else:
            answer = Prompt.ask(question, console=console, default=default)
        if not any("\udc80" <= ch <= "\udcff" for ch in answer):
            return plain_text(answer)  # a line of control characters only (NUL) is blank
        console.print("[red]that line is not UTF-8 text: type it again[/]")


def _ask_task(console: Console, user: str) -> str:
    """The request, asked again while the answer is empty (a bare Enter, a NUL)."""
    while not (task := _ask(console, f"[bold]{user}[/], what should the robot do", None)):
        console.print("[red]say what the robot should do[/]")
    return task


def _confirm(console: Console, question: str, *, default: bool) -> bool:
    """A yes/no answer in words as well as letters ("yes", "ok", "nope"); asked again otherwise."""
    shown = f"{question} (yes/no)"
    while True:
        answer = _ask(console, shown, "y" if default else "n").strip().lower()
        if answer in _APPROVE - {""}:
            return True
        if answer in _DECLINE:
            return False
        console.print("[red]please answer yes or no[/]")


def _input_ended(user: str | None) -> NoReturn:
    """End of input (closed stdin, Ctrl-D): one line; what was planned stays open."""
    if user is None:
        sys.stderr.write("alignbot: error: no more input: no task was given, nothing planned\n")
    else:
        sys.stderr.write(
            "alignbot: error: no more input: the dialogue stays open; go on with "
            f"`alignbot feedback --user {terminal_safe(user)} TEXT` or "
            f"`alignbot approve --user {terminal_safe(user)}`\n"
        )
    raise typer.Exit(1)


def _check_reading(console: Console, assistant: Assistant, turnout: Turnout) -> Turnout:
    """Show what the feedback was read as; an unsure reading is enforced only after a yes."""
    assert turnout.reminder is not None
    readings = assistant.readings_of(turnout.reminder)
    for r in readings:
        mark = "" if r.confirmed else " [yellow](unsure: not enforced yet)[/]"
        console.print(f"[magenta]remembered[/] ({r.kind.value}): {r.cue}{mark}")
    unsure = [r for r in readings if not r.confirmed and r.constraint is not None]
    if not unsure:
        return turnout
    if _confirm(console, "Did I get that right?", default=True):
        assistant.confirm(unsure, yes=True)
        return assistant.replan(turnout.dialogue.id)
    console.print("[dim]kept as a note, not enforced; say it another way to try again[/]")
    return turnout


def _approve(console: Console, assistant: Assistant, turnout: Turnout) -> bool:
    """Approve, asking before accepting a plan that breaks the member's own rule; a plan that
    breaks a household safety rule is never approved. Whether the dialogue is closed."""
    from alignbot.errors import RuleOverrideNeeded, SafetyError

    try:
        case = assistant.approve(turnout.dialogue.id)
    except SafetyError as error:
        console.print(f"[red]{error}[/]; tell me what to change")
        return False
    except RuleOverrideNeeded as error:
        console.print(f"[yellow]{error}[/]")
        anyway = "Approve it anyway (it will not be kept as a case)?"
        if not _confirm(console, anyway, default=False):
            return False
        case = assistant.approve(turnout.dialogue.id, anyway=True)
    if case is None:
        console.print("[green]approved[/] (not kept as a case)")
    else:
        console.print(f"[green]approved[/]: saved as case {case.id}")
    return True


def _check_safety(console: Console, assistant: Assistant, turnout: Turnout) -> Turnout:
    """Say why feedback is not followed; replace a health or safety wish only after a yes."""
    reminder = turnout.reminder
    safety = reminder.safety if reminder is not None else None
    if reminder is None or safety is None:
        return turnout
    if safety.reason:
        console.print(f"[red]not followed[/]: {safety.reason}")
    if safety.kept:
        ask = "This replaces a health or safety wish you gave earlier. Replace it?"
        if _confirm(console, ask, default=False):
            assistant.replace_kept(reminder.id)
            return assistant.replan(turnout.dialogue.id)
        console.print("[dim]kept your earlier wish; this one waits until you confirm it[/]")
    return turnout
