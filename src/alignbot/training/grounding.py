"""Semantic-grounding questions (D_s): what is in a scene, what colour, where, in what state.

Only what the picture can show is asked: an object inside a closed container (a cola in the
closed fridge) is out of view. Every question carries the names of the objects its answer talks
about, so that an augmented view (a crop, an occluded copy) is asked only what it still shows.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass

from alignbot.domain.world import world_from_scene
from alignbot.training import templates
from alignbot.training.images import Box
from alignbot.types import Scene, SceneObject

_TEMPLATES = "grounding.yaml"
_DETAIL_KEYS_SKIPPED = {"color"}


@dataclass(frozen=True)
class Question:
    kind: str
    prompt: str
    answer: str
    objects: tuple[str, ...]  # the objects the answer is about (they must stay visible)


def _join(items: list[str]) -> str:
    if len(items) <= 1:
        return "".join(items)
    return ", ".join(items[:-1]) + f" and {items[-1]}"


def _ask(kind: str, objects: tuple[str, ...], **values: str) -> Question:
    entry = templates.data(_TEMPLATES)[kind]
    return Question(
        kind=kind,
        prompt=str(entry["question"]).format(**values),
        answer=str(entry["answer"]).format(**values),
        objects=objects,
    )


def visible_objects(scene: Scene) -> list[SceneObject]:
    """The scene's objects that are not shut inside a closed container."""
    world = world_from_scene(scene)
    return [obj for obj in scene.objects if world.enclosing_closed(obj.name) is None]


def scene_questions(objects: list[SceneObject]) -> list[Question]:
    """Questions about the whole view: the objects in it and those of each category."""
    names = [obj.name for obj in objects]
    if not names:
        return []
    questions = [_ask("objects", tuple(names), names=_join(names))]
    categories: dict[str, list[str]] = {}
    for obj in objects:
        if obj.category:
            categories.setdefault(obj.category, []).append(obj.name)
    for category, members in categories.items():
        questions.append(_ask("category", tuple(members), category=category, names=_join(members)))
    return questions


def object_questions(obj: SceneObject, where: tuple[str, str] | None) -> list[Question]:
    """Questions about one object: colour, look, place (``where``: in/on, place), states."""
    name, own = obj.name, (obj.name,)
    questions = []
    color = obj.attributes.get("color")
    if isinstance(color, str) and color:
        questions.append(_ask("colour", own, name=name, color=color))
    details = [
        f"{key.replace('_', ' ')} {value}"
        for key, value in obj.attributes.items()
        if key not in _DETAIL_KEYS_SKIPPED and isinstance(value, str | int | float) and value != ""
    ]
    if details:
        questions.append(_ask("appearance", own, name=name, details=_join(details)))
    if where is not None:
        relation, place = where
        questions.append(
            _ask("location", (name, place), name=name, relation=relation or "at", place=place)
        )
    return questions + state_questions(obj)


def state_questions(obj: SceneObject) -> list[Question]:
    if not obj.states:
        return []
    opposites: dict[str, str] = templates.data(_TEMPLATES)["opposites"]
    own = (obj.name,)
    questions = [_ask("states", own, name=obj.name, states=_join(list(obj.states)))]
    for state in obj.states:
        questions.append(_ask("state_yes", own, name=obj.name, state=state))
        other = opposites.get(state)
        if other and other not in obj.states:
            questions.append(_ask("state_no", own, name=obj.name, state=state, other=other))
    return questions


def position_question(name: str, box: Box, size: tuple[int, int]) -> Question:
    """Where the object's box lies in the picture, by thirds ("top left", "middle centre")."""
    thirds = templates.data(_TEMPLATES)["thirds"]
    x = (box[0] + box[2]) / 2 / max(size[0], 1)
    y = (box[1] + box[3]) / 2 / max(size[1], 1)
    column, row = min(int(x * 3), 2), min(int(y * 3), 2)
    return _ask(
        "position",
        (name,),
        name=name,
        horizontal=thirds["horizontal"][column],
        vertical=thirds["vertical"][row],
    )


def all_questions(
    scene: Scene, boxes: Mapping[str, Box] | None = None, size: tuple[int, int] = (1, 1)
) -> list[Question]:
    """Everything the picture shows; positions in it too for the objects whose box is known."""
    visible = visible_objects(scene)
    shown = {obj.name for obj in visible}
    questions = scene_questions(visible)
    locations = world_from_scene(scene).location  # in/on decided as the validator does
    for obj in visible:
        where = locations.get(obj.name)
        if where is not None and where[1] not in shown and scene.object(where[1]) is not None:
            where = None  # its place is out of view
        questions += object_questions(obj, where)
        if boxes and obj.name in boxes:
            questions.append(position_question(obj.name, boxes[obj.name], size))
    return questions
