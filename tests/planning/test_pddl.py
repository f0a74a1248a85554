from __future__ import annotations

from pathlib import Path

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


@pytest.mark.parametrize(
    ("facts", "check"),
    [
        ([("filled", "watering can", None)], ("filled", "watering can")),
        ([("brewed", "blue mug", None)], ("brewed", "blue mug")),
        ([("open", "laptop", None), ("switched_on", "laptop", None)], None),
    ],
)
def test_fast_downward_taps_pouring_and_laptops(
    facts: list[tuple[str, str, str | None]], check: tuple[str, str] | None
) -> None:
    from alignbot.domain.validator import simulate
    from alignbot.planning.pddl import solve
    from alignbot.types import SceneObject

    def o(name: str, location: str | None, category: str, *states: str) -> SceneObject:
        return SceneObject(name=name, location=location, category=category, states=list(states))

    scene = Scene(
        objects=[
            o("counter", None, "furniture"),
            o("kettle", "counter", "appliance", "off"),
            o("blue mug", "counter", "cup"),
            o("tea bags", "counter", "drink ingredient"),
            o("watering can", "patio", "container"),
            o("hose tap", "garden wall", "fixture", "off"),
            o("laptop", "counter", "electronics", "closed", "off"),
        ]
    )
    world = world_from_scene(scene)
    steps = solve(world, facts)
    assert steps is not None
    _, final, failure = simulate(world, steps)
    assert failure is None, (failure, steps)
    if check is not None:
        assert final.has_fact(*check), steps
    else:
        assert final.is_open("laptop") and "laptop" in final.switched_on


def test_fast_downward_leaves_the_working_directory_alone(
    kitchen: Scene, tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    from alignbot.planning.pddl import PddlPlanner

    # Fast Downward's default translator output is ./output.sas: two planners in one working
    # directory (the web app's workers) would overwrite each other's. Where that path cannot
    # be a file, a planner that still wrote there finds no plan.
    monkeypatch.chdir(tmp_path)
    (tmp_path / "output.sas").mkdir()
    result = PddlPlanner().plan(PlanRequest(user="bob", task="boil some water", scene=kitchen))
    assert result.valid, (result.error, result.violations)
    assert [p.name for p in tmp_path.iterdir()] == ["output.sas"]


NESTED = Scene(
    objects=[
        {"name": "dining table", "category": "furniture"},
        {"name": "wall cupboard", "category": "furniture", "states": ["closed"]},
        {"name": "medicine box", "category": "container", "states": ["closed"],
         "location": "wall cupboard"},
        {"name": "pill bottle", "category": "container", "location": "medicine box"},
        {"name": "ibuprofen", "location": "medicine box"},
    ]
)  # fmt: skip


@pytest.mark.parametrize("planner", ["symbolic", "pddl"])
def test_a_box_in_a_closed_cupboard_is_reached_outermost_first(planner: str) -> None:
    from alignbot.planning.pddl import PddlPlanner
    from alignbot.planning.symbolic import SymbolicPlanner

    chosen = PddlPlanner() if planner == "pddl" else SymbolicPlanner()
    request = PlanRequest(user="bob", task="bring me the ibuprofen", scene=NESTED)
    result = chosen.plan(request)
    assert result.valid, (result.error, result.violations)
    opened = [s.args[0] for s in result.plan if s.action == "open"]
    assert opened == ["wall cupboard", "medicine box"]


def test_nested_links_are_given_to_the_planner() -> None:
    text = problem_text(world_from_scene(NESTED), [("at", "ibuprofen", "dining table")])
    assert "(nested o_ibuprofen o_wall_cupboard)" in text
    assert "(nested o_medicine_box" not in text  # one level down is plain "inside"
    assert "shut_in" not in domain_text()  # expanded before any planner reads it
