"""Where each object of a drawn scene is, found by drawing it again with one thing changed.

An object recoloured (or a fixture put in its other state: open/closed, on/off) changes exactly
the pixels that show it; the box around the changed pixels is where the object's evidence is.
This needs nothing of the renderer but ``render_scene(scene, path)`` and determinism. An object
whose change alters no pixel is not visible (e.g. inside a closed fridge) and gets no box.
"""

from __future__ import annotations

import tempfile
from collections.abc import Collection
from pathlib import Path

from PIL import Image, ImageChops

from alignbot.training import templates
from alignbot.training.images import Box, Renderer
from alignbot.types import Scene, SceneObject

_PROBE_COLOURS = ("red", "blue")


def _variants(obj: SceneObject) -> list[SceneObject]:
    """Copies of ``obj`` that should look different where it is drawn."""
    variants = []
    if obj.attributes.get("color") or obj.attributes.get("shape"):
        for colour in _PROBE_COLOURS:
            variants.append(
                obj.model_copy(update={"attributes": {**obj.attributes, "color": colour}})
            )
    opposites: dict[str, str] = templates.data("grounding.yaml")["opposites"]
    for state in obj.states:
        other = opposites.get(state)
        if other and other not in obj.states:
            states = [other if s == state else s for s in obj.states]
            variants.append(obj.model_copy(update={"states": states}))
    return variants


def _draw(renderer: Renderer, scene: Scene, folder: Path, name: str) -> Image.Image:
    path = folder / f"{name}.png"
    renderer(scene, path)
    with Image.open(path) as opened:
        return opened.convert("RGB")


def _merge(a: Box | None, b: Box | None) -> Box | None:
    if a is None or b is None:
        return a or b
    return min(a[0], b[0]), min(a[1], b[1]), max(a[2], b[2]), max(a[3], b[3])


def probe_boxes(
    scene: Scene, renderer: Renderer, names: Collection[str] | None = None
) -> dict[str, Box]:
    """Object name -> the box of pixels that show it, for the visible ones of ``names`` (all)."""
    boxes: dict[str, Box] = {}
    with tempfile.TemporaryDirectory() as scratch:
        folder = Path(scratch)
        base = _draw(renderer, scene, folder, "base")
        for index, obj in enumerate(scene.objects):
            if names is not None and obj.name not in names:
                continue
            found: Box | None = None
            for number, variant in enumerate(_variants(obj)):
                objects = [variant if i == index else o for i, o in enumerate(scene.objects)]
                changed = scene.model_copy(update={"objects": objects})
                picture = _draw(renderer, changed, folder, f"{index}-{number}")
                found = _merge(found, ImageChops.difference(base, picture).getbbox())
            if found is not None:
                boxes[obj.name] = found
    return boxes
