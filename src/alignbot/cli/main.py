"""The ``alignbot`` command: typer app, global options, and one-line errors."""

from __future__ import annotations

import errno
import logging
import os
import re
import sys
from typing import Annotated, cast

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
from alignbot.errors import AlignbotError, InputError, OutputClosed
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


# click's error classes, from typer's own copy of click (newer typer) or from click itself
_CLICK_ERRORS = {c.__name__: c for c in typer.BadParameter.__mro__}
ClickError = cast(type[Exception], _CLICK_ERRORS["ClickException"])
UsageError = cast(type[Exception], _CLICK_ERRORS["UsageError"])


# a bad number for an option, in the CLI's words rather than the validation library's
_OPTION_WORDS = (
    (re.compile(r"Input should be a valid integer(?:, [^.(]*)?"), "must be a whole number"),
    (re.compile(r"Input should be a valid number(?:, [^.(]*)?"), "must be a number"),
    (re.compile(r"Input should be greater than or equal to"), "must be at least"),
    (re.compile(r"Input should be less than or equal to"), "must be at most"),
    (re.compile(r"Input should be greater than"), "must be more than"),
    (re.compile(r"Input should be less than"), "must be less than"),
    (re.compile(r"Input should be a finite number"), "must be a finite number"),
)


def _plain_option_words(message: str) -> str:
    for pattern, words in _OPTION_WORDS:
        message = pattern.sub(words, message)
    return message


def usage_line(error: Exception) -> str:
    """A click/typer error (a bad option value, a missing or unknown option) as one line,
    with the command whose ``--help`` explains it, instead of typer's boxed panel."""
    message = " ".join(terminal_safe(getattr(error, "format_message", error.__str__)()).split())
    message = _plain_option_words(message)
    ctx = getattr(error, "ctx", None)
    if isinstance(error, UsageError) and ctx is not None:
        message += f" (see {ctx.command_path} --help)"
    return message


def run() -> None:
    """Console entry point: user mistakes are one line on stderr and exit status 2; output
    that cannot be written (a full disk, a closed pipe) is one line and exit status 1."""
    try:
        _run()
    except OSError as error:
        if not _stdout_failed(error):
            raise
        _silence_stdout()
        reason = error.strerror or type(error).__name__
        sys.stderr.write(f"alignbot: error: cannot write the output: {reason}\n")
        sys.exit(1)


_OUTPUT_ERRNOS = {errno.ENOSPC, errno.EPIPE, errno.EIO, errno.EDQUOT, errno.EFBIG}


def _stdout_failed(error: OSError) -> bool:
    """Whether ``error`` is stdout refusing what was written (not some file of the command)."""
    if isinstance(error, BrokenPipeError) or error.errno in _OUTPUT_ERRNOS:
        try:
            sys.stdout.flush()
        except OSError:
            return True
        return getattr(error, "filename", None) is None
    return False


def _silence_stdout() -> None:
    """Point stdout at /dev/null so that the exit flush of what is still buffered cannot fail
    again and print Python's own 'Exception ignored' lines."""
    try:
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
    except (OSError, ValueError):  # stdout is not a real file (a test's capture)
        pass


def _run() -> None:
    try:
        code = app(standalone_mode=False)  # click's errors come here, to be printed our way
        sys.stdout.flush()  # a full device is reported here, not at interpreter exit
    except AlignbotError as error:
        sys.stderr.write(f"alignbot: error: {terminal_safe(str(error))}\n")
        sys.exit(2)
    except OutputClosed as error:
        _silence_stdout()
        sys.stderr.write(f"alignbot: error: cannot write the output: {error}\n")
        sys.exit(1)
    except ClickError as error:
        if type(error).__name__ != "NoArgsIsHelpError":  # that one has printed the help
            sys.stderr.write(f"alignbot: error: {usage_line(error)}\n")
        sys.exit(getattr(error, "exit_code", 2))
    except typer.Abort:
        sys.stderr.write("Aborted!\n")
        sys.exit(1)
    except KeyboardInterrupt:
        sys.stderr.write("alignbot: interrupted\n")
        sys.exit(130)
    sys.exit(code if isinstance(code, int) else 0)


if __name__ == "__main__":
    run()
