"""Scene images: fixtures as boxes in their state, objects with their colours and states.

An open fridge, drawer, cabinet, microwave or box is drawn open (door swung, inside shown with
what it holds); a closed one hides its contents. A stove that is on glows, a running faucet
pours, a machine that is on lights up. Objects are drawn by shape and colour with their cap or
label colour, and small name labels are optional. The same scene always gives the same pixels;
the scene's ``viewpoint`` ("front", "left", "right", "close") warps the picture a little.
"""

from __future__ import annotations

import math
from pathlib import Path

from PIL import Image, ImageDraw, ImageFont

from alignbot.domain.world import WorldState, world_from_scene
from alignbot.sim.glyphs import OUTLINE, color_of, draw_item
from alignbot.sim.scenes import BUILTIN_SCENES, Box, Fixture, SceneTemplate, Style
from alignbot.types import Scene, SceneObject

CANVAS = 448
_FRIDGE_SHELVES = 4
_HOLDERS = {
    "bowl": 0.3,
    "basket": 0.3,
    "pot": 0.3,
    "pan": 0.12,
    "mug": 0.35,
    "cup": 0.35,
    "plate": 0.1,
    "board": 0.12,
}
_STYLE_BY_WORD: dict[str, Style] = {
    "fridge": "fridge",
    "refrigerator": "fridge",
    "counter": "counter",
    "stove": "stove",
    "sink": "sink",
    "faucet": "faucet",
    "tap": "faucet",
    "drawer": "drawer",
    "cabinet": "cabinet",
    "cupboard": "cabinet",
    "microwave": "microwave",
    "machine": "coffee_machine",
    "toaster": "toaster",
    "shelf": "shelf",
    "table": "table",
    "desk": "table",
    "sofa": "sofa",
    "couch": "sofa",
    "stand": "stand",
    "box": "box",
    "chair": "chair",
    "sideboard": "counter",
}


class _Canvas:
    def __init__(self, template: SceneTemplate, labels: bool) -> None:
        self.image = Image.new("RGB", (CANVAS, CANVAS), template.wall)
        self.draw = ImageDraw.Draw(self.image)
        self.draw.rectangle((0, template.horizon, CANVAS, CANVAS), fill=template.floor)
        self.labels = labels
        self.font = ImageFont.load_default(size=9)
        self.small = ImageFont.load_default(size=8)
        self.taken: list[tuple[float, float, float, float]] = []

    def _free(self, box: tuple[float, float, float, float]) -> bool:
        inside = box[0] >= 0 and box[1] >= 0 and box[2] <= CANVAS and box[3] <= CANVAS
        return inside and not any(
            box[0] < o[2] and o[0] < box[2] and box[1] < o[3] and o[1] < box[3] for o in self.taken
        )

    def label(self, text: str, x: float, below: float, above: float) -> None:
        """A name under the object (or above it, or further down when that place is taken)."""
        if not self.labels:
            return
        width = self.draw.textlength(text, font=self.font)
        tops = (below + 1, above - 11, below + 11, above - 21, below + 21)
        for top in tops:
            left = min(max(x - width / 2, 0), CANVAS - width)
            box = (left - 1, top, left + width + 1, top + 10)
            if self._free(box):
                break
        self.taken.append(box)
        self.draw.rectangle(box, fill="#fffdf5")
        self.draw.text((box[0] + 1, box[1]), text, fill="#222222", font=self.font)

    def tag(self, text: str, box: Box) -> None:
        """A fixture's name in its top-left corner (kept inside the picture)."""
        if not self.labels:
            return
        width = self.draw.textlength(text, font=self.small)
        left = min(box[0] + 2, CANVAS - width - 2)
        top = box[1] + 1 if box[3] >= 14 else box[1] + box[3] + 1
        self.draw.rectangle((left - 1, top, left + width + 1, top + 9), fill="#f4f1ea")
        self.draw.text((left, top), text, fill="#3d3d3d", font=self.small)


# --- fixtures ------------------------------------------------------------------------------
def _rect(box: Box) -> tuple[int, int, int, int]:
    x, y, w, h = box
    return (x, y, x + w, y + h)


def _inner(box: Box, pad: int = 4) -> Box:
    x, y, w, h = box
    return (x + pad, y + pad, w - 2 * pad, h - 2 * pad)


def _door(cv: _Canvas, box: Box, side: str, fill: str) -> None:
    """An open door swung out from the hinge side, drawn in perspective."""
    x, y, w, h = box
    edge = x if side == "left" else x + w
    out = -min(16, w // 4) if side == "left" else min(16, w // 4)
    cv.draw.polygon(
        [(edge, y), (edge + out, y + 8), (edge + out, y + h - 8), (edge, y + h)],
        fill=fill,
        outline=OUTLINE,
    )


def _openable(cv: _Canvas, f: Fixture, is_open: bool, body: str, inside: str) -> Box | None:
    x, y, w, h = f.box
    cv.draw.rectangle(_rect(f.box), fill=body, outline=OUTLINE, width=2)
    if is_open:
        cv.draw.rectangle(_rect(_inner(f.box)), fill=inside, outline=OUTLINE)
        if f.style == "fridge":  # glass shelves
            for level in range(1, _FRIDGE_SHELVES):
                ly = y + 4 + (h - 8) * level // _FRIDGE_SHELVES
                cv.draw.line((x + 5, ly, x + w - 5, ly), fill="#a9c6d6", width=2)
        if f.style == "cabinet":
            _door(cv, f.box, "left", body)
            _door(cv, f.box, "right", body)
        else:
            _door(cv, f.box, "left", body)
        return f.area or _inner(f.box, 6)
    if f.style == "cabinet":
        cv.draw.line((x + w // 2, y + 3, x + w // 2, y + h - 3), fill=OUTLINE, width=2)
        for knob in (x + w // 2 - 7, x + w // 2 + 4):
            cv.draw.rectangle((knob, y + h // 2 - 4, knob + 3, y + h // 2 + 4), fill=OUTLINE)
    else:
        cv.draw.rectangle((x + w - 10, y + 16, x + w - 6, y + min(h - 10, 80)), fill=OUTLINE)
    return None


def _drawer(cv: _Canvas, f: Fixture, is_open: bool) -> Box | None:
    x, y, w, h = f.box
    if not is_open:
        cv.draw.rectangle(_rect(f.box), fill="#c7a27a", outline=OUTLINE, width=2)
        cv.draw.rectangle(
            (x + w // 2 - 12, y + h // 2 - 2, x + w // 2 + 12, y + h // 2 + 2), fill=OUTLINE
        )
        return None
    cv.draw.rectangle(_rect(f.box), fill="#5b4636", outline=OUTLINE, width=2)
    front = (x - 4, y + h - 9, x + w + 4, y + h + 3)  # the front pulled out towards us
    cv.draw.rectangle(front, fill="#c7a27a", outline=OUTLINE, width=2)
    cv.draw.rectangle((x + w // 2 - 12, y + h - 5, x + w // 2 + 12, y + h - 2), fill=OUTLINE)
    return (x + 4, y + 2, w - 8, h - 11)


def _stove(cv: _Canvas, f: Fixture, on: bool) -> Box | None:
    x, y, w, h = f.box
    cv.draw.rectangle(_rect(f.box), fill="#2f2f33", outline=OUTLINE)
    for cx in (x + w // 4, x + 3 * w // 4):
        if on:
            cv.draw.ellipse(
                (cx - 14, y - 4, cx + 14, y + h + 4), fill="#ff7a1a", outline="#ff2d00", width=3
            )
        else:
            cv.draw.ellipse((cx - 12, y - 2, cx + 12, y + h + 2), fill="#4a4a50", outline="#777777")
    if on:
        cv.draw.text((x + w - 16, y + h + 2), "ON", fill="#ff2d00", font=cv.small)
    return f.area


def _faucet(cv: _Canvas, f: Fixture, on: bool) -> None:
    x, y, w, h = f.box
    cv.draw.rectangle((x + w - 5, y, x + w, y + h + 16), fill="#9aa0a6", outline=OUTLINE)
    cv.draw.rectangle((x - 6, y, x + w, y + 5), fill="#9aa0a6", outline=OUTLINE)
    if on:
        cv.draw.rectangle((x - 6, y + 5, x - 2, y + h + 20), fill="#4aa3df")


def _machine(cv: _Canvas, f: Fixture, on: bool) -> Box | None:
    x, y, w, h = f.box
    cv.draw.rectangle(_rect(f.box), fill="#3b3b40", outline=OUTLINE, width=2)
    cv.draw.rectangle((x + 4, y + h // 2 - 4, x + w - 4, y + h - 4), fill="#1f1f22")
    cv.draw.ellipse((x + w - 10, y + 4, x + w - 4, y + 10), fill="#39e05a" if on else "#666666")
    return f.area


def _toaster(cv: _Canvas, f: Fixture, on: bool) -> Box | None:
    x, y, w, _ = f.box
    cv.draw.rounded_rectangle(_rect(f.box), radius=6, fill="#c4c8ce", outline=OUTLINE, width=2)
    for sx in (x + w // 3, x + 2 * w // 3):
        cv.draw.rectangle((sx - 5, y + 2, sx + 5, y + 5), fill="#ff5a1a" if on else "#444444")
    return f.area


def _surface(cv: _Canvas, f: Fixture, template: SceneTemplate) -> Box | None:
    x, y, w, h = f.box
    style = f.style
    if style == "counter":
        cv.draw.rectangle(
            (x, y + h, x + w, max(template.horizon, y + h + 20)), fill="#b58a5c", outline=OUTLINE
        )
        cv.draw.rectangle(_rect(f.box), fill="#d9d4cc", outline=OUTLINE, width=2)
    elif style == "table":
        cv.draw.rectangle(_rect(f.box), fill="#9b6b3d", outline=OUTLINE, width=2)
        for lx in (x + 8, x + w - 16):
            cv.draw.rectangle((lx, y + h, lx + 8, min(CANVAS - 4, y + h + 44)), fill="#7a5230")
    elif style == "shelf":
        cv.draw.rectangle(_rect(f.box), fill="#a87442", outline=OUTLINE)
        for bx in (x + 10, x + w - 16):
            cv.draw.polygon([(bx, y + h), (bx + 6, y + h), (bx + 6, y + h + 10)], fill=OUTLINE)
    elif style == "sofa":
        cv.draw.rounded_rectangle(
            (x, y, x + w, y + h * 0.55), radius=10, fill="#6d8fb3", outline=OUTLINE, width=2
        )
        cv.draw.rounded_rectangle(
            (x, y + h * 0.4, x + w, y + h), radius=8, fill="#5a7ca0", outline=OUTLINE, width=2
        )
    elif style == "stand":
        cv.draw.rectangle((x + 30, y - 110, x + w - 30, y - 40), fill="#151515", outline=OUTLINE)
        cv.draw.rectangle(_rect(f.box), fill="#8c6a4f", outline=OUTLINE, width=2)
    elif style == "chair":
        cv.draw.rectangle((x, y - 50, x + 10, y + h), fill="#8a5a32")
        cv.draw.rectangle((x, y, x + w, y + 10), fill="#9b6b3d", outline=OUTLINE)
    else:
        cv.draw.rectangle(_rect(f.box), fill="#cfc6b8", outline=OUTLINE, width=2)
    return f.area or (x, max(0, y - 40), w, 40)


def _box_fixture(cv: _Canvas, f: Fixture, is_open: bool, color: str) -> Box | None:
    x, y, w, h = f.box
    cv.draw.rectangle(_rect(f.box), fill=color, outline=OUTLINE, width=2)
    if is_open:
        cv.draw.polygon(
            [(x, y), (x - 10, y - 14), (x + w // 3, y - 14), (x + w // 3, y)],
            fill=color,
            outline=OUTLINE,
        )
        cv.draw.polygon(
            [(x + w, y), (x + w + 10, y - 14), (x + 2 * w // 3, y - 14), (x + 2 * w // 3, y)],
            fill=color,
            outline=OUTLINE,
        )
        return f.area
    cv.draw.rectangle((x - 2, y - 6, x + w + 2, y + 2), fill=color, outline=OUTLINE, width=2)
    cv.draw.line((x + w // 2, y - 6, x + w // 2, y + h), fill="#d8c9a0", width=4)
    return None


def _fixture(cv: _Canvas, f: Fixture, world: WorldState, template: SceneTemplate) -> Box | None:
    """Draw one fixture; return where its contents go, or None when they are hidden."""
    is_open, on = world.is_open(f.name), f.name in world.switched_on
    style = f.style
    area: Box | None
    if style in ("fridge", "cabinet"):
        area = _openable(cv, f, is_open, "#eef0f2" if style == "fridge" else "#b98c5e", "#f7fbff")
    elif style == "microwave":
        area = _openable(cv, f, is_open, "#d9dde2", "#fff7c2" if on else "#f2f2f2")
        if not is_open:
            x, y, w, h = f.box
            glass = "#ffd84a" if on else "#2c3440"
            cv.draw.rectangle((x + 6, y + 6, x + w - 22, y + h - 6), fill=glass, outline=OUTLINE)
    elif style == "drawer":
        area = _drawer(cv, f, is_open)
    elif style == "stove":
        area = _stove(cv, f, on)
    elif style == "sink":
        cv.draw.rectangle(_rect(f.box), fill="#7f8790", outline=OUTLINE, width=2)
        area = f.area
    elif style == "faucet":
        _faucet(cv, f, on)
        area = None
    elif style == "coffee_machine":
        area = _machine(cv, f, on)
    elif style == "toaster":
        area = _toaster(cv, f, on)
    elif style == "box":
        area = _box_fixture(cv, f, is_open, color_of(f.attributes.get("color"), "#b08552"))
    else:
        area = _surface(cv, f, template)
    cv.tag(f.name, f.box)
    return area


# --- objects -------------------------------------------------------------------------------
def _cells(
    area: Box, count: int, shelves: int = 0, largest: float = 28.0
) -> list[tuple[float, float, float]]:
    """Centre x, bottom y and size of ``count`` objects laid out in rows, bottom row first.

    With ``shelves`` the rows sit on that many evenly spaced shelves (a fridge's).
    """
    x, y, w, h = area
    size = largest
    while True:
        per_row = max(1, int(w // (size + 6)))
        rows = math.ceil(count / per_row)
        if rows * (size + 4) <= h or size <= 12:
            break
        size -= 2
    cells = []
    for i in range(count):
        row, col = divmod(i, per_row)
        in_row = min(per_row, count - row * per_row)
        step = w / in_row
        spacing = h / shelves if shelves else (h / rows if rows > 1 else 0)
        bottom = y + h - row * spacing
        cells.append((x + step * (col + 0.5), bottom, size))
    return cells


def _draw_object(
    cv: _Canvas,
    obj: SceneObject,
    cell: tuple[float, float, float],
    world: WorldState,
    nested: dict[str, list[SceneObject]],
) -> None:
    states = set(obj.states) | {fact for fact, name in world.facts if name == obj.name}
    draw_item(cv.draw, cell, obj.attributes, states)
    x, bottom, size = cell
    inside = nested.get(obj.name, [])
    lift = _HOLDERS.get(str(obj.attributes.get("shape", "")))
    if inside and lift is not None:
        small = size * 0.6
        for i, item in enumerate(inside):
            sub = (x + (i - (len(inside) - 1) / 2) * small * 0.8, bottom - size * lift, small)
            _draw_object(cv, item, sub, world, nested)
    cv.label(obj.name, x, bottom, bottom - size)


def _auto_template(scene: Scene, base: SceneTemplate | None) -> SceneTemplate:
    """A template for a scene without one: unknown fixtures laid out in a grid."""
    known = {f.name: f for f in base.fixtures} if base else {}
    fixtures = [known[o.name] for o in scene.objects if o.name in known]
    loose = [
        o
        for o in scene.objects
        if o.name not in known and not o.location and not _movable_looking(o)
    ]
    for i, obj in enumerate(loose):
        col, row = i % 4, i // 4
        words = obj.name.lower().split()
        style = next((_STYLE_BY_WORD[w] for w in reversed(words) if w in _STYLE_BY_WORD), "plain")
        box = (12 + col * 108, 60 + row * 110, 96, 60)
        fixtures.append(
            Fixture(name=obj.name, style=style, box=box, area=(box[0], box[1] - 36, 96, 36))
        )
    return SceneTemplate(
        name=scene.scene or "scene",
        fixtures=fixtures,
        horizon=base.horizon if base else 300,
        item_size=base.item_size if base else 28,
    )


def _movable_looking(obj: SceneObject) -> bool:
    return "shape" in obj.attributes


def _template_for(scene: Scene, template: SceneTemplate | None) -> SceneTemplate:
    """The room's layout; fixtures it does not know (a custom scene) get an automatic one."""
    base = template or BUILTIN_SCENES.get(scene.scene or "")
    known = {f.name for f in base.fixtures} if base else set()
    if base is None or any(
        o.name not in known and not o.location and not _movable_looking(o) for o in scene.objects
    ):
        return _auto_template(scene, base)
    return base


def _lay_out(
    cv: _Canvas,
    area: Box,
    items: list[SceneObject],
    shelves: int,
    size: float,
    world: WorldState,
    by_place: dict[str, list[SceneObject]],
) -> None:
    for obj, cell in zip(items, _cells(area, len(items), shelves, size), strict=True):
        _draw_object(cv, obj, cell, world, by_place)


def draw_scene(
    scene: Scene, template: SceneTemplate | None = None, labels: bool = True
) -> Image.Image:
    """The scene as a 448x448 picture."""
    base = _template_for(scene, template)
    world = world_from_scene(scene)
    cv = _Canvas(base, labels)
    names = {o.name for o in scene.objects}
    fixtures = {f.name: f for f in base.fixtures if f.name in names}
    areas = {}
    for fixture in fixtures.values():
        area = _fixture(cv, fixture, world, base)
        if area is not None:  # None: closed, its contents hidden
            areas[fixture.name] = area
    by_place: dict[str, list[SceneObject]] = {}
    for obj in scene.objects:
        where = world.place_of(obj.name)
        if where is not None and obj.name not in fixtures:
            by_place.setdefault(where, []).append(obj)
    size = float(base.item_size)
    for place, area in areas.items():
        shelves = _FRIDGE_SHELVES if fixtures[place].style == "fridge" else 0
        _lay_out(cv, area, by_place.get(place, []), shelves, size, world, by_place)
    elsewhere = [o for place, objs in by_place.items() if place not in names for o in objs]
    if elsewhere:  # on the floor, or on a place the scene only names
        _lay_out(cv, (8, CANVAS - 44, CANVAS - 16, 36), elsewhere, 0, 28.0, world, by_place)
    return _viewpoint(cv.image, str(getattr(scene, "viewpoint", None) or "front"))


def _coefficients(
    source: list[tuple[float, float]], target: list[tuple[float, float]]
) -> tuple[float, ...]:
    """PERSPECTIVE coefficients mapping output points ``target`` to input points ``source``."""
    import numpy as np

    rows = []
    for (x, y), (u, v) in zip(target, source, strict=True):
        rows.append([x, y, 1, 0, 0, 0, -u * x, -u * y])
        rows.append([0, 0, 0, x, y, 1, -v * x, -v * y])
    solution = np.linalg.solve(np.array(rows, dtype=float), np.array(source, dtype=float).ravel())
    return tuple(float(c) for c in solution)


def _viewpoint(image: Image.Image, viewpoint: str) -> Image.Image:
    n = float(CANVAS)
    corners = [(0.0, 0.0), (n, 0.0), (n, n), (0.0, n)]
    if viewpoint == "close":
        return image.crop((34, 34, CANVAS - 34, CANVAS - 34)).resize((CANVAS, CANVAS))
    if viewpoint in ("left", "right"):
        squeeze = n * 0.07
        seen = [(0.0, squeeze), (n, 0.0), (n, n), (0.0, n - squeeze)]
        if viewpoint == "right":
            seen = [(0.0, 0.0), (n, squeeze), (n, n - squeeze), (0.0, n)]
        coeffs = _coefficients(corners, seen)
        return image.transform(
            image.size,
            Image.Transform.PERSPECTIVE,
            coeffs,
            Image.Resampling.BICUBIC,
            fillcolor="#ffffff",
        )
    return image


def render_scene(
    scene: Scene,
    path: str | Path,
    *,
    size: int = CANVAS,
    template: SceneTemplate | None = None,
    labels: bool = True,
) -> Path:
    """Write the scene as a PNG (``size`` pixels square) and return its path."""
    image = draw_scene(scene, template=template, labels=labels)
    if size != CANVAS:
        image = image.resize((size, size), Image.Resampling.LANCZOS)
    out = Path(path)
    out.parent.mkdir(parents=True, exist_ok=True)
    image.save(out, format="PNG")
    return out
