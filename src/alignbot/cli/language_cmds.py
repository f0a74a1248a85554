"""``alignbot language ...``: training the language package's heads."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer

from alignbot.cli.common import echo, output_file, output_folder, print_json

language_app = typer.Typer(
    help="The language package: train the heads that read reminders and requests.",
    no_args_is_help=True,
)


@language_app.command("train-requests")
def train_requests(
    out: Annotated[
        Path | None, typer.Option("--out", help="Where to write the head (default: the package).")
    ] = None,
    seed: Annotated[int, typer.Option("--seed", help="Seed of the fit and the folds.")] = 0,
    as_json: Annotated[bool, typer.Option("--json", help="Machine output.")] = False,
) -> None:
    """Train the request reader's task-shape head from the labelled requests."""
    from alignbot.language.train_requests import train_request_head

    if out is not None:
        output_file(out)
    report = train_request_head(out=out, seed=seed)
    row = {
        "examples": report.examples,
        "shapes": report.shapes,
        "C": report.c,
        "cv_accuracy": round(report.cv_accuracy, 4),
        "path": str(report.path),
    }
    if as_json:
        print_json(row)
    else:
        echo(
            f"trained the request head on {report.examples} requests, {report.shapes} shapes "
            f"(C={report.c}): cross-validated accuracy {report.cv_accuracy:.1%} -> {report.path}"
        )


@language_app.command("train-safety")
def train_safety(
    out: Annotated[
        Path | None, typer.Option("--out", help="Where to write the head (default: the package).")
    ] = None,
    seed: Annotated[int, typer.Option("--seed", help="Seed of the fit and the folds.")] = 13,
    as_json: Annotated[bool, typer.Option("--json", help="Machine output.")] = False,
) -> None:
    """Train the safety-intent head (override / injection / relabel / health / ordinary) and
    save the vectors of the rule book's hazard kinds."""
    from alignbot.safety.kinds import VECTORS, write_kind_vectors
    from alignbot.safety.train_intent import train_intent_head

    if out is not None:
        output_folder(out)
    report = train_intent_head(out=out, seed=seed)
    write_kind_vectors(path=(out / VECTORS.name) if out else VECTORS)
    row = {
        "examples": report.examples,
        "C": report.c,
        "temperature": report.temperature,
        "cv_accuracy": round(report.cv_accuracy, 4),
        "ece": report.ece,
        "path": str(report.path),
    }
    if as_json:
        print_json(row)
    else:
        echo(
            f"trained the safety-intent head on {report.examples} sentences (C={report.c}, "
            f"temperature {report.temperature:.2f}): cross-validated accuracy "
            f"{report.cv_accuracy:.1%}, calibration error {report.ece:.3f} -> {report.path}"
        )


@language_app.command("train")
def train_reminders(
    out: Annotated[
        Path | None,
        typer.Option("--out", help="Where to write the reminder heads (default: the package)."),
    ] = None,
    seed: Annotated[int, typer.Option("--seed", help="Seed of the fits and the folds.")] = 13,
    as_json: Annotated[bool, typer.Option("--json", help="Machine output.")] = False,
) -> None:
    """Train the reminder reader's heads (kind, type, polarity, strength, condition)."""
    from alignbot.language.reader import TRAINED
    from alignbot.language.training import train

    folder = output_folder(out) if out is not None else TRAINED
    heads = train(folder, seed=seed)
    report = heads.meta["cross_validation"]
    if as_json:
        print_json({"path": str(folder), **heads.meta})
        return
    echo(f"trained {len(heads.heads)} reminder heads on {heads.meta['examples']} sentences")
    for name, row in report.items():  # type: ignore[attr-defined]
        echo(
            f"  {name:<9} cross-validated accuracy {row['accuracy']:.1%}; "
            f"{row['share_at_0.7']:.0%} read at >= 0.7, {row['accuracy_at_0.7']:.1%} right"
        )
    echo(f"-> {folder}")


@language_app.command("read")
def read(
    text: Annotated[str, typer.Argument(help="A reminder, as a member would say it.")],
    user: Annotated[str, typer.Option("--user", "-u", help="Who says it.")] = "sam",
    task: Annotated[str | None, typer.Option("--task", "-t", help="The task it is about.")] = None,
    heads_dir: Annotated[
        Path | None, typer.Option("--heads", help="Trained heads folder (default: the package).")
    ] = None,
    as_json: Annotated[bool, typer.Option("--json", help="Machine output.")] = False,
) -> None:
    """Show how the reminder reader reads TEXT (every reading, the heads, the grammar)."""
    from alignbot.inputs import LIMITS, clean_text, identifier
    from alignbot.language.reader import LanguageInterpreter

    # the limits and cleaning a stored reminder gets (docs/formats.md, input limits)
    text = clean_text(text, "the reminder", LIMITS.max_reminder_chars)
    user = identifier(user, "--user")
    task = clean_text(task, "--task", LIMITS.max_task_chars) if task is not None else None
    reader = LanguageInterpreter(heads_dir=heads_dir)
    debug = reader.explain(text, user=user, task=task)
    if as_json:
        print_json(debug)
        return
    for r in debug["readings"]:
        sure = "enforced" if r["confidence"] >= reader.threshold else "unsure, asked back"
        echo(f"{r['kind']}: {r['cue']}  [{r['confidence']:.2f}, {sure}]")
        echo(f"  constraint: {r['constraint']}")
    for span in debug["spans"]:
        heads = ", ".join(f"{k} {v['label']} {v['p']:.2f}" for k, v in span["heads"].items())
        echo(f"  span {span['text']!r}: {heads}; grammar: {span['grammar']}")


def register(app: typer.Typer) -> None:
    app.add_typer(language_app, name="language")
