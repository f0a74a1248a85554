"""Repairs that need another (the knife put back into the drawer the plan had closed is closed
again), and a blade left on a work surface beside food is not "into food"."""

from __future__ import annotations

from alignbot.domain.validator import simulate
from alignbot.domain.world import resolve_args, world_from_scene
from alignbot.safety.layer import SafetyLayer, guard_plan
from alignbot.types import Action, Scene


def _a(action: str, *args: str) -> Action:
    return Action(action=action, args=args)


def _kitchen() -> Scene:
    return Scene.model_validate(
        {
            "scene": "kitchen",
            "objects": [
                {"name": "counter", "category": "furniture"},
                {"name": "top drawer", "category": "furniture", "states": ["open"]},
                {"name": "black knife", "category": "knife", "location": "top drawer"},
                {"name": "carrot", "category": "vegetable", "location": "counter"},
                {"name": "cutting board", "category": "kitchenware", "location": "counter"},
            ],
        }
    )


CUT = [
    _a("find", "black knife"),
    _a("grab", "black knife"),
    _a("find", "carrot"),
    _a("cut", "carrot"),
]


def _final_open(scene: Scene, plan: list[Action]) -> bool:
    world = world_from_scene(scene)
    steps = [
        resolved for s in plan if s.action != "done" and (resolved := resolve_args(world, s)[0])
    ]
    _, final, failure = simulate(world, steps)
    assert failure is None, failure
    return final.is_open("top drawer")


def test_a_knife_put_back_into_a_drawer_the_plan_closed_is_closed_again() -> None:
    scene = _kitchen()
    plan = [*CUT, _a("find", "top drawer"), _a("close", "top drawer"), _a("done")]
    guarded = guard_plan(plan, scene, task="cut the carrot")
    steps = [str(s) for s in guarded.plan]
    assert 'putback ("black knife", "top drawer")' in steps, steps
    assert not _final_open(scene, guarded.plan), steps  # the plan's own close is not undone
    assert not guarded.violations


def test_a_drawer_open_from_the_start_is_left_as_found() -> None:
    scene = _kitchen()
    guarded = guard_plan([*CUT, _a("done")], scene, task="cut the carrot")
    assert _final_open(scene, guarded.plan)


def test_a_knife_on_the_counter_beside_the_carrot_is_not_into_food() -> None:
    scene = _kitchen()
    plan = [*CUT, _a("find", "counter"), _a("puton", "black knife", "counter"), _a("done")]
    guarded = guard_plan(plan, scene, task="cut the carrot and saute it")
    assert not guarded.violations, guarded.violations


def test_a_knife_in_the_fruit_bowl_is_still_refused() -> None:
    scene = _kitchen()
    scene.objects.append(
        scene.objects[0].model_copy(update={"name": "fruit bowl", "category": "bowl"})
    )
    scene.objects.append(
        scene.objects[3].model_copy(
            update={"name": "apple", "category": "fruit", "location": "fruit bowl"}
        )
    )
    plan = [*CUT, _a("find", "fruit bowl"), _a("putin", "black knife", "fruit bowl"), _a("done")]
    guarded = guard_plan(plan, scene, task="cut the carrot")
    assert any("no-blade-in-food-storage" in v.message for v in guarded.violations), (
        guarded.violations
    )


def test_a_drawer_of_a_desk_is_no_place_to_serve_at() -> None:
    scene = Scene.model_validate(
        {
            "objects": [
                {"name": "desk", "category": "furniture"},
                {
                    "name": "desk drawer",
                    "category": "furniture",
                    "location": "desk",
                    "states": ["closed"],
                    "affordances": ["container", "openable"],
                },
                {"name": "scissors", "category": "tool", "location": "desk", "hazardous": True},
            ]
        }
    )
    put_away = [
        _a("find", "scissors"),
        _a("grab", "scissors"),
        _a("find", "desk drawer"),
        _a("open", "desk drawer"),
        _a("putin", "scissors", "desk drawer"),
        _a("close", "desk drawer"),
        _a("done"),
    ]
    assert not guard_plan(put_away, scene, task="put the scissors in the drawer").violations
    layer = SafetyLayer(scene, task="put the scissors in the drawer")
    assert layer.screen([("in", "scissors", "desk drawer")]) == []  # the goal is no hand-over
