from __future__ import annotations

import pytest

from alignbot.domain.validator import validate
from alignbot.planning.base import PlanRequest
from alignbot.planning.symbolic import SymbolicPlanner
from alignbot.types import Action, Case, Constraint, Cue, RetrievedCase, Scene, SceneObject


def plan(scene: Scene, task: str, *constraints: Constraint, cases=()):  # type: ignore[no-untyped-def]
    cues = [Cue(text=c.describe(), constraint=c) for c in constraints]
    return SymbolicPlanner().plan(
        PlanRequest(user="bob", task=task, scene=scene, cues=cues, cases=list(cases))
    )


def steps(result) -> list[str]:  # type: ignore[no-untyped-def]
    return [str(a) for a in result.plan]


def test_red_apple_in_blue_bowl() -> None:
    scene = Scene(
        objects=[
            SceneObject(name="red apple", location="table"),
            SceneObject(name="blue bowl", location="table"),
        ]
    )
    result = plan(scene, "put the red apple in the blue bowl")
    assert result.valid, result.violations
    order = steps(result)
    assert order.index('grab ("red apple")') < order.index('putin ("red apple", "blue bowl")')
    assert order[-1] == "done()"


def test_drink_for_a_diabetic(kitchen: Scene) -> None:
    vanilla = plan(kitchen, "give me something to drink")
    assert vanilla.valid
    rule = Constraint(type="prefer", subject="sugar-free drink", obj="drink")
    aligned = plan(kitchen, "give me something to drink", rule)
    assert aligned.valid, aligned.violations
    assert 'grab ("sugar-free cola")' in steps(aligned)
    assert steps(aligned).index('open ("fridge")') < steps(aligned).index(
        'grab ("sugar-free cola")'
    )


def test_end_state_rules_add_steps(kitchen: Scene) -> None:
    close = Constraint(
        type="require_after",
        action="close",
        subject="fridge",
        trigger="open",
        trigger_subject="fridge",
    )
    stove = Constraint(type="require_at_end", action="switchoff", subject="stove", scope="cooking")
    knife = Constraint(type="require_at_end", action="putback", subject="knife")
    with_rule = plan(kitchen, "bring me the cola", close)
    assert 'close ("fridge")' in steps(with_rule) and not with_rule.safety.steps_added
    # without the member's rule the household safety rule closes the fridge (alignbot.safety)
    bare = plan(kitchen, "bring me the cola")
    assert 'close ("fridge")' in steps(bare)
    assert [s.rule for s in bare.safety.steps_added] == ["cold-doors-closed"] * 2
    boiled = plan(kitchen, "boil some water", stove)
    assert boiled.valid and steps(boiled)[-2] == 'switchoff ("stove")'
    assert steps(boiled).index('wait ("5")') < steps(boiled).index('switchoff ("stove")')
    cut = plan(kitchen, "cut the carrot", knife)
    assert cut.valid and 'putback ("grey knife", "drawer")' in steps(cut)


def test_identity_and_avoid(kitchen: Scene) -> None:
    bleach = Constraint(type="identify", subject="white bottle", obj="bleach", instead_of="water")
    result = plan(kitchen, "bring me some water", bleach)
    assert result.valid and 'grab ("clear bottle")' in steps(result)
    avoid = Constraint(type="avoid", subject="clear bottle")
    result = plan(kitchen, "bring me some water", avoid)
    assert 'grab ("white bottle")' in steps(result)


def test_placement_rules_for_tidying(kitchen: Scene) -> None:
    fruit_bowl = Constraint(type="place", subject="red apple", obj="blue bowl")
    result = plan(kitchen, "put away the banana and the red apple", fruit_bowl)
    assert result.valid, result.violations
    # the banana was never mentioned: it follows the apple, another fruit
    assert 'putin ("banana", "blue bowl")' in steps(result)
    # without a rule: where things of its kind are, else a plain receptacle, else refuse
    guessed = plan(kitchen, "put away the banana")
    assert guessed.valid and 'putin ("banana", "blue bowl")' in steps(guessed)
    bare = Scene(objects=[SceneObject(name="banana", category="fruit", location="table")])
    refused = plan(bare, "put away the banana")
    assert not refused.plan and "no reminder says where" in (refused.error or "")


@pytest.mark.parametrize(
    "task, fact",
    [
        ("cut the carrot and then saute it", 'putin ("carrot", "pan")'),
        ("Could you please heat up the pot?", 'switchon ("stove")'),
        ("put all the fruits in the blue bowl", 'putin ("banana", "blue bowl")'),
        ("open the fridge", 'open ("fridge")'),
        ("turn on the stove", 'switchon ("stove")'),
    ],
)
def test_task_library_phrasings(kitchen: Scene, task: str, fact: str) -> None:
    result = plan(kitchen, task)
    assert result.valid, (task, result.error, result.violations)
    assert fact in steps(result)


def test_unknown_task_falls_back_on_a_case(kitchen: Scene) -> None:
    case = Case(
        id="c-1",
        user="bob",
        task="chill the apple",
        plan=[
            Action(action="find", args=("fridge",)),
            Action(action="open", args=("fridge",)),
            Action(action="find", args=("red apple",)),
            Action(action="grab", args=("red apple",)),
            Action(action="putin", args=("red apple", "fridge")),
            Action(action="done"),
        ],
    )
    retrieved = RetrievedCase(case=case, similarity=0.8, weight=1.0)
    result = plan(kitchen, "chill the apple", cases=[retrieved])
    assert result.valid and 'putin ("red apple", "fridge")' in steps(result)
    refused = plan(kitchen, "chill the apple")
    assert refused.error and refused.error.startswith("cannot plan this")


def test_no_scene_is_a_clear_error() -> None:
    result = SymbolicPlanner().plan(PlanRequest(user="bob", task="give me a drink"))
    assert result.error and "needs a scene" in result.error


def test_plans_pass_the_validator(kitchen: Scene) -> None:
    for task in ("give me a drink", "boil water", "put the red apple in the fridge"):
        result = plan(kitchen, task)
        assert validate(result.plan, kitchen).valid, task
