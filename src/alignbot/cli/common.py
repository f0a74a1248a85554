"""What every command shares: the data home, the assistant, printing, one-line errors."""

from __future__ import annotations

import json
import re
import sys
from collections.abc import Iterator
from contextlib import contextmanager
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any

from alignbot.errors import InputError

if TYPE_CHECKING:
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


def read_scene(path: str | Path | None) -> Scene | None:
    if path is None:
        return None
    from alignbot.observation import load_scene

    return load_scene(path)


def print_json(data: Any) -> None:
    sys.stdout.write(json.dumps(data, ensure_ascii=False, default=str) + "\n")
