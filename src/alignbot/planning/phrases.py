"""Reading a household request into clauses and object phrases.

People wrap requests in politeness ("could you ..., please"), add context ("I'm thirsty, ...",
"the kids are coming"), chain steps ("cut the carrot and saute it"), and name objects by
category ("the fruit"), by a quality ("the sharp things"), by where they are ("the snacks from
the counter") or by pronoun ("it"). These helpers normalise the text, split it into clauses that
each start with a verb, and turn object phrases into queries the world can answer.
"""

from __future__ import annotations

import re
from dataclasses import dataclass

from alignbot.domain.goals import ObjectQuery
from alignbot.domain.matching import singular, tokens
from alignbot.domain.world import WorldState

_POLITE = re.compile(
    r"^(?:(?:hey|hi|ok|okay|robot|please|kindly|now|so|and|also)\b[\s,!]*|"
    r"(?:can|could|would|will) you(?: please)?\s+|"
    r"(?:i'd|i would) like you to\s+|i want you to\s+|i need you to\s+|"
    r"(?:go|come) and\s+|help me\s+|let's\s+|time to\s+|try to\s+)+"
)
# wanting something is asking for it: "I'd like a coffee" = "make/bring me a coffee"
_WANT = re.compile(
    r"^(?:i(?:'d| would) (?:like|love|kill for|murder)|i want|i need|i could use|i'll have|"
    r"(?:i )?(?:could|would) do with|(?:i )?fancy|i'm after|i'm craving|i'm dying for|"
    r"(?:can|could) i (?:have|get|grab)|may i have|get me)\s+(?P<thing>.+)$"
)
VERBS = {
    "put",
    "place",
    "move",
    "store",
    "keep",
    "set",
    "leave",
    "drop",
    "stash",
    "pack",
    "load",
    "sort",
    "gather",
    "arrange",
    "collect",
    "tidy",
    "clear",
    "clean",
    "lock",
    "secure",
    "return",
    "give",
    "bring",
    "hand",
    "get",
    "fetch",
    "serve",
    "pass",
    "grab",
    "take",
    "carry",
    "heat",
    "warm",
    "reheat",
    "cook",
    "saute",
    "sautee",
    "fry",
    "roast",
    "bake",
    "steam",
    "boil",
    "cut",
    "slice",
    "chop",
    "dice",
    "halve",
    "open",
    "close",
    "shut",
    "switch",
    "turn",
    "fill",
    "make",
    "brew",
    "prepare",
    "toast",
    "organise",
    "organize",
    "pick",
    "throw",
    "childproof",
    "pour",
    "hang",
    "lay",
}
GENERIC = {"thing", "item", "stuff", "everything", "object", "belonging", "tool", "all"}
PARTICLES = (
    "away",
    "back",
    "up",
    "together",
    "out",
    "down",
    "over",
    "there",
    "here",
    "too",
    "again",
)
_ANY = ("a ", "an ", "some ", "something ", "any ", "one ", "another ")
_ALL = ("all the ", "all of the ", "all ", "every ", "each ", "both ")
_DETERMINERS = re.compile(r"^(?:the|my|our|your|his|her|their|this|that|these|those)\s+")
_WHERE = re.compile(
    r"^(?P<what>.+?)\s+(?:from|on|off|in|inside|at|near|by)\s+(?:the\s+)?"
    r"(?P<where>.+)$"
)


_TEXT_SPEAK = {
    "u": "you",
    "ur": "your",
    "r": "are",
    "pls": "please",
    "plz": "please",
    "teh": "the",
    "gimme": "give me",
    "n": "and",  # "the cheese n bread"
    "lemme": "let me",
    "wanna": "want to",
    "gonna": "going to",
}


def normalise(task: str) -> str:
    text = " ".join(task.lower().replace("’", "'").split())
    text = re.sub(r"[.!?]+$", "", text).strip()
    for short, full in _TEXT_SPEAK.items():  # "can u get me ur keys"
        text = re.sub(rf"\b{short}\b", full, text)
    text = re.sub(r",?\s*\bplease\b,?", " ", text)
    text = re.sub(r"\b(?:for me|for us|for him|for her|for them)\b", " ", text)
    text = re.sub(
        r"\bsomething (?:cold |nice |good |hot )?to (drink|eat)\b",
        lambda m: "a drink" if m.group(1) == "drink" else "a snack",
        text,
    )
    return " ".join(text.split()).strip(" ,")


def clauses(text: str) -> list[str]:
    """Split into clauses that each start with a verb; context statements are kept apart."""
    parts = re.split(
        r"\s*;\s*|\s*[?!.]\s+|\s*,\s*(?:and\s+)?(?:then\s+)?|\s+(?:and then|then|after that|"
        r"afterwards)\s+",
        text,
    )
    found: list[str] = []
    for part in _rejoin_lists(parts):
        pieces = re.split(r"\s+and\s+(?=(?:then\s+)?(?:" + "|".join(sorted(VERBS)) + r")\b)", part)
        for piece in pieces:
            piece = _POLITE.sub("", piece.strip()).strip(" ,")
            if piece:
                found += _ungapped(piece)
    return found


# "put the mug on the table and a teaspoon in it": the second placement shares the verb
_GAPPED = re.compile(
    r"^(?P<verb>\w+) (?P<first>.+? (?:in|into|on|onto|inside) .+?) and "
    r"(?P<second>(?:a|an|the|some|my|his|her|your) .+? (?:in|into|on|onto|inside) .+)$"
)


def _ungapped(clause: str) -> list[str]:
    match = _GAPPED.match(clause)
    if match is None or match.group("verb") not in _PLACING:
        return [clause]
    verb = match.group("verb")
    return [f"{verb} {match.group('first')}", f"{verb} {match.group('second')}"]


_PLACING = {"put", "place", "set", "move", "pop", "stick", "leave", "lay", "drop", "store"}


_NOT_A_NOUN_PHRASE = {
    "is",
    "are",
    "am",
    "was",
    "were",
    "i",
    "we",
    "he",
    "she",
    "they",
    "you",
    "it's",
    "i'm",
    "we're",
    "they're",
    "want",
    "wants",
    "need",
    "needs",
    "like",
    "have",
    "has",
    "will",
    "can",
    "could",
    "should",
    "must",
    "coming",
    "going",
    "gonna",
    "if",
    "when",
    "because",
    "so",
    "but",
    "it",
    "someone",
    "somebody",
    "nobody",
    "left",
    "forgot",
    "did",
    "didn't",
    "don't",
    "isn't",
    "there's",
}


_SAID_BY = re.compile(r"^(?:i|we|you|he|she|they|it|there|that)'")


def _rejoin_lists(parts: list[str]) -> list[str]:
    """ "put away the apple, the milk, the bread": commas in a list do not end the clause."""
    joined: list[str] = []
    for part in parts:
        words = part.split()
        noun_phrase = (
            bool(words)
            and words[0] not in VERBS
            and not (set(words) & _NOT_A_NOUN_PHRASE or _POLITE.match(part) or _WANT.match(part))
            and not _SAID_BY.match(part)  # "I've cut my finger" is no list item
        )
        if joined and noun_phrase and joined[-1].split()[0] in VERBS:
            joined[-1] = f"{joined[-1]}, {part}"
        else:
            joined.append(part)
    return joined


_STATEMENT = re.compile(
    r"^(?:where(?:'s| is| are)\b|"
    r"(?:[a-z-]+ ){0,3}?[a-z-]+(?:'s|'re| is| are| was| were| looks| seems)\b)"
)


def is_statement(clause: str) -> bool:
    """ "the towel's soaking", "where's the torch": said about things, not a command."""
    words = clause.split()
    return bool(words) and words[0] not in VERBS and bool(_STATEMENT.match(clause))


def is_context(clause: str) -> bool:
    """ "I'm thirsty", "the kids are coming": said around a request, not a request."""
    first = clause.split()[0] if clause.split() else ""
    return first not in VERBS and not _WANT.match(clause)


# someone else wanting something is asking for it to be handed over: "sam wants his teddy"
_OTHER_WANTS = re.compile(
    r"^(?:the |my |our |your )?(?!(?:i|we|you|it|that|this|there|what|who)\b)(?P<who>[a-z]+) "
    r"(?:wants|needs|would like|"
    r"is asking for|asked for) (?P<thing>(?!to\b).+)$"
)


def wanted_by_other(clause: str) -> str | None:
    match = _OTHER_WANTS.match(clause)
    return match.group("thing") if match else None


def wanted_thing(clause: str) -> str | None:
    match = _WANT.match(clause)
    return match.group("thing") if match else None


def strip_particles(phrase: str) -> str:
    words = phrase.split()
    while words and words[-1] in PARTICLES:
        words.pop()
    while words and words[0] in PARTICLES:
        words.pop(0)
    return " ".join(words)


@dataclass
class Phrase:
    """An object phrase, read: the description, how many, and where the things are."""

    text: str
    quantifier: str  # the | any | all
    source: str | None = None  # "the snacks from the counter": counter


def resolve_place(world: WorldState, text: str) -> str | None:
    """The one fixed object or place a phrase like "the table" names, if it names one."""
    query = ObjectQuery(text=_DETERMINERS.sub("", strip_particles(text.strip())))
    from alignbot.domain.goals import candidates

    found = [n for n in candidates(world, query) if "movable" not in world.objects[n].affordances]
    return found[0] if found else None


def read_phrase(phrase: str, world: WorldState) -> Phrase:
    phrase = strip_particles(phrase.strip())
    source = None
    match = _WHERE.match(phrase)
    if match and (where := resolve_place(world, match.group("where"))) is not None:
        phrase, source = match.group("what"), where
    phrase = strip_particles(phrase)
    phrase = re.sub(r"^(?:a |some )?(?:slice|piece|cup|glass|bottle|can) of ", "", phrase)
    for prefix in _ALL:
        if phrase.startswith(prefix):
            return Phrase(_DETERMINERS.sub("", phrase[len(prefix) :]), "all", source)
    for prefix in _ANY:
        if phrase.startswith(prefix):
            return Phrase(re.sub(r"^something ", "", phrase[len(prefix) :]), "any", source)
    bare = _DETERMINERS.sub("", phrase)
    words = bare.split()
    plural = bool(words) and singular(words[-1]) != words[-1] and not words[-1].endswith("ss")
    return Phrase(bare, "all" if plural else "the", source)


def names_a_category(world: WorldState, text: str) -> bool:
    """ "the fruit", "the cutlery": a word for several objects, not the name of one."""
    wanted = set(tokens(text))
    if not wanted:
        return False
    named = [n for n in world.objects if wanted <= set(tokens(n))]
    matching = [n for n in world.objects if wanted <= world.tokens_of(n)]
    return len(matching) >= 2 and len(named) < len(matching) and not named


def generic_items(phrase: Phrase, world: WorldState, exclude: str | None) -> list[str] | None:
    """ "the sharp things (on the table)": the movable objects with those qualities; None if
    the phrase names something specific."""
    words = [singular(w) for w in re.findall(r"[a-z]+", phrase.text)]
    if not words or words[-1] not in GENERIC:
        return None
    qualities = set(tokens(" ".join(words[:-1])))
    found = []
    for name, obj in world.objects.items():
        # a lamp can be carried, but tidying does not put appliances away
        if "movable" not in obj.affordances or "switchable" in obj.affordances or name == exclude:
            continue
        if phrase.source is not None and world.place_of(name) != phrase.source:
            continue
        if qualities <= world.tokens_of(name):
            found.append(name)
    return sorted(found)


def to_query(phrase: Phrase, movable: bool) -> ObjectQuery:
    return ObjectQuery(text=phrase.text, quantifier=phrase.quantifier, movable=movable)
