"""Drawing one movable object: its shape, colour, cap or label colour, and visible states.

Each shape of the catalogue ("round", "bottle", "mug"...) has a small drawing function that
fills a square cell; states show on top (dirty spots, cut lines, steam when boiled, water when
filled, coffee when brewed, heat waves when heated). Coordinates inside a cell are given in
units of its size, measured right of its centre and up from its bottom (``_r`` and ``_p``).
"""

from __future__ import annotations

from collections.abc import Callable

from PIL import ImageDraw

Cell = tuple[float, float, float]  # x of the centre, y of the bottom, size
Draw = ImageDraw.ImageDraw
Attrs = dict[str, object]
Painter = Callable[[Draw, Cell, str, Attrs], None]

COLORS: dict[str, str] = {
    "red": "#d63a32", "green": "#4c9f38", "yellow": "#f2cd2e", "orange": "#f08a24",
    "brown": "#8a5a32", "white": "#f7f7f2", "black": "#2b2b2b", "grey": "#8d9198",
    "silver": "#c4c8ce", "blue": "#3a6fd6", "purple": "#7a3d9a", "pink": "#f29bb2",
    "clear": "#dff2f7", "beige": "#e2cfa5", "wood": "#a87442",
}  # fmt: skip
OUTLINE = "#333333"
LEAF = "#3f8f2f"
STEEL = "#9aa0a6"


def color_of(name: object, default: str = "#b0b0b0") -> str:
    return COLORS.get(str(name), default) if name else default


def _p(c: Cell, dx: float, up: float) -> tuple[float, float]:
    """A point ``dx`` cell sizes right of the centre and ``up`` sizes above the bottom."""
    x, bottom, s = c
    return (x + dx * s, bottom - up * s)


def _r(c: Cell, left: float, top: float, right: float, low: float) -> tuple[float, ...]:
    """A box from its left, top, right and bottom in cell units (top and low measured up)."""
    return (*_p(c, left, top), *_p(c, right, low))


def _body(width: float, height: float, radius: float = 0.0) -> Painter:
    """A (rounded) block standing on the cell's bottom: bars, packs, loaves, plates..."""

    def paint(d: Draw, c: Cell, fill: str, a: Attrs) -> None:
        d.rounded_rectangle(
            _r(c, -width / 2, height, width / 2, 0),
            radius=c[2] * radius,
            fill=fill,
            outline=OUTLINE,
        )
        if a.get("kind") == "snack":  # a printed stripe on the wrapper
            d.line((*_p(c, -0.3, height / 2), *_p(c, 0.3, height / 2)), fill="#ffffff", width=2)

    return paint


def _round(d: Draw, c: Cell, fill: str, a: Attrs) -> None:
    d.ellipse(_r(c, -0.4, 0.8, 0.4, 0), fill=fill, outline=OUTLINE)
    d.line((*_p(c, 0, 0.8), *_p(c, 0.08, 0.95)), fill="#5b3a1a", width=2)


def _oval(d: Draw, c: Cell, fill: str, a: Attrs) -> None:
    d.ellipse(_r(c, -0.42, 0.6, 0.42, 0), fill=fill, outline=OUTLINE)


def _pear(d: Draw, c: Cell, fill: str, a: Attrs) -> None:
    d.ellipse(_r(c, -0.38, 0.6, 0.38, 0), fill=fill, outline=OUTLINE)
    d.ellipse(_r(c, -0.22, 0.9, 0.22, 0.45), fill=fill, outline=OUTLINE)


def _long(d: Draw, c: Cell, fill: str, a: Attrs) -> None:
    _body(0.96, 0.3, 0.14)(d, c, fill, a)
    if a.get("color") == "orange":  # a carrot's leaves
        d.line((*_p(c, -0.48, 0.15), *_p(c, -0.6, 0.4)), fill=LEAF, width=3)


def _bunch(d: Draw, c: Cell, fill: str, a: Attrs) -> None:
    for dx, up in ((-0.22, 0.2), (0, 0.2), (0.22, 0.2), (-0.11, 0.42), (0.11, 0.42), (0, 0.64)):
        d.ellipse(_r(c, dx - 0.13, up + 0.13, dx + 0.13, up - 0.13), fill=fill, outline=OUTLINE)


def _berry(d: Draw, c: Cell, fill: str, a: Attrs) -> None:
    d.polygon([_p(c, -0.3, 0.55), _p(c, 0.3, 0.55), _p(c, 0, 0)], fill=fill, outline=OUTLINE)
    d.rectangle(_r(c, -0.25, 0.65, 0.25, 0.55), fill=LEAF)


def _wedge(d: Draw, c: Cell, fill: str, a: Attrs) -> None:
    d.pieslice(_r(c, -0.45, 0.45, 0.45, -0.45), 180, 360, fill=LEAF, outline=OUTLINE)
    d.pieslice(_r(c, -0.38, 0.38, 0.38, -0.38), 180, 360, fill=fill)


def _tree(d: Draw, c: Cell, fill: str, a: Attrs) -> None:
    d.rectangle(_r(c, -0.07, 0.4, 0.07, 0), fill="#8fbf5a")
    for dx in (-0.2, 0, 0.2):
        d.ellipse(_r(c, dx - 0.18, 0.8, dx + 0.18, 0.4), fill=fill, outline=OUTLINE)


def _mushroom(d: Draw, c: Cell, fill: str, a: Attrs) -> None:
    d.rectangle(_r(c, -0.1, 0.4, 0.1, 0), fill="#f3ead8", outline=OUTLINE)
    d.pieslice(_r(c, -0.4, 0.75, 0.4, 0.15), 180, 360, fill=fill, outline=OUTLINE)


def _can(d: Draw, c: Cell, fill: str, a: Attrs) -> None:
    d.rectangle(_r(c, -0.25, 0.8, 0.25, 0), fill=fill, outline=OUTLINE)
    label = color_of(a.get("label"), fill)
    d.rectangle(_r(c, -0.25, 0.55, 0.25, 0.3), fill=label, outline=OUTLINE)


def _carton(d: Draw, c: Cell, fill: str, a: Attrs) -> None:
    d.rectangle(_r(c, -0.28, 0.75, 0.28, 0), fill=fill, outline=OUTLINE)
    d.polygon([_p(c, -0.28, 0.75), _p(c, 0.28, 0.75), _p(c, 0, 0.95)], fill=fill, outline=OUTLINE)
    d.rectangle(_r(c, -0.28, 0.45, 0.28, 0.25), fill=color_of(a.get("label"), fill))


def _bottle(d: Draw, c: Cell, fill: str, a: Attrs) -> None:
    d.rounded_rectangle(_r(c, -0.22, 0.72, 0.22, 0), radius=c[2] * 0.08, fill=fill, outline=OUTLINE)
    d.rectangle(_r(c, -0.09, 0.86, 0.09, 0.72), fill=fill, outline=OUTLINE)
    cap = color_of(a.get("cap"), "#777777")
    d.rectangle(_r(c, -0.12, 0.98, 0.12, 0.86), fill=cap, outline=OUTLINE)
    if a.get("label"):
        d.rectangle(_r(c, -0.22, 0.45, 0.22, 0.25), fill="#e9f6ff", outline=OUTLINE)


def _shaker(d: Draw, c: Cell, fill: str, a: Attrs) -> None:
    d.rectangle(_r(c, -0.17, 0.55, 0.17, 0), fill=fill, outline=OUTLINE)
    cap = color_of(a.get("cap"), "#999999")
    d.pieslice(_r(c, -0.17, 0.72, 0.17, 0.4), 180, 360, fill=cap, outline=OUTLINE)


def _pot(d: Draw, c: Cell, fill: str, a: Attrs) -> None:
    d.rectangle(_r(c, -0.4, 0.5, 0.4, 0), fill=fill, outline=OUTLINE)
    for side in (-0.5, 0.4):
        d.rectangle(_r(c, side, 0.45, side + 0.1, 0.38), fill=OUTLINE)


def _pan(d: Draw, c: Cell, fill: str, a: Attrs) -> None:
    d.ellipse(_r(c, -0.4, 0.25, 0.25, 0), fill=fill, outline=OUTLINE)
    d.line((*_p(c, 0.22, 0.14), *_p(c, 0.55, 0.2)), fill=OUTLINE, width=3)


def _kettle(d: Draw, c: Cell, fill: str, a: Attrs) -> None:
    d.chord(_r(c, -0.35, 0.75, 0.35, -0.1), 180, 360, fill=fill, outline=OUTLINE)
    d.rectangle(_r(c, -0.35, 0.33, 0.35, 0), fill=fill, outline=OUTLINE)
    d.line((*_p(c, 0.35, 0.2), *_p(c, 0.52, 0.45)), fill=OUTLINE, width=3)
    d.arc(_r(c, -0.2, 0.9, 0.2, 0.5), 180, 360, fill=OUTLINE, width=2)


def _knife(d: Draw, c: Cell, fill: str, a: Attrs) -> None:
    blade = [_p(c, -0.45, 0.23), _p(c, 0.1, 0.25), _p(c, 0.1, 0.09)]
    d.polygon(blade, fill="#e3e6ea", outline=OUTLINE)
    d.rectangle(_r(c, 0.1, 0.22, 0.48, 0.1), fill=fill, outline=OUTLINE)


def _utensil(head: str) -> Painter:
    def paint(d: Draw, c: Cell, fill: str, a: Attrs) -> None:
        d.rectangle(_r(c, -0.05, 0.15, 0.48, 0.09), fill=fill, outline=OUTLINE)
        if head == "spoon":
            d.ellipse(_r(c, -0.4, 0.22, -0.05, 0.02), fill=fill, outline=OUTLINE)
        elif head == "fork":
            for up in (0.04, 0.12, 0.2):
                d.line((*_p(c, -0.4, up), *_p(c, -0.05, up)), fill=OUTLINE, width=2)
        else:
            d.rectangle(_r(c, -0.38, 0.24, -0.05, 0), fill=fill, outline=OUTLINE)

    return paint


def _bowl(d: Draw, c: Cell, fill: str, a: Attrs) -> None:
    d.chord(_r(c, -0.5, 0.7, 0.5, 0), 0, 180, fill=fill, outline=OUTLINE)


def _basket(d: Draw, c: Cell, fill: str, a: Attrs) -> None:
    d.arc(_r(c, -0.35, 0.9, 0.35, 0.2), 180, 360, fill=fill, width=3)
    rim = [_p(c, -0.5, 0.4), _p(c, 0.5, 0.4), _p(c, 0.38, 0), _p(c, -0.38, 0)]
    d.polygon(rim, fill=fill, outline=OUTLINE)
    for dx in (-0.23, -0.01, 0.21):
        d.line((*_p(c, dx, 0.38), *_p(c, dx, 0.02)), fill="#5e3b1c")


def _mug(d: Draw, c: Cell, fill: str, a: Attrs) -> None:
    d.ellipse(_r(c, 0.15, 0.5, 0.42, 0.15), outline=OUTLINE, width=3)
    d.rectangle(_r(c, -0.3, 0.6, 0.25, 0), fill=fill, outline=OUTLINE)


def _cup(d: Draw, c: Cell, fill: str, a: Attrs) -> None:
    side = [_p(c, -0.3, 0.65), _p(c, 0.3, 0.65), _p(c, 0.2, 0), _p(c, -0.2, 0)]
    d.polygon(side, fill=fill, outline=OUTLINE)


def _bear(d: Draw, c: Cell, fill: str, a: Attrs) -> None:
    d.ellipse(_r(c, -0.3, 0.5, 0.3, 0), fill=fill, outline=OUTLINE)
    d.ellipse(_r(c, -0.2, 0.85, 0.2, 0.45), fill=fill, outline=OUTLINE)
    for dx in (-0.2, 0.2):
        d.ellipse(_r(c, dx - 0.08, 0.92, dx + 0.08, 0.76), fill=fill, outline=OUTLINE)


def _car(d: Draw, c: Cell, fill: str, a: Attrs) -> None:
    d.rectangle(_r(c, -0.45, 0.4, 0.45, 0.12), fill=fill, outline=OUTLINE)
    d.rectangle(_r(c, -0.2, 0.58, 0.2, 0.4), fill=fill, outline=OUTLINE)
    for dx in (-0.28, 0.28):
        d.ellipse(_r(c, dx - 0.1, 0.2, dx + 0.1, 0), fill=OUTLINE)


def _duck(d: Draw, c: Cell, fill: str, a: Attrs) -> None:
    d.ellipse(_r(c, -0.4, 0.4, 0.3, 0), fill=fill, outline=OUTLINE)
    d.ellipse(_r(c, 0.05, 0.7, 0.35, 0.35), fill=fill, outline=OUTLINE)
    d.polygon([_p(c, 0.35, 0.55), _p(c, 0.5, 0.5), _p(c, 0.35, 0.45)], fill="#f08a24")


def _blocks(d: Draw, c: Cell, fill: str, a: Attrs) -> None:
    for (left, low), color in zip(((-0.3, 0), (0, 0), (-0.15, 0.3)), (fill, "#d63a32", "#f2cd2e"),
                                  strict=True):  # fmt: skip
        d.rectangle(_r(c, left, low + 0.3, left + 0.3, low), fill=color, outline=OUTLINE)


def _ball(d: Draw, c: Cell, fill: str, a: Attrs) -> None:
    d.ellipse(_r(c, -0.3, 0.6, 0.3, 0), fill=fill, outline=OUTLINE)
    d.line((*_p(c, -0.3, 0.3), *_p(c, 0.3, 0.3)), fill="#ffffff", width=2)


def _remote(d: Draw, c: Cell, fill: str, a: Attrs) -> None:
    d.rectangle(_r(c, -0.4, 0.16, 0.4, 0), fill=fill, outline=OUTLINE)
    for dx in (-0.2, 0, 0.2):
        d.ellipse(_r(c, dx - 0.05, 0.11, dx + 0.05, 0.05), fill="#d63a32")


def _book(d: Draw, c: Cell, fill: str, a: Attrs) -> None:
    d.rectangle(_r(c, -0.22, 0.8, 0.22, 0), fill=fill, outline=OUTLINE)
    d.line((*_p(c, -0.15, 0.8), *_p(c, -0.15, 0)), fill="#ffffff", width=1)


def _scissors(d: Draw, c: Cell, fill: str, a: Attrs) -> None:
    for up in (0.3, 0.1):
        d.ellipse(_r(c, 0.15, up + 0.08, 0.35, up - 0.08), outline=fill, width=3)
    d.line((*_p(c, 0.15, 0.3), *_p(c, -0.45, 0.1)), fill=STEEL, width=2)
    d.line((*_p(c, 0.15, 0.1), *_p(c, -0.45, 0.3)), fill=STEEL, width=2)


def _candle(d: Draw, c: Cell, fill: str, a: Attrs) -> None:
    d.rectangle(_r(c, -0.15, 0.6, 0.15, 0), fill=fill, outline=OUTLINE)
    d.ellipse(_r(c, -0.06, 0.8, 0.06, 0.62), fill="#f2cd2e")


def _pump(d: Draw, c: Cell, fill: str, a: Attrs) -> None:
    d.rounded_rectangle(_r(c, -0.2, 0.65, 0.2, 0), radius=3, fill=fill, outline=OUTLINE)
    d.line((*_p(c, 0, 0.65), *_p(c, 0, 0.85), *_p(c, 0.18, 0.85)), fill=OUTLINE, width=2)


PAINTERS: dict[str, Painter] = {
    "round": _round, "oval": _oval, "pear": _pear, "long": _long, "bunch": _bunch,
    "berry": _berry, "wedge": _wedge, "tree": _tree, "bell": _body(0.8, 0.55, 0.2),
    "leafy": _body(0.8, 0.5, 0.25), "mushroom": _mushroom, "can": _can, "carton": _carton,
    "bottle": _bottle, "bar": _body(0.9, 0.3, 0.05), "pack": _body(0.9, 0.55, 0.05),
    "pouch": _body(0.8, 0.6, 0.15), "loaf": _body(0.9, 0.5, 0.22), "shaker": _shaker,
    "grinder": _body(0.3, 0.7, 0.1), "pot": _pot, "pan": _pan, "kettle": _kettle,
    "knife": _knife, "fork": _utensil("fork"), "spoon": _utensil("spoon"),
    "spatula": _utensil("spatula"), "bowl": _bowl, "basket": _basket,
    "plate": _body(0.95, 0.14, 0.5), "mug": _mug, "cup": _cup, "board": _body(0.95, 0.16, 0.05),
    "pump": _pump, "sponge": _body(0.6, 0.4, 0.1), "bear": _bear, "car": _car, "duck": _duck,
    "blocks": _blocks, "ball": _ball, "remote": _remote, "book": _book, "scissors": _scissors,
    "candle": _candle,
}  # fmt: skip
_GENERIC = _body(0.7, 0.6, 0.15)


def _states(d: Draw, c: Cell, states: set[str]) -> None:
    if "dirty" in states:
        for dx, up in ((-0.12, 0.35), (0.1, 0.5), (0.0, 0.2)):
            d.ellipse(_r(c, dx - 0.06, up + 0.06, dx + 0.06, up - 0.06), fill="#6b4a22")
    if states & {"filled", "boiled"}:
        d.rectangle(_r(c, -0.36, 0.45, 0.36, 0.38), fill="#4aa3df")
    if "brewed" in states:
        d.rectangle(_r(c, -0.26, 0.58, 0.2, 0.5), fill="#5a3416")
    if "cut" in states:
        for dx in (-0.15, 0.0, 0.15):
            d.line((*_p(c, dx, 0.45), *_p(c, dx, 0)), fill="#ffffff", width=2)
    if states & {"heated", "boiled"}:
        color = "#9aa7b0" if "boiled" in states else "#e0483c"
        for dx in (-0.15, 0.0, 0.15):
            d.arc(_r(c, dx - 0.1, 1.05, dx + 0.1, 0.88), 90, 270, fill=color, width=2)
            d.arc(_r(c, dx - 0.1, 0.9, dx + 0.1, 0.73), 270, 90, fill=color, width=2)


def draw_item(d: Draw, cell: Cell, attributes: Attrs, states: set[str]) -> None:
    """Draw an object in the cell (centre x, bottom y, size), then its visible states."""
    painter = PAINTERS.get(str(attributes.get("shape", "")), _GENERIC)
    painter(d, cell, color_of(attributes.get("color")), attributes)
    _states(d, cell, states)
