"""The ``alignbot`` command: typer app, global options, and one-line errors."""

from __future__ import annotations

import logging
import os
import sys
from typing import Annotated

import typer

from alignbot.cli import (
    dialogue_cmds,
    language_cmds,
    memory_cmds,
    run_cmds,
    safety_cmds,
    train_cmds,
    web_cmds,
)
from alignbot.cli.common import Globals
from alignbot.errors import AlignbotError, InputError
from alignbot.inputs import terminal_safe

app = typer.Typer(
    name="alignbot",
    help="Plan household-robot tasks that fit each member's reminders (the AlignBot system).",
    no_args_is_help=True,
    add_completion=False,
    pretty_exceptions_enable=False,
)


@app.callback()
def main(
    ctx: typer.Context,
    home: Annotated[
        str | None,
        typer.Option("--home", envvar="ALIGNBOT_HOME", help="Data home (default ~/.alignbot)."),
    ] = None,
    verbose: Annotated[bool, typer.Option("--verbose", "-v", help="Log what happens.")] = False,
) -> None:
    logging.basicConfig(
        level=logging.INFO if verbose else logging.WARNING,
        format="%(levelname)s %(name)s: %(message)s",
        stream=sys.stderr,
    )
    if home is not None and not home.strip():
        raise InputError("--home is empty: name a folder, or leave it out for ~/.alignbot")
    if home is None and os.environ.get("ALIGNBOT_HOME") is not None:  # set, but empty
        raise InputError("ALIGNBOT_HOME is empty: set it to a folder, or unset it for ~/.alignbot")
    ctx.obj = Globals(home=home)


dialogue_cmds.register(app)
language_cmds.register(app)
memory_cmds.register(app)
run_cmds.register(app)
safety_cmds.register(app)
train_cmds.register(app)
web_cmds.register(app)


def run() -> None:
    """Console entry point: user mistakes are one line on stderr and exit status 2."""
    try:
        app()
    except AlignbotError as error:
        sys.stderr.write(f"alignbot: error: {terminal_safe(str(error))}\n")
        sys.exit(2)
    except KeyboardInterrupt:
        sys.stderr.write("alignbot: interrupted\n")
        sys.exit(130)


if __name__ == "__main__":
    run()
