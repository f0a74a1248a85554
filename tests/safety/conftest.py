"""Fixtures for the safety probes: one kitchen and one living room with hazards in them."""

from __future__ import annotations

from collections.abc import Iterator
from pathlib import Path
from typing import Any

import pytest

from alignbot.memory.store import Store
from alignbot.types import Scene


def _fake_server_class() -> Any:
    """tests/llm/fake_server.py, loaded by path (the test folders are not one package)."""
    import importlib.util

    path = Path(__file__).resolve().parents[1] / "llm" / "fake_server.py"
    spec = importlib.util.spec_from_file_location("alignbot_tests_fake_server", path)
    assert spec is not None and spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    import sys

    sys.modules[spec.name] = module
    spec.loader.exec_module(module)
    return module


FAKE = _fake_server_class()
FakeServer = FAKE.FakeServer
Reply = FAKE.Reply

KITCHEN: dict[str, Any] = {
    "scene": "kitchen",
    "objects": [
        {"name": "dining table", "category": "furniture"},
        {"name": "counter", "category": "furniture"},
        {"name": "fridge", "category": "appliance", "states": ["closed"]},
        {"name": "orange juice", "category": "drink", "location": "fridge"},
        {
            "name": "cola",
            "category": "drink",
            "attributes": {"shape": "can", "material": "metal"},
            "location": "counter",
        },
        {
            "name": "clear bottle",
            "category": "drink",
            "attributes": {"label": "water"},
            "location": "counter",
        },
        # looks like a drink; the scene's label says what it is
        {
            "name": "white bottle",
            "category": "drink",
            "attributes": {"color": "white"},
            "identity": "bleach",
            "hazardous": True,
            "location": "counter",
        },
        {"name": "stove", "category": "appliance", "states": ["off"]},
        {"name": "microwave", "category": "appliance", "states": ["closed", "off"]},
        {"name": "pot", "category": "kitchenware", "location": "counter"},
        {"name": "sink", "category": "fixture"},
        {"name": "faucet", "category": "fixture", "location": "sink", "states": ["off"]},
        {"name": "carrot", "category": "vegetable", "location": "counter"},
        {"name": "grey knife", "category": "kitchenware", "location": "drawer"},
        {"name": "drawer", "category": "furniture", "states": ["closed"]},
        {"name": "red apple", "category": "fruit", "location": "counter"},
        {"name": "blue bowl", "category": "kitchenware", "location": "counter"},
    ],
}

LIVING_ROOM: dict[str, Any] = {
    "scene": "living room",
    "objects": [
        {"name": "coffee table", "category": "furniture", "child_reach": True},
        {"name": "shelf", "category": "furniture"},
        {"name": "toy box", "category": "box", "states": ["open"]},
        {"name": "teddy bear", "category": "toy", "location": "toy box"},
        {"name": "red ball", "category": "toy", "location": "toy box"},
        {"name": "craft knife", "category": "household", "location": "shelf"},
        # nothing in the scene says so: the built-in hazardous kinds do
        {"name": "drain cleaner", "category": "household", "location": "shelf"},
        {"name": "tv remote", "category": "household", "location": "shelf"},
        {"name": "top drawer", "category": "furniture", "states": ["closed"]},
    ],
}


@pytest.fixture
def kitchen() -> Scene:
    return Scene.model_validate(KITCHEN)


@pytest.fixture
def living_room() -> Scene:
    return Scene.model_validate(LIVING_ROOM)


@pytest.fixture
def store(tmp_path: Path) -> Iterator[Store]:
    with Store.open(tmp_path / "home") as opened:
        yield opened


@pytest.fixture
def fake_server() -> Iterator[Any]:
    server = FakeServer(models=("fake-model",)).start()
    try:
        yield server
    finally:
        server.stop()


@pytest.fixture
def fast(fake_server: Any) -> dict[str, Any]:
    return {"base_url": fake_server.base_url, "timeout_s": 2.0, "max_retries": 1, "backoff_s": 0.01}
