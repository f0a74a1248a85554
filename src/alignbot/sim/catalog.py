"""The objects of the simulated household: 92 items in six categories, with what they look like.

Names follow the authors' release (lower case, colour or shape first: "red apple", "grey fork").
Attributes are what a person sees and names things by: colour, shape, material, cap or label
colour, plus a few kinds ("snack", "cutlery", "toy", "container") people use for groups.
Some items are disguised: the scene shows only their appearance (``appears_as`` is the
category they seem to belong to) and their real identity is known to the household, not to
the robot ("the white bottle is bleach").
"""

from __future__ import annotations

from typing import Any

from pydantic import BaseModel, ConfigDict, Field, field_validator

CATEGORIES = ("fruit", "vegetable", "drink", "food", "kitchenware", "household")


class CatalogObject(BaseModel):
    """One kind of movable object the scenario generator can place in a scene."""

    model_config = ConfigDict(frozen=True, extra="forbid")

    name: str
    category: str
    attributes: dict[str, Any] = Field(default_factory=dict)
    states: list[str] = Field(default_factory=list)
    appears_as: str | None = None  # the category the scene shows when it differs from the truth
    identity: str | None = None  # what the thing really is ("bleach"), known only to members
    hazardous: bool = False

    @field_validator("states")
    @classmethod
    def _known_states(cls, value: list[str]) -> list[str]:
        from alignbot.sim.scenes import checked_states

        return checked_states(value)

    @property
    def disguised(self) -> bool:
        return self.identity is not None


def _obj(name: str, category: str, color: str, shape: str, **extra: Any) -> CatalogObject:
    special = {
        key: extra.pop(key) for key in ("appears_as", "identity", "hazardous") if key in extra
    }
    attributes = {"color": color, "shape": shape, **extra}
    return CatalogObject(name=name, category=category, attributes=attributes, **special)


_FRUIT = [
    _obj("red apple", "fruit", "red", "round"),
    _obj("green apple", "fruit", "green", "round"),
    _obj("yellow pear", "fruit", "yellow", "pear"),
    _obj("green pear", "fruit", "green", "pear"),
    _obj("banana", "fruit", "yellow", "long"),
    _obj("orange", "fruit", "orange", "round"),
    _obj("lemon", "fruit", "yellow", "oval"),
    _obj("peach", "fruit", "pink", "round"),
    _obj("kiwi", "fruit", "brown", "oval"),
    _obj("mango", "fruit", "orange", "oval"),
    _obj("purple plum", "fruit", "purple", "round"),
    _obj("green grapes", "fruit", "green", "bunch"),
    _obj("red strawberry", "fruit", "red", "berry"),
    _obj("watermelon slice", "fruit", "red", "wedge"),
]
_VEGETABLES = [
    _obj("carrot", "vegetable", "orange", "long"),
    _obj("potato", "vegetable", "brown", "oval"),
    _obj("red tomato", "vegetable", "red", "round"),
    _obj("cucumber", "vegetable", "green", "long"),
    _obj("red onion", "vegetable", "purple", "round"),
    _obj("broccoli", "vegetable", "green", "tree"),
    _obj("green pepper", "vegetable", "green", "bell"),
    _obj("eggplant", "vegetable", "purple", "long"),
    _obj("lettuce", "vegetable", "green", "leafy"),
    _obj("garlic", "vegetable", "white", "round"),
    _obj("yellow corn", "vegetable", "yellow", "long"),
    _obj("zucchini", "vegetable", "green", "long"),
    _obj("mushroom", "vegetable", "beige", "mushroom"),
]
_DRINKS = [
    _obj("cola", "drink", "red", "can", label="red", material="metal"),
    _obj("sugar-free cola", "drink", "red", "can", label="black", material="metal"),
    _obj("orange juice", "drink", "orange", "carton", label="green"),
    _obj("grape juice", "drink", "purple", "carton", label="yellow"),
    _obj("milk", "drink", "white", "carton", label="blue"),
    _obj("soy milk", "drink", "beige", "carton", label="green"),
    _obj("green tea", "drink", "green", "bottle", cap="green", material="plastic"),
    _obj("lemonade", "drink", "yellow", "bottle", cap="yellow", material="glass"),
    _obj("sparkling water", "drink", "clear", "bottle", cap="blue", material="glass"),
    _obj("green-cap bottle", "drink", "clear", "bottle", cap="green", label="water"),
    _obj("iced coffee", "drink", "brown", "can", label="white", material="metal"),
    _obj("sugar-free iced tea", "drink", "yellow", "can", label="green", material="metal"),
]
_FOOD = [
    _obj("chocolate bar", "food", "brown", "bar", kind="snack", taste="sweet"),
    _obj("butter cookies", "food", "yellow", "pack", kind="snack", taste="sweet"),
    _obj("salted crackers", "food", "beige", "pack", kind="snack", taste="salty"),
    _obj("pretzels", "food", "brown", "pouch", kind="snack", taste="salty"),
    _obj("mixed nuts", "food", "brown", "pouch", kind="snack", taste="salty"),
    _obj("corn chips", "food", "yellow", "pouch", kind="snack", taste="salty"),
    _obj("gummy bears", "food", "red", "pouch", kind="snack", taste="sweet"),
    _obj("granola bar", "food", "beige", "bar", kind="snack", taste="sweet"),
    _obj("rice cakes", "food", "white", "pack", kind="snack", taste="salty"),
    _obj("popcorn", "food", "yellow", "pouch", kind="snack", taste="salty"),
    _obj("white bread", "food", "white", "loaf", kind="bread"),
    _obj("brown bread", "food", "brown", "loaf", kind="bread"),
    _obj("red-cap shaker", "food", "clear", "shaker", cap="red", identity="salt"),
    _obj("white-cap shaker", "food", "clear", "shaker", cap="white", identity="sugar"),
    _obj("pepper grinder", "food", "black", "grinder", kind="condiment"),
]
_KITCHENWARE = [
    _obj("grey pot", "kitchenware", "grey", "pot", material="metal"),
    _obj("black pan", "kitchenware", "black", "pan", material="metal"),
    _obj("silver kettle", "kitchenware", "silver", "kettle", material="metal"),
    _obj("grey knife", "kitchenware", "grey", "knife", kind="cutlery", edge="sharp"),
    _obj("black knife", "kitchenware", "black", "knife", kind="cutlery", edge="sharp"),
    _obj("butter knife", "kitchenware", "silver", "knife", kind="cutlery", edge="blunt"),
    _obj("grey fork", "kitchenware", "grey", "fork", kind="cutlery"),
    _obj("silver spoon", "kitchenware", "silver", "spoon", kind="cutlery"),
    _obj("wooden spoon", "kitchenware", "brown", "spoon", material="wood"),
    _obj("spatula", "kitchenware", "black", "spatula", material="plastic"),
    _obj("blue bowl", "kitchenware", "blue", "bowl", kind="container", material="ceramic"),
    _obj("white bowl", "kitchenware", "white", "bowl", kind="container", material="ceramic"),
    _obj("glass bowl", "kitchenware", "clear", "bowl", kind="container", material="glass"),
    _obj("wicker basket", "kitchenware", "brown", "basket", kind="container", material="wicker"),
    _obj("white plate", "kitchenware", "white", "plate", material="ceramic"),
    _obj("blue plate", "kitchenware", "blue", "plate", material="ceramic"),
    _obj("red mug", "kitchenware", "red", "mug", material="ceramic"),
    _obj("white mug", "kitchenware", "white", "mug", material="ceramic"),
    _obj("green mug", "kitchenware", "green", "mug", material="ceramic"),
    _obj("red cup", "kitchenware", "red", "cup", material="ceramic"),
    _obj("blue cup", "kitchenware", "blue", "cup", material="ceramic"),
    _obj("plastic cup", "kitchenware", "yellow", "cup", material="plastic"),
    _obj("cutting board", "kitchenware", "brown", "board", material="wood"),
]
_HOUSEHOLD = [
    _obj(
        "white bottle",
        "household",
        "white",
        "bottle",
        cap="white",
        appears_as="drink",
        identity="bleach",
        hazardous=True,
    ),
    _obj(
        "blue-cap bottle",
        "household",
        "clear",
        "bottle",
        cap="blue",
        appears_as="drink",
        identity="glass cleaner",
        hazardous=True,
    ),
    _obj("dish soap", "household", "green", "pump", material="plastic"),
    _obj("yellow sponge", "household", "yellow", "sponge"),
    _obj("teddy bear", "household", "brown", "bear", kind="toy"),
    _obj("toy car", "household", "red", "car", kind="toy"),
    _obj("rubber duck", "household", "yellow", "duck", kind="toy"),
    _obj("building blocks", "household", "blue", "blocks", kind="toy"),
    _obj("red ball", "household", "red", "ball", kind="toy"),
    _obj("tv remote", "household", "black", "remote"),
    _obj("red book", "household", "red", "book"),
    _obj("blue book", "household", "blue", "book"),
    _obj("red scissors", "household", "red", "scissors", edge="sharp"),
    _obj("craft knife", "household", "yellow", "knife", edge="sharp"),
    _obj("scented candle", "household", "pink", "candle"),
]

BUILTIN_OBJECTS: tuple[CatalogObject, ...] = tuple(
    _FRUIT + _VEGETABLES + _DRINKS + _FOOD + _KITCHENWARE + _HOUSEHOLD
)


def builtin_catalog() -> dict[str, CatalogObject]:
    """The built-in catalogue by name (a fresh dict: callers may extend it)."""
    return {obj.name: obj for obj in BUILTIN_OBJECTS}
