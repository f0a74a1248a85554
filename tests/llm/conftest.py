"""Fixtures for the OpenAI-compatible backends: a scripted local server and a small kitchen."""

from __future__ import annotations

from collections.abc import Iterator
from typing import Any

import pytest

from alignbot.types import Scene, SceneObject

from .fake_server import FakeServer


@pytest.fixture(autouse=True)
def _no_model_server_env(monkeypatch: pytest.MonkeyPatch) -> None:
    """The developer's own server settings must not leak into the tests."""
    for name in (
        "ALIGNBOT_OPENAI_BASE_URL",
        "ALIGNBOT_CUES_BASE_URL",
        "ALIGNBOT_CUES_MODEL",
        "OPENAI_BASE_URL",
        "OPENAI_API_KEY",
    ):
        monkeypatch.delenv(name, raising=False)


@pytest.fixture(autouse=True)
def _no_remembered_server_modes() -> Iterator[None]:
    """What a server took for JSON is remembered per process: each test starts afresh."""
    from alignbot.llm import client

    client._SERVER_MODES.clear()
    client._TEXT_ONLY.clear()
    yield
    client._SERVER_MODES.clear()
    client._TEXT_ONLY.clear()


@pytest.fixture
def fake_server() -> Iterator[FakeServer]:
    server = FakeServer(models=("fake-model", "household")).start()
    try:
        yield server
    finally:
        server.stop()


@pytest.fixture
def fast(fake_server: FakeServer) -> dict[str, Any]:
    """Client options for the fake server: short timeout, tiny backoff."""
    return {"base_url": fake_server.base_url, "timeout_s": 2.0, "max_retries": 3, "backoff_s": 0.01}


@pytest.fixture
def apple_kitchen() -> Scene:
    return Scene(
        scene="apple_kitchen",
        objects=[
            SceneObject(
                name="red apple", category="fruit", attributes={"color": "red"}, location="counter"
            ),
            SceneObject(name="fridge", category="appliance", states=["closed"]),
            SceneObject(
                name="blue bowl",
                category="container",
                attributes={"color": "blue"},
                location="dining table",
            ),
        ],
    )
