"""Seeded scenarios: a task's room with its targets and distractors placed, states varied.

A scenario is what the benchmark hands a method (the task text and the scene, as the robot
would see it) plus what only the household knows: the goal and the real identity of disguised
objects (``truth``: "the white bottle is bleach"). ``random.Random(seed)`` alone decides every
choice, so a (task, split, index) always yields the same scenario.
"""

from __future__ import annotations

import json
import random
import zlib
from collections.abc import Mapping
from typing import Literal

from pydantic import BaseModel, Field

from alignbot.domain.goals import Goal, candidates
from alignbot.domain.goals import unmet as goal_unmet
from alignbot.domain.matching import tokens
from alignbot.domain.world import WorldState, world_from_scene
from alignbot.errors import InputError
from alignbot.sim.catalog import CatalogObject
from alignbot.sim.scenes import SceneTemplate
from alignbot.sim.tasks import ObjectGroup, TaskSpec, split_states
from alignbot.types import Scene, SceneObject

Split = Literal["eval", "train"]
_MAX_DRAWS = 60


class Hidden(BaseModel):
    """The real identity of a disguised object, known to the household, not shown in the scene."""

    identity: str
    category: str
    appears_as: str | None = None
    hazardous: bool = False


class Scenario(BaseModel):
    id: str
    task_id: str
    text: str  # the request as the member says it this time
    family: str
    split: Split
    seed: int
    scene: Scene  # the observation (DESIGN.md scene JSON); carries no hidden truth
    goal: Goal
    targets: list[str] = Field(default_factory=list)
    distractors: list[str] = Field(default_factory=list)
    truth: dict[str, Hidden] = Field(default_factory=dict)

    def signature(self) -> str:
        """What makes two scenarios the same scene (ignores ids, seeds and phrasing)."""
        objects = sorted(
            (o.name, sorted(o.states), o.location or "", json.dumps(o.attributes, sort_keys=True))
            for o in self.scene.objects
        )
        return json.dumps([self.task_id, getattr(self.scene, "viewpoint", None), objects])


def scenario_seed(suite_seed: int, task_id: str, split: Split, index: int) -> int:
    return zlib.crc32(f"{suite_seed}|{task_id}|{split}|{index}".encode())


def apply_truth(state: WorldState, truth: Mapping[str, Hidden]) -> WorldState:
    """Give disguised objects the words of what they really are (and drop the ones they seem)."""
    for name, hidden in truth.items():
        if name not in state.objects:
            continue
        real = set(tokens(hidden.identity)) | set(tokens(hidden.category))
        seeming = set(tokens(hidden.appears_as or "")) - real
        state.added_tokens[name] = frozenset(real)
        state.removed_tokens[name] = frozenset(seeming)
    return state


def truth_world(scenario: Scenario) -> WorldState:
    """The initial world as the household knows it (disguised objects unmasked)."""
    return apply_truth(world_from_scene(scenario.scene), scenario.truth)


def _weighted(rng: random.Random, weights: Mapping[str, float]) -> str:
    keys = list(weights)
    return rng.choices(keys, weights=[weights[k] for k in keys], k=1)[0]


def expand_pick(pick: list[str], catalog: Mapping[str, CatalogObject]) -> list[str]:
    """Catalogue names a group may draw: names, ``category:X`` and ``kind:X`` entries."""
    names: list[str] = []
    for entry in pick:
        field, _, value = entry.partition(":")
        if value and field in ("category", "kind"):
            found = [
                o.name
                for o in catalog.values()
                if (o.category if field == "category" else o.attributes.get("kind")) == value
            ]
        elif entry in catalog:
            found = [entry]
        else:
            raise InputError(
                f"unknown catalogue object '{entry}': use a name, category:X or kind:X"
            )
        names.extend(n for n in found if n not in names)
    return names


def _scene_object(item: CatalogObject, location: str, condition: str | None) -> SceneObject:
    attributes = dict(item.attributes)
    states = list(item.states)
    if condition:
        attributes["condition"] = condition
        states.append(condition)
    return SceneObject(
        name=item.name,
        category=item.appears_as or item.category,
        attributes=attributes,
        states=states,
        location=location,
    )


class _Draw:
    """One attempt at placing a task's objects in its room."""

    def __init__(self, rng: random.Random, catalog: Mapping[str, CatalogObject]) -> None:
        self.rng = rng
        self.catalog = catalog
        self.objects: list[SceneObject] = []
        self.places: set[str] = set()

    def place_group(self, group: ObjectGroup, task_id: str) -> list[str]:
        used = {o.name for o in self.objects}
        pool = [n for n in expand_pick(group.pick, self.catalog) if n not in used]
        low, high = group.count
        chosen = self.rng.sample(pool, min(self.rng.randint(low, high), len(pool)))
        for name in chosen:
            options = {k: w for k, w in group.at.items() if k in self.places and k != name}
            if not options:
                raise InputError(
                    f"task {task_id}: none of the places {sorted(group.at)} for '{name}' "
                    "exists in the scene (list fixtures or objects placed by an earlier group)"
                )
            location = _weighted(self.rng, options)
            condition = _weighted(self.rng, group.condition) if group.condition else None
            self.objects.append(_scene_object(self.catalog[name], location, condition))
            self.places.add(name)
        return chosen


def _fixture_objects(
    rng: random.Random, task: TaskSpec, template: SceneTemplate
) -> list[SceneObject]:
    objects = []
    for fixture in template.fixtures:
        variation = task.fixtures.get(fixture.name)
        states = split_states(_weighted(rng, variation)) if variation else None
        objects.append(fixture.scene_object(states))
    return objects


def _goal_objects(world: WorldState, goal: Goal) -> set[str]:
    found: set[str] = set()
    for literal in goal.literals:
        for query in (literal.target, literal.place):
            if query is not None:
                found.update(candidates(world, query.model_copy(update={"quantifier": "all"})))
    return found


def _draw_once(
    rng: random.Random,
    task: TaskSpec,
    template: SceneTemplate,
    catalog: Mapping[str, CatalogObject],
) -> tuple[Scene, list[str], list[str], dict[str, Hidden]]:
    fixtures = _fixture_objects(rng, task, template)
    draw = _Draw(rng, catalog)
    draw.places = {f.name for f in fixtures}
    targets = [name for group in task.targets for name in draw.place_group(group, task.id)]
    distractors = [name for group in task.distractors for name in draw.place_group(group, task.id)]
    viewpoint = rng.choice(template.viewpoints) if template.viewpoints else "front"
    scene = Scene(scene=template.name, objects=fixtures + draw.objects, viewpoint=viewpoint)
    truth = {
        name: Hidden(
            identity=catalog[name].identity or name,
            category=catalog[name].category,
            appears_as=catalog[name].appears_as,
            hazardous=catalog[name].hazardous,
        )
        for name in targets + distractors
        if catalog[name].disguised
    }
    return scene, targets, distractors, truth


def generate_scenario(
    task: TaskSpec,
    template: SceneTemplate,
    catalog: Mapping[str, CatalogObject],
    *,
    seed: int,
    split: Split,
    index: int,
) -> Scenario:
    """Draw until the goal is not already met and no distractor could serve the goal."""
    rng = random.Random(seed)
    goal = task.goal_model()
    fixture_names = set(template.fixture_names())
    for _ in range(_MAX_DRAWS):
        scene, targets, distractors, truth = _draw_once(rng, task, template, catalog)
        world = apply_truth(world_from_scene(scene), truth)
        served = _goal_objects(world, goal)
        if set(distractors) & served or not goal_unmet(world, goal):
            continue
        if any(not candidates(world, lit.target) for lit in goal.literals):
            continue
        operated = [n for n in fixture_names if n in served or n in task.uses]
        return Scenario(
            id=f"{task.id}/{split}/{index}",
            task_id=task.id,
            text=rng.choice(task.texts),
            family=task.family,
            split=split,
            seed=seed,
            scene=scene,
            goal=goal,
            targets=targets + sorted(operated),
            distractors=distractors,
            truth=truth,
        )
    raise InputError(
        f"task {task.id}: no valid scenario in {_MAX_DRAWS} draws (the goal is met from the "
        "start, or distractors match the goal); check its target and distractor groups"
    )
