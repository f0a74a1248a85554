"""What every command shares: the data home, the assistant, printing, one-line errors."""

from __future__ import annotations

import json
import re
import sys
import tempfile
from collections.abc import Iterator
from contextlib import contextmanager
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any

import typer

from alignbot.errors import InputError, OutputClosed
from alignbot.inputs import terminal_safe

if TYPE_CHECKING:
    from rich.console import Console

    from alignbot.dialogue.session import Assistant
    from alignbot.memory.store import Store
    from alignbot.types import Scene


@dataclass
class Globals:
    """Options given before the command (``alignbot --home DIR plan ...``)."""

    home: str | None = None
    backend_options: dict[str, dict[str, object]] = field(default_factory=dict)


@contextmanager
def open_store(home: str | None) -> Iterator[Store]:
    from alignbot.memory.store import Store

    with Store.open(home) as store:
        yield store


def make_assistant(
    store: Store,
    *,
    cues: str = "memory",
    planner: str = "symbolic",
    interpreter: str = "offline",
    seed: int | None = None,
    scope: str = "user",
    use_cases: bool = True,
    options: dict[str, dict[str, object]] | None = None,
) -> Assistant:
    from alignbot.dialogue.session import Assistant, AssistantConfig
    from alignbot.retrieval.config import RetrievalConfig

    if scope not in ("user", "household"):
        raise InputError(f"--scope must be user or household, not {scope!r}")
    config = AssistantConfig(
        cues=cues,
        planner=planner,
        interpreter=interpreter,
        use_cases=use_cases,
        retrieval=RetrievalConfig(seed=seed, scope=scope),
        backend_options=options or {},
    )
    return Assistant(store, config)


def backend_options(
    base_url: str | None,
    model: str | None,
    adapter: str | None,
    cues: str,
    planner: str,
    *,
    cues_base_url: str | None = None,
    cues_model: str | None = None,
) -> dict[str, dict[str, object]]:
    """Flags that configure the chosen model backends (ignored by the offline ones).

    ``--base-url``/``--model`` go to the model backends in use; ``--cues-base-url`` and
    ``--cues-model`` send the cue adapter elsewhere (GPT-4o plans, a local LLaVA gives cues).
    """
    for flag, url in (("--base-url", base_url), ("--cues-base-url", cues_base_url)):
        if url and not re.match(r"^https?://[^\s/]+", url):
            raise InputError(f"{flag} {url!r} is not a URL: give http://HOST:PORT/v1")
    options: dict[str, dict[str, object]] = {"cues": {}, "planner": {}, "interpreter": {}}
    if base_url:
        for part in ("cues", "planner", "interpreter"):
            options[part]["base_url"] = base_url
    if model:
        options["planner" if planner == "openai" else "cues"]["model"] = model
    if cues_base_url:
        options["cues"]["base_url"] = cues_base_url
    if cues_model:
        options["cues"]["model"] = cues_model
    if adapter:
        options["cues"]["adapter"] = adapter
    return options


def interpreter_options(base_url: str | None, model: str | None) -> dict[str, dict[str, object]]:
    """``--base-url`` and ``--interpreter-model`` for the reminder interpreter."""
    if base_url and not re.match(r"^https?://[^\s/]+", base_url):
        raise InputError(f"--base-url {base_url!r} is not a URL: give http://HOST:PORT/v1")
    chosen: dict[str, object] = {"base_url": base_url} if base_url else {}
    if model:
        chosen["model"] = model
    return {"interpreter": chosen}


def read_scene(path: str | Path | None) -> Scene | None:
    if path is None:
        return None
    from alignbot.observation import load_scene

    return load_scene(path)


def print_json(data: Any) -> None:
    text = json.dumps(data, ensure_ascii=False, default=str)
    # a lone surrogate (a non-UTF-8 file name) is written as its escape, not a crash
    try:
        sys.stdout.write(text.encode("utf-8", "backslashreplace").decode("utf-8") + "\n")
    except OSError as error:  # a reader that stopped (`| head`) or a full disk
        raise OutputClosed(error.strerror or type(error).__name__) from None


def echo(message: str, err: bool = False) -> None:
    """One line for a person: every plain-text line the CLI prints goes through here, so that
    names, tasks and reminders echoed back can never carry terminal escapes."""
    try:
        typer.echo(terminal_safe(message), err=err)
    except OSError as error:  # as print_json: said in one line, not swallowed by click
        raise OutputClosed(error.strerror or type(error).__name__) from None


def safe_console(stderr: bool = False) -> Console:
    """A rich console whose output has no escapes from user text (rich's own styles stay)."""
    from rich.console import Console
    from rich.segment import Segment

    class SafeConsole(Console):
        def render_str(self, text: str, *args: Any, **kwargs: Any) -> Any:
            # user text is cleaned before rich lays it out (so widths stay right)
            return super().render_str(terminal_safe(text), *args, **kwargs)

        def render(self, renderable: Any, options: Any = None) -> Any:
            # and whatever reached a segment another way loses its control characters (ESC
            # included, so no sequence survives); rich's own styles are not in segment text
            for segment in super().render(renderable, options):
                if segment.control is None and not segment.text.isprintable():
                    yield Segment(_no_controls(segment.text), segment.style)
                else:
                    yield segment

    return SafeConsole(stderr=stderr)


def _no_controls(text: str) -> str:
    return "".join(ch for ch in text if ch in "\n\t" or ch.isprintable())


def _unwritable(folder: Path, make: bool = False) -> str | None:
    """Why ``folder`` (made first when ``make``) cannot take a new file, or None."""
    try:
        if make:
            folder.mkdir(parents=True, exist_ok=True)
        with tempfile.TemporaryFile(dir=folder):
            pass
    except OSError as error:
        return error.strerror or type(error).__name__
    return None


def output_folder(path: Path, flag: str = "--out") -> Path:
    """Make sure ``path`` is (or can become) a writable folder before any work starts: a file,
    an unwritable or impossible parent, or a name too long is one line, not a traceback after
    minutes of training."""
    if path.exists() and not path.is_dir():
        raise InputError(f"{flag} {path} is a file: name a folder")
    reason = _unwritable(path, make=True)
    if reason is not None:
        raise InputError(f"{flag} {path} cannot be written ({reason}): name a writable folder")
    return path


def output_file(path: Path, flag: str = "--out") -> Path:
    """Make sure ``path`` can be written as a file before any work starts (its folder exists
    and is writable, and it is not itself a folder)."""
    if path.is_dir():
        raise InputError(f"{flag} {path} is a folder: name a file")
    reason = _unwritable(path.parent)
    if reason is not None:
        raise InputError(
            f"{flag} {path}: its folder {path.parent} cannot be written ({reason}): "
            "name a file in a writable folder"
        )
    return path
