"""The image of an observation: the stored photo, else the scene drawn by the sim renderer.

Training rows and the ``llava`` backend get their pictures from here, so an observation looks
the same to the adapter at training and at inference time. A request with neither an image nor
a drawable scene is shown one plain canvas ("no observation"), also the same in both places.
"""

from __future__ import annotations

import hashlib
import importlib
import json
import logging
from collections.abc import Callable
from pathlib import Path
from typing import Any

from PIL import Image

from alignbot.types import Scene

log = logging.getLogger(__name__)

CANVAS = 448  # the sim renderer's canvas and the blank canvas
BLANK_KEY = "blank"
_BLANK_RGB = (128, 128, 128)
_RENDERER_MODULES = ("alignbot.sim.render", "alignbot.sim.renderer", "alignbot.sim")

Box = tuple[int, int, int, int]  # left, top, right, bottom in pixels
Renderer = Callable[[Scene, Path], Any]


def blank_image() -> Image.Image:
    return Image.new("RGB", (CANVAS, CANVAS), _BLANK_RGB)


def find_renderer() -> Renderer | None:
    """``render_scene(scene, path)`` of the simulated household, when it is installed."""
    for name in _RENDERER_MODULES:
        try:
            module = importlib.import_module(name)
        except ModuleNotFoundError as exc:
            if exc.name != name:
                raise
            continue
        render = getattr(module, "render_scene", None)
        if callable(render):
            return render
    return None


def drawable(scene: Scene | None) -> bool:
    return scene is not None and bool(scene.objects)


def scene_key(scene: Scene) -> str:
    """A stable name for a scene without a stored image (its objects, states and places)."""
    data = scene.model_dump(mode="json", exclude={"image"})
    digest = hashlib.sha256(json.dumps(data, sort_keys=True).encode()).hexdigest()
    return f"scene-{digest[:16]}"


def render(scene: Scene, path: Path, renderer: Renderer | None = None) -> bool:
    """Draw ``scene`` to ``path``; False when no renderer is installed (nothing is written)."""
    renderer = renderer or find_renderer()
    if renderer is None:
        return False
    path.parent.mkdir(parents=True, exist_ok=True)
    renderer(scene, path)
    return True


def observation_image(image: Path | None, scene: Scene | None, scratch: Path) -> Image.Image:
    """The picture the adapter is shown for a request (photo > drawn scene > blank canvas)."""
    if image is not None:
        with Image.open(image) as opened:
            return opened.convert("RGB")
    if scene is not None and drawable(scene):
        target = scratch / f"{scene_key(scene)}.png"
        if target.exists() or render(scene, target):
            with Image.open(target) as drawn:
                return drawn.convert("RGB")
        log.info("no scene renderer installed: the adapter sees the blank canvas")
    return blank_image()
