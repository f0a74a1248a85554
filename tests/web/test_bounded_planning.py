"""One member's heavy requests are bounded: one planning request in flight per member (more
get 429 with Retry-After), planning on its own pool, so light requests and other members go on."""

from __future__ import annotations

import asyncio
import threading
import time
from collections.abc import Callable
from pathlib import Path

import pytest
from fastapi import FastAPI
from fastapi.testclient import TestClient

from alignbot.web.services import Backend, Busy, Services

from .helpers import api_login


def _blocker(release: threading.Event) -> Callable[[Backend], str]:
    def work(_: Backend) -> str:
        release.wait(10)
        return "planned"

    return work


def test_a_second_plan_of_one_member_is_refused_and_others_go_on(tmp_path: Path) -> None:
    services = Services(tmp_path / "home", workers=1, plan_workers=2)
    release = threading.Event()

    async def scenario() -> None:
        first = asyncio.ensure_future(services.plan("eve", _blocker(release)))
        await asyncio.sleep(0.1)
        with pytest.raises(Busy) as refused:
            await services.plan("eve", lambda b: "again")
        assert refused.value.retry_after_s >= 1
        start = time.monotonic()
        assert await services.call(lambda b: "light") == "light"  # not behind eve's plan
        assert await services.plan("bob", lambda b: "bob's") == "bob's"
        assert time.monotonic() - start < 2
        release.set()
        assert await first == "planned"
        assert await services.plan("eve", lambda b: "after") == "after"  # the slot is free

    try:
        asyncio.run(scenario())
    finally:
        release.set()
        services.close()


def test_the_api_answers_429_with_retry_after(
    app: FastAPI, client: TestClient, monkeypatch: pytest.MonkeyPatch
) -> None:
    client.headers["X-CSRF-Token"] = api_login(client, "bob")
    services: Services = app.state.web.services
    monkeypatch.setattr(services, "_in_flight", {"bob": 1})  # a plan of bob's is running
    answer = client.post("/api/plan", json={"task": "give me something to drink"})
    assert answer.status_code == 429
    assert int(answer.headers["retry-after"]) >= 1
    assert "already has a plan" in answer.json()["detail"]
