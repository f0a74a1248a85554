"""``alignbot language ...``: training the language package's heads."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer

from alignbot.cli.common import print_json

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
        typer.echo(
            f"trained the request head on {report.examples} requests, {report.shapes} shapes "
            f"(C={report.c}): cross-validated accuracy {report.cv_accuracy:.1%} -> {report.path}"
        )


def register(app: typer.Typer) -> None:
    app.add_typer(language_app, name="language")
