from __future__ import annotations

from alignbot.domain.affordances import infer_affordances
from alignbot.domain.world import apply, resolve_args, world_from_scene
from alignbot.types import Action, Scene, SceneObject


def act(verb: str, *args: str) -> Action:
    return Action(action=verb, args=args)


def run(scene: Scene, *steps: Action):  # type: ignore[no-untyped-def]
    state = world_from_scene(scene)
    for step in steps:
        state, problem = apply(state, step)
        assert problem is None, f"{step}: {problem}"
    return state


def test_locations_and_relations(kitchen: Scene) -> None:
    world = world_from_scene(kitchen)
    assert world.location["cola"] == ("in", "fridge")
    assert world.location["red apple"] == ("on", "counter")
    assert world.location["grey knife"] == ("in", "drawer")
    assert world.enclosing_closed("cola") == "fridge"


def test_implicit_places_become_surfaces() -> None:
    world = world_from_scene(Scene(objects=[SceneObject(name="cup", location="on the shelf")]))
    assert world.location["cup"] == ("on", "shelf")
    assert world.objects["shelf"].implicit and "surface" in world.objects["shelf"].affordances


def test_one_arm(kitchen: Scene) -> None:
    state = run(kitchen, act("find", "red apple"), act("grab", "red apple"), act("find", "banana"))
    _, problem = apply(state, act("grab", "banana"))
    assert problem and "already holds" in problem


def test_closed_container_blocks_grab_and_putin(kitchen: Scene) -> None:
    state = run(kitchen, act("find", "cola"))
    _, problem = apply(state, act("grab", "cola"))
    assert problem and 'open ("fridge")' in problem
    state = run(kitchen, act("find", "red apple"), act("grab", "red apple"), act("find", "fridge"))
    _, problem = apply(state, act("putin", "red apple", "fridge"))
    assert problem and "closed" in problem
    state, problem = apply(state, act("open", "fridge"))
    assert problem is None
    state, problem = apply(state, act("putin", "red apple", "fridge"))
    assert problem is None and state.location["red apple"] == ("in", "fridge")


def test_find_first(kitchen: Scene) -> None:
    _, problem = apply(world_from_scene(kitchen), act("grab", "red apple"))
    assert problem and "has not found" in problem


def test_boiling_needs_water_heat_and_time(kitchen: Scene) -> None:
    state = run(
        kitchen,
        act("find", "pot"),
        act("grab", "pot"),
        act("find", "sink"),
        act("putin", "pot", "sink"),
        act("find", "faucet"),
        act("switchon", "faucet"),
    )
    assert state.has_fact("filled", "pot")
    state = run(kitchen)  # the same steps, then heat without waiting
    steps = [
        act("find", "pot"),
        act("grab", "pot"),
        act("find", "sink"),
        act("putin", "pot", "sink"),
        act("find", "faucet"),
        act("switchon", "faucet"),
        act("switchoff", "faucet"),
        act("grab", "pot"),
        act("find", "stove"),
        act("puton", "pot", "stove"),
        act("switchon", "stove"),
    ]
    state = run(kitchen, *steps)
    assert not state.has_fact("boiled", "pot")
    state, _ = apply(state, act("wait", "5"))
    assert state.has_fact("heated", "pot") and state.has_fact("boiled", "pot")


def test_cut_needs_a_held_knife(kitchen: Scene) -> None:
    state = run(kitchen, act("find", "carrot"))
    _, problem = apply(state, act("cut", "carrot"))
    assert problem and "knife" in problem
    state = run(
        kitchen,
        act("find", "grey knife"),
        act("open", "drawer"),
        act("grab", "grey knife"),
        act("find", "carrot"),
        act("cut", "carrot"),
    )
    assert state.has_fact("cut", "carrot")


def test_states_are_checked(kitchen: Scene) -> None:
    state = run(kitchen, act("find", "stove"), act("switchon", "stove"))
    _, problem = apply(state, act("switchon", "stove"))
    assert problem and "already on" in problem
    _, problem = apply(state, act("open", "stove"))
    assert problem and "cannot be opened" in problem


def test_resolution_is_case_insensitive(kitchen: Scene) -> None:
    world = world_from_scene(kitchen)
    resolved, problem = resolve_args(world, act("grab", "Red Apple"))
    assert problem is None and resolved == act("grab", "red apple")
    _, problem = resolve_args(world, act("grab", "purple apple"))
    assert problem and "unknown object" in problem
    _, problem = resolve_args(world, act("dance", "red apple"))
    assert problem and "unknown action" in problem


def test_affordance_override_and_inference() -> None:
    fridge = infer_affordances(SceneObject(name="fridge"))
    assert {"openable", "container"} <= fridge.flags and "movable" not in fridge.flags
    machine = infer_affordances(SceneObject(name="coffee machine"))
    assert "brewer" in machine.flags and "switchable" in machine.flags
    custom = infer_affordances(
        SceneObject.model_validate({"name": "thing", "affordances": ["surface"]})
    )
    assert custom.flags == frozenset({"surface"})
    box = infer_affordances(SceneObject(name="toy box", states=["closed"]))
    assert "openable" in box.flags
