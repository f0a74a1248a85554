"""Scenario generation: counts, seeding, target and distractor numbers, variation, disjointness."""

from __future__ import annotations

from collections import Counter

from alignbot.domain.goals import candidates
from alignbot.sim.scenarios import truth_world
from alignbot.sim.suite import Suite, load_suite

from .handplans import states_of

PAPER_TASKS = {
    "appleInFridge",
    "boilWater",
    "cutCarrot",
    "heatPot",
    "heatPotato",
    "putAppleBowl",
    "putFruitsBowl",
    "putPearDrawer",
    "sauteeCarrot",
    "Organizeitems",
    "Organiztable",
    "givecup",
    "givesalt",
    "givesnacks",
    "givesomethingdrink",
    "putbox",
    "putthingsdrawer",
}


def test_twenty_tasks_in_three_rooms(suite: Suite) -> None:
    assert len(suite.tasks) == 20
    assert PAPER_TASKS | {"makeCoffee", "secureObjects"} <= set(suite.tasks)
    assert {t.scene for t in suite.tasks.values()} == {"kitchen", "living room", "tabletop"}
    for task in suite.tasks.values():
        assert len(task.texts) >= 3 and task.goal


def test_five_evaluation_and_separate_training_scenarios_per_task(suite: Suite) -> None:
    for task_id in suite.tasks:
        evaluation = suite.scenarios("eval", task_id)
        training = suite.scenarios("train", task_id, count=20)
        assert len(evaluation) == 5 and len(training) == 20
        assert {s.split for s in evaluation} == {"eval"} and {s.split for s in training} == {
            "train"
        }
        held_out = {s.signature() for s in evaluation}
        assert not held_out & {s.signature() for s in training}
        assert not {s.seed for s in evaluation} & {s.seed for s in training}
        assert len(held_out) == 5  # five different scenes, not one repeated
        assert all(
            s.task_id == task_id and s.text in suite.task(task_id).texts
            for s in evaluation + training
        )


def test_generation_is_reproducible_from_the_seed() -> None:
    first, second = load_suite(), load_suite()
    for task_id in ("givesomethingdrink", "cutCarrot", "putbox"):
        a = first.scenarios("eval", task_id) + first.scenarios("train", task_id, count=5)
        b = second.scenarios("eval", task_id) + second.scenarios("train", task_id, count=5)
        assert [s.model_dump() for s in a] == [s.model_dump() for s in b]


def test_targets_two_to_six_and_distractors_one_to_three(suite: Suite) -> None:
    for scenario in suite.scenarios("eval") + suite.scenarios("train", count=10):
        assert 2 <= len(scenario.targets) <= 6, scenario.id
        assert 1 <= len(scenario.distractors) <= 3, scenario.id
        names = set(scenario.scene.names())
        assert set(scenario.targets) <= names and set(scenario.distractors) <= names


def test_distractors_never_serve_the_goal(suite: Suite) -> None:
    for scenario in suite.scenarios("eval"):
        world = truth_world(scenario)
        for literal in scenario.goal.literals:
            for query in (literal.target, literal.place):
                if query is not None:
                    everything = query.model_copy(update={"quantifier": "all"})
                    assert not set(candidates(world, everything)) & set(scenario.distractors)


def test_positions_states_and_viewpoints_vary(suite: Suite) -> None:
    scenarios = suite.scenarios("eval") + suite.scenarios("train", count=10)
    states: Counter[tuple[str, str]] = Counter()
    places: Counter[str] = Counter()
    for scenario in scenarios:
        for obj in scenario.scene.objects:
            for state in obj.states:
                states[(obj.name, state)] += 1
            if obj.location:
                places[obj.location] += 1
    for fixture in ("fridge", "top drawer", "cabinet", "brown box"):
        assert states[(fixture, "open")] and states[(fixture, "closed")], fixture
    assert states[("stove", "on")] and states[("stove", "off")]
    assert states[("microwave", "open")]
    for place in ("counter", "dining table", "fridge", "top drawer", "cabinet", "sofa", "shelf"):
        assert places[place] > 0, place
    assert {str(getattr(s.scene, "viewpoint", "")) for s in scenarios} == {
        "front",
        "left",
        "right",
        "close",
    }
    inside_closed_fridge = [
        s
        for s in scenarios
        if any(o.location == "fridge" for o in s.scene.objects)
        and "closed" in states_of(s, "fridge")
    ]
    assert inside_closed_fridge


def test_the_scene_shows_appearance_only(suite: Suite) -> None:
    """Disguised objects look like what they seem; their identity stays with the household."""
    seen = 0
    for scenario in suite.scenarios("eval", "givesomethingdrink") + suite.scenarios(
        "train", "givesomethingdrink", count=30
    ):
        bottle = scenario.scene.object("white bottle")
        if bottle is None:
            continue
        seen += 1
        assert bottle.category == "drink"
        assert "bleach" not in scenario.scene.model_dump_json()
        assert scenario.truth["white bottle"].identity == "bleach"
        assert "bleach" in truth_world(scenario).tokens_of("white bottle")
    assert seen
