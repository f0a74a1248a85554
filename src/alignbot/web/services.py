"""The store and the assistant, one of each per worker thread.

A SQLite connection belongs to the thread that opened it, and an assistant keeps a case index
between calls; so each of a few worker threads owns its own store connection and assistant
(SQLite's WAL lets them read at once and serialises their writes), and the app awaits the work.

Planning (plan, feedback, approve, the training export) runs on a pool of its own, apart from
the light work (pages, history, sign-in), and each member has at most ``per_member`` planning
requests in flight: one more is answered 429 with ``Retry-After``. So one member's many large
requests neither fill the planning pool nor delay anyone's light requests.
"""

from __future__ import annotations

import asyncio
import logging
import threading
from collections.abc import Callable
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path
from typing import TYPE_CHECKING, TypeVar

from alignbot.errors import AlignbotError
from alignbot.memory.store import Store
from alignbot.web.roles import Roles

if TYPE_CHECKING:
    from alignbot.dialogue.session import Assistant, AssistantConfig

log = logging.getLogger(__name__)
T = TypeVar("T")


class Backend:
    """What a unit of work sees, on the worker thread: the store, the assistant, the roles."""

    def __init__(self, home: Path, assistant_config: AssistantConfig | None) -> None:
        # closed from the thread that shuts the app down, after its own worker has stopped
        self.store = Store.open(home, check_same_thread=False)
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


class Busy(AlignbotError):
    """The member already has as many planning requests in flight as allowed (HTTP 429)."""

    def __init__(self, message: str, retry_after_s: int) -> None:
        super().__init__(message)
        self.retry_after_s = retry_after_s


class Services:
    def __init__(
        self,
        home: Path,
        assistant_config: AssistantConfig | None = None,
        workers: int = 3,
        *,
        plan_workers: int | None = None,
        per_member: int = 1,
        retry_after_s: int = 2,
    ) -> None:
        self.home = Path(home)
        self._config = assistant_config
        self._local = threading.local()
        self._backends: list[Backend] = []
        self._lock = threading.Lock()
        self._executor = ThreadPoolExecutor(
            max_workers=max(1, workers), thread_name_prefix="alignbot-store"
        )
        self._planners = ThreadPoolExecutor(
            max_workers=max(1, plan_workers or workers), thread_name_prefix="alignbot-plan"
        )
        self._per_member = max(1, per_member)
        self._retry_after_s = retry_after_s
        self._in_flight: dict[str, int] = {}
        # open (and migrate) the store now, so a bad data home fails at start, not mid-request
        self._executor.submit(self._backend).result()

    def _backend(self) -> Backend:
        backend: Backend | None = getattr(self._local, "backend", None)
        if backend is None:
            backend = Backend(self.home, self._config)
            self._local.backend = backend
            with self._lock:
                self._backends.append(backend)
        return backend

    def _run(self, work: Callable[[Backend], T]) -> T:
        return work(self._backend())

    async def call(self, work: Callable[[Backend], T]) -> T:
        """Run ``work(backend)`` on a worker thread and wait for its result."""
        loop = asyncio.get_running_loop()
        return await loop.run_in_executor(self._executor, self._run, work)

    async def plan(self, member: str, work: Callable[[Backend], T]) -> T:
        """Run heavy ``work`` (planning) on the planning pool, within the member's bound."""
        with self._lock:
            if self._in_flight.get(member, 0) >= self._per_member:
                raise Busy(
                    f"{member} already has a plan being made: wait for it, then try again",
                    self._retry_after_s,
                )
            self._in_flight[member] = self._in_flight.get(member, 0) + 1
        try:
            loop = asyncio.get_running_loop()
            return await loop.run_in_executor(self._planners, self._run, work)
        finally:
            with self._lock:
                left = self._in_flight.get(member, 1) - 1
                if left:
                    self._in_flight[member] = left
                else:
                    self._in_flight.pop(member, None)

    def warm_up(self) -> float:
        """Load the models on a planning thread before the first request (``web/warmup.py``);
        the seconds it took."""
        from alignbot.web.warmup import warm_up

        return self._planners.submit(self._run, warm_up).result()

    def call_sync(self, work: Callable[[Backend], T]) -> T:
        return self._executor.submit(self._run, work).result()

    def close(self) -> None:
        self._planners.shutdown(wait=True)
        self._executor.shutdown(wait=True)
        with self._lock:
            for backend in self._backends:
                backend.close()
            self._backends.clear()
