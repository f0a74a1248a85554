"""The three rooms of the simulated household and their fixtures (with where each is drawn).

A scene template lists the fixtures of a room: the fridge, drawers, stove, tables... with their
default states and a box on the 448x448 canvas that the renderer draws them in. Scenario
generation copies the fixtures into a Scene (DESIGN.md scene JSON), varies their states, and
places catalogue objects in and on them.
"""

from __future__ import annotations

from typing import Literal

from pydantic import BaseModel, ConfigDict, Field, field_validator

from alignbot.types import SceneObject


def checked_states(value: list[str]) -> list[str]:
    """A suite's states, checked as a scene file's are (known, not contradictory)."""
    from alignbot.errors import InputError
    from alignbot.observation import check_states

    try:
        return check_states(value, "states") or []
    except InputError as error:  # pydantic reports it with its place in the suite file
        raise ValueError(str(error)) from None


def checked_affordances(value: list[str] | None) -> list[str] | None:
    from alignbot.errors import InputError
    from alignbot.observation import check_affordances

    try:
        check_affordances(value, "affordances")
    except InputError as error:
        raise ValueError(str(error)) from None
    return value


Box = tuple[int, int, int, int]  # x, y, width, height on the 448x448 canvas
Style = Literal[
    "fridge",
    "counter",
    "stove",
    "sink",
    "faucet",
    "drawer",
    "cabinet",
    "microwave",
    "coffee_machine",
    "toaster",
    "shelf",
    "table",
    "sofa",
    "stand",
    "box",
    "chair",
    "plain",
]


class Fixture(BaseModel):
    """A piece of furniture or an appliance: part of the room, not moved by tasks."""

    model_config = ConfigDict(extra="forbid")

    name: str
    category: str = "furniture"
    states: list[str] = Field(default_factory=list)
    attributes: dict[str, str] = Field(default_factory=dict)
    affordances: list[str] | None = None  # explicit override of the inferred affordances
    style: Style = "plain"
    box: Box = (0, 0, 40, 40)
    area: Box | None = None  # where the fixture's contents are drawn (default: its box)

    @field_validator("states")
    @classmethod
    def _known_states(cls, value: list[str]) -> list[str]:
        return checked_states(value)

    @field_validator("affordances")
    @classmethod
    def _known_affordances(cls, value: list[str] | None) -> list[str] | None:
        return checked_affordances(value)

    def scene_object(self, states: list[str] | None = None) -> SceneObject:
        extra = {"affordances": list(self.affordances)} if self.affordances is not None else {}
        return SceneObject(
            name=self.name,
            category=self.category,
            attributes=dict(self.attributes),
            states=list(self.states if states is None else states),
            **extra,
        )


class SceneTemplate(BaseModel):
    model_config = ConfigDict(extra="forbid")

    name: str
    description: str = ""
    fixtures: list[Fixture]
    wall: str = "#efe7da"
    floor: str = "#c9b193"
    horizon: int = 300  # where the wall meets the floor
    item_size: int = 28  # how large objects are drawn, at most (pixels)
    viewpoints: list[str] = Field(default_factory=lambda: ["front", "left", "right", "close"])

    def fixture(self, name: str) -> Fixture | None:
        return next((f for f in self.fixtures if f.name == name), None)

    def fixture_names(self) -> list[str]:
        return [f.name for f in self.fixtures]


def _f(name: str, style: Style, box: Box, area: Box | None = None, **fields: object) -> Fixture:
    return Fixture.model_validate(
        {"name": name, "style": style, "box": box, "area": area, **fields}
    )


KITCHEN = SceneTemplate(
    name="kitchen",
    description="a kitchen: fridge, counter with stove and sink, drawers, cabinet, appliances",
    horizon=330,
    fixtures=[
        _f(
            "fridge",
            "fridge",
            (18, 80, 80, 250),
            (24, 86, 68, 238),
            category="appliance",
            states=["closed"],
        ),
        _f("shelf", "shelf", (100, 150, 336, 8), (192, 104, 190, 46)),
        _f(
            "microwave",
            "microwave",
            (104, 96, 82, 54),
            (110, 102, 52, 42),
            category="appliance",
            states=["closed", "off"],
        ),
        _f(
            "coffee machine",
            "coffee_machine",
            (388, 92, 42, 58),
            (392, 120, 34, 30),
            category="appliance",
            states=["off"],
        ),
        _f("counter", "counter", (100, 236, 344, 12), (144, 190, 152, 46)),
        _f(
            "toaster",
            "toaster",
            (104, 212, 36, 24),
            (106, 200, 32, 16),
            category="appliance",
            states=["off"],
            affordances=["container", "switchable", "heater"],
        ),
        _f(
            "stove",
            "stove",
            (300, 228, 70, 8),
            (302, 188, 66, 40),
            category="appliance",
            states=["off"],
        ),
        _f("sink", "sink", (376, 236, 64, 16), (380, 206, 56, 30), category="fixture"),
        _f("faucet", "faucet", (424, 190, 14, 30), category="fixture", states=["off"]),
        _f("top drawer", "drawer", (104, 252, 110, 34), states=["closed"]),
        _f("bottom drawer", "drawer", (104, 290, 110, 34), states=["closed"]),
        _f("cabinet", "cabinet", (220, 252, 150, 66), (226, 258, 138, 56), states=["closed"]),
        _f("dining table", "table", (150, 384, 260, 12), (160, 340, 240, 44)),
    ],
)

LIVING_ROOM = SceneTemplate(
    name="living room",
    description="a living room: sofa, coffee table, shelf, tv stand with drawers, two boxes",
    horizon=290,
    wall="#e4ebf0",
    floor="#b89c7d",
    fixtures=[
        _f("shelf", "shelf", (20, 110, 170, 8), (26, 64, 158, 46)),
        _f("tv stand", "stand", (250, 200, 176, 64), (256, 164, 164, 36)),
        _f("top drawer", "drawer", (256, 208, 78, 24), states=["closed"]),
        _f("bottom drawer", "drawer", (256, 236, 78, 24), states=["closed"]),
        _f("tv cabinet", "cabinet", (340, 208, 80, 52), (344, 212, 72, 44), states=["closed"]),
        _f("sofa", "sofa", (16, 240, 210, 100), (40, 236, 170, 44)),
        _f("coffee table", "table", (120, 392, 210, 12), (130, 348, 190, 44)),
        _f(
            "brown box",
            "box",
            (352, 312, 76, 46),
            (356, 292, 68, 20),
            category="container",
            attributes={"color": "brown", "kind": "container"},
            states=["open"],
        ),
        _f(
            "blue box",
            "box",
            (352, 386, 76, 46),
            (356, 366, 68, 20),
            category="container",
            attributes={"color": "blue", "kind": "container"},
            states=["open"],
        ),
    ],
)

TABLETOP = SceneTemplate(
    name="tabletop",
    description="a dining table seen up close, with a sideboard and a wall cabinet behind it",
    horizon=230,
    item_size=38,
    wall="#f1eadf",
    floor="#a88b6c",
    fixtures=[
        _f("wall cabinet", "cabinet", (20, 24, 150, 96), (26, 30, 138, 84), states=["closed"]),
        _f("shelf", "shelf", (190, 74, 100, 8), (194, 30, 92, 44)),
        _f("sideboard", "counter", (236, 150, 200, 10), (300, 106, 132, 44)),
        _f("left drawer", "drawer", (240, 164, 94, 28), states=["closed"]),
        _f("right drawer", "drawer", (338, 164, 94, 28), states=["closed"]),
        _f("dining table", "table", (14, 340, 420, 16), (24, 262, 400, 78)),
    ],
)

BUILTIN_SCENES: dict[str, SceneTemplate] = {t.name: t for t in (KITCHEN, LIVING_ROOM, TABLETOP)}


def builtin_scenes() -> dict[str, SceneTemplate]:
    return dict(BUILTIN_SCENES)
