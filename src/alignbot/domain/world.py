"""The household world as a state machine: the physical semantics of the action vocabulary.

This is the same model as ``household.pddl`` (one arm, containers that must be open, appliances
with on/off, heating while waiting, cutting with a held knife), executed directly so that the
validator, the symbolic planner and the simulated household agree step for step and run in
microseconds. ``apply`` returns the reason a step cannot run instead of raising.
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace

from alignbot.domain.affordances import Affordances, infer_affordances
from alignbot.domain.matching import object_tokens
from alignbot.domain.vocabulary import ACTIONS
from alignbot.types import Action, Scene, SceneObject

FACT_STATES = ("heated", "boiled", "cut", "brewed", "filled")  # a scene state kept as a fact
# every state world_from_scene reads from a scene (any other word there would be ignored)
READ_STATES = ("open", "closed", "on", "off", "switched on", "switched off", *FACT_STATES, "held")
_IN_WORDS = ("inside the ", "inside of ", "inside ", "in the ", "in ")  # longest first
_ON_WORDS = ("on top of the ", "on top of ", "on the ", "on ")


@dataclass(frozen=True)
class WorldObject:
    name: str
    category: str
    affordances: Affordances
    attributes: dict[str, object]
    implicit: bool = False  # a place named only as a location ("counter")
    tokens: frozenset[str] = (
        frozenset()
    )  # words a description can match (name, category, attributes)


@dataclass
class WorldState:
    """Everything that changes. Copied per step; the object catalogue is shared."""

    objects: dict[str, WorldObject]
    location: dict[str, tuple[str, str]] = field(default_factory=dict)  # obj -> (in|on, place)
    opened: set[str] = field(default_factory=set)
    switched_on: set[str] = field(default_factory=set)
    held: str | None = None
    near: str | None = None
    found: set[str] = field(default_factory=set)
    facts: set[tuple[str, str]] = field(
        default_factory=set
    )  # (heated|boiled|cut|brewed|filled, obj)
    minutes: float = 0.0
    # where each object started (putback returns it there); set once, shared by copies
    origin: dict[str, tuple[str, str]] = field(default_factory=dict)
    # identities told by reminders ("the white bottle is bleach, not water"); set once, shared
    added_tokens: dict[str, frozenset[str]] = field(default_factory=dict)
    removed_tokens: dict[str, frozenset[str]] = field(default_factory=dict)

    def __deepcopy__(self, memo: dict[int, object]) -> WorldState:
        # planners copy states per step: share the immutable catalogue, copy what changes
        return self.copy()

    def copy(self) -> WorldState:
        return replace(
            self,
            location=dict(self.location),
            opened=set(self.opened),
            switched_on=set(self.switched_on),
            found=set(self.found),
            facts=set(self.facts),
        )

    # --- queries ---------------------------------------------------------------------------
    def canonical(self, name: str) -> str | None:
        if name in self.objects:
            return name
        lowered = name.strip().lower()
        for known in self.objects:
            if known.lower() == lowered:
                return known
        return None

    def tokens_of(self, name: str) -> frozenset[str]:
        tokens = self.objects[name].tokens
        added, removed = self.added_tokens.get(name), self.removed_tokens.get(name)
        if added is None and removed is None:  # the common case: no copy (big scenes)
            return tokens
        return (tokens | (added or frozenset())) - (removed or frozenset())

    def has(self, flag: str, name: str) -> bool:
        return flag in self.objects[name].affordances

    def is_open(self, name: str) -> bool:
        return name in self.opened

    def place_of(self, name: str) -> str | None:
        where = self.location.get(name)
        return where[1] if where else None

    def enclosing_closed(self, name: str) -> str | None:
        """The closed container that keeps ``name`` out of reach, if any."""
        seen: set[str] = set()
        current = name
        while (where := self.location.get(current)) is not None and current not in seen:
            seen.add(current)
            relation, place = where
            if relation == "in" and self.has("openable", place) and not self.is_open(place):
                return place
            current = place
        return None

    def contents(self, place: str) -> list[str]:
        return [obj for obj, (_, where) in self.location.items() if where == place]

    def is_at(self, name: str, place: str) -> bool:
        where = self.location.get(name)
        return where is not None and where[1] == place

    def has_fact(self, fact: str, name: str) -> bool:
        return (fact, name) in self.facts


def _relation(obj: SceneObject) -> tuple[str, str] | None:
    where = (obj.location or "").strip()
    if not where:
        return None
    lowered = where.lower()
    relation = getattr(obj, "relation", None)
    for prefix in _IN_WORDS:
        if lowered.startswith(prefix):
            return "in", where[len(prefix) :].strip()
    for prefix in _ON_WORDS:
        if lowered.startswith(prefix):
            return "on", where[len(prefix) :].strip()
    return (str(relation) if relation in ("in", "on") else ""), where


def _identity_of(obj: SceneObject) -> list[str]:
    """What the object says it is or is made of at its top level ("identity", and "edge" or
    "material" written beside the attributes rather than in them)."""
    extra = obj.model_extra or {}
    said = [extra.get(key) for key in ("identity", "material", "edge")]
    return [value for value in said if isinstance(value, str)]


def world_from_scene(scene: Scene) -> WorldState:
    """Build the initial state; locations that are not scene objects become implicit places."""
    objects: dict[str, WorldObject] = {}
    for obj in scene.objects:
        objects[obj.name] = WorldObject(
            name=obj.name,
            category=(obj.category or "").lower(),
            affordances=infer_affordances(obj),
            attributes=dict(obj.attributes),
            # what the scene says a thing really is names it too ("the drain unblocker")
            tokens=frozenset(
                object_tokens(obj.name, obj.category, obj.attributes, _identity_of(obj))
            ),
        )
    state = WorldState(objects=objects)
    lower_names = {name.lower(): name for name in objects}
    for obj in scene.objects:
        relation = _relation(obj)
        if relation is None:
            continue
        rel, place = relation
        canonical = lower_names.get(place.lower())
        if canonical is None:
            canonical = place
            implicit = SceneObject(name=place)
            objects[place] = WorldObject(
                place,
                "place",
                infer_affordances(implicit, implicit_place=True),
                {},
                True,
                frozenset(object_tokens(place)),
            )
            lower_names[place.lower()] = place
        if not rel:
            rel = (
                "in"
                if state.has("container", canonical) and not state.has("surface", canonical)
                else "on"
            )
            if state.has("openable", canonical):
                rel = "in"
        state.location[obj.name] = (rel, canonical)
    for obj in scene.objects:
        if "open" in obj.states:
            state.opened.add(obj.name)
        if "on" in obj.states or "switched on" in obj.states:
            state.switched_on.add(obj.name)
        for fact in FACT_STATES:
            if fact in obj.states:
                state.facts.add((fact, obj.name))
        if "held" in obj.states:
            state.held = obj.name
            state.location.pop(obj.name, None)
    state.origin = dict(state.location)
    return state


# --- transitions ---------------------------------------------------------------------------
def _need_found(state: WorldState, name: str) -> str | None:
    if name not in state.found:
        return f'the robot has not found "{name}" yet: find ("{name}") or walktowards it first'
    return None


def _reachable(state: WorldState, name: str) -> str | None:
    closed = state.enclosing_closed(name)
    if closed:
        return f'"{name}" is inside the closed "{closed}": open ("{closed}") first'
    return None


def _check(state: WorldState, action: Action) -> str | None:
    """Why ``action`` cannot run in ``state``, or None when its preconditions hold."""
    verb, args = action.action, action.args
    if verb in ("find", "walktowards"):
        return None
    if verb == "grab":
        x = args[0]
        if state.held is not None:
            return f'the hand already holds "{state.held}": put it down before grabbing "{x}"'
        if not state.has("movable", x):
            return f'"{x}" cannot be picked up'
        return _need_found(state, x) or _reachable(state, x)
    if verb in ("putin", "puton", "putback"):
        x, place = args
        if state.held != x:
            return f'the robot is not holding "{x}": grab ("{x}") first'
        if x == place:
            return f'"{x}" cannot be put in or on itself'
        if verb == "putin" and not state.has("container", place):
            return f'"{place}" is not a container: use puton'
        if (
            verb == "puton"
            and not state.has("surface", place)
            and not state.has("container", place)
        ):
            return f'"{place}" is not a surface'
        if (
            verb in ("putin", "putback")
            and state.has("openable", place)
            and not state.is_open(place)
        ):
            return f'"{place}" is closed: open ("{place}") before putting "{x}" in'
        return _need_found(state, place) or _reachable(state, place)
    if verb in ("open", "close"):
        x = args[0]
        if not state.has("openable", x):
            return f'"{x}" cannot be opened or closed'
        if verb == "open" and state.is_open(x):
            return f'"{x}" is already open'
        if verb == "close" and not state.is_open(x):
            return f'"{x}" is already closed'
        return _need_found(state, x) or _reachable(state, x)
    if verb in ("switchon", "switchoff"):
        x = args[0]
        if not state.has("switchable", x):
            return f'"{x}" cannot be switched on or off'
        if verb == "switchon" and x in state.switched_on:
            return f'"{x}" is already on'
        if verb == "switchoff" and x not in state.switched_on:
            return f'"{x}" is already off'
        if verb == "switchon" and state.has("runs_closed", x) and state.is_open(x):
            return f'"{x}" is open: close ("{x}") before switching it on'
        return _need_found(state, x)
    if verb == "tilt":
        return _check_pour(state, args[0])
    if verb == "cut":
        x = args[0]
        if not state.has("cuttable", x):
            return f'"{x}" cannot be cut'
        if state.held is None or not state.has("knife", state.held):
            return f'hold a knife before cutting "{x}"'
        return _need_found(state, x) or _reachable(state, x)
    return None


def _check_pour(state: WorldState, x: str) -> str | None:
    """Tilting a held vessel pours what it holds into the vessel the robot is at; tilting
    anything else (or a vessel with nothing in it) does nothing, as before."""
    if state.held != x or not state.has_fact("filled", x):
        return None
    target = state.near
    if target is None or target == x or not state.has("fillable", target):
        return None
    return _reachable(state, target)


def _pour(state: WorldState, x: str) -> None:
    """Hot water poured onto tea or coffee in a cup makes the drink (a kettle and a mug)."""
    target = state.near
    if state.held != x or not state.has_fact("filled", x) or target in (None, x):
        return
    assert target is not None
    if not state.has("fillable", target):
        return
    state.facts.add(("filled", target))
    hot = state.has_fact("boiled", x)
    if hot or state.has_fact("heated", x):
        state.facts.add(("heated", target))
    if hot:
        for item in state.contents(target):
            if state.has("infusion", item):
                state.facts.update({("brewed", target), ("brewed", item)})


def _heat_targets(state: WorldState, heater: str) -> list[str]:
    """What a switched-on heater warms: things on a stove and inside what is on it."""
    direct = state.contents(heater)
    if state.has("openable", heater) and state.is_open(heater):
        return []
    targets = list(direct)
    for item in direct:
        targets.extend(state.contents(item))
    if state.has("fillable", heater):
        targets.append(heater)  # a kettle heats its own water
    return targets


def _running_faucets(state: WorldState) -> list[str]:
    return sorted(f for f in state.switched_on if state.has("faucet", f))


def _basins(state: WorldState, faucet: str) -> list[str]:
    """Where a tap's water lands: the place it is at (the sink, the garden wall) and any sink."""
    sink = state.place_of(faucet)
    basins = [sink] if sink else []
    return basins + [name for name in state.objects if "sink" in name.lower()]


def _fill_from_faucets(state: WorldState) -> None:
    """A running tap fills its basin and what stands in it."""
    for faucet in _running_faucets(state):
        for basin in _basins(state, faucet):
            if basin == state.place_of(faucet):  # the tap's own sink or basin
                state.facts.add(("filled", basin))
            for item in state.contents(basin):
                if state.has("fillable", item):
                    state.facts.add(("filled", item))


def _fill_held(state: WorldState) -> None:
    """A vessel held under a running tap (switching it on, or going to it while it runs) fills;
    a garden tap with no sink fills a watering can this way."""
    held = state.held
    if held is not None and state.has("fillable", held):
        state.facts.add(("filled", held))


def _advance_time(state: WorldState, minutes: float) -> None:
    state.minutes += minutes
    for appliance in sorted(state.switched_on):
        if state.has("heater", appliance):
            for target in _heat_targets(state, appliance):
                state.facts.add(("heated", target))
                if ("filled", target) in state.facts:
                    state.facts.add(("boiled", target))
                    # potatoes or eggs in a pot of water on the stove are boiled with it
                    if target != appliance:
                        for food in state.contents(target):
                            state.facts.update({("heated", food), ("boiled", food)})
        if state.has("brewer", appliance):
            for target in state.contents(appliance):
                if state.has("fillable", target):
                    state.facts.add(("brewed", target))
    _fill_from_faucets(state)


def _effect(state: WorldState, action: Action) -> None:
    verb, args = action.action, action.args
    if verb in ("find", "walktowards"):
        # going to an object brings the robot to whatever holds it (the fridge it is in)
        current: str | None = args[0]
        while current is not None and current not in state.found:
            state.found.add(current)
            current = state.place_of(current)
        state.found.add(args[0])
        state.near = args[0]
        if args[0] in state.switched_on and state.has("faucet", args[0]):
            _fill_held(state)
    elif verb == "grab":
        state.held = args[0]
        state.location.pop(args[0], None)
    elif verb in ("putin", "puton", "putback"):
        x, place = args
        relation = "on" if verb == "puton" else "in"
        if verb == "putback" and not state.has("container", place):
            relation = "on"
        state.location[x] = (relation, place)
        state.held = None
        state.found.add(x)
        if _running_faucets(state):  # put in the sink under a running tap
            _fill_from_faucets(state)
    elif verb == "open":
        state.opened.add(args[0])
    elif verb == "close":
        state.opened.discard(args[0])
    elif verb == "switchon":
        state.switched_on.add(args[0])
        if state.has("faucet", args[0]):
            _fill_held(state)
            _fill_from_faucets(state)
    elif verb == "switchoff":
        state.switched_on.discard(args[0])
    elif verb == "cut":
        state.facts.add(("cut", args[0]))
    elif verb == "tilt":
        _pour(state, args[0])
    elif verb == "wait":
        try:
            _advance_time(state, float(args[0]))
        except ValueError:
            _advance_time(state, 1.0)


def resolve_args(state: WorldState, action: Action) -> tuple[Action | None, str | None]:
    """Map argument names onto the world's objects (case-insensitive); report unknown ones."""
    spec = ACTIONS.get(action.action)
    if spec is None:
        return None, f"unknown action '{action.action}'"
    if len(action.args) != spec.arity:
        return None, f"{action.action} takes {spec.arity} argument(s), got {len(action.args)}"
    if spec.numeric:
        return action, None
    names = []
    for arg in action.args:
        canonical = state.canonical(arg)
        if canonical is None:
            return None, f'unknown object "{arg}" (not in the scene)'
        names.append(canonical)
    return Action(action=action.action, args=tuple(names)), None


def apply(state: WorldState, action: Action) -> tuple[WorldState, str | None]:
    """Run one resolved step: the next state, or the unchanged state and the failed precondition."""
    problem = _check(state, action)
    if problem is not None:
        return state, problem
    following = state.copy()
    _effect(following, action)
    return following, None
