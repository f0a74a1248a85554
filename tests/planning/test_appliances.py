"""Heating with what suits the food, filling at any tap, boiling food, tea from a kettle,
holders that are containers, and a laptop opened before it is switched on."""

from __future__ import annotations

import pytest

from alignbot.domain.affordances import infer_affordances
from alignbot.domain.validator import simulate
from alignbot.domain.world import apply, world_from_scene
from alignbot.planning.base import PlanRequest
from alignbot.planning.htn import find_plan
from alignbot.planning.symbolic import SymbolicPlanner
from alignbot.types import Action, Scene, SceneObject


def obj(name: str, location: str | None = None, category: str = "", *states: str) -> SceneObject:
    return SceneObject(name=name, location=location, category=category, states=list(states))


def kitchen(*extra: SceneObject) -> Scene:
    return Scene(
        objects=[
            obj("counter", None, "furniture"),
            obj("stove", None, "appliance", "off"),
            obj("oven", None, "appliance", "closed", "off"),
            obj("microwave", "counter", "appliance", "closed", "off"),
            obj("toaster", "counter", "appliance", "off"),
            obj("kettle", "counter", "appliance", "off"),
            obj("frying pan", "counter", "cookware"),
            obj("saucepan", "counter", "cookware"),
            obj("bread", "counter", "food"),
            obj("sweet potato", "counter", "vegetable"),
            obj("potatoes", "counter", "vegetable"),
            obj("soup", "counter", "food"),
            obj("blue mug", "counter", "cup"),
            obj("tea bags", "counter", "drink ingredient"),
            *extra,
        ]
    )


def sink_and_tap(*tap_states: str) -> list[SceneObject]:
    return [obj("sink", None, "fixture"), obj("faucet", "sink", "fixture", *tap_states)]


def plan_for(scene: Scene, *facts: tuple[str, str, str | None]) -> list[Action]:
    world = world_from_scene(scene)
    steps = find_plan(world, list(facts), frozenset())
    assert steps is not None, facts
    _, final, failure = simulate(world, steps)
    assert failure is None, failure
    for predicate, target, _ in facts:
        if predicate in ("heated", "boiled", "filled", "brewed", "cut"):
            assert final.has_fact(predicate, target), (predicate, target, steps)
    return steps


def used(steps: list[Action]) -> set[str]:
    return {arg for step in steps for arg in step.args}


@pytest.mark.parametrize(
    ("food", "heater", "not_used"),
    [("bread", "toaster", "stove"), ("sweet potato", "oven", "stove"), ("soup", "stove", "oven")],
)
def test_heating_picks_the_appliance_that_suits_the_food(
    food: str, heater: str, not_used: str
) -> None:
    steps = plan_for(kitchen(*sink_and_tap("off")), ("heated", food, None))
    assert heater in used(steps) and not_used not in used(steps)
    assert "toaster" not in used(steps) or food == "bread"


def test_a_food_already_in_the_toaster_or_oven_is_heated_there() -> None:
    steps = plan_for(kitchen(), ("in", "sweet potato", "oven"), ("heated", "sweet potato", None))
    assert "stove" not in used(steps)
    assert [s.action for s in steps][-4:] == ["putin", "close", "switchon", "wait"]


def test_soup_warms_in_the_saucepan() -> None:
    steps = plan_for(kitchen(), ("heated", "soup", None))
    assert Action(action="putin", args=("soup", "saucepan")) in steps


def test_a_running_tap_fills_what_is_put_in_the_sink() -> None:
    steps = plan_for(kitchen(*sink_and_tap("on")), ("filled", "saucepan", None))
    assert Action(action="putin", args=("saucepan", "sink")) in steps
    assert Action(action="switchon", args=("faucet",)) not in steps


def test_a_garden_tap_fills_a_held_watering_can() -> None:
    scene = kitchen(
        obj("watering can", "patio", "container"), obj("hose tap", "garden wall", "fixture", "off")
    )
    steps = plan_for(scene, ("filled", "watering can", None))
    assert [s.action for s in steps][-3:] == ["find", "switchon", "switchoff"]
    assert Action(action="grab", args=("watering can",)) in steps


def test_an_iron_is_filled_and_carried() -> None:
    iron = infer_affordances(obj("iron", "ironing board", "appliance", "off"))
    assert {"fillable", "movable", "switchable"} <= iron.flags and "container" not in iron
    steps = plan_for(
        Scene(objects=[obj("iron", "ironing board", "appliance", "off"), *sink_and_tap("on")]),
        ("filled", "iron", None),
    )
    assert Action(action="walktowards", args=("faucet",)) in steps


def test_rubbish_cans_are_not_vessels() -> None:
    assert "fillable" not in infer_affordances(obj("empty can", "desk", "rubbish"))
    assert "fillable" not in infer_affordances(obj("trash can", "floor", "container"))


def test_potatoes_boil_in_a_pot_of_water_on_the_stove() -> None:
    steps = plan_for(kitchen(*sink_and_tap("off")), ("boiled", "potatoes", None))
    assert Action(action="putin", args=("potatoes", "saucepan")) in steps
    assert Action(action="puton", args=("saucepan", "stove")) in steps


def test_tea_from_the_kettle_without_a_machine() -> None:
    steps = plan_for(kitchen(*sink_and_tap("off")), ("brewed", "blue mug", None))
    assert Action(action="putin", args=("tea bags", "blue mug")) in steps
    assert steps.index(Action(action="switchon", args=("kettle",))) < steps.index(
        Action(action="tilt", args=("kettle",))
    )


def test_tilting_a_kettle_with_nothing_in_it_does_nothing() -> None:
    world = world_from_scene(kitchen())
    state = world
    for step in (("find", "kettle"), ("grab", "kettle"), ("find", "blue mug"), ("tilt", "kettle")):
        state, problem = apply(state, Action(action=step[0], args=step[1:]))
        assert problem is None
    assert not state.has_fact("filled", "blue mug")


def test_a_knife_block_holds_knives_and_is_not_one() -> None:
    block = infer_affordances(obj("knife block", "counter", "kitchenware"))
    assert "container" in block and "knife" not in block
    assert "knife" in infer_affordances(obj("chef's knife", "counter", "knife"))
    scene = Scene(
        objects=[obj("knife block", "counter", "kitchenware"), obj("bread knife", "table", "knife")]
    )
    steps = plan_for(scene, ("in", "bread knife", "knife block"))
    assert steps[-1] == Action(action="putin", args=("bread knife", "knife block"))


def test_a_laptop_is_opened_then_switched_on_but_an_oven_runs_shut() -> None:
    scene = Scene(
        objects=[
            obj("desk", None, "furniture"),
            obj("laptop", "desk", "electronics", "closed", "off"),
            obj("oven", None, "appliance", "open", "off"),
        ]
    )
    steps = plan_for(scene, ("open", "laptop", None), ("switched_on", "laptop", None))
    assert [s.action for s in steps] == ["find", "open", "switchon"]
    steps = plan_for(scene, ("switched_on", "oven", None))
    assert [s.action for s in steps] == ["find", "close", "switchon"]


def test_cutting_takes_food_out_of_the_fridge_onto_the_board() -> None:
    scene = Scene(
        objects=[
            obj("counter", None, "furniture"),
            obj("fridge", None, "appliance", "closed"),
            obj("cucumber", "fridge", "vegetable"),
            obj("chopping board", "counter", "kitchenware"),
            obj("kitchen knife", "counter", "knife"),
        ]
    )
    steps = plan_for(scene, ("cut", "cucumber", None))
    assert Action(action="puton", args=("cucumber", "chopping board")) in steps


def test_make_toast_end_to_end() -> None:
    result = SymbolicPlanner().plan(
        PlanRequest(user="bob", task="make me some toast", scene=kitchen())
    )
    assert result.valid, result.violations
    assert "stove" not in {a for step in result.plan for a in step.args}


def test_the_sink_itself_is_filled_by_running_its_tap() -> None:
    steps = plan_for(kitchen(*sink_and_tap("off")), ("filled", "sink", None))
    assert [(s.action, s.args) for s in steps][-2:] == [
        ("switchon", ("faucet",)),
        ("switchoff", ("faucet",)),
    ]
