"""The store and the assistant, owned by one worker thread.

A SQLite connection belongs to the thread that opened it, and the assistant keeps a case index
between calls; so the app runs every piece of store and assistant work on one dedicated thread
and awaits it. SQLite serialises writers anyway, and a household is a handful of people.
"""

from __future__ import annotations

import asyncio
import logging
from collections.abc import Callable
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path
from typing import TYPE_CHECKING, TypeVar

from alignbot.memory.store import Store
from alignbot.web.roles import Roles

if TYPE_CHECKING:
    from alignbot.dialogue.session import Assistant, AssistantConfig

log = logging.getLogger(__name__)
T = TypeVar("T")


class Backend:
    """What a unit of work sees, on the worker thread: the store, the assistant, the roles."""

    def __init__(self, home: Path, assistant_config: AssistantConfig | None) -> None:
        self.store = Store.open(home)
        self.roles = Roles(self.store.home)
        self._assistant_config = assistant_config
        self._assistant: Assistant | None = None

    @property
    def assistant(self) -> Assistant:
        # made on first use: sign-in and history work even while a backend cannot load
        if self._assistant is None:
            from alignbot.dialogue.session import Assistant, AssistantConfig

            # the planner's search deadline holds on this worker thread too (planning/htn.py)
            self._assistant = Assistant(self.store, self._assistant_config or AssistantConfig())
        return self._assistant

    def close(self) -> None:
        self.store.close()


class Services:
    def __init__(self, home: Path, assistant_config: AssistantConfig | None = None) -> None:
        self.home = Path(home)
        self._executor = ThreadPoolExecutor(max_workers=1, thread_name_prefix="alignbot-store")
        self._backend: Backend | None = None
        self._config = assistant_config
        # open (and migrate) the store now, so a bad data home fails at start, not mid-request
        self._executor.submit(self._open).result()

    def _open(self) -> None:
        self._backend = Backend(self.home, self._config)

    def _run(self, work: Callable[[Backend], T]) -> T:
        assert self._backend is not None, "services are closed"
        return work(self._backend)

    async def call(self, work: Callable[[Backend], T]) -> T:
        """Run ``work(backend)`` on the worker thread and wait for its result."""
        loop = asyncio.get_running_loop()
        return await loop.run_in_executor(self._executor, self._run, work)

    def call_sync(self, work: Callable[[Backend], T]) -> T:
        return self._executor.submit(self._run, work).result()

    def close(self) -> None:
        def shut() -> None:
            if self._backend is not None:
                self._backend.close()
                self._backend = None

        self._executor.submit(shut).result()
        self._executor.shutdown(wait=True)
