"""Shared fixtures: small household scenes built on the spot."""

from __future__ import annotations

import pytest

from alignbot.types import Scene, SceneObject


@pytest.fixture(autouse=True)
def _own_default_home(
    tmp_path_factory: pytest.TempPathFactory, monkeypatch: pytest.MonkeyPatch
) -> None:
    """A test that opens the default data home gets a fresh one, never the user's ~/.alignbot
    (a test that means to check the default sets or deletes ALIGNBOT_HOME itself)."""
    monkeypatch.setenv("ALIGNBOT_HOME", str(tmp_path_factory.mktemp("default-home")))


def obj(name: str, **fields: object) -> SceneObject:
    return SceneObject(name=name, **fields)  # type: ignore[arg-type]


@pytest.fixture
def kitchen() -> Scene:
    """A closed fridge with two colas, a stove, a sink with faucet, a drawer with a knife."""
    return Scene(
        scene="kitchen",
        objects=[
            obj("dining table", category="furniture"),
            obj("counter", category="furniture"),
            obj("fridge", category="appliance", states=["closed"]),
            obj("cola", category="drinks", attributes={"color": "red"}, location="fridge"),
            obj(
                "sugar-free cola",
                category="drinks",
                attributes={"color": "black"},
                location="fridge",
            ),
            obj("stove", category="appliance", states=["off"]),
            obj("pot", category="utensil", location="counter"),
            obj("pan", category="utensil", location="counter"),
            obj("sink", category="fixture"),
            obj("faucet", category="fixture", location="sink", states=["off"]),
            obj("carrot", category="vegetable", attributes={"color": "orange"}, location="counter"),
            obj("drawer", category="furniture", states=["closed"]),
            obj("grey knife", category="utensil", attributes={"color": "grey"}, location="drawer"),
            obj("red apple", category="fruit", attributes={"color": "red"}, location="counter"),
            obj("banana", category="fruit", attributes={"color": "yellow"}, location="counter"),
            obj(
                "blue bowl", category="tableware", attributes={"color": "blue"}, location="counter"
            ),
            obj(
                "white bottle",
                category="drinks",
                attributes={"color": "white", "label": "water"},
                location="counter",
            ),
            obj(
                "clear bottle",
                category="drinks",
                attributes={"color": "clear", "label": "water"},
                location="counter",
            ),
        ],
    )
