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
    r"(?:can|could) i (?:maybe |possibly |just |please )?(?:have|get|grab)|may i have|get me)"
    r"\s+(?P<thing>.+)$"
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
    # everyday placing verbs ("pop the crisps, the chocolate and the drink on the table")
    "pop",
    "chuck",
    "shove",
    "bung",
    "plonk",
    "push",
    "stick",
    # running a machine ("load the washer and start it", "wash the towels")
    "start",
    "run",
    "wash",
    "stop",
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
    "b4": "before",
    "frm": "from",
    "wiv": "with",
    "tho": "though",
    "2day": "today",
    "2nite": "tonight",
    "tonite": "tonight",
}
# who is spoken to, between commas or at an end: dropped
_VOCATIVE = re.compile(
    r"(?:^|,)\s*(?:love|luv|hun|hon|babe|dear|darling|sweetie|sweetheart|pet|mate|buddy|pal|"
    r"robot)\s*(?=,|$)"
)
# "4 the bbq", "2 me": a digit said as a word, only where a number cannot stand
_DIGIT_WORDS = re.compile(
    r"\b(?P<d>[24])\b(?= (?:the|a|an|my|me|us|you|him|her|them|later|tonight|school|work|"
    r"dinner|lunch|breakfast|now)\b)"
)


def normalise(task: str) -> str:
    text = " ".join(task.lower().replace("’", "'").split())
    text = re.sub(r"[.!?]+$", "", text).strip()
    for short, full in _TEXT_SPEAK.items():  # "can u get me ur keys"
        text = re.sub(rf"\b{short}\b", full, text)
    text = _DIGIT_WORDS.sub(lambda m: "for" if m.group("d") == "4" else "to", text)
    text = re.sub(r"(?<=\w)\s+please\s*,\s*(?=\w)", ", ", text)  # "X away please, Y": two
    text = re.sub(r",?\s*\bplease\b,?", " ", text)
    text = _VOCATIVE.sub("", text)  # "put the kettle on, love, I'm gasping"
    text = re.sub(r"\b(?:for me|for us|for him|for her|for them)\b", " ", text)
    text = re.sub(
        r"\bsomething (?:cold |nice |good |hot )?to (drink|eat)\b",
        lambda m: "a drink" if m.group(1) == "drink" else "a snack",
        text,
    )
    return " ".join(text.split()).strip(" ,")


def clauses(text: str) -> list[str]:
    """Split into clauses that each start with a verb; context statements are kept apart."""
    text = _headed_list(text)
    parts = re.split(
        r"\s*;\s*|\s*[?!.]\s+|\s*,\s*(?:and\s+)?(?:then\s+)?|\s+(?:and then|then|after that|"
        r"afterwards)\s+",
        text,
    )
    found: list[str] = []
    # "the apple juice, not the orange one": what is ruled out is no request
    parts = [_CONTRAST.sub("", p) for p in parts]
    for part in _rejoin_lists(parts):
        pieces = re.split(r"\s+and\s+(?=(?:then\s+)?(?:" + "|".join(sorted(VERBS)) + r")\b)", part)
        for piece in pieces:
            piece = _POLITE.sub("", piece.strip()).strip(" ,")
            if piece and found and _STATE_ALONE.match(piece):
                piece = "heat it"  # "bottle for the baby, warm", "soup. hot": it, heated
            if piece:
                found += _ungapped(piece)
    return found


_STATE_ALONE = re.compile(r"^(?:warm|warmed|hot|heated|warmed up|heated up|nice and (?:warm|hot))$")


_CONTRAST = re.compile(
    r"(?:^|[\s,]+)(?:but |and )?(?:not|never) (?:the|a|an|any|my|that|those|this|these) .+$"
)


# "put the mug on the table and a teaspoon in it": the second placement shares the verb
_GAPPED = re.compile(
    r"^(?P<verb>\w+) (?P<first>.+? (?:in|into|on|onto|inside) .+?) and "
    r"(?P<second>(?:a|an|the|some|my|his|her|your) .+? (?:in|into|on|onto|inside) .+)$"
)


def _ungapped(clause: str) -> list[str]:
    verb, _, rest = clause.partition(" ")
    if verb not in _PLACING:
        return [clause]
    # "put the cup on the table, the plate in the sink and the fork in the drawer"
    segments = re.split(r",\s*(?:and\s+)?|\s+and\s+", rest)
    if len(segments) > 1 and all(_PLACED.match(seg) for seg in segments):
        return [f"{verb} {seg}" for seg in segments]
    match = _GAPPED.match(clause)
    if match is None:
        return [clause]
    return [f"{verb} {match.group('first')}", f"{verb} {match.group('second')}"]


_PLACING = {"put", "place", "set", "move", "pop", "stick", "leave", "lay", "drop", "store"}
_PLACING |= {"chuck", "shove", "bung", "plonk", "hang", "load", "stash", "return"}
_PLACED = re.compile(r"^\S.*? (?:in|into|on|onto|inside|under|next to|by|beside) \S.*$")
# "quick tidy before gran comes: the cups in the sink, the books on the shelf"
_HEADED = re.compile(r"^(?P<head>[^:]+?)\s*:\s*(?P<body>.+)$")


def _headed_list(text: str) -> str:
    """A header and a list of placements: the header is context, each item a placement."""
    match = _HEADED.match(text)
    if match is None:
        return text
    head, body = match.group("head"), match.group("body")
    first = body.split()[0]
    if first in VERBS or re.match(r"^(?:lay|set)\b.*\btable$", head):
        return text
    items = re.split(r",\s*(?:and\s+)?|\s+and\s+", body)
    if not items or not _PLACED.match(items[0]):
        return text
    return f"{head}; put {body}"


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


_MODAL = re.compile(r"\b(?:can|could|will|would) (?:i|you|we|he|she|they|it|u)\b")
_SAID_BY = re.compile(r"^(?:i|we|you|he|she|they|it|there|that)'")


# a statement plain from its verb: a copula, or "'s" before a participle or a degree word
# ("mia's scared", "the towel's soaking", "it's so dark"), never a possessive ("mia's coat")
_CLEAR_STATEMENT = re.compile(
    r"^(?:[a-z'-]+ ){0,4}?[a-z-]+(?:(?: is| are| was| were|'re|'m| am) |"
    r"'s (?:(?:been|got|gone|so|too|very|really|always|still|not|a bit|all|asleep|awake|"
    r"home|back|out|ill|sick|poorly|tired|hungry|thirsty|cold|hot|freezing|ready|late|here)\b|"
    r"[a-z]+(?:ed|ing)\b))"
)


def _rejoin_lists(parts: list[str]) -> list[str]:
    """ "put away the apple, the milk, the bread": commas in a list do not end the clause."""
    joined: list[str] = []
    made: set[int] = set()  # clauses given a "put" here ("shirt on the airer, towel on the rail")
    for index, part in enumerate(parts):
        words = part.split()
        noun_phrase = (
            bool(words)
            and words[0] not in VERBS
            and not (set(words) & _NOT_A_NOUN_PHRASE or _POLITE.match(part) or _WANT.match(part))
            and not _SAID_BY.match(part)  # "I've cut my finger" is no list item
            and not _MODAL.search(part)  # "can you ...", not "the empty can"
            and not _CLEAR_STATEMENT.match(part)  # "..., mia's scared of the dark"
        )
        verb = joined[-1].split()[0] if joined else ""
        placed = noun_phrase and _PLACED.match(part) and not is_statement(part)
        # a verbless list of placements: this part and the next are both "X on Y"
        listed = index + 1 < len(parts) and bool(_PLACED.match(parts[index + 1]))
        after_placed = (not joined and listed) or (bool(joined) and len(joined) - 1 in made)
        if placed and ((verb in VERBS and verb not in _PLACING) or after_placed):
            # "tidy the workbench, tools in a cabinet"; "shirt on the airer, towel on the rail"
            made.add(len(joined))
            joined.append(f"put {part}")
        elif joined and noun_phrase and verb in VERBS:
            joined[-1] = f"{joined[-1]}, {part}"
        else:
            joined.append(part)
    return joined


_STATEMENT = re.compile(
    r"^(?:where(?:'s| is| are)\b|"
    r"(?:[a-z'-]+ ){0,4}?[a-z-]+(?:'s|'re|'m| am| is| are| was| were| looks| seems| has| have|"
    r" had|'ve| should| shouldn't| isn't| aren't| wasn't| keeps| won't| can't| needs)\b)"
)


def is_statement(clause: str) -> bool:
    """ "the towel's soaking", "where's the torch": said about things, not a command."""
    words = clause.split()
    return bool(words) and words[0] not in VERBS and bool(_STATEMENT.match(clause))


def statement_subject(clause: str) -> str:
    """ "the bread knife's been left out" -> "the bread knife"; "" if no statement."""
    if not is_statement(clause):
        return ""
    match = _STATEMENT.match(clause)
    assert match is not None
    said = match.group(0)
    if said.startswith("where"):
        return clause[len(said) :].strip()
    subject = re.sub(r"'[a-z]+$", "", said) if re.search(r"'[a-z]+$", said) else said
    subject = subject if subject != said else re.sub(r"\s*[a-z']+$", "", said)
    subject = subject.strip()
    words = clause.split()
    # "josh's games console has been on": past a possessive, up to the first auxiliary
    aux = next((i for i, w in enumerate(words) if w in _AUXILIARIES), None)
    if aux:
        subject = re.sub(r"'(?:s|re|ve|m|d)$", "", " ".join(words[:aux]))
    return "" if subject in _NOT_A_NOUN_PHRASE else subject


_AUXILIARIES = frozenset(
    {"is", "are", "was", "were", "has", "have", "had", "been", "should", "shouldn't", "isn't"}
    | {"aren't", "wasn't", "keeps", "won't", "can't", "needs", "looks", "seems"}
)


_NEGATORS = re.compile(
    r"\b(?:not|no|never|shouldn't|mustn't|isn't|aren't|wasn't|don't|doesn't|won't|can't|"
    r"cannot)\b|n't\b"
)


def negated(clause: str) -> bool:
    return bool(_NEGATORS.search(clause))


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
    words = query.text.split()
    if not found and len(words) > 1:  # "the sink counter": the counter (by the sink)
        head = ObjectQuery(text=words[-1])
        found = [
            n for n in candidates(world, head) if "movable" not in world.objects[n].affordances
        ]
        found = found if len(found) == 1 else []
    return found[0] if found else None


# "a drink from the white bottle": an amount taken from a thing is the thing itself
_AMOUNT_FROM = re.compile(
    r"^(?:a |an |some |a little )?(?:drink|glass|cup|mug|sip|splash|bit|dose|spoonful|slice"
    r"|piece|portion|some|little)\s+(?:of it\s+)?from\s+(?P<thing>(?:the |my |that |this )?.+)$"
)


def _amount_from_a_thing(phrase: str, world: WorldState) -> str | None:
    """The thing an amount is taken from, when it is a movable scene object (a bottle, a jug),
    not a place ("a drink from the fridge" stays a drink)."""
    from alignbot.domain.goals import candidates

    match = _AMOUNT_FROM.match(phrase)
    if match is None:
        return None
    thing = match.group("thing")
    query = ObjectQuery(text=_DETERMINERS.sub("", strip_particles(thing)))
    found = [n for n in candidates(world, query) if "movable" in world.objects[n].affordances]
    return thing if found else None


def read_phrase(phrase: str, world: WorldState) -> Phrase:
    phrase = strip_particles(phrase.strip())
    thing = _amount_from_a_thing(phrase, world)
    if thing is not None:
        phrase = thing if _DETERMINERS.match(thing) else f"the {thing}"
    source = None
    match = _WHERE.match(phrase)
    if match and (where := resolve_place(world, match.group("where"))) is not None:
        phrase, source = match.group("what"), where
    phrase = strip_particles(phrase)
    phrase = re.sub(r"^(?:a |some )?(?:slice|piece|cup|glass|bottle|can) of ", "", phrase)
    # "a slice off the loaf", "a chunk from the cheese": the food it is cut from
    phrase = re.sub(
        r"^(?:a |some )?(?:slice|piece|chunk|bit|wedge|hunk)s? (?:off|from) ", "", phrase
    )
    for prefix in _ALL:
        if phrase.startswith(prefix):
            return Phrase(_DETERMINERS.sub("", phrase[len(prefix) :]), "all", source)
    for prefix in _ANY:
        if phrase.startswith(prefix):
            return Phrase(re.sub(r"^something ", "", phrase[len(prefix) :]), "any", source)
    bare = _without_owner(_DETERMINERS.sub("", phrase), world)
    words = bare.split()
    plural = bool(words) and singular(words[-1]) != words[-1] and not words[-1].endswith("ss")
    return Phrase(bare, "all" if plural else "the", source)


_OWNER = re.compile(r"^(?:the\s+)?(?P<who>[a-z]+)(?:'s?)?\s+(?=\S)")


def _without_owner(phrase: str, world: WorldState) -> str:
    """ "leo's bottle", "dad's tools", "the baby's clothes": whose it is is no part of what it
    is, unless the scene names things by their owner ("sam's mug")."""
    match = _OWNER.match(phrase)
    if match is None:
        return phrase
    if not match.group(0).rstrip().endswith(("'s", "s'")):
        from alignbot.language.grounding import english_words

        # "leos bottle": a name's possessive written without its apostrophe
        who = match.group("who")
        known = who in english_words()
        known = known or any(
            who in name.lower().split() or singular(who) in world.tokens_of(name)
            for name in world.objects
        )
        rest = phrase[match.end() :].split()
        if known or not who.endswith("s") or len(who) < 4 or rest[0] in ("and", "of", "with"):
            return phrase
        return phrase[match.end() :]
    who = match.group("who")
    if any(f"{who}'s" in name.lower() for name in world.objects):
        return phrase
    if any(who in world.tokens_of(name) for name in world.objects):
        return f"{who} {phrase[match.end() :]}"  # "the baby's bottle": the baby bottle
    return phrase[match.end() :]


# rooms of a home: "in the nursery" says where the speaker is, "tidy the bathroom" the room
ROOMS = frozenset(
    {"kitchen", "bathroom", "nursery", "garage", "bedroom", "living room", "lounge", "hall"}
    | {"hallway", "dining room", "utility room", "utility", "study", "office", "landing"}
    | {"loft", "attic", "cellar", "basement", "conservatory", "playroom", "laundry room"}
    | {"en suite", "ensuite", "toilet", "loo", "shed", "workshop", "den", "snug", "room"}
)
_IN_ROOM = re.compile(
    r"\s+(?:in|of|around)\s+(?:here|there|(?:the|this|my|our|his|her)\s+(?P<room>[a-z ]+?))$"
)


def is_room(world: WorldState, phrase: str) -> bool:
    """A room's name that is no object's name here ("the nursery", not the nursery rug)."""
    room = _DETERMINERS.sub("", phrase.strip())
    room = re.sub(r"^(?:the\s+)?", "", room)
    if room not in ROOMS:
        return False
    return not any(name.lower().split()[-1:] == room.split()[-1:] for name in world.objects)


def without_room(clause: str, world: WorldState) -> str:
    """ "put the lights on in the nursery", "switch a lamp on in here": the room is where the
    speaker is, not a place to put things."""
    match = _IN_ROOM.search(clause)
    if match is None or len(clause[: match.start()].split()) < 2 or clause.split()[0] not in VERBS:
        return clause  # "it's so stuffy in here" says what is wrong with the room
    room = match.group("room")
    if room is not None and not is_room(world, room):
        return clause
    rest = clause[: match.start()]
    if rest.split()[0] in _PLACING and not re.search(r"\b(?:on|off)$", rest):
        return clause  # "put the teddy in the nursery": a place, if a strange one here
    return rest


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
    if words[-1] != "all" and any(words[-1] in world.tokens_of(n) for n in world.objects):
        return None  # "the tools" in a garage with tools are those, not everything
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


def named_pairs(world: WorldState) -> frozenset[tuple[str, str]]:
    """Word pairs joined by "and" inside a scene name ("salt and vinegar crisps")."""
    pairs = set()
    for name in world.objects:
        words = name.lower().split()
        inner = range(1, len(words) - 1)
        pairs |= {(words[i - 1], words[i + 1]) for i in inner if words[i] == "and"}
    return frozenset(pairs)


def split_list(words: list[str], pairs: frozenset[tuple[str, str]]) -> list[list[str]]:
    """ "A, B and C" -> items; an "and" inside a scene name does not split it."""
    items: list[list[str]] = [[]]
    for i, word in enumerate(words):
        inside = word == "and" and 0 < i < len(words) - 1 and (words[i - 1], words[i + 1]) in pairs
        if word in (",", "&", "and") and not inside:
            items.append([])
        else:
            items[-1].append(word)
    return [item for item in items if item]
