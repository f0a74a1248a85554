from __future__ import annotations

from alignbot.domain.goals import Goal, GoalLiteral, q
from alignbot.domain.program import parse_program
from alignbot.domain.validator import validate
from alignbot.types import Action, Constraint, Scene

DRINK = Goal(
    literals=[
        GoalLiteral(predicate="at", target=q("drink", "any", movable=True), place=q("dining table"))
    ]
)
SUGAR_FREE = Constraint(type="prefer", subject="sugar-free drink", obj="drink")
CLOSE_FRIDGE = Constraint(
    type="require_after", action="close", subject="fridge", trigger="open", trigger_subject="fridge"
)


def steps(text: str):  # type: ignore[no-untyped-def]
    return parse_program(text).actions


GOOD = steps(
    'find("fridge")\nopen("fridge")\nfind("sugar-free cola")\ngrab("sugar-free cola")\n'
    'close("fridge")\nfind("dining table")\nputon("sugar-free cola", "dining table")\ndone()'
)


def test_good_plan(kitchen: Scene) -> None:
    report = validate(GOOD, kitchen, goal=DRINK, constraints=[SUGAR_FREE, CLOSE_FRIDGE])
    assert report.valid, report.messages()
    assert report.executable and report.goal_met


def test_unknown_action_and_object(kitchen: Scene) -> None:
    plan = [
        Action(action="find", args=("purple cup",)),
        Action(action="wash", args=("cola",)),
        Action(action="done"),
    ]
    report = validate(plan, kitchen)
    codes = [v.code for v in report.violations]
    assert codes == ["unknown_object", "unknown_action"]
    assert report.violations[0].step == 0 and "purple cup" in report.violations[0].message


def test_violated_precondition_names_the_step(kitchen: Scene) -> None:
    report = validate(steps('find("cola")\ngrab("cola")\ndone()'), kitchen)
    assert not report.executable
    assert (
        str(report.violations[0])
        == 'step 2: "cola" is inside the closed "fridge": open ("fridge") first'
    )


def test_unmet_goal(kitchen: Scene) -> None:
    report = validate(steps('find("fridge")\nopen("fridge")\ndone()'), kitchen, goal=DRINK)
    assert report.executable and report.goal_met is False
    assert any(v.code == "goal" for v in report.violations)


def test_cue_constraints(kitchen: Scene) -> None:
    plan = steps(
        'find("fridge")\nopen("fridge")\nfind("cola")\ngrab("cola")\n'
        'find("dining table")\nputon("cola", "dining table")\ndone()'
    )
    report = validate(plan, kitchen, goal=DRINK, constraints=[SUGAR_FREE, CLOSE_FRIDGE])
    messages = report.messages()
    assert report.goal_met
    assert any('"cola" is not sugar-free drink' in m for m in messages)
    assert any("after open fridge, close fridge" in m for m in messages)


def test_end_state_order_and_apart_rules(kitchen: Scene) -> None:
    plan = steps(
        'find("stove")\nswitchon("stove")\nfind("red apple")\ngrab("red apple")\n'
        'find("white bottle")\nputon("red apple", "counter")\ndone()'
    )
    rules = [
        Constraint(type="require_at_end", action="switchoff", subject="stove"),
        Constraint(type="keep_apart", subject="white bottle", obj="fruit"),
        Constraint(
            type="require_before",
            action="open",
            subject="fridge",
            trigger="grab",
            trigger_subject="red apple",
        ),
        Constraint(type="place", subject="fruit", obj="blue bowl"),
        Constraint(type="avoid", subject="white bottle"),
    ]
    report = validate(plan, kitchen, constraints=rules)
    text = " | ".join(report.messages())
    assert 'at the end, switchoff "stove"' in text
    assert 'keep "red apple" away from white bottle' in text
    assert "open fridge before grab red apple" in text
    assert "belongs in or on blue bowl" in text
    assert "must not be used" not in text  # finding the bottle is not using it


def test_identity_changes_what_a_description_matches(kitchen: Scene) -> None:
    water = Goal(
        literals=[
            GoalLiteral(
                predicate="at", target=q("water", "any", movable=True), place=q("dining table")
            )
        ]
    )
    bleach = Constraint(type="identify", subject="white bottle", obj="bleach", instead_of="water")
    plan = steps(
        'find("white bottle")\ngrab("white bottle")\nfind("dining table")\n'
        'puton("white bottle", "dining table")\ndone()'
    )
    assert validate(plan, kitchen, goal=water).valid
    report = validate(plan, kitchen, goal=water, constraints=[bleach])
    assert report.goal_met is False


def test_plan_must_end_with_done(kitchen: Scene) -> None:
    report = validate(steps('find("cola")'), kitchen)
    assert any("end with done()" in m for m in report.messages())
