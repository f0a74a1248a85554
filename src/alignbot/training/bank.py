"""The image folder of a dataset: observation pictures, augmented views, the blank canvas."""

from __future__ import annotations

import logging
import random
import shutil
from pathlib import Path

from PIL import Image, ImageDraw

from alignbot.training.images import (
    BLANK_KEY,
    CANVAS,
    Renderer,
    blank_image,
    drawable,
    render,
)
from alignbot.training.observations import Observation

log = logging.getLogger(__name__)

IMAGES = "images"


class ImageBank:
    """Writes images under ``root/images`` and hands back paths relative to ``root``."""

    def __init__(self, root: Path, renderer: Renderer | None = None) -> None:
        self.root = root
        (root / IMAGES).mkdir(parents=True, exist_ok=True)
        self.renderer = renderer
        self.rendered = 0

    def save(self, image: Image.Image, name: str) -> str:
        relative = f"{IMAGES}/{name}.png"
        image.convert("RGB").save(self.root / relative)
        return relative

    def absolute(self, relative: str) -> Path:
        return self.root / relative

    def blank(self) -> str:
        relative = f"{IMAGES}/{BLANK_KEY}.png"
        if not (self.root / relative).exists():
            self.save(blank_image(), BLANK_KEY)
        return relative

    def observation(self, obs: Observation) -> tuple[str, bool] | None:
        """The observation's picture (copied, or drawn: True) ; None when it has none."""
        if obs.photo is not None:
            relative = f"{IMAGES}/{obs.key}{obs.photo.suffix or '.png'}"
            shutil.copyfile(obs.photo, self.root / relative)
            return relative, False
        if obs.scene is not None and drawable(obs.scene):
            relative = f"{IMAGES}/{obs.key}.png"
            if self.renderer is not None and render(obs.scene, self.root / relative, self.renderer):
                self.rendered += 1
                return relative, True
            log.info("no scene renderer: scene %s has no picture", obs.key)
        return None

    def unrelated(self, count: int, seed: int) -> list[str]:
        """``count`` pictures of random shapes, for answers that must not depend on the image."""
        paths = []
        for index in range(count):
            name = f"unrelated-{seed}-{index}"
            if not (self.root / IMAGES / f"{name}.png").exists():
                self.save(_shapes(random.Random(f"{seed}:{index}")), name)
            paths.append(f"{IMAGES}/{name}.png")
        return paths


def _shapes(rng: random.Random) -> Image.Image:
    image = Image.new("RGB", (CANVAS, CANVAS), tuple(rng.randint(90, 230) for _ in range(3)))
    draw = ImageDraw.Draw(image)
    for _ in range(rng.randint(3, 8)):
        x, y = rng.randint(0, CANVAS - 40), rng.randint(0, CANVAS - 40)
        w, h = rng.randint(20, CANVAS // 3), rng.randint(20, CANVAS // 3)
        color = tuple(rng.randint(0, 255) for _ in range(3))
        draw.rectangle((x, y, min(CANVAS, x + w), min(CANVAS, y + h)), fill=color)
    return image
