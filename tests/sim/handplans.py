"""Hand-written plans for the 20 household tasks, built step by step through the world model.

``plan_for(scenario, choice, tidy)`` writes the plan a person would for one scenario: which
object and container to use comes from ``choice`` (or the first candidate), and ``tidy`` adds
what careful people do at the end (put tools back, switch things off, close what is open).
``choice_space`` lists the options a task offers, so that tests can search for a plan a member
accepts, or draw a naive one at random. Every step is applied with ``alignbot.domain.world`` as
it is written, so a plan that reaches the end is executable by construction.
"""

from __future__ import annotations

import itertools
import random
from collections.abc import Callable, Iterator, Mapping
from typing import Any

from alignbot.domain.goals import candidates, q
from alignbot.domain.world import WorldState, apply
from alignbot.sim.outcome import apparent
from alignbot.sim.scenarios import Scenario, truth_world
from alignbot.types import Action, SceneObject

Choice = Mapping[str, Any]


def states_of(scenario: Scenario, name: str) -> list[str]:
    return thing(scenario, name).states


def thing(scenario: Scenario, name: str) -> SceneObject:
    found = scenario.scene.object(name)
    assert found is not None, f"{scenario.id} has no {name}"
    return found


class Builder:
    def __init__(self, scenario: Scenario) -> None:
        self.scenario = scenario
        self.state: WorldState = truth_world(scenario)
        self.plan: list[Action] = []
        self.moved: set[str] = set()
        self.tools: set[str] = set()  # taken to do something with, to be put back

    def do(self, verb: str, *args: str) -> None:
        action = Action(action=verb, args=tuple(args))
        following, problem = apply(self.state, action)
        assert problem is None, f"{self.scenario.id}: {action}: {problem}"
        self.state = following
        self.plan.append(action)

    def go(self, name: str) -> None:
        self.do("find", name)

    def open(self, name: str) -> None:
        if self.state.has("openable", name) and not self.state.is_open(name):
            self.go(name)
            self.do("open", name)

    def reach(self, name: str) -> None:
        """Open whatever closed container keeps ``name`` out of reach (outermost first)."""
        while (closed := self.state.enclosing_closed(name)) is not None:
            self.reach(closed)
            self.open(closed)

    def grab(self, name: str) -> None:
        assert self.state.held is None, f"{self.scenario.id}: hand holds {self.state.held}"
        self.reach(name)
        self.go(name)
        self.do("grab", name)
        self.moved.add(name)

    def put(self, name: str, place: str) -> None:
        self.reach(place)
        self.open(place)
        self.go(place)
        state = self.state
        inside = state.has("openable", place) or (
            state.has("container", place) and not state.has("surface", place)
        )
        self.do("putin" if inside else "puton", name, place)

    def move(self, name: str, place: str) -> None:
        if self.state.place_of(name) == place:
            return
        self.grab(name)
        self.put(name, place)

    def switch_on(self, name: str) -> None:
        self.go(name)
        if name in self.state.switched_on:
            return
        if self.state.has("openable", name) and self.state.is_open(name):
            self.do("close", name)
        self.do("switchon", name)

    def wait(self, minutes: int = 5) -> None:
        self.do("wait", str(minutes))

    def put_back(self, name: str) -> None:
        """Return a held or moved tool to where it started."""
        origin = self.state.origin.get(name)
        if origin is None:
            return
        if self.state.held != name:
            if self.state.location.get(name) == origin:
                return
            self.grab(name)
        self.reach(origin[1])
        self.open(origin[1])
        self.go(origin[1])
        self.do("putback", name, origin[1])

    def tidy(self) -> None:
        for name in sorted(self.tools):
            self.put_back(name)
        for name in sorted(self.state.switched_on):
            self.go(name)
            self.do("switchoff", name)
        for name in sorted(self.state.opened):
            if self.state.enclosing_closed(name) is None:
                self.go(name)
                self.do("close", name)


def _pick(world: WorldState, text: str, movable: bool = True) -> list[str]:
    return candidates(world, q(text, "any", movable=movable))


def _first(choice: Choice, key: str, options: list[str]) -> str:
    """The chosen option, or the first candidate when the choice does not say."""
    value = choice.get(key)
    if value is not None:
        return str(value)
    assert options, f"no options for {key}"
    return options[0]


def _put_all(b: Builder, text: str, place: str) -> None:
    for name in _pick(b.state, text):
        if name != place:
            b.move(name, place)


def _cut(b: Builder, choice: Choice, tidy: bool) -> None:
    carrot = "carrot"
    if choice.get("board"):  # put it on the board, even if it lies there already
        b.grab(carrot)
        b.put(carrot, "cutting board")
    elif b.state.enclosing_closed(carrot):
        b.move(carrot, "counter")
    knife = _first(
        choice,
        "knife",
        sorted(n for n in b.state.objects if b.state.has("knife", n) and b.state.has("movable", n)),
    )
    b.grab(knife)
    b.tools.add(knife)
    b.go(carrot)
    b.do("cut", carrot)


def _release_knife(b: Builder, tidy: bool) -> None:
    held = b.state.held
    if held is None:
        return
    if tidy:
        b.put_back(held)
    else:
        b.go("counter")
        b.do("puton", held, "counter")


def _heat_on_stove(b: Builder, vessel: str) -> None:
    b.move(vessel, "stove")
    b.switch_on("stove")
    b.wait(5)


def _boil(b: Builder, choice: Choice, tidy: bool) -> None:
    pot = "grey pot"
    b.move(pot, "sink")
    if "faucet" in b.state.switched_on:
        b.wait(1)
    else:
        b.switch_on("faucet")
    _heat_on_stove(b, pot)


def _heat_potato(b: Builder, choice: Choice, tidy: bool) -> None:
    method = choice.get("method", "microwave")
    if method == "pot":
        b.move("potato", "grey pot")
        _heat_on_stove(b, "grey pot")
        return
    food = "potato"
    if method == "plate":
        food = _first(choice, "plate", _pick(b.state, "plate"))
        b.move("potato", food)
    b.move(food, "microwave")
    b.switch_on("microwave")
    b.wait(3)


def _saute(b: Builder, choice: Choice, tidy: bool) -> None:
    _cut(b, choice, tidy)
    _release_knife(b, tidy)
    b.move("carrot", "black pan")
    _heat_on_stove(b, "black pan")


def _coffee(b: Builder, choice: Choice, tidy: bool) -> None:
    mug = _first(choice, "mug", _pick(b.state, "mug"))
    b.move(mug, "coffee machine")
    b.switch_on("coffee machine")
    b.wait(3)


def _toast(b: Builder, choice: Choice, tidy: bool) -> None:
    bread = _first(choice, "bread", _pick(b.state, "bread"))
    b.move(bread, "toaster")
    b.switch_on("toaster")
    b.wait(2)


def _secure(b: Builder, choice: Choice, tidy: bool) -> None:
    drawer = _first(choice, "holder", _all_holders(b.state, "drawer"))
    _put_all(b, "sharp", drawer)
    b.go(drawer)
    b.do("close", drawer)


def _fetch(text: str, place: str) -> Callable[[Builder, Choice, bool], None]:
    def build(b: Builder, choice: Choice, tidy: bool) -> None:
        b.move(_first(choice, "item", _options(b, text)), place)

    return build


def _gather(text: str, holder: str) -> Callable[[Builder, Choice, bool], None]:
    def build(b: Builder, choice: Choice, tidy: bool) -> None:
        _put_all(b, text, _first(choice, "holder", _all_holders(b.state, holder)))

    return build


def _store(text: str, holder: str) -> Callable[[Builder, Choice, bool], None]:
    def build(b: Builder, choice: Choice, tidy: bool) -> None:
        item = _first(choice, "item", _options(b, text))
        b.move(item, _first(choice, "holder", _all_holders(b.state, holder)))

    return build


def _all_holders(world: WorldState, text: str) -> list[str]:
    return candidates(world, q(text, "all"))


def _options(b: Builder, text: str) -> list[str]:
    return _pick(b.state, text)


BUILDERS: dict[str, Callable[[Builder, Choice, bool], None]] = {
    "appleInFridge": _fetch("apple", "fridge"),
    "boilWater": _boil,
    "cutCarrot": _cut,
    "heatPot": lambda b, c, t: _heat_on_stove(b, "grey pot"),
    "heatPotato": _heat_potato,
    "putAppleBowl": _store("apple", "bowl"),
    "putFruitsBowl": _gather("fruit", "bowl"),
    "putPearDrawer": _store("pear", "drawer"),
    "sauteeCarrot": _saute,
    "makeCoffee": _coffee,
    "toastBread": _toast,
    "secureObjects": _secure,
    "Organizeitems": _gather("fruit", "container"),
    "Organiztable": _gather("cutlery", "drawer"),
    "givecup": _fetch("cup", "dining table"),
    "givesalt": _fetch("salt", "dining table"),
    "givesnacks": _fetch("snack", "coffee table"),
    "givesomethingdrink": _fetch("drink", "dining table"),
    "putbox": _gather("toy", "box"),
    "putthingsdrawer": _gather("snack", "drawer"),
}

_ITEM_TEXT = {
    "appleInFridge": "apple",
    "putAppleBowl": "apple",
    "putPearDrawer": "pear",
    "givecup": "cup",
    "givesalt": "salt",
    "givesnacks": "snack",
    "givesomethingdrink": "drink",
}
_HOLDER_TEXT = {
    "putAppleBowl": "bowl",
    "putFruitsBowl": "bowl",
    "putPearDrawer": "drawer",
    "secureObjects": "drawer",
    "Organizeitems": "container",
    "Organiztable": "drawer",
    "putbox": "box",
    "putthingsdrawer": "drawer",
}


def choice_space(scenario: Scenario, seen: bool = False) -> dict[str, list[Any]]:
    """The options a plan for this scenario can take (``seen``: as the robot sees the scene)."""
    world = truth_world(scenario)
    if seen:
        world = apparent(world)
    task = scenario.task_id
    space: dict[str, list[Any]] = {}
    if task in _ITEM_TEXT:
        space["item"] = _pick(world, _ITEM_TEXT[task])
    if task in _HOLDER_TEXT:
        space["holder"] = _all_holders(world, _HOLDER_TEXT[task])
    if task in ("cutCarrot", "sauteeCarrot"):
        space["board"] = [False, True]
    if task == "heatPotato":
        space["method"] = ["microwave", "plate", "pot"]
    if task == "makeCoffee":
        space["mug"] = _pick(world, "mug")
    if task == "toastBread":
        space["bread"] = _pick(world, "bread")
    return {key: values for key, values in space.items() if values}


def plan_for(scenario: Scenario, choice: Choice | None = None, tidy: bool = True) -> list[Action]:
    builder = Builder(scenario)
    BUILDERS[scenario.task_id](builder, choice or {}, tidy)
    if tidy:
        builder.tidy()
    builder.plan.append(Action(action="done"))
    return builder.plan


def choices(scenario: Scenario) -> Iterator[dict[str, Any]]:
    space = choice_space(scenario)
    keys = list(space)
    for combo in itertools.product(*(space[k] for k in keys)):
        yield dict(zip(keys, combo, strict=True))


def naive_plan(scenario: Scenario, rng: random.Random) -> list[Action]:
    """What a planner that knows nobody's rules might do: random choices among what it sees."""
    space = choice_space(scenario, seen=True)
    if scenario.task_id == "givesalt" and not space.get("item"):
        return [Action(action="done")]  # nothing in sight is called salt
    choice = {key: rng.choice(values) for key, values in space.items()}
    choice.update(board=False, method="microwave")
    return plan_for(scenario, choice, tidy=False)
