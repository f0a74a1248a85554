"""The PDDL form of the household domain: the domain file and problems built from a world.

``household.pddl`` states the same physics as ``world.py`` for PDDL planners (Fast Downward
through unified-planning). Object names become PDDL identifiers (``red apple`` ->
``o_red_apple``) and map back. Differences are kept small and documented: PDDL's ``cut`` names the
knife and its ``tilt`` the vessel poured into, containment is checked one level deep, and a
running tap fills every basin (the world: its own place and the sinks).
"""

from __future__ import annotations

import re
from collections.abc import Sequence
from importlib import resources

from alignbot.domain.world import WorldState
from alignbot.types import Action

_FLAGS = (
    "movable",
    "container",
    "surface",
    "openable",
    "switchable",
    "heater",
    "brewer",
    "faucet",
    "knife",
    "cuttable",
    "fillable",
    "runs_closed",
    "infusion",
)
_FACT = {
    "heated": "heated",
    "boiled": "boiled",
    "cut": "sliced",
    "brewed": "brewed",
    "filled": "filled",
}


def domain_text() -> str:
    text = resources.files("alignbot.domain").joinpath("household.pddl").read_text("utf-8")
    return re.sub(r"\(shut_in (\?\w+)\)", lambda m: _shut_in(m.group(1)), text)


def _shut_in(var: str) -> str:
    """``var`` is in a closed container, or deeper inside one (``WorldState.enclosing_closed``;
    ``nested`` holds the deeper links, see ``_nested``)."""
    direct = f"(exists (?in - item) (and (inside {var} ?in) (openable ?in) (not (opened ?in))))"
    deeper = f"(exists (?out - item) (and (nested {var} ?out) (openable ?out) (not (opened ?out))))"
    return f"(or {direct} {deeper})"


def _nested(world: WorldState) -> list[tuple[str, str]]:
    """(object, container) for every container an object is in two or more levels down (the
    pills in a box in the cupboard): a static fact the search need not derive, dropped when the
    object is picked up."""
    pairs = []
    for name in world.location:
        seen, current, depth = {name}, name, 0
        while (where := world.location.get(current)) is not None and where[1] not in seen:
            relation, place = where
            depth += 1
            if depth >= 2 and relation == "in":
                pairs.append((name, place))
            seen.add(place)
            current = place
    return pairs


def identifiers(world: WorldState) -> dict[str, str]:
    """Scene name -> PDDL identifier, unique and valid."""
    result: dict[str, str] = {}
    used: set[str] = set()
    for name in sorted(world.objects):
        # a prefix keeps objects apart from predicate and type names ("faucet", "knife")
        ident = "o_" + (re.sub(r"[^a-z0-9]+", "_", name.lower()).strip("_") or "obj")
        base, n = ident, 2
        while ident in used:
            ident, n = f"{base}_{n}", n + 1
        used.add(ident)
        result[name] = ident
    return result


def _goal(fact: tuple[str, str, str | None], world: WorldState, ids: dict[str, str]) -> str:
    predicate, target, place = fact
    x = ids[target]
    p = ids[place] if place else ""
    if predicate == "at":
        return f"(or (inside {x} {p}) (ontop {x} {p}))"
    if predicate == "returned":
        home = world.origin.get(target)
        if home is None:
            return "(and)"
        relation = "inside" if home[0] == "in" else "ontop"
        return f"({relation} {x} {ids[home[1]]})"
    simple = {
        "in": f"(inside {x} {p})",
        "on": f"(ontop {x} {p})",
        "open": f"(opened {x})",
        "closed": f"(not (opened {x}))",
        "switched_on": f"(switchedon {x})",
        "switched_off": f"(not (switchedon {x}))",
        "held": f"(holding {x})",
    }
    if predicate in simple:
        return simple[predicate]
    return f"({_FACT[predicate]} {x})"


_UNUSABLE = frozenset(
    {"movable", "heater", "brewer", "knife", "container", "surface", "fillable", "faucet"}
    | {"infusion"}
)


def problem_text(
    world: WorldState,
    facts: Sequence[tuple[str, str, str | None]],
    banned: frozenset[str] = frozenset(),
) -> str:
    ids = identifiers(world)
    init: list[str] = []
    for name, obj in world.objects.items():
        for flag in _FLAGS:
            # a banned object is neither carried nor used as a tool, heater or receptacle
            if flag in obj.affordances and not (flag in _UNUSABLE and name in banned):
                init.append(f"({flag} {ids[name]})")
    # where a tap's water lands: any sink, and the place a tap is at (the garden wall)
    basins = {n for n in world.objects if "sink" in n.lower()}
    basins |= {
        place
        for name, obj in world.objects.items()
        if "faucet" in obj.affordances and (place := world.place_of(name)) is not None
    }
    init += [f"(basin {ids[n]})" for n in sorted(basins)]
    for name, (relation, place) in world.location.items():
        init.append(f"({'inside' if relation == 'in' else 'ontop'} {ids[name]} {ids[place]})")
    init += [f"(nested {ids[x]} {ids[c]})" for x, c in _nested(world)]
    init += [f"(opened {ids[n]})" for n in world.opened]
    init += [f"(switchedon {ids[n]})" for n in world.switched_on]
    init += [f"(found {ids[n]})" for n in world.found]
    init += [f"(near {ids[world.near]})"] if world.near in ids else []
    init += [f"({_FACT[f]} {ids[n]})" for f, n in world.facts if f in _FACT]
    init.append(f"(holding {ids[world.held]})" if world.held else "(handempty)")
    goals = " ".join(_goal(fact, world, ids) for fact in facts)
    objects = " ".join(sorted(ids.values()))
    return (
        f"(define (problem alignbot-task) (:domain alignbot-household)\n"
        f"  (:objects {objects} - item)\n  (:init {' '.join(sorted(init))})\n"
        f"  (:goal (and {goals})))\n"
    )


def actions_from_pddl(
    steps: Sequence[tuple[str, Sequence[str]]], world: WorldState, wait_minutes: str = "5"
) -> list[Action]:
    """Map PDDL plan steps back to vocabulary actions with scene names."""
    names = {ident: name for name, ident in identifiers(world).items()}
    actions = []
    for verb, args in steps:
        scene_args = [names.get(a, a) for a in args]
        if verb == "wait":
            scene_args = [wait_minutes]
        elif verb in ("cut", "tilt"):
            scene_args = scene_args[:1]  # the knife, the vessel poured into: implicit here
        actions.append(Action(action=verb, args=tuple(scene_args)))
    return actions
