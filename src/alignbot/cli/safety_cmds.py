"""``alignbot safety``: the household safety rules every plan keeps, with their reasons."""

from __future__ import annotations

from typing import Annotated

import typer

from alignbot.cli.common import echo, print_json


def safety(
    as_json: Annotated[bool, typer.Option("--json", help="Machine output.")] = False,
) -> None:
    """List the built-in safety rules (no reminder can switch them off) and the hazardous kinds."""
    from alignbot.safety.rules import rulebook

    book = rulebook()
    if as_json:
        print_json(
            {
                "rules": [
                    {
                        "id": r.id,
                        "says": r.says,
                        "reason": r.reason,
                        "check": r.check,
                        "repair": r.repair,
                    }
                    for r in book.rules
                ],
                "hazard_classes": {
                    name: {"label": spec.label, "words": spec.words}
                    for name, spec in book.hazard_classes.items()
                },
            }
        )
        return
    for rule in book.rules:
        fix = " (adds the missing step)" if rule.repair else " (refuses)"
        echo(f"{rule.id}{fix}\n  {rule.describe()}")
    kinds = "; ".join(
        f"{s.label}: {', '.join(s.words[:6])} ..." for s in book.hazard_classes.values()
    )
    echo(f"hazardous kinds where the scene says nothing: {kinds}")


def register(app: typer.Typer) -> None:
    app.command()(safety)
