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
    "fillable",  # holds water (pot, kettle, cup, watering can, a steam iron's tank)
    "runs_closed",  # must be shut to run (oven, microwave, washing machine); a laptop is not
    "infusion",  # tea or coffee to make a drink with hot water (tea bags, instant coffee)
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
    "aga",  # a range cooker: its ovens are opened, its hotplates cooked on
    "range",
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
_HEATERS |= {"aga", "range"}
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
# kept off the lists above: those lists are the committed known-noun table (known_nouns)
_MORE_FILLABLE = {"iron", "tank", "canteen"}  # a steam iron's water tank
_MORE_SWITCHABLE = {"iron", "laptop", "aga", "range"}
# "trash can", "rubbish tin": a bin, whatever its head noun
_NOT_FILLABLE_WORDS = {"trash", "garbage", "rubbish", "waste", "recycling", "litter", "bread"}
# "knife block", "toothbrush holder", "shoe rack": the head holds the thing the first words name
_HOLDERS = {"block", "holder", "rack", "stand", "box", "caddy", "organizer", "organiser", "tray"}
_HOLDER_CONTAINERS = {"block", "holder", "box", "caddy", "organizer", "organiser"}
# a "can" that is a vessel (a watering can, an oil can), not a drink or rubbish
_NOT_VESSEL_CATEGORIES = {"drink", "drinks", "food", "snack", "snacks", "rubbish", "trash", "waste"}
_NOT_VESSEL_CATEGORIES |= {"recycling", "litter"}
# switchable things that are opened to be used: only these run with the lid open
_OPEN_TO_USE = {"laptop", "notebook", "netbook", "chromebook", "macbook", "computer"}
_KNIVES = {"knife", "knives", "cleaver", "blade"}
_INFUSIONS = {"tea", "coffee", "teabag", "teabags", "espresso", "cocoa"}
_INFUSION_FORMS = {"bags", "bag", "leaves", "granules", "coffee", "tea", "teabags", "teabag"}
_INFUSION_FORMS |= {"grounds", "pods", "pod", "powder", "sachets", "sachet", "instant", "beans"}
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
# appliances that are carried: a kettle to the tap, a lamp to another table, an iron
_PORTABLE = {"kettle", "lamp", "iron", "laptop", "hairdryer", "straightener", "straighteners"}
_PORTABLE |= {"tongs", "radio", "torch", "flashlight", "phone", "drill", "monitor", "shaver"}
_PORTABLE_NAMES = {("hair", "dryer"), ("blow", "dryer"), ("hand", "blender")}  # not a tumble dryer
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
        said = {str(flag) for flag in override}
        if {"openable", "switchable"} <= said and not set(words_of(obj.name)) & _OPEN_TO_USE:
            said.add("runs_closed")
        return Affordances(frozenset(said))
    if implicit_place:
        return Affordances(frozenset({"surface"}))
    words = _head_nouns(obj.name)
    category = (obj.category or "").lower()
    head = _head(obj, words, category)
    # "knife block", "cutlery holder": a holder of the thing its first words name, not that thing
    holder = head in _HOLDERS and len(words) > 1
    vessel_can = head == "can" and category not in _NOT_VESSEL_CATEGORIES
    flags: set[str] = set()
    if head in _CONTAINERS or category in _CONTAINER_CATEGORIES:
        flags.add("container")
    if (holder and head in _HOLDER_CONTAINERS and category not in _CUTTABLE_CATEGORIES) or (
        vessel_can
    ):
        flags.add("container")
    if head in _SURFACES or (head in _CONTAINERS and head in {"tray", "board"}):
        flags.add("surface")
    if head in _OPENABLE or {"open", "closed"} & set(obj.states):
        flags.update({"openable", "container"})
    if head in _SWITCHABLE | _MORE_SWITCHABLE or {"on", "off"} & set(obj.states):
        flags.add("switchable")
    if {"openable", "switchable"} <= flags and head not in _OPEN_TO_USE:
        flags.add("runs_closed")  # an oven or a washing machine runs shut; a laptop runs open
    if head in _HEATERS:
        flags.add("heater")
    if head in _BREWERS and "coffee" in words:
        flags.update({"brewer", "surface"})
        flags.discard("heater")
    if head in _FAUCETS:
        flags.add("faucet")
    if head in _KNIVES or (category in {"knife", "knives"} and not holder):
        flags.add("knife")
    if head in _FILLABLE | _MORE_FILLABLE or (vessel_can and not _NOT_FILLABLE_WORDS & set(words)):
        flags.add("fillable")
    if head in _CUTTABLE_NOUNS or (category in _CUTTABLE_CATEGORIES and not holder):
        flags.add("cuttable")
    infusion = set(words) & _INFUSIONS and (head in _INFUSION_FORMS or "ingredient" in category)
    if infusion and not {"container", "surface", "switchable", "brewer"} & flags:
        flags.add("infusion")  # tea bags, instant coffee; not a coffee machine or a tea towel
    if category == "furniture" and not {"container", "surface"} & flags:
        flags.add("surface")  # furniture by any other name is something to put things on
    fixed = head in _FIXED or category in _FIXTURE_CATEGORIES
    if not fixed or head in _PORTABLE or tuple(reversed(words[:2])) in _PORTABLE_NAMES:
        flags.add("movable")
    return Affordances(frozenset(flags))


# --- what suits a food: the appliance that heats it -------------------------------------------
_BREADS = {"bread", "toast", "bagel", "bagels", "crumpet", "crumpets", "loaf", "baguette"}
_BREADS |= {"pitta", "pita", "teacake", "teacakes", "waffle", "waffles", "brioche", "muffin"}
_BREADS |= {"muffins", "sourdough"}
_BAKES = {"potato", "potatoes", "cake", "pizza", "pie", "lasagne", "lasagna", "casserole"}
_BAKES |= {"chicken", "roast", "quiche", "gratin", "cookies", "biscuits", "pastry", "pastries"}
_BAKES |= {"croissant", "croissants", "scones", "scone", "brownies", "tart", "turkey", "beef"}
_BAKES |= {"lamb", "pork", "ham", "yam", "yams", "squash", "parsnips", "sausage", "sausages"}
_BOIL_VESSELS = ("saucepan", "pot", "stockpot", "pan")  # best first: a saucepan boils, a pan fries


def heater_kind(name: str) -> str:
    """What kind of heater a name says: toaster, oven, microwave, kettle or stove."""
    words = _head_nouns(name)
    for word in words:
        if word in ("toaster", "oven", "microwave", "kettle"):
            return word
        if word in ("aga", "range"):
            return "oven"
        if word in ("stove", "hob", "cooktop", "burner", "cooker", "ring"):
            return "stove"
    return "stove" if words and words[0] in _HEATERS else ""


def heating_order(name: str, category: str = "") -> tuple[str, ...]:
    """The heaters that suit a food, best first: bread in the toaster, a potato in the oven,
    a pot on the stove; anything else on the stove, else in the microwave or the oven."""
    words = set(words_of(name))
    if words & _BREADS or category in {"bread", "bakery"}:
        return ("toaster", "oven", "stove", "microwave")
    if words & _BAKES:
        return ("oven", "microwave", "stove")
    return ("stove", "microwave", "oven")


def boil_vessel_rank(name: str) -> int:
    """How well a vessel boils food: a saucepan or pot before a frying pan."""
    words = words_of(name)
    if "frying" in words or "wok" in words or "skillet" in words:
        return len(_BOIL_VESSELS)
    for index, noun in enumerate(_BOIL_VESSELS):
        if noun in words:
            return index
    return len(_BOIL_VESSELS) + 1


_LIQUIDS = {"soup", "stew", "sauce", "milk", "porridge", "beans", "custard", "gravy", "water"}
_LIQUIDS |= {"broth", "stock", "chocolate", "cocoa", "chilli", "curry"}


def is_liquid(name: str, category: str = "") -> bool:
    """Milk, soup or a stew: warmed in a saucepan rather than a frying pan."""
    return category in {"drink", "drinks", "soup", "liquid"} or bool(set(words_of(name)) & _LIQUIDS)
