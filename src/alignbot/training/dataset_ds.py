"""The semantic-grounding set D_s: questions about each observation picture and its views.

The original picture is asked everything the scene shows (objects, categories, colours, places,
states). For a picture the renderer drew, a few objects are located (``layout.probe_boxes``)
and each gets an augmented view, a crop or an occluded copy that keeps it whole, asked only
about it; the original is also asked where in the picture those objects are.
"""

from __future__ import annotations

import random
from collections.abc import Sequence

from PIL import Image

from alignbot.training.augment import crop_view, occlusion_view
from alignbot.training.bank import ImageBank
from alignbot.training.grounding import (
    Question,
    all_questions,
    object_questions,
    visible_objects,
)
from alignbot.training.images import Box, Renderer
from alignbot.training.layout import probe_boxes
from alignbot.training.samples import Sample
from alignbot.types import Scene, SceneObject


def _rows(
    scenario: str, image: str, view: str, questions: Sequence[Question], start: int
) -> list[Sample]:
    return [
        Sample(
            id=f"grounding-{scenario}-{start + i}",
            phase="grounding",
            scenario=scenario,
            image=image,
            prompt=q.prompt,
            answer=q.answer,
            kind=q.kind,
            view=view,
        )
        for i, q in enumerate(questions)
    ]


def _view(image: Image.Image, box: Box, rng: random.Random, kind: str) -> Image.Image | None:
    return crop_view(image, [box], rng) if kind == "crop" else occlusion_view(image, [box], rng)


def augmented_rows(
    scenario: str,
    targets: Sequence[SceneObject],
    image: Image.Image,
    boxes: dict[str, Box],
    bank: ImageBank,
    rng: random.Random,
    start: int,
) -> list[Sample]:
    """One crop or occlusion per located target, asked about its look and states."""
    rows: list[Sample] = []
    for index, obj in enumerate(t for t in targets if t.name in boxes):
        questions = [q for q in object_questions(obj, None) if q.objects == (obj.name,)]
        kind = ("crop", "occlusion")[index % 2]
        picture = _view(image, boxes[obj.name], rng, kind)
        if picture is None or not questions:
            continue
        path = bank.save(picture, f"{scenario}-{kind}-{index}")
        rows += _rows(scenario, path, kind, questions, start + len(rows))
    return rows


def grounding_rows(
    scenario: str,
    scene: Scene,
    image_path: str,
    bank: ImageBank,
    rng: random.Random,
    views: int,
    renderer: Renderer | None,
) -> list[Sample]:
    """D_s rows of one observation; ``renderer``: the picture was drawn by it (else a photo)."""
    with Image.open(bank.absolute(image_path)) as opened:
        image = opened.convert("RGB")
    targets: list[SceneObject] = []
    boxes: dict[str, Box] = {}
    if renderer is not None and views > 0:
        candidates = [o for o in visible_objects(scene) if o.attributes or o.states]
        targets = rng.sample(candidates, min(views, len(candidates)))
        boxes = probe_boxes(scene, renderer, [t.name for t in targets])
    rows = _rows(scenario, image_path, "original", all_questions(scene, boxes, image.size), 0)
    return rows + augmented_rows(scenario, targets, image, boxes, bank, rng, len(rows))
