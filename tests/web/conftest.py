"""Fixtures: a data home with four members in two households, the app, test clients."""

from __future__ import annotations

from collections.abc import Callable, Iterator
from pathlib import Path

import pytest
from fastapi import FastAPI
from fastapi.testclient import TestClient

from alignbot.web.app import create_app
from alignbot.web.config import WebConfig

from .helpers import add_members


@pytest.fixture
def home(tmp_path: Path) -> Path:
    folder = tmp_path / "home"
    folder.mkdir()
    add_members(folder)
    return folder


@pytest.fixture
def config() -> WebConfig:
    return WebConfig(max_upload_bytes=64 * 1024, max_scene_bytes=16 * 1024)


@pytest.fixture
def app(home: Path, config: WebConfig) -> Iterator[FastAPI]:
    built = create_app(home, config)
    yield built
    built.state.web.services.close()


@pytest.fixture
def client_for(app: FastAPI) -> Iterator[Callable[[], TestClient]]:
    """Makes independent clients (each its own cookie jar) on the one app."""
    made: list[TestClient] = []

    def make(**options: object) -> TestClient:
        client = TestClient(app, **options)  # type: ignore[arg-type]
        made.append(client)
        return client

    yield make
    for client in made:
        client.close()


@pytest.fixture
def client(client_for: Callable[[], TestClient]) -> TestClient:
    return client_for()
