"""The task library: what a household request asks for, as a goal in the domain.

Requests are read clause by clause ("cut the carrot and then saute it") into goal literals:
fetch-and-give, put X in/on Y, put away / tidy (each item where this member wants such things),
heat, boil, cook, cut, make coffee, open/close, switch on/off, secure the room. Objects are
named as people name them ("a drink", "the fruits", "the things on the counter", "it").
Where this member's placement rules are needed (tidying), a ``placement`` callback says where
an item goes; without one, an item goes where things of its kind already are, and if there is
no such place the request cannot be planned and the caller says so.
"""

from __future__ import annotations

import re
from collections.abc import Callable
from dataclasses import dataclass, field

from alignbot.domain.goals import Goal, GoalLiteral, ObjectQuery, candidates
from alignbot.domain.matching import singular, tokens
from alignbot.domain.world import WorldState
from alignbot.language.requests import (
    SAID,
    ClauseReading,
    RequestReader,
    offers,
)
from alignbot.language.spelling import household_words, spelled_out
from alignbot.planning.clause_reading import missing, read_clause
from alignbot.planning.mentions import PLURAL, PRONOUNS, Mentions
from alignbot.planning.phrases import (
    VERBS,
    clauses,
    generic_items,
    is_context,
    is_room,
    named_pairs,
    names_a_category,
    normalise,
    read_phrase,
    resolve_place,
    split_list,
    strip_particles,
    to_query,
    wanted_by_other,
    wanted_thing,
)

Placement = Callable[[str], str | None]  # object name -> where this member wants it, if known


@dataclass
class TaskReading:
    """The goal read from a request, and anything that kept it from being complete."""

    goal: Goal
    problems: list[str] = field(default_factory=list)
    explanation: str = ""  # what was understood and what can be done, when it cannot be planned

    @property
    def ok(self) -> bool:
        return bool(self.goal.literals) and not self.problems


_PARTS = frozenset({"door", "doors", "lid", "flap"})
# where what is fetched is served, best first; a workbench or worktop where there is no table
_SERVING: tuple[str, ...] = ("dining table", "coffee table", "kitchen table", "table", "counter")
_SERVING += ("desk", "worktop", "workbench", "work surface")


def _items(phrase: str, world: WorldState) -> list[str]:
    words = re.findall(r"[^\s,&]+|,|&", phrase)
    return [" ".join(item) for item in split_list(words, named_pairs(world))]


class GoalBuilder:
    def __init__(self, world: WorldState, placement: Placement | None) -> None:
        self.world = world
        self.placement = placement
        self.literals: list[GoalLiteral] = []
        self.problems: list[str] = []
        self.mentions = Mentions(world)
        self.picked: ObjectQuery | None = None  # "pick up X", held if nothing else is asked
        self.tentative: list[GoalLiteral] = []  # "take the milk out": a goal unless placed later
        self.securing = False  # "make it safe", "lock away": stored things are shut in

    # -- object phrases --------------------------------------------------------------------
    @property
    def last_object(self) -> str | None:
        return self.mentions.last

    def objects(
        self,
        text: str,
        exclude: str | None = None,
        collective: bool = False,
        movable: bool = True,
        needs: frozenset[str] = frozenset(),
    ) -> list[ObjectQuery]:
        """Queries for an object phrase; ``collective``: a category word means all of them;
        ``needs``: what the verb asks of a thing "it" may stand for (shut it: openable)."""
        text = self._owner_of_part(strip_particles(text.strip()))
        if text in PRONOUNS and self.mentions.last:
            said = self.mentions.referent(text, needs)
            several = len(said) == 1 and _several(self.world, said[0])
            if (text in PLURAL or collective) and several:
                return [ObjectQuery(text=said[0], quantifier="all", movable=True)]  # them: toys
            return [ObjectQuery(text=t) for t in said]
        queries: list[ObjectQuery] = []
        for item in _items(text, self.world):
            phrase = read_phrase(item, self.world)
            generic = generic_items(phrase, self.world, exclude)
            if generic is not None:
                if not generic:
                    self.problems.append(f'there is nothing to move for "{item}"')
                queries += [ObjectQuery(text=name) for name in generic]
                continue
            if (
                collective
                and phrase.quantifier == "the"
                and names_a_category(self.world, phrase.text)
            ):
                phrase.quantifier = "all"
            query = to_query(phrase, movable)
            there = [
                n for n in candidates(self.world, query) if self.world.place_of(n) == phrase.source
            ]
            if phrase.source is not None and query.quantifier == "all":
                if not candidates(self.world, query):
                    queries.append(query)  # "the pills off the counter": grounded later
                queries += [ObjectQuery(text=n) for n in there]
            else:
                queries.append(query)
        self.mentions.objects([q.text for q in queries])
        return queries

    def _owner_of_part(self, text: str) -> str:
        """ "the door" of a room with no door is the door of what was named ("hang the jeans
        in the wardrobe and close the door": the wardrobe); "the washing machine door" is the
        washing machine's."""
        words = text.split()
        if (
            not words
            or words[-1] not in _PARTS
            or any(words[-1] in self.world.tokens_of(n) for n in self.world.objects)
        ):
            return text
        owner = [w for w in words[:-1] if w not in ("the", "its", "a", "that", "this")]
        return " ".join(words[:-1]) if owner else "it"

    def place(self, text: str) -> ObjectQuery:
        text = strip_particles(text.strip())
        if text in PRONOUNS and self.mentions.last:  # "and a teaspoon in it"
            holds = frozenset({"container", "surface"})
            return ObjectQuery(text=self.mentions.referent(text, holds)[0])
        phrase = read_phrase(text, self.world)
        self.mentions.place(phrase.text)
        quantifier = "any" if phrase.quantifier == "all" else phrase.quantifier
        return ObjectQuery(text=phrase.text, quantifier=quantifier)

    def add(self, predicate: str, target: ObjectQuery, place: ObjectQuery | None = None) -> None:
        self.literals.append(GoalLiteral(predicate=predicate, target=target, place=place))

    def has_serving_place(self) -> bool:
        return any(p in name.lower() for name in self.world.objects for p in _SERVING)

    def serve_place(self, phrase: str | None) -> ObjectQuery | None:
        if phrase:
            return self.place(phrase)
        names = sorted(self.world.objects)
        for preferred in _SERVING:
            for name in names:
                if preferred in name.lower():
                    return ObjectQuery(text=name)
        self.problems.append("there is no table or counter to put it on; say where it should go")
        return None

    def home_for(self, name: str) -> str | None:
        """Where the member wants it; else where things of its kind already are."""
        home = self.placement(name) if self.placement else None
        return home or default_home(self.world, name)

    # -- clauses ---------------------------------------------------------------------------
    def clause(self, text: str) -> bool:
        if water_vessel(self.world, text) is not None:
            text = f"bring me {text}"  # "cup of water please"
        thing = wanted_thing(text)
        if thing is not None:
            states = _resultatives(thing)
            if states:  # "could I have the basket on the worktop and the door open"
                return all([self.clause(s) for s in states])
            mark = len(self.literals)
            read = self.clause(_wanted_as_request(thing))
            # "fancy a coke, bring one out to the bench": brought where a later clause says
            self.tentative += self.literals[mark:]
            return read
        if (thing := wanted_by_other(text)) is not None:
            text = f"give him {thing}"  # "sam wants his teddy": handed to sam
        for pattern, handler in _CLAUSES:
            match = pattern.match(text)
            if match:
                handler(self, match)
                return True
        return False


def _several(world: WorldState, text: str) -> bool:
    """Whether a phrase names several movable things here ("toys"), not one ("the teddy")."""
    query = ObjectQuery(text=text, quantifier="all", movable=True)
    return text not in world.objects and len(candidates(world, query)) > 1


def default_home(world: WorldState, name: str) -> str | None:
    """A guess without any reminder: the container or shelf holding most things of its kind."""
    category = world.objects[name].category
    best: tuple[int, str] | None = None
    for place, obj in world.objects.items():
        if place == name or "container" not in obj.affordances or "heater" in obj.affordances:
            continue
        company = sum(
            1
            for other in world.contents(place)
            if other != name and world.objects[other].category == category
        )
        if company and (best is None or company > best[0]):
            best = (company, place)
    if best is not None:
        return best[1]
    # a thing already shut away in a container is put away: it stays
    where = world.location.get(name)
    if (
        where is not None
        and where[0] == "in"
        and "heater" not in world.objects[where[1]].affordances
    ):
        return where[1]
    # else a plain receptacle (bowl, basket, box), not a pot or a cup
    receptacles = sorted(
        p
        for p, o in world.objects.items()
        if p != name
        and {"container", "movable"} <= o.affordances.flags
        and not {"fillable", "heater"} & o.affordances.flags
    )
    return receptacles[0] if receptacles else _storage_for(world, name)


# storage in a room, best first where nothing else says: shut away, then a drawer, then a box
_STORAGE = ("cabinet", "cupboard", "closet", "wardrobe", "drawer", "chest", "box", "crate")
_NOT_STORAGE = {"sink", "bin", "trash", "rubbish", "waste", "recycling", "basket", "hamper"}


def _storage_for(world: WorldState, name: str) -> str | None:
    """The room's storage for a thing no reminder places and no kind-mate shows: a fixed
    cabinet, cupboard, drawer or box (no appliance, sink or bin), one named for its kind first
    ("the toys": the toy box)."""
    item = world.tokens_of(name)
    best: tuple[tuple[int, int], str] | None = None
    for place, obj in sorted(world.objects.items()):
        flags = obj.affordances.flags
        words = set(re.findall(r"[a-z]+", place.lower()))
        if place == name or "container" not in flags or "movable" in flags:
            continue
        if {"heater", "switchable", "faucet"} & flags or words & _NOT_STORAGE:
            continue
        if (obj.category or "").lower() in ("appliance", "appliances"):
            continue
        rank = next((i for i, noun in enumerate(_STORAGE) if noun in words), len(_STORAGE))
        own = {str(v).lower() for v in obj.attributes.values()}  # its colour is no kind
        named_for = len({singular(w) for w in words - own} & item)
        score = (-named_for, rank)
        if best is None or score < best[0]:
            best = (score, place)
    return best[1] if best is not None else None


_RESULT_PLACE = re.compile(
    r"^(?P<obj>.+?)\s+(?:(?:up|back|out|down|over)\s+)?(?P<rel>on|onto|in|into|inside|next to|"
    r"by)\s+(?P<place>.+)$"
)
_RESULT_STATE = re.compile(r"^(?P<obj>.+?)\s+(?P<state>open|opened|closed|shut|on|off)$")
_STATE_VERB = {"open": "open", "opened": "open", "closed": "close", "shut": "close"}
_STATE_VERB |= {"on": "switch on", "off": "switch off"}


def _resultatives(thing: str) -> list[str]:
    """ "the basket up on the worktop and the door open": how things should end up, as
    requests; [] when the wanted thing is only a thing ("a coke")."""
    parts = re.split(r"\s+and\s+(?=(?:the|a|an|my|your|some|his|her)\b)", thing)
    said = []
    for part in parts:
        if (m := _RESULT_STATE.match(part)) is not None:
            said.append(f"{_STATE_VERB[m.group('state')]} {m.group('obj')}")
        elif (m := _RESULT_PLACE.match(part)) is not None:
            said.append(f"put {m.group('obj')} {m.group('rel')} {m.group('place')}")
        else:
            return []
    return said


def _wanted_as_request(thing: str) -> str:
    words = set(tokens(thing))
    if "coffee" in words:
        return "make coffee"
    if "toast" in words:
        return "make toast"
    if words & {"boiling", "hot"} and "water" in words:
        return "boil water"
    return f"bring me {thing}"


def _give(r: GoalBuilder, m: re.Match[str]) -> None:
    place = m.group("place")
    if place:  # "out to me on the bench": brought to the bench
        place = re.sub(r"^(?:me|us)\s+(?:on|at|in|by|onto|over)\s+", "", place.strip())
        place = None if place in ("me", "us") else place
    # given to someone else ("give him his teddy", "take it to sam"): handed over, held
    other = m.group("who") in _OTHERS or (place or "").strip() in _OTHERS
    mark = len(r.literals)
    _serve(r, m.group("obj"), None if other else place, hand_over=other)
    if m.group("who") is None and not place and m.group(0).split()[0] in ("get", "fetch", "grab"):
        # "get a tablet from under the sink and put it in the dishwasher": fetched for the
        # placement a later clause asks, not to be handed over (_settled)
        r.tentative += r.literals[mark:]


_OTHERS = ("him", "her", "them")


# "a cup of water (from the kitchen tap)", "some water from the tap": a tap is where water
# comes from, so it says nothing more than "water"
_OF_WATER = re.compile(
    r"^(?:a |an |some |the |my |another )?(?:(?P<vessel>[a-z -]+?) of )?(?:cold |fresh )?water"
    r"(?: (?:from|out of|at) (?:the )?(?:[a-z]+ )?(?:tap|faucet|sink))?$"
)


def water_vessel(world: WorldState, phrase: str) -> ObjectQuery | None:
    """ "a cup of water" where there is no water to pour but a tap: a cup filled at the tap."""
    match = _OF_WATER.match(phrase.strip())
    if match is None or candidates(world, ObjectQuery(text="water", movable=True)):
        return None
    if not any("faucet" in o.affordances for o in world.objects.values()):
        return None
    said_vessel = match.group("vessel")
    for said in (*([singular(said_vessel)] if said_vessel else []), "cup", "glass", "mug"):
        vessel = ObjectQuery(text=said, quantifier="any", movable=True)
        if any("fillable" in world.objects[n].affordances for n in candidates(world, vessel)):
            return vessel  # "a glass of water" where the only glass cannot hold water: a cup
    return None


def _serve(r: GoalBuilder, obj: str, place: str | None, hand_over: bool = False) -> None:
    if (vessel := water_vessel(r.world, obj)) is not None:  # "a glass of water": filled
        r.add("filled", vessel)
        r.mentions.objects([vessel.text])
        return
    # with no table or counter in the room, it is handed over: held at the end
    hand_over = hand_over or (not place and not r.has_serving_place())
    where = None if hand_over else r.serve_place(place)
    if where is None and not hand_over:
        return
    for query in r.objects(obj):
        if not (query.quantifier == "the" and not names_a_category(r.world, query.text)):
            query = ObjectQuery(text=query.text, quantifier="any", movable=True)
        if where is None:
            r.add("held", query)
        else:
            r.add("at", query, where)


def _take_out(r: GoalBuilder, m: re.Match[str]) -> None:
    """ "take the milk out (of the fridge)": fetched, as with "get me the milk", unless a later
    clause says where it goes ("... and put it on the bed")."""
    mark = len(r.literals)
    _serve(r, m.group("obj"), None)
    r.tentative += r.literals[mark:]


def _pour(r: GoalBuilder, m: re.Match[str]) -> None:
    """ "pour me a glass (of it)": the drink named, else the thing just named, is served;
    "pour me a drink from the white bottle": the bottle (from the fridge: a drink there)."""
    if m.group("source"):
        _serve(r, f"a drink from {m.group('source')}", None)
        return
    _serve(r, m.group("obj") or ("it" if r.last_object else "a drink"), None)


def _put(r: GoalBuilder, m: re.Match[str]) -> None:
    where = r.place(m.group("place"))
    if m.group("rel") in _BESIDE:  # "by the hob": where the hob stands
        where = _beside(r.world, where)
    for query in r.objects(m.group("obj"), exclude=where.text, collective=True):
        r.add("at", query, where)
    if (r.securing or m.group("verb") in ("lock", "secure")) and candidates(r.world, where):
        r.add("closed", where)


_BESIDE = ("next to", "by", "beside", "near")


def _beside(world: WorldState, place: ObjectQuery) -> ObjectQuery:
    found = candidates(world, place)
    holder = world.place_of(found[0]) if found else None
    return ObjectQuery(text=holder) if holder else place


def _put_away(r: GoalBuilder, m: re.Match[str]) -> None:
    phrase = (m.group("obj") or "").strip() or "things"
    if is_room(r.world, phrase):  # "tidy up the bathroom": the room's things
        phrase = "things"
    surface = resolve_place(r.world, phrase)
    things = candidates(r.world, ObjectQuery(text=read_phrase(phrase, r.world).text, movable=True))
    if surface is not None and not things:  # "the toys" are toys, not the toy box
        phrase = f"things on {surface}"  # "tidy up the table": what is on it
    names: list[str] = []
    for query in r.objects(phrase, collective=True):
        found = candidates(r.world, query)
        if not found:
            r.problems.append(f'nothing in the scene matches "{query.text}"')
        names.extend(found if query.quantifier == "all" else found[:1])
    for name in dict.fromkeys(names):
        home = r.home_for(name)
        if home is None:
            r.problems.append(f'no reminder says where "{name}" goes: tell me once')
        elif not r.world.is_at(name, home):
            r.add("at", ObjectQuery(text=name), ObjectQuery(text=home))
    if not names and not r.problems:
        r.problems.append("there is nothing to put away")


def _put_on(r: GoalBuilder, m: re.Match[str]) -> None:
    """ "put the telly on": switched on; "put the kettle on": a kettle is put on to boil;
    "put a wash on": the washing machine loaded and run."""
    said = {singular(w) for w in re.findall(r"[a-z]+", m.group("obj"))}
    unnamed = not candidates(r.world, ObjectQuery(text=m.group("obj").strip()))
    if said & set(_RUNS) and unnamed and _run_machine(r, _Said(m.group("obj"), "put")):
        return
    for query in r.objects(m.group("obj"), movable=False, needs=_NEEDS["switched_on"]):
        found = candidates(r.world, query)
        boils = (
            bool(found) and {"heater", "fillable"} <= r.world.objects[found[0]].affordances.flags
        )
        r.add("boiled" if boils else "switched_on", query)


# what a machine is loaded with, as people say it, most likely first: a washing machine takes
# the laundry, a dishwasher the dirty dishes
_LOADS = (
    (("dishwasher",), ("dirty dishes", "dishes", "plates")),
    (("washing machine", "washer", "washing-machine"), ("laundry", "dirty clothes", "washing")),
    (("dryer", "drier"), ("wet laundry", "laundry")),
)
# a machine's run named as a thing: "put a wash on", "stick the washing on"
_RUNS = {"wash": "washer", "washing": "washer", "laundry": "washer", "load": "washer"}
_RUNS |= {"dishes": "dishwasher", "dishwasher": "dishwasher"}


def _machine(world: WorldState, kind: str) -> str | None:
    """The scene's washing machine (a switchable container named for washing) or dishwasher."""
    for name, obj in sorted(world.objects.items()):
        words = name.lower()
        if not {"container", "switchable"} <= obj.affordances.flags:
            continue
        if kind == "dishwasher" and "dishwasher" in words:
            return name
        if kind == "washer" and "wash" in words and "dish" not in words:
            return name
    return None


def _load_of(world: WorldState, machine: str) -> str | None:
    """What goes in a machine ("load the washer"): the scene's laundry for a washing machine."""
    name = machine.lower()
    for machines, loads in _LOADS:
        if any(m in name for m in machines) and not ("dish" in name and "dish" not in machines[0]):
            for load in loads:
                if candidates(world, ObjectQuery(text=load, quantifier="all", movable=True)):
                    return load
    return None


def _load(r: GoalBuilder, m: re.Match[str] | _Said) -> None:
    """ "load the washer (with the towels)": what it takes put in it; "put a wash on", "wash
    the laundry": loaded and switched on."""
    where = r.place(m.group("place"))
    found = candidates(r.world, where)
    said = (m.groupdict().get("obj") or "").strip()
    # "the washer" matching nothing yet is grounded by the clause reader, as any phrase
    usual = _load_of(r.world, found[0]) if found else "laundry"
    if not said and usual is None:
        r.problems.append(f'I do not know what goes in "{found[0]}": say what to load')
        return
    queries = (
        r.objects(said, exclude=where.text, collective=True)
        if said
        else [ObjectQuery(text=str(usual), quantifier="all", movable=True)]
    )
    for query in queries:
        r.add("at", _whole_load(r.world, query), where)
    r.mentions.objects([where.text])  # "... and start it": the machine


def _whole_load(world: WorldState, query: ObjectQuery) -> ObjectQuery:
    """ "the towels", "the dirty laundry": a load is all of them, not one."""
    wider = query.model_copy(update={"quantifier": "all", "movable": True})
    if query.quantifier == "the" and len(candidates(world, wider)) != 1:
        return wider
    return query


def _run_machine(r: GoalBuilder, m: re.Match[str] | _Said) -> bool:
    """ "put a wash on", "do the laundry", "wash the dirty towels": the washing machine loaded
    (with what was named, else its usual load) and switched on; False if there is none."""
    said = m.group("obj")
    words = [singular(w) for w in re.findall(r"[a-z]+", said)]
    kind = next((_RUNS[w] for w in reversed(words) if w in _RUNS), None)
    if kind is None:  # "wash the towels": clothes and linen in the washer, the rest dishes
        found = candidates(r.world, ObjectQuery(text=said, quantifier="all", movable=True))
        fabric = any(r.world.tokens_of(n) & _FABRIC for n in found)
        kind = "washer" if fabric else "dishwasher"
    machine = _machine(r.world, kind)
    if machine is None:
        return False
    named = said if m.group("verb") in ("wash", "launder") else ""
    mark = len(r.literals)
    if named:
        where = ObjectQuery(text=machine)
        for query in r.objects(named, exclude=machine, collective=True):
            r.add("at", _whole_load(r.world, query), where)
    else:
        _load(r, _Said(machine, "load", key="place"))
    if len(r.literals) == mark and not r.problems:
        return False
    r.add("switched_on", ObjectQuery(text=machine))
    r.mentions.objects([machine])
    return True


_FABRIC = {"laundry", "clothing", "clothes", "towel", "linen", "bedding", "sheet", "cotton"}
_FABRIC |= {"denim", "wool", "sock", "shirt", "jeans", "washing"}


def _wash(r: GoalBuilder, m: re.Match[str]) -> None:
    if not _run_machine(r, m):
        r.problems.append(f'there is no machine here to wash "{m.group("obj")}" in')


def _mention(r: GoalBuilder, m: re.Match[str]) -> None:
    """ "pick up the toys (and put them ...)": a means, not a goal; it names what "them" is.
    Said alone of one thing ("pick up the toy car off the floor"), the robot ends holding it."""
    queries = r.objects(m.group("obj"), collective=True)
    r.picked = queries[0] if len(queries) == 1 and queries[0].quantifier != "all" else None


# what a state change asks of the thing ("shut it": the box, not the teddy in it)
_NEEDS = {
    "open": frozenset({"openable"}),
    "closed": frozenset({"openable"}),
    "switched_on": frozenset({"switchable"}),
    "switched_off": frozenset({"switchable"}),
    "cut": frozenset({"cuttable"}),
    "filled": frozenset({"fillable"}),
}


def _state(predicate: str) -> Callable[[GoalBuilder, re.Match[str]], None]:
    def handler(r: GoalBuilder, m: re.Match[str]) -> None:
        needs = _NEEDS.get(predicate, frozenset())
        said = m.group("obj")
        if predicate.startswith("switched") and (tap := _tap_for(r.world, said)) is not None:
            said = tap  # "stop the water", "turn the water off": the tap that runs it
        for query in r.objects(said, movable=False, needs=needs):
            r.add(predicate, _able(r.world, query, needs))

    return handler


def _tap_for(world: WorldState, said: str) -> str | None:
    """ "the water" to switch, where no water is switchable: the scene's one running tap (or
    its only tap)."""
    if set(tokens(said)) != {"water"}:
        return None
    taps = sorted(n for n, o in world.objects.items() if "faucet" in o.affordances)
    running = [n for n in taps if n in world.switched_on]
    chosen = running if len(running) == 1 else taps
    return chosen[0] if len(chosen) == 1 else None


def _able(world: WorldState, query: ObjectQuery, needs: frozenset[str]) -> ObjectQuery:
    """ "cut the bread" with a bread knife and two loaves: the things the verb can act on
    (a loaf is cuttable, the knife is not), when the best match by name cannot be."""
    found = candidates(world, query)
    if not needs or query.quantifier != "the" or not found:
        return query
    if any(needs <= world.objects[n].affordances.flags for n in found):
        return query
    wider = candidates(world, query.model_copy(update={"quantifier": "any"}))
    able = [n for n in wider if needs <= world.objects[n].affordances.flags]
    if len(able) == 1:
        return query.model_copy(update={"text": able[0]})
    return query.model_copy(update={"quantifier": "any"}) if able else query


class _Said:
    """A match-like view of words a handler reads again ("put a wash on": obj "a wash")."""

    def __init__(self, obj: str, verb: str, key: str = "obj") -> None:
        self._groups = {key: obj, "verb": verb}

    def group(self, key: str) -> str:
        return self._groups.get(key, "")

    def groupdict(self) -> dict[str, str]:
        return dict(self._groups)


def _fill_water(r: GoalBuilder, m: re.Match[str]) -> None:
    """ "fill me a cup of water": the cup filled."""
    vessel = water_vessel(r.world, m.group("obj"))
    if vessel is None:
        _state("filled")(r, m)
        return
    r.add("filled", vessel)
    r.mentions.objects([vessel.text])


def _boil(r: GoalBuilder, m: re.Match[str]) -> None:
    vessel = m.group("vessel")
    query = r.place(vessel) if vessel else ObjectQuery(text="pot", quantifier="any")
    if not vessel and not candidates(r.world, query):
        query = ObjectQuery(text="kettle", quantifier="any")
    r.add("boiled", query)


def _cook(r: GoalBuilder, m: re.Match[str]) -> None:
    vessel = m.group("vessel")
    for query in r.objects(m.group("obj")):
        if vessel:
            r.add("in", query, r.place(vessel))
        elif m.group("verb") in ("saute", "sautee", "fry", "stir-fry", "stir fry"):
            r.add("in", query, ObjectQuery(text="pan", quantifier="any"))
        r.add("heated", query)


def _toast(r: GoalBuilder, m: re.Match[str]) -> None:
    toasters = ObjectQuery(text="toaster", quantifier="any")
    phrase = m.group("obj") or "some bread"
    for query in r.objects(phrase):
        if query.quantifier == "the" and not candidates(r.world, query):
            query = ObjectQuery(text=query.text, quantifier="any", movable=True)
        if candidates(r.world, toasters):
            r.add("in", query, toasters)
        r.add("heated", query)


def _coffee(r: GoalBuilder, m: re.Match[str]) -> None:
    cup = r.place(m.group("cup")) if m.group("cup") else ObjectQuery(text="mug", quantifier="any")
    if not candidates(r.world, cup):
        cup = ObjectQuery(text="cup", quantifier="any")
    r.add("brewed", ObjectQuery(text=cup.text, quantifier="any", var="coffee"))


def _secure(r: GoalBuilder, m: re.Match[str]) -> None:
    del m
    for name, obj in sorted(r.world.objects.items()):
        if "openable" in obj.affordances and r.world.is_open(name):
            r.add("closed", ObjectQuery(text=name))
        if "heater" in obj.affordances and name in r.world.switched_on:
            r.add("switched_off", ObjectQuery(text=name))


_OBJ = r"(?P<obj>.+?)"
_PUT_VERBS = (
    r"put|place|move|store|keep|set|leave|drop|stash|pack|load|sort|gather|arrange|"
    r"collect|tidy|clear|clean|lock|secure|return|pick up|throw|organi[sz]e|hang|drape|pop|"
    r"stick|chuck|shove|bung|plonk|push|tuck|slide|load"
)
_CLAUSES: list[tuple[re.Pattern[str], Callable[[GoalBuilder, re.Match[str]], None]]] = [
    (
        re.compile(
            r"^(?:make|brew|prepare|pour)(?: me| us)? (?:a |some |the )?(?:cup of |mug of )?"
            r"coffee(?: (?:in|into) (?P<cup>.+))?$"
        ),
        _coffee,
    ),
    (re.compile(r"^(?:make|prepare)(?: me| us)? (?:some |a )?toast(?P<obj>)$"), _toast),
    (re.compile(r"^toast (?P<obj>.+)$"), _toast),
    (re.compile(r"^boil (?:some )?water(?: (?:in|with) (?P<vessel>.+))?$"), _boil),
    (re.compile(r"^boil (?P<vessel>.+?)(?: of water)?$"), _boil),
    (
        re.compile(
            r"^(?P<verb>"
            + _PUT_VERBS
            + r")\s+(?:away\s+|up\s+)?"
            + _OBJ
            + r"\s+(?:(?:away|back|up|together|out)\s+)?(?P<rel>into|inside of|inside|in|onto|"
            r"on top of|on|over|to|next to|by|beside|near)\s+(?P<place>.+)$"
        ),
        _put,
    ),
    (
        re.compile(
            r"^(?P<verb>take|bring|carry)\s+" + _OBJ + r"\s+(?:back\s+)?(?P<rel>to|into|in)\s+"
            r"(?P<place>(?!me\b).+)$"
        ),
        _put,
    ),
    (
        # "get the stain remover out of the cupboard onto the worktop": moved there
        re.compile(
            r"^(?P<verb>get|take|fetch|grab|bring|move)\s+(?!(?:me|us)\b)" + _OBJ + r"\s+"
            r"(?:out of|out from|from|off of|off)\s+.+?\s+(?P<rel>onto|into|on|in|to)\s+"
            r"(?P<place>.+)$"
        ),
        _put,
    ),
    (
        re.compile(r"^(?:take|get|fetch|grab)\s+" + _OBJ + r"\s+out(?:\s+of\s+.+)?$"),
        _take_out,
    ),
    (
        # "chuck us a cola": thrown to the speaker is handed over
        re.compile(
            r"^(?:chuck|toss|lob|throw|bung|sling)\s+(?P<who>me|us)\s+"
            + _OBJ
            + r"(?:\s+(?:to|on|onto)\s+(?P<place>.+))?$"
        ),
        _give,
    ),
    (
        re.compile(
            r"^pour(?: me| us)?(?: a| another| some)?(?: glass| cup| mug| drink| one)?"
            r"(?: of (?P<obj>.+)| from (?P<source>.+))?$"
        ),
        _pour,
    ),
    (
        re.compile(
            r"^(?P<verb>lay|set)\s+(?P<place>(?:the\s+)?[a-z ]*?table)(?P<rel>)"
            r"(?:\s*:\s*|\s+with\s+)(?P<obj>.+)$"
        ),
        _put,
    ),
    (re.compile(r"^(?:put|stick|pop|get)\s+" + _OBJ + r"\s+on$"), _put_on),
    # "load the washer with the towels" = put the towels in the washer; "load the dishwasher"
    (
        re.compile(
            r"^(?:load|stock|fill)\s+(?:up\s+)?(?P<place>.+?)\s+with\s+(?P<obj>(?!water\b).+)$"
        ),
        _load,
    ),
    (re.compile(r"^load\s+(?:up\s+)?(?P<place>.+?)(?:\s+up)?$"), _load),
    (re.compile(r"^(?P<verb>wash|launder)\s+(?P<obj>.+)$"), _wash),
    (
        re.compile(
            r"^(?P<verb>do|run|start|put on)\s+(?:the\s+|a\s+|some\s+)?(?P<obj>washing|laundry|"
            r"dishes|wash|load(?: of washing)?)$"
        ),
        _wash,
    ),
    # "start the washing machine", "run the dishwasher": switched on
    (
        re.compile(r"^(?:start|run|set off|kick off)\s+" + _OBJ + r"(?:\s+(?:going|up|off))?$"),
        _state("switched_on"),
    ),
    (re.compile(r"^(?:pick up|grab|take|lift)\s+(?!(?:me|us)\b)" + _OBJ + r"$"), _mention),
    (re.compile(r"^pick\s+" + _OBJ + r"\s+up\s+(?:off|from)\s+.+$"), _mention),
    (
        re.compile(r"^(?:secure|childproof|make)\b.*\b(?:safe|secure|childproof)\b.*$|^secure$"),
        _secure,
    ),
    (re.compile(r"^(?:put|tidy|clear|clean|pack|store)\s+(?:away|up)\s*(?P<obj>.*)$"), _put_away),
    (re.compile(r"^(?:put|tidy|clear|clean|pick)\s+(?P<obj>.+?)\s+(?:away|up)$"), _put_away),
    (
        re.compile(
            r"^(?:organi[sz]e|tidy|arrange|sort|declutter|clear|clean)\s*(?:up\s+)?"
            r"(?P<obj>.*)$"
        ),
        _put_away,
    ),
    (
        re.compile(
            r"^(?:give|bring|hand|get(?! rid of)|fetch|serve|pass|grab)\s+"
            r"(?:(?P<who>me|us|him|her|them)\s+)?"
            + _OBJ
            + r"(?:\s+(?:to|on|onto)\s+(?P<place>.+))?$"
        ),
        _give,
    ),
    (
        re.compile(r"^(?:heat|warm|reheat)(?: up)?\s+" + _OBJ + r"(?: up)?(?: (?:on|in) .+)?$"),
        _state("heated"),
    ),
    (
        re.compile(
            r"^(?P<verb>cook|saute|sautee|fry|stir-fry|stir fry|roast|bake|steam)\s+"
            + _OBJ
            + r"(?:\s+(?:in|on)\s+(?P<vessel>.+))?$"
        ),
        _cook,
    ),
    (
        # "... with the bread knife": the tool is the planner's to choose among the knives
        re.compile(
            r"^(?:cut|slice|chop|dice|halve)(?: up)?\s+"
            + _OBJ
            + r"(?: up)?(?:\s+(?:with|using)\s+(?:the |a |my |your )?[a-z' -]*(?:knife|cleaver))?$"
        ),
        _state("cut"),
    ),
    (re.compile(r"^(?:open)\s+" + _OBJ + r"$"), _state("open")),
    (re.compile(r"^(?:close|shut)\s+" + _OBJ + r"$"), _state("closed")),
    (re.compile(r"^(?:switch|turn)\s+on\s+" + _OBJ + r"$"), _state("switched_on")),
    (re.compile(r"^(?:switch|turn)\s+" + _OBJ + r"\s+on$"), _state("switched_on")),
    (re.compile(r"^(?:switch|turn)\s+off\s+" + _OBJ + r"$"), _state("switched_off")),
    (re.compile(r"^(?:stop|shut off)\s+" + _OBJ + r"(?:\s+running)?$"), _state("switched_off")),
    (re.compile(r"^(?:switch|turn)\s+" + _OBJ + r"\s+off$"), _state("switched_off")),
    (re.compile(r"^fill\s+(?:me\s+|us\s+)?(?P<obj>.+? of (?:cold )?water)$"), _fill_water),
    (
        re.compile(
            r"^fill\s+(?:me\s+|us\s+)?" + _OBJ + r"(?: (?:up|with water|with some water))?"
            r"(?: (?:at|from|under|in) (?:the )?(?:[a-z]+ )?(?:tap|faucet|sink))?$"
        ),
        _state("filled"),
    ),
    # "toys away!", "meds away, the little one is crawling about": put away, verb unsaid
    (
        re.compile(r"^(?!(?:" + "|".join(sorted(VERBS)) + r")\b)(?P<obj>[a-z].*?)\s+away$"),
        _put_away,
    ),
]


def read_task(
    task: str,
    world: WorldState,
    placement: Placement | None = None,
    language: RequestReader | None = None,
) -> TaskReading:
    """The goal a request asks for in this world.

    Each clause is read by the grammar first (fast, no model); a clause it cannot read, or whose
    objects match nothing here, goes to the trained reader (shape head + grounding), whose
    reading is rephrased plainly and built into literals the same way.
    """
    reader = GoalBuilder(world, placement)
    language = language or RequestReader(world)
    # text speak spelled out ("put em", "b4"); typos are left to grounding, which knows the scene
    text = normalise(spelled_out(task, household_words(world.objects), mend=False))
    reader.securing = bool(re.search(r"\b(?:safe|secure|lock|childproof)\b", text))
    parts = clauses(text)
    if not parts:
        reader.problems.append("the task is empty")
    pending: list[ClauseReading] = []  # "I'm parched": a request only if nothing else is
    failed: list[ClauseReading] = []
    for clause in parts:
        outcome = read_clause(reader, language, _someone_served(clause, world))
        if isinstance(outcome, ClauseReading):
            pending_one = outcome.indirect and not outcome.problems
            (pending if pending_one else failed).append(outcome)
    if not reader.literals:
        for reading in pending[:1]:
            if reading.phrasing and reader.clause(reading.phrasing):
                reading.problems += missing(world, reader.literals)
            if reading.problems or not reader.literals:
                reader.literals.clear()
                failed.append(reading)
    reader.literals = _settled(reader)
    if not reader.literals and not reader.problems and reader.picked is not None:
        reader.add("held", reader.picked)
    understood: list[ClauseReading] = []
    for reading in failed:
        # context around a request ("the kids are coming") is fine; an unread request is not
        if reader.literals and (reading.intent in (None, "none") or is_context(reading.clause)):
            continue
        reader.problems += reading.problems or [
            f'cannot read "{reading.clause}" as a household task'
        ]
        understood.append(reading)
    for literal in reader.literals:
        for query in (literal.target, literal.place):
            if query is not None and not candidates(world, query):
                reader.problems.append(f'nothing in the scene matches "{query.text}"')
    return TaskReading(
        goal=Goal(literals=list(dict.fromkeys(reader.literals)), description=task),
        problems=list(dict.fromkeys(reader.problems)),
        explanation=explain(world, understood, language) if understood else "",
    )


_SERVED = re.compile(
    r"^(?P<verb>(?:give|bring|hand|get|fetch|serve|pass|pour|make|grab|take))\s+"
    r"(?P<who>(?:(?:the|my|our|little)\s+)?[a-z]+)\s+"
    r"(?=(?:a|an|some|the|my|his|her|their|another|one|two|three|\d+)\b)"
)


def _someone_served(clause: str, world: WorldState) -> str:
    """ "get Rosa a cup of water", "give the kids some juice": the person served is left out of
    the thing asked for (read as "get them ..."); the safety layer still reads who it is from
    the request itself. A word that names something in the scene is not a person."""
    match = _SERVED.match(clause)
    if match is None:
        return clause
    who = match.group("who").split()[-1]
    if who in ("me", "us", "him", "her", "them", "it") or _names_an_object(world, who):
        return clause
    return f"{match.group('verb')} them {clause[match.end() :]}"


def _names_an_object(world: WorldState, word: str) -> bool:
    """Whether ``word`` is a word of some object's name, category or attributes ("Rosa's
    beaker" names an owner: Rosa is no object)."""
    known = {t for name in world.objects for t in world.tokens_of(name)}
    owners = {m.group(1) for name in world.objects for m in re.finditer(r"(\w+)'s?\b", name)}
    return singular(word) in known and word not in owners


def _settled(reader: GoalBuilder) -> list[GoalLiteral]:
    """Without the fetches a later clause made a means ("take it out ... put it on the bed",
    "... and heat it")."""
    placed = {lit.target.text for lit in reader.literals if lit not in reader.tentative}
    return [
        lit
        for lit in reader.literals
        if not (lit in reader.tentative and lit.target.text in placed)
    ]


def explain(world: WorldState, readings: list[ClauseReading], language: RequestReader) -> str:
    """ "I understood: bring you a beer, but there is no beer here; I can bring: cola, ..." """
    said = [r.said() for r in readings if r.said()]
    if not said:
        return ""
    first = readings[0]
    problems = "; ".join(dict.fromkeys(p for r in readings for p in r.problems))
    text = f"I understood: {'; '.join(said)}" + (f", but {problems}" if problems else "")
    options = offers(world, first, language.grounder)
    if options and first.intent:
        verb = SAID.get(first.intent, "do").split()[0]
        text += f"; I can {verb}: {', '.join(options)}"
    return text
