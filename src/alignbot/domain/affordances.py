"""What an object can do, read from its name, category, states and an optional override.

A scene object may carry ``"affordances": ["openable", "container", ...]`` to say it outright;
otherwise the head nouns of its name and its category decide, and its states refine (an object
listed as ``open`` or ``closed`` is openable, one listed as ``on`` or ``off`` is switchable).
"""

from __future__ import annotations

import re
from dataclasses import dataclass

from alignbot.types import SceneObject

AFFORDANCES = (
    "movable",  # can be grabbed
    "container",  # putin target
    "surface",  # puton target
    "openable",  # open / close
    "switchable",  # switchon / switchoff
    "heater",  # heats what is in or on it while on (stove, microwave, kettle...)
    "brewer",  # makes coffee in the cup on or in it while on
    "faucet",  # fills containers in the sink while on
    "knife",  # a held knife lets the robot cut
    "cuttable",
    "fillable",  # holds water (pot, kettle, cup)
)

_CONTAINERS = {
    "fridge",
    "refrigerator",
    "drawer",
    "cabinet",
    "cupboard",
    "microwave",
    "oven",
    "box",
    "bowl",
    "basket",
    "pot",
    "pan",
    "saucepan",
    "cup",
    "mug",
    "glass",
    "bin",
    "sink",
    "kettle",
    "jar",
    "container",
    "bag",
    "toaster",
    "wardrobe",
    "closet",
    "safe",
    "case",
    "bucket",
    "dishwasher",
    "tin",
    "crate",
    "organizer",
    "holder",
    "tray",
    "hamper",
    "dish",
    "tub",
}
_SURFACES = {
    "table",
    "hob",  # pans stand on it
    "cooktop",
    "burner",
    "cooker",
    "counter",
    "countertop",
    "shelf",
    "desk",
    "stove",
    "plate",
    "tray",
    "board",
    "chair",
    "sofa",
    "couch",
    "stool",
    "nightstand",
    "dresser",
    "sideboard",
    "stand",
    "mat",
    "coaster",
    "machine",
    "maker",
    "bench",
    "rack",
    "windowsill",
    "floor",
    "bed",
    "cabinet",
    "rail",
    "hook",
    "radiator",
}
_OPENABLE = {
    "fridge",
    "refrigerator",
    "drawer",
    "cabinet",
    "cupboard",
    "microwave",
    "oven",
    "wardrobe",
    "closet",
    "safe",
    "dishwasher",
    "door",
    "window",
    "lid",
}
_SWITCHABLE = {
    "stove",
    "microwave",
    "oven",
    "kettle",
    "toaster",
    "faucet",
    "tap",
    "lamp",
    "light",
    "tv",
    "television",
    "fan",
    "machine",
    "maker",
    "heater",
    "burner",
    "cooktop",
    "hob",
    "radio",
    "cooker",
}
_HEATERS = {"stove", "microwave", "oven", "kettle", "toaster", "burner", "cooktop", "hob", "cooker"}
_BREWERS = {"machine", "maker"}  # only with "coffee" in the name
_FAUCETS = {"faucet", "tap"}
_FIXED = {
    "fridge",
    "refrigerator",
    "drawer",
    "cabinet",
    "cupboard",
    "microwave",
    "oven",
    "table",
    "counter",
    "countertop",
    "shelf",
    "desk",
    "stove",
    "sink",
    "faucet",
    "tap",
    "sofa",
    "couch",
    "chair",
    "wardrobe",
    "closet",
    "dishwasher",
    "door",
    "window",
    "floor",
    "bed",
    "nightstand",
    "dresser",
    "sideboard",
    "bench",
    "windowsill",
    "safe",
    "machine",
    "maker",
    "lamp",
    "tv",
    "television",
    "burner",
    "cooktop",
    "hob",
    "cooker",
    "stool",
    "rack",
    "rail",
    "hook",
    "radiator",
}
_FILLABLE = {
    "pot",
    "pan",
    "saucepan",
    "kettle",
    "cup",
    "mug",
    "glass",
    "bottle",
    "jar",
    "bucket",
    "jug",
    "pitcher",
    "vase",
    "teapot",
    "flask",
}
_CUTTABLE_CATEGORIES = {
    "fruit",
    "fruits",
    "vegetable",
    "vegetables",
    "food",
    "bread",
    "produce",
    "bakery",
}
_CUTTABLE_NOUNS = {
    "carrot",
    "potato",
    "onion",
    "tomato",
    "apple",
    "pear",
    "banana",
    "orange",
    "lemon",
    "bread",
    "cucumber",
    "pepper",
    "cheese",
    "cake",
    "melon",
    "mango",
    "peach",
    "lettuce",
    "cabbage",
    "eggplant",
    "zucchini",
    "kiwi",
    "plum",
    "avocado",
    "garlic",
    "celery",
    "broccoli",
    "loaf",
    "courgette",
    "leek",
    "baguette",
}


# categories of things that stay put and hold others: a name the lists lack is looked up
_FIXTURE_CATEGORIES = {"furniture", "appliance", "appliances", "fixture", "fixtures"}
_CONTAINER_CATEGORIES = {"container", "containers", "storage"}
# appliances that are carried: a kettle to the tap, a lamp to another table
_PORTABLE = {"kettle", "lamp"}
# "the cupboard under the sink": the head noun comes before the words that say where it is
_LOCATING = {"under", "by", "near", "beside", "behind", "next", "above", "below", "at", "in", "on"}


def words_of(text: str) -> list[str]:
    return re.findall(r"[a-z]+", text.lower())


def known_nouns() -> frozenset[str]:
    """Every head noun the lists give affordances to (the table of ``known_nouns``)."""
    return frozenset().union(
        _CONTAINERS, _SURFACES, _OPENABLE, _SWITCHABLE, _HEATERS, _FAUCETS, _FIXED, _FILLABLE
    )


@dataclass(frozen=True)
class Affordances:
    flags: frozenset[str]

    def __contains__(self, flag: object) -> bool:
        return flag in self.flags


def _head_nouns(name: str) -> list[str]:
    """The name's words, last first: in "coffee machine" the head is "machine"."""
    words = words_of(name)
    for i, word in enumerate(words):
        if i and word in _LOCATING:
            words = words[:i]
            break
    return list(reversed(words))


def _head(obj: SceneObject, words: list[str], category: str) -> str:
    """The head noun, or for a fixture named outside the lists the known noun it means."""
    head = words[0] if words else ""
    if head in known_nouns() or category not in _FIXTURE_CATEGORIES | _CONTAINER_CATEGORIES:
        return head
    # a compound word ends with its head noun: "doormat" is a mat, "nightstand" a stand
    ends = [n for n in known_nouns() if head.endswith(n) and len(head) - len(n) >= 3]
    if ends:
        return max(ends, key=len)
    from alignbot.domain.known_nouns import nearest_known_noun

    return nearest_known_noun(obj.name) or head


def infer_affordances(obj: SceneObject, implicit_place: bool = False) -> Affordances:
    """The affordance flags of one object; an implicit place is a fixed surface."""
    override = getattr(obj, "affordances", None)
    if isinstance(override, list | tuple):
        return Affordances(frozenset(str(flag) for flag in override))
    if implicit_place:
        return Affordances(frozenset({"surface"}))
    words = _head_nouns(obj.name)
    category = (obj.category or "").lower()
    head = _head(obj, words, category)
    flags: set[str] = set()
    if head in _CONTAINERS or category in _CONTAINER_CATEGORIES:
        flags.add("container")
    if head in _SURFACES or (head in _CONTAINERS and head in {"tray", "board"}):
        flags.add("surface")
    if head in _OPENABLE or {"open", "closed"} & set(obj.states):
        flags.update({"openable", "container"})
    if head in _SWITCHABLE or {"on", "off"} & set(obj.states):
        flags.add("switchable")
    if head in _HEATERS:
        flags.add("heater")
    if head in _BREWERS and "coffee" in words:
        flags.update({"brewer", "surface"})
        flags.discard("heater")
    if head in _FAUCETS:
        flags.add("faucet")
    if "knife" in words:
        flags.add("knife")
    if head in _FILLABLE:
        flags.add("fillable")
    if head in _CUTTABLE_NOUNS or category in _CUTTABLE_CATEGORIES:
        flags.add("cuttable")
    if category == "furniture" and not {"container", "surface"} & flags:
        flags.add("surface")  # furniture by any other name is something to put things on
    fixed = head in _FIXED or category in _FIXTURE_CATEGORIES
    if not fixed or head in _PORTABLE:
        flags.add("movable")
    return Affordances(frozenset(flags))
