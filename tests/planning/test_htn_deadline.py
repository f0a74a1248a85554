"""The task search stops at its deadline on any thread (the web app plans off the main one)."""

from __future__ import annotations

import threading
from pathlib import Path

from alignbot.domain.world import world_from_scene
from alignbot.observation import load_scene
from alignbot.planning.htn import find_plan

SCENE = Path(__file__).resolve().parents[2] / "examples" / "kitchen.json"
FACTS = [("at", "red apple", "blue bowl"), ("boiled", "pot", None)]


def _search(timeout_ms: int) -> bool:
    world = world_from_scene(load_scene(SCENE))
    return find_plan(world, FACTS, frozenset(), timeout_ms) is not None


def test_deadline_holds_off_the_main_thread() -> None:
    found: dict[str, bool] = {}

    def work() -> None:
        found["none"] = _search(0)
        found["enough"] = _search(5000)

    thread = threading.Thread(target=work)
    thread.start()
    thread.join(30)
    assert found == {"none": False, "enough": True}
