"""Task methods for the household domain, planned by GTPyhop (hierarchical task networks).

Goal facts such as ``("at", "milk", "fridge")`` or ``("heated", "pot")`` become GTPyhop tasks;
each method decomposes one fact into the steps the world model needs (reach into a closed
container, free the single hand, find, grab, put), with alternatives GTPyhop backtracks over
(heat with what suits the food: bread in the toaster, a potato in the oven, a pot on the
stove, else the microwave). The actions are the world model's own transitions,
so a plan GTPyhop returns executes in the validator as it is.
"""

from __future__ import annotations

import contextlib
import functools
import io
import logging
import threading
import time
from collections.abc import Callable, Sequence
from functools import lru_cache
from typing import Any

from alignbot.domain.affordances import (
    boil_vessel_rank,
    heater_kind,
    heating_order,
    is_liquid,
)
from alignbot.domain.vocabulary import ACTIONS
from alignbot.domain.world import WorldState, apply
from alignbot.types import Action

Task = tuple[Any, ...]
log = logging.getLogger(__name__)
_LOCK = threading.Lock()
WAIT_MINUTES = "5"


def _quiet(*_: object, **__: object) -> None:
    """GTPyhop's print: we always plan at verbose 0 and want nothing on the terminal."""


def _gtpyhop() -> Any:
    # GTPyhop prints a banner on import and "Verbose level set to ..." on every search.
    # Swapping sys.stdout around each search (redirect_stdout) is process-wide and races
    # between the web app's worker threads, so its module's own print is silenced instead.
    with contextlib.redirect_stdout(io.StringIO()):
        import gtpyhop
        import gtpyhop.main

    gtpyhop.main.print = _quiet
    return gtpyhop


# --- actions ---------------------------------------------------------------------------------
class SearchTimeout(Exception):
    """The search ran past its deadline (checked at every step, on any thread)."""


def _check_deadline(state: Any) -> None:
    if time.monotonic() > state.deadline:
        raise SearchTimeout


def _with_deadline(method: Callable[..., Any]) -> Callable[..., Any]:
    @functools.wraps(method)  # GTPyhop knows methods by their names
    def checked(state: Any, *args: Any) -> Any:
        _check_deadline(state)
        return method(state, *args)

    return checked


def _make_action(verb: str) -> Callable[..., Any]:
    def action(state: Any, *args: str) -> Any:
        _check_deadline(state)
        following, problem = apply(state.w, Action(action=verb, args=tuple(args)))
        if problem is not None:
            return False
        state.w = following
        return state

    action.__name__ = verb
    return action


# --- helpers ---------------------------------------------------------------------------------
def _w(state: Any) -> WorldState:
    return state.w


def _usable(state: Any, name: str) -> bool:
    return name not in state.banned


def _first(state: Any, flag: str, exclude: Sequence[str] = ()) -> list[str]:
    w = _w(state)
    names = [n for n, o in w.objects.items() if flag in o.affordances and n not in exclude]
    return sorted(names, key=lambda n: (not _usable(state, n), n))


def _put_verb(w: WorldState, place: str, relation: str) -> str:
    if relation == "in":
        return "putin"
    if relation == "on":
        return "puton"
    if w.has("container", place) and (w.has("openable", place) or not w.has("surface", place)):
        return "putin"
    return "puton"


# --- helper tasks ----------------------------------------------------------------------------
def t_goto(state: Any, x: str) -> list[Task]:
    return [] if x in _w(state).found else [("find", x)]


def t_reach(state: Any, x: str) -> list[Task]:
    closed = _w(state).enclosing_closed(x)
    if closed is None:
        return []
    # the box may sit in a closed cupboard itself: reach it first (outermost opens first)
    return [("t_reach", closed), ("t_goto", closed), ("open", closed), ("t_reach", x)]


def t_free_hand(state: Any) -> list[Task]:
    w = _w(state)
    if w.held is None:
        return []
    held = w.held
    home = w.origin.get(held)
    if home is not None:
        return [("t_place", held, home[1], home[0])]
    surfaces = _first(state, "surface")
    return [("t_place", held, surfaces[0], "on")] if surfaces else []


def t_fetch(state: Any, x: str) -> list[Task]:
    if _w(state).held == x:
        return []
    return [("t_free_hand",), ("t_reach", x), ("t_goto", x), ("grab", x)]


def t_place(state: Any, x: str, place: str, relation: str) -> list[Task]:
    w = _w(state)
    verb = _put_verb(w, place, relation)
    steps: list[Task] = [("t_fetch", x), ("t_reach", place), ("t_goto", place)]
    if verb == "putin" and w.has("openable", place):
        steps.append(("g_open", place))
    return [*steps, (verb, x, place)]


# --- goal tasks ------------------------------------------------------------------------------
def g_at(state: Any, x: str, place: str) -> list[Task]:
    return [] if _w(state).is_at(x, place) else [("t_place", x, place, "at")]


def g_in(state: Any, x: str, place: str) -> list[Task]:
    done = _w(state).location.get(x) == ("in", place)
    return [] if done else [("t_place", x, place, "in")]


def g_on(state: Any, x: str, place: str) -> list[Task]:
    done = _w(state).location.get(x) == ("on", place)
    return [] if done else [("t_place", x, place, "on")]


def g_open(state: Any, x: str) -> list[Task]:
    return [] if _w(state).is_open(x) else [("t_reach", x), ("t_goto", x), ("open", x)]


def g_closed(state: Any, x: str) -> list[Task]:
    return [("t_goto", x), ("close", x)] if _w(state).is_open(x) else []


def g_switched_on(state: Any, x: str) -> list[Task]:
    w = _w(state)
    if x in w.switched_on:
        return []
    steps: list[Task] = [("t_goto", x)]
    if w.has("runs_closed", x) and w.is_open(x):
        steps.append(("close", x))  # an oven runs shut; a laptop is opened to be used
    return [*steps, ("switchon", x)]


def g_switched_off(state: Any, x: str) -> list[Task]:
    return [("t_goto", x), ("switchoff", x)] if x in _w(state).switched_on else []


def g_held(state: Any, x: str) -> list[Task]:
    return [("t_fetch", x)]


def g_returned(state: Any, x: str) -> list[Task]:
    w = _w(state)
    home = w.origin.get(x)
    if home is None or w.location.get(x) == home:
        return []
    return [
        ("t_fetch", x),
        ("t_reach", home[1]),
        ("t_goto", home[1]),
        *([("g_open", home[1])] if w.has("openable", home[1]) else []),
        ("putback", x, home[1]),
    ]


def _chopping_board(state: Any) -> str | None:
    boards = [
        b
        for b in _first(state, "surface")
        if "board" in b.lower()
        and any(k in b.lower() for k in ("chopping", "cutting"))
        and _usable(state, b)
    ]
    return boards[0] if boards else None


def g_cut(state: Any, x: str) -> list[Task] | bool:
    w = _w(state)
    if w.has_fact("cut", x):
        return []
    knives = [k for k in _first(state, "knife") if _usable(state, k)]
    if not knives:
        return False
    knife = w.held if w.held in knives else knives[0]
    steps: list[Task] = []
    # food is cut on a chopping board, not inside the fridge or the pantry it is kept in
    where = w.location.get(x)
    board = _chopping_board(state)
    if (
        board is not None
        and where is not None
        and where[0] == "in"
        and w.has("movable", x)
        and (w.has("openable", where[1]) or not w.has("movable", where[1]))
    ):
        steps.append(("g_on", x, board))
    return [*steps, ("t_fetch", knife), ("t_reach", x), ("t_goto", x), ("cut", x)]


def _heat_on_stove(state: Any, x: str) -> list[Task] | bool:
    w = _w(state)
    stoves = [s for s in _first(state, "heater") if w.has("surface", s) and _usable(state, s)]
    if not stoves:
        return False
    stove = stoves[0]
    vessel = x
    if not w.has("fillable", x) and not w.has("container", x):
        inside = _vessel_holding(w, x)
        if inside:
            vessel = inside
        else:
            pots = [p for p in _movable_vessels(state, x) if any(k in p for k in ("pan", "pot"))]
            if not pots:
                return False
            # milk or soup warms in a saucepan; bread or an egg in the frying pan
            vessel = (
                min(pots, key=boil_vessel_rank) if is_liquid(x, w.objects[x].category) else pots[0]
            )
    steps: list[Task] = []
    if vessel != x:
        steps.append(("g_in", x, vessel))
    return [*steps, ("g_at", vessel, stove), ("g_switched_on", stove), ("wait", WAIT_MINUTES)]


def _vessel_holding(w: WorldState, x: str) -> str | None:
    """The fillable vessel ``x`` is already in (a potato in the pot), if any."""
    where = w.location.get(x)
    inside = where[1] if where and where[0] == "in" else None
    return inside if inside is not None and w.has("fillable", inside) else None


def _movable_vessels(state: Any, x: str) -> list[str]:
    """Pots, pans and other fillable containers the robot can use and carry, ``x`` aside."""
    w = _w(state)
    return [
        p
        for p in _first(state, "fillable")
        if w.has("container", p) and w.has("movable", p) and _usable(state, p) and p != x
    ]


def _heat_self(state: Any, x: str) -> list[Task] | bool:
    w = _w(state)
    if not (w.has("heater", x) and w.has("fillable", x)):
        return False
    # a kettle boils where it stands, not in the hand that filled it
    steps: list[Task] = [("t_free_hand",)] if w.held == x else []
    return [*steps, ("g_switched_on", x), ("wait", WAIT_MINUTES)]


def _heat_in_place(state: Any, x: str) -> list[Task] | bool:
    """Already in the toaster or oven, or in a pot on the stove: switch that heater on."""
    w = _w(state)
    where = w.location.get(x)
    if where is None:
        return False
    heater = where[1]
    if not w.has("heater", heater):
        outer = w.location.get(heater)
        if outer is None or not w.has("heater", outer[1]) or not w.has("container", heater):
            return False
        heater = outer[1]
    if not _usable(state, heater) or heater == x:
        return False
    steps: list[Task] = []
    if w.has("openable", heater) and w.is_open(heater):
        steps.append(("t_close_now", heater))
    return [*steps, ("g_switched_on", heater), ("wait", WAIT_MINUTES)]


def _heat_in_appliance(state: Any, x: str, kind: str = "") -> list[Task] | bool:
    w = _w(state)
    ovens = [
        o
        for o in _first(state, "heater")
        if w.has("container", o)
        and _usable(state, o)
        and (not kind or heater_kind(o) == kind or (kind == "microwave" and not heater_kind(o)))
    ]
    if not ovens or w.has("heater", x):
        return False
    oven = ovens[0]
    steps: list[Task] = [("g_in", x, oven)]
    if w.has("openable", oven):
        steps.append(("t_close_now", oven))
    return [*steps, ("g_switched_on", oven), ("wait", WAIT_MINUTES)]


def _heat_with(state: Any, x: str, rank: int) -> list[Task] | bool:
    """The ``rank``-th heater that suits ``x``: bread in the toaster, a potato in the oven, a
    pot on the stove (toasters are for bread only)."""
    w = _w(state)
    kinds = heating_order(x, w.objects[x].category)
    if w.has("fillable", x) and w.has("container", x):
        kinds = ("stove", "microwave", "oven")  # a pot, a pan, a mug of soup
    if rank >= len(kinds):
        return False
    kind = kinds[rank]
    if kind == "stove":
        return _heat_on_stove(state, x)
    return _heat_in_appliance(state, x, kind)


def _heat_first(state: Any, x: str) -> list[Task] | bool:
    return _heat_with(state, x, 0)


def _heat_second(state: Any, x: str) -> list[Task] | bool:
    return _heat_with(state, x, 1)


def _heat_third(state: Any, x: str) -> list[Task] | bool:
    return _heat_with(state, x, 2)


def _heat_fourth(state: Any, x: str) -> list[Task] | bool:
    return _heat_with(state, x, 3)


def t_close_now(state: Any, x: str) -> list[Task]:
    return g_closed(state, x)


def g_heated(state: Any, x: str) -> list[Task] | bool:
    return [] if _w(state).has_fact("heated", x) else [("t_heat", x)]


def _faucets(state: Any) -> list[str]:
    """Usable taps, running ones first."""
    w = _w(state)
    taps = [f for f in _first(state, "faucet") if _usable(state, f)]
    return sorted(taps, key=lambda f: f not in w.switched_on)


def g_filled(state: Any, x: str) -> list[Task] | bool:
    """A pot, bucket or kettle is filled standing in the sink under the tap; a sink or basin
    by running its tap."""
    w = _w(state)
    if w.has_fact("filled", x):
        return []
    faucets = _faucets(state)
    own = [f for f in faucets if w.place_of(f) == x]
    if own or (faucets and "sink" in x.lower()):  # the basin itself: run its tap
        tap = (own or faucets)[0]
        return [("g_switched_on", tap), ("g_switched_off", tap)]
    sinks = [n for n in w.objects if "sink" in n.lower() and n != x]
    if not faucets or not sinks or not w.has("container", x):
        return False
    # the sink a tap runs into, and that tap
    pairs = [(s, f) for s in sinks for f in faucets if w.place_of(f) == s]
    sink, faucet = pairs[0] if pairs else (sinks[0], faucets[0])
    return [("g_in", x, sink), ("g_switched_on", faucet), ("g_switched_off", faucet)]


def _fill_under_tap(state: Any, x: str) -> list[Task] | bool:
    """Held under the tap: a watering can at the garden tap, an iron, a kettle with no sink."""
    w = _w(state)
    if w.has_fact("filled", x):
        return []
    faucets = _faucets(state)
    if not faucets or not w.has("movable", x):
        return False
    faucet = faucets[0]
    if faucet in w.switched_on:
        return [("t_fetch", x), ("walktowards", faucet), ("g_switched_off", faucet)]
    return [("t_fetch", x), ("t_goto", faucet), ("switchon", faucet), ("switchoff", faucet)]


def g_boiled(state: Any, x: str) -> list[Task] | bool:
    w = _w(state)
    if w.has_fact("boiled", x):
        return []
    if not w.has("fillable", x):
        return False
    return [("g_filled", x), ("t_heat", x)]


def _boil_food(state: Any, x: str) -> list[Task] | bool:
    """Potatoes, eggs or pasta boil in a pot of water on the stove."""
    w = _w(state)
    if w.has_fact("boiled", x):
        return []
    if w.has("fillable", x) or not w.has("movable", x):
        return False
    inside = _vessel_holding(w, x)
    if inside is not None and not w.has("heater", inside):
        vessel = inside
    else:
        pots = [
            p
            for p in _movable_vessels(state, x)
            if not w.has("heater", p) and boil_vessel_rank(p) <= 3
        ]
        if not pots:
            return False
        vessel = min(pots, key=lambda p: (boil_vessel_rank(p), p))
    return [("g_in", x, vessel), ("g_filled", vessel), ("t_heat", vessel)]


def g_brewed(state: Any, x: str) -> list[Task] | bool:
    w = _w(state)
    if w.has_fact("brewed", x):
        return []
    machines = [m for m in _first(state, "brewer") if _usable(state, m)]
    if not machines:
        return False
    return [("g_at", x, machines[0]), ("g_switched_on", machines[0]), ("wait", "2")]


def _brew_with_kettle(state: Any, x: str) -> list[Task] | bool:
    """No coffee machine: tea or instant coffee in the mug, the kettle boiled and poured."""
    w = _w(state)
    if w.has_fact("brewed", x):
        return []
    if not w.has("fillable", x) or w.has("heater", x):
        return False
    kettles = [
        k
        for k in _first(state, "heater")
        if w.has("fillable", k) and w.has("movable", k) and _usable(state, k) and k != x
    ]
    infusions = [i for i in _first(state, "infusion") if _usable(state, i) and i != x]
    if not kettles or not infusions:
        return False
    inside = [i for i in infusions if w.location.get(i) == ("in", x)]
    ingredient = (inside or sorted(infusions, key=lambda i: "coffee" not in i.lower()))[0]
    kettle = kettles[0]
    return [
        ("g_in", ingredient, x),
        ("g_boiled", kettle),
        ("g_switched_off", kettle),
        ("t_fetch", kettle),
        ("t_reach", x),
        ("walktowards", x),
        ("tilt", kettle),
        ("t_free_hand",),
    ]


_GOAL_METHODS: dict[str, Sequence[Callable[..., Any]]] = {
    "t_goto": [t_goto],
    "t_reach": [t_reach],
    "t_free_hand": [t_free_hand],
    "t_fetch": [t_fetch],
    "t_place": [t_place],
    "t_close_now": [t_close_now],
    "t_heat": [_heat_in_place, _heat_self, _heat_first, _heat_second, _heat_third, _heat_fourth],
    "g_at": [g_at],
    "g_in": [g_in],
    "g_on": [g_on],
    "g_open": [g_open],
    "g_closed": [g_closed],
    "g_switched_on": [g_switched_on],
    "g_switched_off": [g_switched_off],
    "g_held": [g_held],
    "g_returned": [g_returned],
    "g_cut": [g_cut],
    "g_heated": [g_heated],
    "g_filled": [g_filled, _fill_under_tap],
    "g_boiled": [g_boiled, _boil_food],
    "g_brewed": [g_brewed, _brew_with_kettle],
}


@lru_cache(maxsize=1)
def household_domain() -> Any:
    """The GTPyhop domain, built once per process (it is immutable after this)."""
    gtpyhop = _gtpyhop()
    with _LOCK:
        domain = gtpyhop.Domain("alignbot_household")
        gtpyhop.declare_actions(*(_make_action(verb) for verb in ACTIONS if verb != "done"))
        for task, methods in _GOAL_METHODS.items():
            gtpyhop.declare_task_methods(task, *(_with_deadline(m) for m in methods))
    return domain


def goal_task(fact: tuple[str, str, str | None]) -> Task:
    predicate, target, place = fact
    return (f"g_{predicate}", target, place) if place is not None else (f"g_{predicate}", target)


def find_plan(
    world: WorldState,
    facts: Sequence[tuple[str, str, str | None]],
    banned: frozenset[str],
    timeout_ms: int = 2000,
) -> list[Action] | None:
    """Steps reaching ``facts`` in order from ``world``, or None when no decomposition works."""
    gtpyhop = _gtpyhop()
    domain = household_domain()
    # GTPyhop's own time limit uses SIGALRM (main thread only): the deadline is checked by our
    # actions and methods instead, so a web worker's search is bounded too
    state = gtpyhop.State(
        "s", w=world, banned=banned, deadline=time.monotonic() + timeout_ms / 1000
    )
    todo = [goal_task(fact) for fact in facts]
    try:
        session = gtpyhop.PlannerSession(domain=domain, verbose=0, structured_logging=False)
        result = session.find_plan(state, todo)
    except SearchTimeout:
        log.warning("the task search ran past %d ms and was stopped", timeout_ms)
        return None
    plan = getattr(result, "plan", None)
    if not getattr(result, "success", False) or plan is None or plan is False:
        return None
    return [Action(action=step[0], args=tuple(str(a) for a in step[1:])) for step in plan]
