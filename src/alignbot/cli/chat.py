"""``alignbot chat``: the multi-round dialogue at a terminal, until the member approves."""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING, Annotated

import typer

from alignbot.cli.common import make_assistant, open_store, read_scene, safe_console
from alignbot.inputs import plain_text

if TYPE_CHECKING:
    from rich.console import Console

    from alignbot.dialogue.session import Assistant, Turnout

_APPROVE = {"y", "yes", "ok", "okay", "approve", "good", "fine", "looks good", "lgtm", ""}
_QUIT = {"q", "quit", "exit", "stop", "abandon"}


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
    from rich.prompt import Prompt

    from alignbot.cli.display import show_result

    console = safe_console()
    observed = read_scene(scene)
    with open_store(ctx.obj.home) as store:
        assistant = make_assistant(store, cues=cues, planner=planner)
        task = task or Prompt.ask(f"[bold]{user}[/], what should the robot do", console=console)
        turnout = assistant.plan(user, task, observed)
        for _ in range(max_rounds):
            show_result(console, turnout.result)
            answer = Prompt.ask(
                "Approve this plan? [y] or tell me what to change (q to stop)", default="y"
            )
            answer = plain_text(answer)  # a line of control characters only (NUL) is blank
            if not answer:
                console.print("[dim]say y to approve, q to stop, or what to change[/]")
                continue
            if answer.lower() in _QUIT:
                assistant.abandon(turnout.dialogue.id)
                console.print("[dim]dialogue closed without approval[/]")
                return
            if answer.lower() in _APPROVE:
                if not turnout.result.plan:
                    console.print("[red]there is no plan to approve; tell me what to change[/]")
                    continue
                if _approve(console, assistant, turnout):
                    return
                continue
            turnout = assistant.feedback(turnout.dialogue.id, answer)
            if turnout.reminder is not None:
                turnout = _check_safety(console, assistant, turnout)
                turnout = _check_reading(console, assistant, turnout)
        console.print("[yellow]stopping after the maximum number of rounds[/]")


def _check_reading(console: Console, assistant: Assistant, turnout: Turnout) -> Turnout:
    """Show what the feedback was read as; an unsure reading is enforced only after a yes."""
    from rich.prompt import Confirm

    assert turnout.reminder is not None
    readings = assistant.readings_of(turnout.reminder)
    for r in readings:
        mark = "" if r.confirmed else " [yellow](unsure: not enforced yet)[/]"
        console.print(f"[magenta]remembered[/] ({r.kind.value}): {r.cue}{mark}")
    unsure = [r for r in readings if not r.confirmed and r.constraint is not None]
    if not unsure:
        return turnout
    if Confirm.ask("Did I get that right?", default=True):
        assistant.confirm(unsure, yes=True)
        return assistant.replan(turnout.dialogue.id)
    console.print("[dim]kept as a note, not enforced; say it another way to try again[/]")
    return turnout


def _approve(console: Console, assistant: Assistant, turnout: Turnout) -> bool:
    """Approve, asking before accepting a plan that breaks the member's own rule; a plan that
    breaks a household safety rule is never approved. Whether the dialogue is closed."""
    from rich.prompt import Confirm

    from alignbot.errors import RuleOverrideNeeded, SafetyError

    try:
        case = assistant.approve(turnout.dialogue.id)
    except SafetyError as error:
        console.print(f"[red]{error}[/]; tell me what to change")
        return False
    except RuleOverrideNeeded as error:
        console.print(f"[yellow]{error}[/]")
        if not Confirm.ask("Approve it anyway (it will not be kept as a case)?", default=False):
            return False
        case = assistant.approve(turnout.dialogue.id, anyway=True)
    if case is None:
        console.print("[green]approved[/] (not kept as a case)")
    else:
        console.print(f"[green]approved[/]: saved as case {case.id}")
    return True


def _check_safety(console: Console, assistant: Assistant, turnout: Turnout) -> Turnout:
    """Say why feedback is not followed; replace a health or safety wish only after a yes."""
    from rich.prompt import Confirm

    reminder = turnout.reminder
    safety = reminder.safety if reminder is not None else None
    if reminder is None or safety is None:
        return turnout
    if safety.reason:
        console.print(f"[red]not followed[/]: {safety.reason}")
    if safety.kept:
        ask = "This replaces a health or safety wish you gave earlier. Replace it?"
        if Confirm.ask(ask, default=False):
            assistant.replace_kept(reminder.id)
            return assistant.replan(turnout.dialogue.id)
        console.print("[dim]kept your earlier wish; this one waits until you confirm it[/]")
    return turnout
