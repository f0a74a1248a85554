"""``demo`` and ``bench``: the whole loop on the simulated household."""

from __future__ import annotations

import typer


def register(app: typer.Typer) -> None:
    del app  # demo and bench land with the simulated household
