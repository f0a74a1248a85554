"""The task search stops at its deadline on any thread (the web app plans off the main one)."""

from __future__ import annotations

import threading
from pathlib import Path

import pytest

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


def test_one_deadline_for_the_whole_plan(monkeypatch: pytest.MonkeyPatch) -> None:
    """Every search of one plan shares its time: a slow search leaves less to the next ones,
    and a plan that runs out of time says so."""
    import time

    from alignbot.planning import symbolic
    from alignbot.planning.base import PlanRequest

    budgets: list[int] = []

    def slow_search(world: object, facts: object, banned: object, timeout_ms: int) -> None:
        budgets.append(timeout_ms)
        time.sleep(0.06)
        return None  # nothing found: the planner tries its other groundings

    monkeypatch.setattr(symbolic, "find_plan", slow_search)
    planner = symbolic.SymbolicPlanner(timeout_ms=150)
    result = planner.plan(
        PlanRequest(user="bob", task="give me something to drink", scene=load_scene(SCENE))
    )
    assert len(budgets) >= 2 and budgets == sorted(budgets, reverse=True)
    assert sum(0.06 for _ in budgets) < 0.150 + 0.06 + 0.01  # no search starts past the deadline
    assert result.error is not None and "in time" in result.error
