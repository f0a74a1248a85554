"""``demo`` and ``bench``: the whole loop on the simulated household."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer


def bench(
    ctx: typer.Context,
    out: Annotated[Path, typer.Option("--out", help="Folder for results, tables, plots.")] = Path(
        "bench-out"
    ),
    suite: Annotated[
        Path | None, typer.Option("--suite", help="Suite file (default: built-in).")
    ] = None,
    methods: Annotated[
        str | None, typer.Option("--methods", help="Comma-separated methods.")
    ] = None,
    planner: Annotated[
        str, typer.Option("--planner", help="symbolic, openai or pddl.")
    ] = "symbolic",
    cues: Annotated[str, typer.Option("--cues", help="Cue generator for AlignBot.")] = "memory",
    base_url: Annotated[str | None, typer.Option("--base-url")] = None,
    model: Annotated[str | None, typer.Option("--model")] = None,
    seed: Annotated[int, typer.Option("--seed")] = 0,
    repetitions: Annotated[int, typer.Option("--repetitions", min=1, max=1000)] = 2,
    train_per_task: Annotated[
        int,
        typer.Option(
            "--train-per-task",
            min=0,
            max=10_000,
            help="Training scenarios per task (x tasks x members dialogues).",
        ),
    ] = 25,
    cue_budget: Annotated[
        int, typer.Option("--cue-budget", min=0, max=100, help="Cues a generator may give.")
    ] = 6,
) -> None:
    """Run the paper's comparison on the simulated household; write results.json and plots."""
    from rich.progress import (
        BarColumn,
        MofNCompleteColumn,
        Progress,
        TaskID,
        TextColumn,
        TimeElapsedColumn,
    )

    from alignbot.bench.methods import METHODS
    from alignbot.bench.protocol import BenchConfig, run_benchmark
    from alignbot.bench.report import markdown, write
    from alignbot.cli.common import backend_options, output_folder, safe_console

    del ctx
    from alignbot.errors import InputError

    output_folder(out)
    chosen = [m.strip() for m in methods.split(",")] if methods is not None else list(METHODS)
    if methods is not None and not methods.strip():
        raise InputError(f"--methods is empty: give some of {', '.join(METHODS)}, or leave it out")
    repeated = [m for i, m in enumerate(chosen) if m in chosen[:i]]
    if repeated:
        raise InputError(f"--methods names {repeated[0]} twice: give each method once")
    config = BenchConfig(
        out=out,
        suite=suite,
        methods=chosen,
        planner=planner,
        cues=cues,
        seed=seed,
        repetitions=repetitions,
        train_per_task=train_per_task,
        cue_budget=cue_budget,
        backend_options=backend_options(base_url, model, None, cues, planner),
    )
    console = safe_console(stderr=True)
    columns = (
        TextColumn("{task.description}"),
        BarColumn(),
        MofNCompleteColumn(),
        TimeElapsedColumn(),
    )
    progress = Progress(*columns, console=console, transient=False)
    bars: dict[str, TaskID] = {}

    def tick(phase: str, done: int, total: int) -> None:
        if not bars:  # started with the first step: an early error is one line, no blank
            progress.start()
        if phase not in bars:
            bars[phase] = progress.add_task(phase, total=total)
        progress.update(bars[phase], completed=done)

    try:
        results = run_benchmark(config, tick)
    finally:
        if bars:
            progress.stop()
    written = write(results, out)
    safe_console().print(markdown(results))
    console.print("wrote " + ", ".join(str(p) for p in written))


def demo(
    ctx: typer.Context,
    seed: Annotated[int, typer.Option("--seed")] = 0,
    tasks: Annotated[int, typer.Option("--tasks", min=1, max=1000, help="Tasks per member.")] = 4,
) -> None:
    """The whole loop offline: simulated members correct the robot until it learns them."""
    from alignbot.dialogue.demo import run_demo

    run_demo(ctx.obj.home, seed=seed, tasks_per_member=tasks)


def register(app: typer.Typer) -> None:
    app.command()(bench)
    app.command()(demo)
