from __future__ import annotations

import pytest

from alignbot.domain.pddl import domain_text, problem_text
from alignbot.domain.validator import validate
from alignbot.domain.world import world_from_scene
from alignbot.planning.base import PlanRequest
from alignbot.types import Scene

pytest.importorskip("up_fast_downward")


def test_problem_text_names(kitchen: Scene) -> None:
    text = problem_text(world_from_scene(kitchen), [("at", "red apple", "blue bowl")])
    assert "o_red_apple" in text and "(inside o_cola o_fridge)" in text
    assert "(define (domain alignbot-household)" in domain_text()


@pytest.mark.parametrize(
    "task", ["give me something to drink", "boil water", "cut the carrot and then saute it"]
)
def test_fast_downward_solves_and_plans_validate(kitchen: Scene, task: str) -> None:
    from alignbot.planning.pddl import PddlPlanner

    result = PddlPlanner().plan(PlanRequest(user="bob", task=task, scene=kitchen))
    assert result.valid, (result.error, result.violations)
    assert validate(result.plan, kitchen).valid
