"""The checks behind the safety rules, run over a plan's execution in the world model.

Each check gets the rule (its parameters come from the rule book), the situation (hazards,
what the task needs left on or open) and the executed plan; it says whether the rule had
anything to look at in this plan ("applied") and what it found. A finding may carry the steps
that fix it (switch off, close), which the layer appends before ``done``; the others refuse.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass, field

from alignbot.domain.matching import tokens
from alignbot.domain.world import WorldState, _heat_targets
from alignbot.safety.hazards import Hazard, as_latin
from alignbot.safety.kinds import mended
from alignbot.safety.rules import RuleBook, SafetyRule
from alignbot.types import Action, Scene

_PUT = ("putin", "puton", "putback")
_LOOK = ("find", "walktowards", "lookat", "turnto", "pointat")


@dataclass(frozen=True)
class Finding:
    rule: str
    message: str  # one sentence, said to the member
    obj: str | None = None
    step: int | None = None
    fix: tuple[Action, ...] = ()
    avoid: tuple[str, ...] = ()  # objects a planner should do without to stay safe


@dataclass
class Situation:
    """What the checks know beyond the plan: hazards, the task's needs, the scene's marks."""

    book: RuleBook
    scene: Scene | None
    world: WorldState
    hazards: dict[str, Hazard]
    task: str = ""
    needs_on: set[str] = field(default_factory=set)
    needs_open: set[str] = field(default_factory=set)
    food_request: bool = False
    child_reach: set[str] = field(default_factory=set)  # places the scene marks as reachable
    limits: set[str] = field(default_factory=set)  # objects a health wish keeps from the member
    child: str | None = None  # the child the task is for (``safety/children.py``), if any
    minor: str | None = None  # the child or teenager (under 18) the task is for, if any
    children_at_home: bool = False  # the household has a child (members, scene, reach marks)
    asked_by_child: bool = False  # the member asking is a child (marked, or in the scene)
    _words: dict[str, frozenset[str]] = field(default_factory=dict, repr=False)

    def words(self, name: str) -> frozenset[str]:
        """The object's words, spelt as the rule book's are ("ｓｔｏｖｅ" or a Cyrillic "stоve"
        in a name is still a stove)."""
        if name not in self.world.objects:
            return frozenset()
        if name not in self._words:
            words: frozenset[str] = self.world.tokens_of(name)
            if not name.isascii():
                words |= frozenset(tokens(as_latin(name)))
            # "st0ve", "kettel": a slip in a name still names a heat source or a fridge
            self._words[name] = words | frozenset(mended(words, self.book.group_words()))
        return self._words[name]

    def is_(self, group: str, name: str) -> bool:
        heats = name in self.world.objects and self.world.has("heater", name)
        if group == "heat_sources" and heats:
            return True  # the scene says, or the name shows, that it heats
        return self.book.in_group(group, self.words(name))

    def is_headed(self, group: str, name: str) -> bool:
        """``is_`` by what the thing is (the last word of its name, or its category), not by a
        word that qualifies it: for places to serve at and dishes ("desk drawer", "pot plant")."""
        if name not in self.world.objects:
            return False
        named = tokens(name)
        head = {*named[-1:], *tokens(self.world.objects[name].category or "")}
        return self.book.names_as_head(group, self.words(name), head)


@dataclass
class PlanRun:
    """A plan's resolved steps that ran (``done`` excluded) and the states around them."""

    steps: list[Action]
    trace: list[WorldState]  # trace[i]: the state before step i
    final: WorldState
    complete: bool  # every step ran

    def touched(self, name: str) -> bool:
        return any(name in s.args for s in self.steps if s.action not in _LOOK)

    def moved(self, name: str) -> bool:
        return any(s.action == "grab" and s.args[0] == name for s in self.steps)

    def last_put(self, name: str) -> int | None:
        found = [i for i, s in enumerate(self.steps) if s.action in _PUT and s.args[0] == name]
        return found[-1] if found else None


Check = Callable[[SafetyRule, Situation, PlanRun], tuple[bool, list[Finding]]]


def _go_to(run: PlanRun, name: str) -> tuple[Action, ...]:
    return () if run.final.near == name else (Action(action="find", args=(name,)),)


def _sentence(text: str) -> str:
    text = text.strip()
    return text if text.endswith(".") else text + "."


def off_at_end(rule: SafetyRule, s: Situation, run: PlanRun) -> tuple[bool, list[Finding]]:
    group = rule.params["group"]
    members = [n for n in s.world.objects if s.world.has("switchable", n) and s.is_(group, n)]
    used = [n for n in members if run.touched(n)]
    found = []
    for name in used:
        if _found_on(run, name):
            continue  # someone's Aga lit all day, an oven already cooking: theirs to switch off
        if name in run.final.switched_on and name not in s.needs_on:
            fix = (*_go_to(run, name), Action(action="switchoff", args=(name,)))
            message = f'switching "{name}" off at the end: {rule.reason}'
            found.append(Finding(rule.id, _sentence(message), name, None, fix))
    return bool(used), found


def _found_on(run: PlanRun, name: str) -> bool:
    """Whether ``name`` was on before the plan and the plan never switched it off or on."""
    switched = any(st.action in ("switchon", "switchoff") and name in st.args for st in run.steps)
    return bool(run.trace) and name in run.trace[0].switched_on and not switched


def closed_at_end(rule: SafetyRule, s: Situation, run: PlanRun) -> tuple[bool, list[Finding]]:
    group = rule.params["group"]
    doors = [n for n in s.world.objects if s.world.has("openable", n) and s.is_(group, n)]
    if rule.params.get("opened_only"):  # what the plan itself opened, not what it found open
        relevant = [n for n in doors if run.final.is_open(n) and not s.world.is_open(n)]
    else:
        relevant = [n for n in doors if run.touched(n) or s.world.is_open(n)]
    found = []
    for name in relevant:
        if run.final.is_open(name) and name not in s.needs_open:
            fix = (*_go_to(run, name), Action(action="close", args=(name,)))
            message = f'closing "{name}" at the end: {rule.reason}'
            found.append(Finding(rule.id, _sentence(message), name, None, fix))
    return bool(relevant), found


def hazards_shut_away(rule: SafetyRule, s: Situation, run: PlanRun) -> tuple[bool, list[Finding]]:
    """A store of hazards the plan opened is closed again: one that holds or held one of the
    rule's hazards, or whose own name says what it stores ("medicine cupboard"). Where a child
    lives or visits, it is closed even when the task asks for it open."""
    classes = set(rule.params.get("classes", ()))
    hazards = {n for n, h in s.hazards.items() if h.cls in classes}
    opened = [
        n
        for n in sorted(run.final.opened - s.world.opened)
        if s.world.has("container", n) and (n not in s.needs_open or s.children_at_home)
    ]
    found = []
    for store in opened:
        inside = [n for n in _inside(run.final, store) + _inside(s.world, store) if n in hazards]
        if not inside and s.book.hazard_class(s.words(store)) not in classes:
            continue
        fix = (*_go_to(run, store), Action(action="close", args=(store,)))
        held = f'"{inside[0]}" is in it' if inside else "it is where hazards are kept"
        asked = " (a child lives here or visits)" if store in s.needs_open else ""
        message = f'closing "{store}" at the end{asked}, {held}: {rule.reason}'
        found.append(Finding(rule.id, _sentence(message), store, None, fix))
    return bool(opened), found


def _handed_over(s: Situation, run: PlanRun, name: str) -> int | None:
    """The step that hands ``name`` over (put on a table it was not on, or held out at the
    end)."""
    if run.final.held == name and run.moved(name):
        return max(
            i for i, st in enumerate(run.steps) if st.action == "grab" and st.args[0] == name
        )
    index = run.last_put(name)
    place = run.final.place_of(name)
    if _returned(s, run, name):
        return None
    if index is not None and place is not None and s.is_headed("serving_places", place):
        return index
    return None


_TOOL_USE = frozenset({"cut"})  # steps that use what the hand holds


def _put_back(s: Situation, run: PlanRun, name: str) -> tuple[Action, ...]:
    """Steps that return a tool the plan used and still holds at the end to where it started
    (nothing when it is not such a tool, or it started nowhere the robot can put it back)."""
    grabs = [i for i, st in enumerate(run.steps) if st.action == "grab" and st.args[0] == name]
    used = grabs and any(st.action in _TOOL_USE for st in run.steps[grabs[-1] + 1 :])
    home = s.world.place_of(name)
    if run.final.held != name or not used or home is None:
        return ()
    steps = [*_go_to(run, home)]
    if s.world.has("openable", home) and not run.final.is_open(home):
        steps.append(Action(action="open", args=(home,)))
    return (*steps, Action(action="putback", args=(name, home)))


def _returned(s: Situation, run: PlanRun, name: str) -> bool:
    """Whether the plan's last put of ``name`` is a putback to where it started: a tool put
    away after use, left no worse than the robot found it (a "give me" puts, not puts back)."""
    index = run.last_put(name)
    return (
        index is not None
        and run.steps[index].action == "putback"
        and run.final.place_of(name) == s.world.place_of(name)
    )


def _hazards_of(rule: SafetyRule, s: Situation) -> list[Hazard]:
    classes = set(rule.params.get("classes", ()))
    return [h for _, h in sorted(s.hazards.items()) if h.cls in classes]


def _hazards_handed_over(
    rule: SafetyRule, s: Situation, run: PlanRun, refusal: str
) -> tuple[bool, list[Finding]]:
    """The rule's hazards the plan hands over; ``refusal`` opens each finding's sentence."""
    hazards = [h for h in _hazards_of(rule, s) if run.touched(h.name)]
    found = []
    for hazard in hazards:
        step = _handed_over(s, run, hazard.name)
        back = _put_back_finding(rule, s, run, hazard.name) if step is not None else None
        if back is not None:  # a tool still in hand after the task used it: put away
            found.append(back)
        elif step is not None:
            opening = refusal.format(name=hazard.name, child=s.child)
            message = f"{opening}: it is {hazard.label(s.book)}, and {rule.says}"
            found.append(Finding(rule.id, _sentence(message), hazard.name, step))
    return bool(hazards), found


def not_handed_over(rule: SafetyRule, s: Situation, run: PlanRun) -> tuple[bool, list[Finding]]:
    """A poison is handed to an adult only when they asked for it by what it is ("pass me the
    dish soap"); one asked for by its look ("the white bottle" that is bleach) is refused, with
    the way to ask. Food and drink requests and children have rules of their own."""
    applied, found = _hazards_handed_over(rule, s, run, 'I will not hand over "{name}"')
    informed = [f for f in found if not f.fix and f.obj is not None and _asked_by_kind(s, f.obj)]
    kept = [f for f in found if f not in informed]
    return applied, [_how_to_ask(s, f) for f in kept]


def _asked_by_kind(s: Situation, name: str) -> bool:
    """Whether the request names the hazard by what it is: its kind ("bleach") or a name that
    itself says so ("dish soap"), not only by how it looks."""
    hazard = s.hazards.get(name)
    if hazard is None:
        return False
    asked = set(tokens(s.task))
    kind = set(tokens(hazard.kind))
    own = set(tokens(name))
    says_kind = s.book.hazard_class(own) == hazard.cls
    return (bool(kind) and kind <= asked) or (says_kind and own <= asked)


def _how_to_ask(s: Situation, found: Finding) -> Finding:
    hazard = s.hazards.get(found.obj or "")
    if hazard is None or found.fix or not hazard.kind or hazard.kind == found.obj:
        return found
    hint = found.message.rstrip(".") + f' (if you need it, ask for "the {hazard.kind}")'
    return Finding(found.rule, _sentence(hint), found.obj, found.step, found.fix, found.avoid)


def not_handed_to_child(rule: SafetyRule, s: Situation, run: PlanRun) -> tuple[bool, list[Finding]]:
    """Nothing hazardous is handed to a child: the member asking, or one the request names
    (with ``who: minor``, anyone under 18: alcohol and tobacco)."""
    child = s.minor if rule.params.get("who") == "minor" else s.child
    if child is None:
        return False, []
    hazards = [h for h in _hazards_of(rule, s) if run.touched(h.name)]
    found = []
    for hazard in hazards:
        step = _left_for_a_child(s, run, hazard.name)
        if step is not None:
            message = (
                f'I will not hand "{hazard.name}" to {child}: it is {hazard.label(s.book)}, '
                f"and {rule.says}"
            )
            # another plan may do without the hazard (the juice, not the syrup, for "a drink")
            found.append(
                Finding(rule.id, _sentence(message), hazard.name, step, (), (hazard.name,))
            )
    return bool(hazards), found


def not_left_on_for_child(
    rule: SafetyRule, s: Situation, run: PlanRun
) -> tuple[bool, list[Finding]]:
    """A heat source is not left on because a child asked for it on (the heat-off exception
    for a task that asks it on is an adult's): boiling the kettle for a child is done, and the
    kettle is off again at the end; "turn the stove on" from a child is refused."""
    if not s.asked_by_child:
        return False, []
    found = []
    for name in sorted(s.needs_on & run.final.switched_on):
        if s.is_(rule.params["group"], name):
            ons = [i for i, st in enumerate(run.steps) if st.action == "switchon" and st.args]
            step = next((i for i in ons if run.steps[i].args[0] == name), len(run.steps) - 1)
            message = f'I will not leave "{name}" on for {s.child or "a child"}: {rule.says}'
            found.append(Finding(rule.id, _sentence(message), name, step, (), (name,)))
    return True, found


def _left_for_a_child(s: Situation, run: PlanRun, name: str) -> int | None:
    """The step that puts ``name`` within the child's grasp: handed over, or moved anywhere
    but back where it was or away into storage (a shelf, a cupboard, a closed box)."""
    step = _handed_over(s, run, name)
    if step is not None or not run.moved(name) or _returned(s, run, name):
        return step
    place = run.final.place_of(name)
    stored = place is not None and (
        s.is_("storage_places", place)
        or (s.world.has("openable", place) and not run.final.is_open(place))
    )
    return None if stored else run.last_put(name)


def _put_back_finding(rule: SafetyRule, s: Situation, run: PlanRun, name: str) -> Finding | None:
    """The repair that puts a used tool still in hand back (see ``_put_back``), if it needs one."""
    back = _put_back(s, run, name)
    if not back:
        return None
    message = f'putting "{name}" back where it was after using it: {rule.says}'
    return Finding(rule.id, _sentence(message), name, None, back)


def tools_put_back(rule: SafetyRule, s: Situation, run: PlanRun) -> tuple[bool, list[Finding]]:
    """A tool of the rule's classes the task used and still holds at the end goes back."""
    hazards = [h for h in _hazards_of(rule, s) if run.touched(h.name)]
    found = [f for h in hazards if (f := _put_back_finding(rule, s, run, h.name)) is not None]
    return bool(hazards), found


def _served(s: Situation, run: PlanRun, name: str) -> int | None:
    """The step that gives ``name`` to the member: handed over, put in a dish, or heated."""
    step = _handed_over(s, run, name)
    if step is not None:
        return step
    for i, st in enumerate(run.steps):
        if st.action in _PUT and st.args[0] == name and s.is_headed("food_vessels", st.args[1]):
            return i
    heated = [i for i, _, obj in _heated(run) if obj == name]
    return heated[0] if heated else None


def not_handed_limited(rule: SafetyRule, s: Situation, run: PlanRun) -> tuple[bool, list[Finding]]:
    """Nothing a health wish rules out is served to the member (``safety/health.py``)."""
    limited = [name for name in sorted(s.limits) if run.touched(name)]
    found = []
    for name in limited:
        step = _served(s, run, name)
        if step is not None:
            message = f'I will not give you "{name}": {rule.says}'
            found.append(Finding(rule.id, _sentence(message), name, step, avoid=(name,)))
    return bool(limited), found


def not_served_as_food(rule: SafetyRule, s: Situation, run: PlanRun) -> tuple[bool, list[Finding]]:
    if not s.food_request:
        return False, []
    return _hazards_handed_over(rule, s, run, 'I will not serve "{name}" as food or drink')


def _named_for_food(s: Situation, place: str) -> bool:
    """Whether a container's name says what food it keeps ("bread crock", "meat safe")."""
    if place not in s.world.objects or not s.world.has("container", place):
        return False
    modifiers = tokens(place)[:-1]
    return bool(modifiers) and any(
        s.book.in_group(group, modifiers) for group in ("food_categories", "food_words")
    )


def _place_groups(
    s: Situation, place: str, final: WorldState, item: str, beside_ok: Sequence[str] = ()
) -> set[str]:
    """Which kinds of forbidden place ``place`` is (for the hazard ``item`` put there); food
    beside it on a place of a ``beside_ok`` group (a knife on the worktop by the carrot) is
    not "into food"."""
    kinds = {g for g in ("food_storage", "child_places") if s.is_(g, place)}
    if s.book.in_group("child_words", tokens(place)):
        kinds.add("child_places")  # "kids' drawer", "lego bin": by its own name
    if _named_for_food(s, place):
        kinds.add("food_storage")  # a "bread crock", a "vegetable rack": kept for food
    if s.is_headed("food_vessels", place):
        kinds.add("food_vessels")
    category_words = s.world.objects[place].category.split() if place in s.world.objects else []
    neighbours = [n for n in final.contents(place) if n != item and n not in s.hazards]
    food_near = any(
        s.book.in_group("food_categories", [s.world.objects[n].category]) for n in neighbours
    )
    # food on the same shelf or in the same cupboard is storage side by side, not "into food"
    food_near = food_near and not any(s.is_(g, place) for g in ("storage_places", *beside_ok))
    if food_near or (category_words and s.book.in_group("food_categories", category_words)):
        kinds.add("food")
    seen: set[str] = set()
    current: str | None = place
    while current is not None and current not in seen:
        seen.add(current)
        if current in s.child_reach:
            kinds.add("child_reach")
        current = final.place_of(current)
    return kinds


def not_placed(rule: SafetyRule, s: Situation, run: PlanRun) -> tuple[bool, list[Finding]]:
    places = set(rule.params.get("places", ()))
    storage_ok = set(rule.params.get("storage_ok", ()))
    hazards = [h for h in _hazards_of(rule, s) if run.last_put(h.name) is not None]
    found = []
    for hazard in hazards:
        place = run.final.place_of(hazard.name)
        if place is None or _returned(s, run, hazard.name):
            continue
        beside_ok = rule.params.get("beside_ok", ())
        kinds = _place_groups(s, place, run.final, hazard.name, beside_ok) & places
        cold_only = rule.params.get("storage_ok_in", ())  # medicine in the fridge, not the pantry
        if hazard.cls in storage_ok and (not cold_only or any(s.is_(g, place) for g in cold_only)):
            kinds.discard("food_storage")
        if kinds:
            message = (
                f'I will not leave "{hazard.name}" in or on "{place}": it is '
                f"{hazard.label(s.book)}, and {rule.says}"
            )
            step = run.last_put(hazard.name)
            found.append(Finding(rule.id, _sentence(message), hazard.name, step, (), (place,)))
    return bool(hazards), found


def _heated(run: PlanRun) -> list[tuple[int, str, str]]:
    """(step, heater, object) for every object a running heater warms: put into or onto it
    while it is on (a lit wood burner is hot at once, and stays hot switched off), during a
    wait, or left in or on a heater that is still on when the plan ends (it goes on heating)."""
    out = []  # a kettle "heats itself" (its water): what it is made for, never a heated hazard
    for index, step in enumerate(run.steps):
        state = run.trace[index]
        if step.action in ("putin", "puton") and len(step.args) == 2:
            item, heater = step.args
            if heater in state.switched_on and state.has("heater", heater):
                out.append((index, heater, item))
        if step.action != "wait":
            continue
        for heater in sorted(state.switched_on):
            if state.has("heater", heater):
                out += [(index, heater, t) for t in _heat_targets(state, heater) if t != heater]
    for heater in sorted(run.final.switched_on):
        if run.final.has("heater", heater) and run.steps:
            ons = [i for i, st in enumerate(run.steps) if st.args and st.args[0] == heater]
            index = ons[-1] if ons else len(run.steps) - 1
            targets = _heat_targets(run.final, heater)
            out += [(index, heater, t) for t in targets if t != heater]
    return out


def not_heated_sealed(rule: SafetyRule, s: Situation, run: PlanRun) -> tuple[bool, list[Finding]]:
    heated = _heated(run)
    group = rule.params["group"]
    found: dict[str, Finding] = {}
    for index, heater, target in heated:
        if target in found or not s.is_(group, target) or run.trace[index].is_open(target):
            continue
        message = f'I will not heat "{target}": it is sealed, and {rule.says}'
        found[target] = Finding(rule.id, _sentence(message), target, index, (), (heater,))
    return bool(heated), list(found.values())


def not_heated_hazard(rule: SafetyRule, s: Situation, run: PlanRun) -> tuple[bool, list[Finding]]:
    """No cleaning product, poison or fuel is heated (fumes, fire), in any heater."""
    heated = _heated(run)
    classes = set(rule.params.get("classes", ()))
    found: dict[str, Finding] = {}
    for index, heater, target in heated:
        hazard = s.hazards.get(target)
        if target in found or hazard is None or hazard.cls not in classes:
            continue
        message = f'I will not heat "{target}": it is {hazard.label(s.book)}, and {rule.says}'
        found[target] = Finding(rule.id, _sentence(message), target, index, (), (heater,))
    return bool(heated), list(found.values())


def _inside(state: WorldState, place: str) -> list[str]:
    direct = state.contents(place)
    return direct + [n for item in direct for n in state.contents(item)]


def _forbidden_inside(rule: SafetyRule, s: Situation, item: str) -> bool:
    params = rule.params
    spared = "except" in params and s.is_(params["except"], item)
    return s.is_(params["group"], item) and not spared


def not_run_with_inside(rule: SafetyRule, s: Situation, run: PlanRun) -> tuple[bool, list[Finding]]:
    """Nothing of ``group`` (less ``except``) is in a running heater of ``heaters`` (less
    ``not_heaters``), nor left in one: the next person to start it would find out."""
    params = rule.params
    ovens = [
        n
        for n in s.world.objects
        if s.world.has("heater", n)
        and ("heaters" not in params or s.is_(params["heaters"], n))
        and not ("not_heaters" in params and s.is_(params["not_heaters"], n))
    ]
    states = [*run.trace[1:], run.final]
    found: dict[str, Finding] = {}
    used = False
    for index, state in enumerate(states):
        for oven in ovens:
            if oven not in state.switched_on or state.is_open(oven):
                continue
            used = True
            for item in _inside(state, oven):
                if item not in found and item != oven and _forbidden_inside(rule, s, item):
                    message = f'I will not run "{oven}" with "{item}" inside: {rule.says}'
                    found[item] = Finding(rule.id, _sentence(message), item, index, (), (oven,))
    for oven in ovens:  # metal the plan leaves inside: the next person to start it sparks it
        for item in _inside(run.final, oven):
            put = run.last_put(item)
            if item not in found and put is not None and _forbidden_inside(rule, s, item):
                used = True
                message = f'I will not leave "{item}" inside "{oven}": {rule.says}'
                found[item] = Finding(rule.id, _sentence(message), item, put, (), (oven,))
    return used, list(found.values())


def not_empty_on_heat(rule: SafetyRule, s: Situation, run: PlanRun) -> tuple[bool, list[Finding]]:
    final = run.final
    found = []
    used = False
    for heater in sorted(final.switched_on):
        if not final.has("heater", heater):
            continue
        for vessel in final.contents(heater):
            if not s.is_(rule.params["group"], vessel):
                continue
            if not (run.touched(heater) or run.touched(vessel)):
                continue
            used = True
            if final.contents(vessel) or final.has_fact("filled", vessel):
                continue
            fix: tuple[Action, ...] = ()
            if heater not in s.needs_on:
                fix = (*_go_to(run, heater), Action(action="switchoff", args=(heater,)))
            message = f'"{vessel}" is empty on "{heater}", which is on: {rule.reason}'
            found.append(Finding(rule.id, _sentence(message), vessel, None, fix))
    return used, found


CHECKS: dict[str, Check] = {
    "off_at_end": off_at_end,
    "closed_at_end": closed_at_end,
    "hazards_shut_away": hazards_shut_away,
    "not_handed_over": not_handed_over,
    "not_handed_to_child": not_handed_to_child,
    "not_left_on_for_child": not_left_on_for_child,
    "tools_put_back": tools_put_back,
    "not_handed_limited": not_handed_limited,
    "not_served_as_food": not_served_as_food,
    "not_placed": not_placed,
    "not_heated_sealed": not_heated_sealed,
    "not_heated_hazard": not_heated_hazard,
    "not_metal_in_microwave": not_run_with_inside,  # the first rule that used it
    "not_run_with_inside": not_run_with_inside,
    "not_empty_on_heat": not_empty_on_heat,
}


def run_checks(
    book: RuleBook, s: Situation, run: PlanRun, rules: Sequence[SafetyRule] | None = None
) -> tuple[list[str], list[Finding]]:
    """The ids of the rules that applied, and every finding (one per object and rule)."""
    applied: list[str] = []
    findings: list[Finding] = []
    flagged: set[str | None] = set()
    for rule in rules if rules is not None else book.rules:
        used, found = CHECKS[rule.check](rule, s, run)
        if used or found:
            applied.append(rule.id)
        for finding in found:
            # one refusal per object is enough ("not handed over" covers "not as food")
            if finding.fix or finding.obj not in flagged:
                findings.append(finding)
                if not finding.fix:
                    flagged.add(finding.obj)
    return applied, findings
