"""Rich rendering of cues, retrieved cases and plans for people at a terminal."""

from __future__ import annotations

from rich.console import Console, ConsoleRenderable, Group
from rich.panel import Panel
from rich.syntax import Syntax
from rich.table import Table
from rich.text import Text

from alignbot.types import PlanResult

_KIND_STYLE = {"preference": "magenta", "correction": "yellow", "context": "cyan", "unknown": "dim"}


def cue_panel(result: PlanResult) -> Panel:
    if not result.cues:
        return Panel(Text("no reminders apply here", style="dim"), title="cues", border_style="dim")
    lines = Text()
    for cue in result.cues:
        style = _KIND_STYLE.get(cue.kind.value, "white")
        lines.append(f"[{cue.kind.value}] ", style=f"bold {style}")
        lines.append(cue.text + "\n")
    return Panel(lines, title=f"cues ({len(result.cues)})", border_style="magenta")


def case_table(result: PlanResult) -> Table | None:
    if not result.cases:
        return None
    table = Table(title="retrieved cases", show_edge=False)
    for column in ("case", "task", "similarity", "priority"):
        table.add_column(column)
    for item in result.cases:
        table.add_row(
            item.case.id, item.case.task, f"{item.similarity:.2f}", f"{item.case.priority:.2f}"
        )
    return table


def _safety_lines(result: PlanResult) -> list[Text]:
    """What the household safety rules added or refused, in words."""
    lines = [
        Text(f"safety added {s.action} ({', '.join(s.args)}): {s.reason}", style="cyan")
        for s in result.safety.steps_added
        if s.action != "find"
    ]
    return lines + [Text(f"safety refused: {r.reason}", style="red") for r in result.safety.refused]


def plan_panel(result: PlanResult) -> Panel:
    if result.error:
        return Panel(Text(result.error, style="red"), title="no plan", border_style="red")
    verdict = (
        Text(
            "valid" if result.goal_checked else "valid (the goal was not checked)",
            style="bold green",
        )
        if result.valid
        else Text("not valid: " + "; ".join(str(v) for v in result.violations), style="bold red")
    )
    parts: list[ConsoleRenderable] = [
        Syntax(result.program, "python", theme="ansi_dark", line_numbers=False),
        verdict,
        *_safety_lines(result),
    ]
    body = Group(*parts)
    return Panel(
        body, title=f"plan ({result.planner})", border_style="green" if result.valid else "red"
    )


def show_result(console: Console, result: PlanResult, dialogue_id: str | None = None) -> None:
    console.print(cue_panel(result))
    table = case_table(result)
    if table is not None:
        console.print(table)
    console.print(plan_panel(result))
    if dialogue_id:
        console.print(
            Text(
                f"dialogue {dialogue_id}: `alignbot approve --user {result.user}` "
                "or `alignbot feedback --user " + result.user + ' "..."`',
                style="dim",
            )
        )
