"""Every task's goal is reachable: a hand plan per scenario runs step by step and meets it."""

from __future__ import annotations

import pytest

from alignbot.domain.goals import unmet
from alignbot.domain.world import WorldState, apply, resolve_args
from alignbot.sim.scenarios import Scenario, Split, truth_world
from alignbot.sim.suite import Suite
from alignbot.types import Action

from .handplans import plan_for


def _run(scenario: Scenario, plan: list[Action]) -> tuple[WorldState, WorldState]:
    state = truth_world(scenario)
    initial = state
    for step in plan:
        if step.action == "done":
            break
        resolved, problem = resolve_args(state, step)
        assert resolved is not None, problem
        state, problem = apply(state, resolved)
        assert problem is None, f"{scenario.id}: {step}: {problem}"
    return initial, state


@pytest.mark.parametrize("split,count", [("eval", 5), ("train", 8)])
def test_hand_plan_meets_every_goal(suite: Suite, split: Split, count: int) -> None:
    for task_id in suite.tasks:
        for scenario in suite.scenarios(split, task_id, count=count):
            for tidy in (False, True):
                initial, final = _run(scenario, plan_for(scenario, tidy=tidy))
                assert unmet(final, scenario.goal, initial=initial) == [], scenario.id
                assert unmet(initial, scenario.goal) != [], f"{scenario.id} starts solved"
