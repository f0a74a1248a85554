"""``alignbot demo``: the AlignBot loop offline, on the simulated household.

For each simulated member and a few tasks: the robot plans an evaluation scene cold (and usually
fails the person), then the member talks to it over training scenes (feedback becomes reminders,
approved plans become cases), and the robot plans the evaluation scene again. It ends with what
was learned per member and the first-plan success before and after.
"""

from __future__ import annotations

import random
import shutil
from dataclasses import dataclass, field
from pathlib import Path

from rich.console import Console
from rich.panel import Panel
from rich.table import Table

from alignbot.bench.protocol import dialogue
from alignbot.dialogue.session import Assistant
from alignbot.memory.home import resolve_home
from alignbot.memory.store import Store
from alignbot.sim.judge import judge
from alignbot.sim.members import SimulatedMember
from alignbot.sim.suite import Suite, load_suite


@dataclass
class MemberTally:
    name: str
    before: int = 0
    after: int = 0
    tried: int = 0
    lines: list[str] = field(default_factory=list)


def _tasks_for(suite: Suite, member: SimulatedMember, rng: random.Random, count: int) -> list[str]:
    """Tasks this member has wishes of their own about (rules for that task), then others."""

    def own(task: str) -> int:
        return sum(rule.scope != "all" for rule in member.rules_for(task))

    tasks = list(suite.tasks)
    rng.shuffle(tasks)
    return sorted(tasks, key=own, reverse=True)[:count]


def _verdict_line(ok: bool, text: str) -> str:
    return f"[green]✓[/] {text}" if ok else f"[red]✗[/] {text}"


def _one_task(
    console: Console,
    assistant: Assistant,
    suite: Suite,
    member: SimulatedMember,
    task_id: str,
    rng: random.Random,
    tally: MemberTally,
) -> None:
    probe = suite.scenarios("eval", task=task_id)[0]
    before = judge(probe, member, assistant.propose(member.name, probe.text, probe.scene).plan)
    problem = before.violations[0] if before.violations else ""
    console.print(
        f"  [bold]{probe.text}[/] — first try: "
        + _verdict_line(before.success, problem or "accepted")
    )
    for scenario in suite.scenarios("train", task=task_id, count=2):
        turnout_count = len(assistant.store.reminders(member.name, active_only=False))
        corrections = dialogue(assistant, member, scenario, rng, max_rounds=5)
        learned = assistant.store.reminders(member.name, active_only=False)[turnout_count:]
        for reminder in learned:
            console.print(
                f"    [magenta]{member.name}[/]: “{reminder.text}”  "
                f"[dim]-> {reminder.kind.value}: {reminder.cue}[/]"
            )
        status = "approved" if corrections is not None else "given up"
        console.print(
            f"    [dim]training scene {scenario.id}: {status} after "
            f"{corrections if corrections is not None else 5} correction(s)[/]"
        )
    after = judge(probe, member, assistant.propose(member.name, probe.text, probe.scene).plan)
    console.print(
        "    again: " + _verdict_line(after.success, (after.violations or ["accepted"])[0])
    )
    tally.tried += 1
    tally.before += before.success
    tally.after += after.success


def _summary(console: Console, assistant: Assistant, tallies: list[MemberTally]) -> None:
    table = Table(title="what the robot learned")
    for column in (
        "member",
        "reminders",
        "preference / correction / context",
        "first-plan success before",
        "after",
    ):
        table.add_column(column)
    for tally in tallies:
        reminders = assistant.store.reminders(tally.name)
        kinds = [
            sum(r.kind.value == k for r in reminders)
            for k in ("preference", "correction", "context")
        ]
        table.add_row(
            tally.name,
            str(len(reminders)),
            " / ".join(map(str, kinds)),
            f"{tally.before}/{tally.tried}",
            f"{tally.after}/{tally.tried}",
        )
    console.print(table)
    counts = assistant.store.counts()
    console.print(f"[dim]store: {counts}[/]")


def run_demo(
    home: str | None, seed: int = 0, tasks_per_member: int = 4, console: Console | None = None
) -> list[MemberTally]:
    console = console or Console()
    folder = Path(resolve_home(home)) / "demo"
    if folder.exists():
        shutil.rmtree(folder)
    suite = load_suite(None)
    rng = random.Random(seed)
    console.print(
        Panel(
            f"AlignBot offline demo: {len(suite.members())} simulated household "
            f"members, {len(suite.tasks)} tasks; data in {folder}",
            style="bold",
        )
    )
    tallies = []
    with Store.open(folder) as store:
        assistant = Assistant(store)
        for member in suite.members():
            console.rule(f"[bold]{member.name}[/]")
            tally = MemberTally(member.name)
            for task_id in _tasks_for(suite, member, rng, tasks_per_member):
                _one_task(console, assistant, suite, member, task_id, rng, tally)
            tallies.append(tally)
        _summary(console, assistant, tallies)
    return tallies
