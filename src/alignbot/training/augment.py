"""Augmented views of an observation image: crops and occlusions that keep chosen objects whole.

A view is asked only about the objects it keeps, so its answers stay true: a crop contains
their boxes, and the occluding patches never touch them.
"""

from __future__ import annotations

import random
from collections.abc import Sequence

from PIL import Image, ImageDraw

from alignbot.training.images import Box

_MIN_CROP = 0.45  # a crop keeps at least this fraction of each side
_ATTEMPTS = 30


def union(boxes: Sequence[Box], size: tuple[int, int]) -> Box:
    width, height = size
    left = max(0, min(b[0] for b in boxes))
    top = max(0, min(b[1] for b in boxes))
    right = min(width, max(b[2] for b in boxes))
    bottom = min(height, max(b[3] for b in boxes))
    return left, top, max(right, left + 1), max(bottom, top + 1)


def _span(rng: random.Random, low: int, high: int, total: int) -> tuple[int, int]:
    """A random interval of [0, total] that contains [low, high] and is not too short."""
    start, end = rng.randint(0, low), rng.randint(high, total)
    shortfall = int(_MIN_CROP * total) - (end - start)
    if shortfall > 0:  # widen it, on whichever side has room
        grow_left = min(start, rng.randint(0, shortfall))
        start -= grow_left
        end = min(total, end + shortfall - grow_left)
        start = max(0, min(start, end - int(_MIN_CROP * total)))
    return start, end


def crop_box(size: tuple[int, int], keep: Sequence[Box], rng: random.Random) -> Box | None:
    """A random crop box that contains every box of ``keep``; None when it is ~the whole image."""
    if not keep:
        return None
    width, height = size
    left, top, right, bottom = union(keep, size)
    x0, x1 = _span(rng, left, right, width)
    y0, y1 = _span(rng, top, bottom, height)
    if (x1 - x0) * (y1 - y0) >= 0.95 * width * height:
        return None
    return x0, y0, x1, y1


def crop_view(image: Image.Image, keep: Sequence[Box], rng: random.Random) -> Image.Image | None:
    """A random crop of ``image`` that keeps every box of ``keep`` whole."""
    box = crop_box(image.size, keep, rng)
    return image.crop(box) if box is not None else None


def _overlaps(a: Box, b: Box) -> bool:
    return a[0] < b[2] and b[0] < a[2] and a[1] < b[3] and b[1] < a[3]


def occlusion_view(
    image: Image.Image, keep: Sequence[Box], rng: random.Random, patches: int = 2
) -> Image.Image | None:
    """A copy with grey patches over parts of the image that none of ``keep`` lies in."""
    width, height = image.size
    placed: list[Box] = []
    for _ in range(_ATTEMPTS):
        if len(placed) == patches:
            break
        w = rng.randint(width // 10, width // 4)
        h = rng.randint(height // 10, height // 4)
        x, y = rng.randint(0, width - w), rng.randint(0, height - h)
        patch = (x, y, x + w, y + h)
        if not any(_overlaps(patch, box) for box in keep):
            placed.append(patch)
    if not placed:
        return None
    occluded = image.copy()
    draw = ImageDraw.Draw(occluded)
    for patch in placed:
        shade = rng.randint(60, 190)
        draw.rectangle(patch, fill=(shade, shade, shade))
    return occluded
