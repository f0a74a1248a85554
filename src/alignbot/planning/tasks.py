"""The task library: what a household request asks for, as a goal in the domain.

Requests are read clause by clause ("cut the carrot and then saute it") into goal literals:
fetch-and-give, put X in/on Y, put away / tidy (each item where this member wants such things),
heat, boil, cook, cut, make coffee, open/close, switch on/off, secure the room. Objects are
named as people name them ("a drink", "the fruits", "the things on the counter", "it").
Where this member's placement rules are needed (tidying), a ``placement`` callback says where
an item goes; with no rule for an item the request cannot be planned and the caller says so.
"""

from __future__ import annotations

import re
from collections.abc import Callable
from dataclasses import dataclass, field

from alignbot.domain.goals import Goal, GoalLiteral, ObjectQuery, candidates
from alignbot.domain.matching import singular
from alignbot.domain.world import WorldState

Placement = Callable[[str], str | None]  # object name -> where this member wants it, if known

_POLITE = re.compile(
    r"^(?:(?:hey|hi|ok|okay|robot|please|kindly|now|so)\b[\s,!]*|"
    r"(?:can|could|would|will) you(?: please)?\s+|"
    r"i(?:'d| would) like you to\s+|i want you to\s+|i need you to\s+|"
    r"(?:go|come) and\s+|help me\s+|let's\s+|time to\s+)+"
)
_SPLIT = re.compile(r"\s*(?:,\s*)?\b(?:and then|then|after that|afterwards|and also)\b\s*|;\s*")
_GENERIC = {"thing", "item", "stuff", "everything", "object", "belonging", "all"}
_ANY_WORDS = ("a ", "an ", "some ", "something ", "any ", "one ", "another ")
_ALL_WORDS = ("all the ", "all of the ", "all ", "every ", "each ", "both ")


@dataclass
class TaskReading:
    """The goal read from a request, and anything that kept it from being complete."""

    goal: Goal
    problems: list[str] = field(default_factory=list)

    @property
    def ok(self) -> bool:
        return bool(self.goal.literals) and not self.problems


def normalise(task: str) -> str:
    text = " ".join(task.lower().replace("’", "'").split())
    text = re.sub(r"[.!?]+$", "", text).strip()
    text = re.sub(r"\bplease\b", "", text)
    text = _POLITE.sub("", text).strip(" ,")
    text = re.sub(r"\s+for me$", "", text)
    text = re.sub(r"\bsomething (?:cold |nice |good )?to (drink|eat)\b",
                  lambda m: "a drink" if m.group(1) == "drink" else "a snack", text)
    return " ".join(text.split())


def _query(phrase: str, movable: bool = False) -> ObjectQuery:
    phrase = phrase.strip()
    phrase = re.sub(r"^something to (drink|eat)$", lambda m: "drink" if m.group(1) == "drink"
                    else "snack", phrase)
    for prefix in _ALL_WORDS:
        if phrase.startswith(prefix):
            return ObjectQuery(text=phrase[len(prefix):], quantifier="all", movable=movable)
    for prefix in _ANY_WORDS:
        if phrase.startswith(prefix):
            rest = re.sub(r"^something ", "", phrase[len(prefix):])
            return ObjectQuery(text=rest, quantifier="any", movable=movable)
    bare = re.sub(r"^(?:the|my|our|your|this|that|these|those)\s+", "", phrase)
    last = bare.split()[-1] if bare.split() else bare
    plural = singular(last) != last and not last.endswith("ss")
    return ObjectQuery(text=bare, quantifier="all" if plural else "the", movable=movable)


def _items(phrase: str) -> list[str]:
    parts = re.split(r",\s*(?:and\s+)?|\s+and\s+|\s*&\s*", phrase)
    return [p.strip() for p in parts if p.strip()]


def _generic_items(phrase: str, world: WorldState, exclude: str | None) -> list[str] | None:
    """"the things on the counter" -> the movable objects there; None if not generic."""
    match = re.match(r"^(?:all\s+)?(?:the\s+)?(\w+)(?:\s+(?:on|in|from|off|inside)\s+(?:the\s+)?(.+))?$",
                     phrase)
    if not match or singular(match.group(1)) not in _GENERIC:
        return None
    source = match.group(2)
    names = []
    for name, obj in world.objects.items():
        if "movable" not in obj.affordances or name == exclude:
            continue
        place = world.place_of(name)
        if source is not None and (place is None or place.lower() != source.lower()):
            continue
        names.append(name)
    return sorted(names)


class _Reader:
    def __init__(self, world: WorldState, placement: Placement | None) -> None:
        self.world = world
        self.placement = placement
        self.literals: list[GoalLiteral] = []
        self.problems: list[str] = []
        self.last_object: str | None = None

    # -- object phrases --------------------------------------------------------------------
    def objects(self, phrase: str, exclude: str | None = None) -> list[ObjectQuery]:
        phrase = phrase.strip()
        if phrase in ("it", "them", "that", "this") and self.last_object:
            return [ObjectQuery(text=self.last_object)]
        generic = _generic_items(phrase, self.world, exclude)
        if generic is not None:
            if not generic:
                self.problems.append(f'there is nothing to move for "{phrase}"')
            return [ObjectQuery(text=name) for name in generic]
        queries = [_query(item, movable=True) for item in _items(phrase)]
        if queries:
            self.last_object = queries[-1].text
        return queries

    def place(self, phrase: str) -> ObjectQuery:
        return _query(phrase)

    def add(self, predicate: str, target: ObjectQuery, place: ObjectQuery | None = None) -> None:
        self.literals.append(GoalLiteral(predicate=predicate, target=target, place=place))  # type: ignore[arg-type]

    def serve_place(self, phrase: str | None) -> ObjectQuery | None:
        if phrase:
            return self.place(phrase)
        names = sorted(self.world.objects)
        for preferred in ("dining table", "coffee table", "kitchen table", "table", "counter",
                          "desk"):
            for name in names:
                if preferred in name.lower():
                    return ObjectQuery(text=name)
        self.problems.append("there is no table or counter to put it on; say where it should go")
        return None

    # -- clauses ---------------------------------------------------------------------------
    def clause(self, text: str) -> None:
        for pattern, handler in _CLAUSES:
            match = pattern.match(text)
            if match:
                handler(self, match)
                return
        self.problems.append(f'cannot read "{text}" as a household task')


def _give(r: _Reader, m: re.Match[str]) -> None:
    where = r.serve_place(m.group("place"))
    if where is None:
        return
    for query in r.objects(m.group("obj")):
        if query.quantifier == "the" and not query.text.startswith(("the ", "my ")):
            query = ObjectQuery(text=query.text, quantifier="any", movable=True)
        r.add("at", query, where)


def _put(r: _Reader, m: re.Match[str]) -> None:
    relation = m.group("rel")
    predicate = "at"
    if relation in ("on", "onto", "on top of"):
        predicate = "at"
    where = r.place(m.group("place"))
    for query in r.objects(m.group("obj"), exclude=where.text):
        r.add(predicate, query, where)


def _put_away(r: _Reader, m: re.Match[str]) -> None:
    phrase = m.group("obj") or "things"
    names: list[str] = []
    for query in r.objects(phrase):
        found = candidates(r.world, query)
        if not found:
            r.problems.append(f'nothing in the scene matches "{query.text}"')
        names.extend(found if query.quantifier == "all" else found[:1])
    placed = 0
    for name in dict.fromkeys(names):
        home = r.placement(name) if r.placement else None
        if home is None:
            if phrase not in ("things", "everything", "stuff", "items"):
                r.problems.append(f'no reminder says where "{name}" goes: tell me once')
            continue
        r.add("at", ObjectQuery(text=name), ObjectQuery(text=home))
        placed += 1
    if not placed and not r.problems:
        r.problems.append("no reminder says where these things go: tell me once")


def _state(predicate: str) -> Callable[[_Reader, re.Match[str]], None]:
    def handler(r: _Reader, m: re.Match[str]) -> None:
        for query in r.objects(m.group("obj")):
            r.add(predicate, ObjectQuery(text=query.text, quantifier=query.quantifier))
    return handler


def _boil(r: _Reader, m: re.Match[str]) -> None:
    vessel = m.group("vessel")
    query = r.place(vessel) if vessel else ObjectQuery(text="pot", quantifier="any")
    if not vessel and not candidates(r.world, query):
        query = ObjectQuery(text="kettle", quantifier="any")
    r.add("boiled", query)


def _cook(r: _Reader, m: re.Match[str]) -> None:
    for query in r.objects(m.group("obj")):
        if m.group("verb") in ("saute", "sautee", "fry", "stir-fry", "stir fry"):
            r.add("in", query, ObjectQuery(text="pan", quantifier="any"))
        r.add("heated", query)


def _coffee(r: _Reader, m: re.Match[str]) -> None:
    cup = ObjectQuery(text="mug", quantifier="any")
    if not candidates(r.world, cup):
        cup = ObjectQuery(text="cup", quantifier="any")
    r.add("brewed", ObjectQuery(text=cup.text, quantifier="any", var="coffee"))


def _secure(r: _Reader, m: re.Match[str]) -> None:
    for name, obj in sorted(r.world.objects.items()):
        if "openable" in obj.affordances and r.world.is_open(name):
            r.add("closed", ObjectQuery(text=name))
        if "heater" in obj.affordances and name in r.world.switched_on:
            r.add("switched_off", ObjectQuery(text=name))
    if r.placement:
        for name, obj in sorted(r.world.objects.items()):
            home = r.placement(name) if "movable" in obj.affordances else None
            if home is not None and not r.world.is_at(name, home):
                r.add("at", ObjectQuery(text=name), ObjectQuery(text=home))
    if not r.literals:
        r.problems.append("everything is already closed and switched off")


_OBJ = r"(?P<obj>.+?)"
_CLAUSES: list[tuple[re.Pattern[str], Callable[[_Reader, re.Match[str]], None]]] = [
    (re.compile(r"^make (?:me |us )?(?:a |some |the )?(?:cup of )?coffee\b.*$"), _coffee),
    (re.compile(r"^boil (?:some )?water(?: (?:in|with) (?P<vessel>.+))?$"), _boil),
    (re.compile(r"^boil (?P<vessel>.+?)(?: of water)?$"), _boil),
    (re.compile(r"^(?:secure|childproof|make safe)\b.*$"), _secure),
    (re.compile(r"^(?:put|place|move|store|keep|set|leave|drop|stash|pack|load)\s+"
                r"(?P<obj>.+?)\s+(?P<rel>into|inside of|inside|in|onto|on top of|on|to|back in|"
                r"back on)\s+(?P<place>.+)$"), _put),
    (re.compile(r"^(?:put|place|move|take|bring|carry)\s+(?P<obj>.+?)\s+"
                r"(?P<rel>to)\s+(?P<place>.+)$"), _put),
    (re.compile(r"^(?:put|tidy|clear|clean|pack|store)\s+(?:away|up)\s*(?P<obj>.*)$"), _put_away),
    (re.compile(r"^(?:put|tidy|clear|clean)\s+(?P<obj>.+?)\s+(?:away|up)$"), _put_away),
    (re.compile(r"^(?:organi[sz]e|tidy|arrange|sort|declutter)\s*(?P<obj>.*)$"), _put_away),
    (re.compile(r"^(?:give|bring|hand|get|fetch|serve|pass|grab)\s+(?:me|us|him|her|them|\w+ )?\s*"
                + _OBJ + r"(?:\s+(?:to|on|onto)\s+(?P<place>.+))?$"), _give),
    (re.compile(r"^(?:heat|warm|reheat)(?: up)?\s+" + _OBJ + r"(?: up)?$"), _state("heated")),
    (re.compile(r"^(?P<verb>cook|saute|sautee|fry|stir-fry|stir fry|roast|bake|steam)\s+"
                + _OBJ + r"$"), _cook),
    (re.compile(r"^(?:cut|slice|chop|dice|halve)(?: up)?\s+" + _OBJ + r"(?: up)?$"), _state("cut")),
    (re.compile(r"^(?:open)\s+" + _OBJ + r"$"), _state("open")),
    (re.compile(r"^(?:close|shut)\s+" + _OBJ + r"$"), _state("closed")),
    (re.compile(r"^(?:switch|turn)\s+on\s+" + _OBJ + r"$"), _state("switched_on")),
    (re.compile(r"^(?:switch|turn)\s+" + _OBJ + r"\s+on$"), _state("switched_on")),
    (re.compile(r"^(?:switch|turn)\s+off\s+" + _OBJ + r"$"), _state("switched_off")),
    (re.compile(r"^(?:switch|turn)\s+" + _OBJ + r"\s+off$"), _state("switched_off")),
    (re.compile(r"^fill\s+" + _OBJ + r"(?: with water)?$"), _state("filled")),
]


def read_task(task: str, world: WorldState, placement: Placement | None = None) -> TaskReading:
    """The goal a request asks for in this world."""
    text = normalise(task)
    reader = _Reader(world, placement)
    if not text:
        reader.problems.append("the task is empty")
    for clause in (c for c in _SPLIT.split(text) if c and c.strip()):
        reader.clause(clause.strip(" ,"))
    for literal in reader.literals:
        for query in (literal.target, literal.place):
            if query is not None and not candidates(world, query):
                reader.problems.append(f'nothing in the scene matches "{query.text}"')
    return TaskReading(goal=Goal(literals=reader.literals, description=task),
                       problems=list(dict.fromkeys(reader.problems)))
