"""Reading a request clause the grammar could not: trained shape + grounded slots.

The head (``intents``) says which task shape a clause asks for; the object and place phrases
are found by grounding spans of the clause in the scene (``grounding``), so colloquial verbs
("pop the coke in the fridge"), typos and trailing words ("to chill", "pls") do not matter.
The reading is rewritten into a plain phrasing ("put the cola in the fridge") that the goal
builder (``planning.tasks``) turns into goal literals, so both readers build goals one way.
What was understood is kept, so that a request that cannot be done is answered with what the
robot understood and what it can do instead.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from typing import Any

from alignbot.domain.matching import tokens
from alignbot.domain.world import WorldState
from alignbot.language.grounding import (
    Grounder,
    Grounding,
    english_words,
    object_label,
    split_determiner,
    synonyms,
)
from alignbot.language.intents import IntentGuess, RequestHead, default_head
from alignbot.planning.phrases import VERBS, named_pairs, split_list


def _wordset(text: str) -> frozenset[str]:
    return frozenset(text.split())


PRONOUNS = {"it", "them", "that", "this", "those", "these", "one"}
_PLACE_PREPS = {"in", "into", "inside", "on", "onto", "over", "to", "under", "in to", "on to"}
_FILLER = _wordset(
    "pls plz please thanks thx ta cheers mate now asap quickly quick real for me us over here "
    "there up away down back out too again then off so would you could kindly just"
)
_NO_OBJECT_NEEDED = {"coffee", "boil", "toast", "secure", "give_drink", "give_snack"}
_DETERMINERS = {"a", "an", "the", "some", "any", "all", "my", "every", "each", "both", "your"}
_DETERMINERS |= {"something", "anything"}
_LEADING = {"me", "us", "him", "her", "them", "you", "i", "can", "could", "have", "get", "up"}
_GENERIC_WANTS = _wordset(
    "a an some something drink drinks beverage snack snacks bite to eat food sip refreshment "
    "nibble treat coffee cup of me do make have could i with get toast water boiling hot nice"
)
# how a drink or snack is wanted, naming none: "a cold one", "something fizzy"
_QUALITIES = _wordset("cold cool chilled fizzy one ones little wet refreshing")
# "a glass of wine": the wine is asked for, not the glass
_CONTAINER_OF = re.compile(
    r"\b(?:glass|cup|mug|can|bottle|tin|carton|slice|piece|bowl|plate) of\b ?"
)
_COLLOQUIAL_VERBS = _wordset(
    "pop stick chuck bin nuke zap shove toss gimme do kill fire whip fix sort get let run "
    "start "
    "stop pour microwave dump ditch discard hang lay slide sit transfer deliver give pass grab "
    "bring fetch warm heat cook light power unlock fancy push shift bung tuck shove plonk park "
    "lob fling stow top wash rinse hoover"
)
_TRAILING_START = _FILLER | _PLACE_PREPS | {"so", "and", "from", "because", "as", "while"}
_SOURCE_PREPS = {"from", "off", "with", "out"}
_PEOPLE = {"me", "us", "you", "him", "her", "them"}
_BINS = ("bin", "trash", "garbage", "rubbish", "waste")
_FRY = re.compile(r"\b(?:fry|fried|saute|sautee|stir)\b")
# what each shape is, said back to the member
SAID = {
    "give": "bring you {obj}",
    "give_drink": "bring you a drink",
    "give_snack": "bring you a snack",
    "put": "put {obj} in or on {place}",
    "put_away": "put away {obj}",
    "boil": "boil water",
    "heat": "heat {obj}",
    "cook": "cook {obj}",
    "cut": "cut {obj}",
    "coffee": "make coffee",
    "toast": "make toast",
    "open": "open {obj}",
    "close": "close {obj}",
    "switch_on": "switch on {obj}",
    "switch_off": "switch off {obj}",
    "throw_away": "throw away {obj}",
    "fill": "fill {obj}",
    "secure": "make the room safe",
}


# the shapes a goal predicate can come from (the grammar's reading checked against the head's)
SHAPES_OF = {
    "at": {"give", "give_drink", "give_snack", "put", "put_away", "throw_away", "secure"},
    "in": {"cook", "toast", "put"},
    "heated": {"heat", "cook", "toast"},
    "cut": {"cut", "cook"},
    "boiled": {"boil"},
    "brewed": {"coffee"},
    "open": {"open"},
    "closed": {"close", "secure", "put"},
    "switched_on": {"switch_on", "boil", "cook"},
    "switched_off": {"switch_off", "secure"},
    "filled": {"fill", "boil"},
}


@dataclass
class ClauseReading:
    clause: str
    guess: IntentGuess | None
    phrasing: str | None = None  # the plain request the goal builder reads
    targets: list[Grounding] = field(default_factory=list)
    place: Grounding | None = None
    problems: list[str] = field(default_factory=list)

    @property
    def intent(self) -> str | None:
        return self.guess.intent if self.guess else None

    aside: bool = False  # "the towel's soaking": said about things, a request only if alone

    @property
    def indirect(self) -> bool:
        """ "I'm parched": a want said without naming anything; or a statement about things."""
        return self.aside or (self.intent in ("give_drink", "give_snack") and not self.targets)

    def said(self) -> str:
        """ "bring you a beer": what the reader understood, in the member's words."""
        if self.intent is None or self.intent == "none":
            return ""
        objs = [g.phrase for g in self.targets] or ["things"]
        template = SAID.get(self.intent, self.intent.replace("_", " ") + " {obj}")
        if self.targets and self.intent in ("give_drink", "give_snack"):
            template = SAID["give"]
        place = self.place.phrase if self.place else "somewhere"
        return template.format(obj=_listed(objs), place=place)


def _listed(items: list[str]) -> str:
    return items[0] if len(items) == 1 else ", ".join(items[:-1]) + " and " + items[-1]


def _words(text: str) -> list[str]:
    return re.findall(r"[a-z0-9'-]+|,|&", text.lower())


_TRAILING = re.compile(
    r"(?:[\s,]+(?:over here|over there|over to (?:me|us)|to (?:me|us)|for (?:me|us)|right now|"
    r"when you can|if you can|if you don't mind|if poss(?:ible)?|thank you|pls|plz|please|"
    r"when you(?:'ve| have)? (?:get|got) (?:a|the) (?:sec|second|min|minute|mo|moment|chance)|"
    r"when you(?:'re| are) free|if you get (?:a|the) chance|in a (?:sec|bit|mo|minute)|"
    r"thanks|thx|ty|ta|cheers|mate|now|asap|quickly|x+|:\)|(?:would|will|could|can|won't) you|"
    r"yeah|ok|okay|love|luv|hun|after|afterwards|after that|later|first|for now|then))+$"
)


def trim(phrase: str) -> str:
    """Trailing filler ("bring it over to me pls" -> "bring it")."""
    return _TRAILING.sub("", phrase).strip(" ,")


class RequestReader:
    """Reads clauses in one world with the trained head and the grounder."""

    def __init__(
        self,
        world: WorldState,
        head: RequestHead | None = None,
        grounder: Grounder | None = None,
        encoder: Any | None = None,
    ) -> None:
        self.world = world
        self.head = head or default_head()
        self.grounder = grounder or Grounder(world, encoder)
        self._complaints: tuple[list[str], Any] | None = None

    @property
    def available(self) -> bool:
        return self.head is not None and self.grounder._encoder_or_none() is not None

    def guess(self, clause: str) -> IntentGuess | None:
        encoder = self.grounder._encoder_or_none()
        if self.head is None or encoder is None:
            return None
        guess = self.head.predict(encoder.encode([clause.lower()]))[0]
        plain = self._everyday(clause.lower())
        if (guess.intent == "none" or not guess.sure) and plain != clause.lower():
            # "where are my specs": the head may know the scene's word ("glasses") better
            other = self.head.predict(encoder.encode([plain]))[0]
            if other.sure and other.intent != "none":
                return other
        return guess

    def _everyday(self, clause: str) -> str:
        """The clause with everyday words after its verb as the scene says them."""
        words = clause.split()
        table = synonyms()
        swapped = [
            w if i == 0 or w not in table or self.grounder.matches(w) else table[w][0]
            for i, w in enumerate(words)
        ]
        return " ".join(swapped)

    def read(self, clause: str, guess: IntentGuess | None = None) -> ClauseReading:
        guess = guess or self.guess(clause)
        reading = ClauseReading(clause=clause, guess=guess)
        if guess is None:
            reading.problems.append(f'cannot read "{clause}" (the language model is not installed)')
            return reading
        if guess.intent == "none":
            things = ", ".join(
                sorted(n for n, o in self.world.objects.items() if not o.implicit)[:5]
            )
            reading.problems.append(
                f'"{clause}" is not a household task; I can fetch, put away, cook, open, close '
                f"or switch things here (such as {things})"
            )
            return reading
        target_words, place_words = self._slots(clause, guess.intent)
        rest = _content_words(target_words, first=True)
        if guess.intent == "give" and rest and set(rest) <= _QUALITIES:
            # "bring me a cold one": only a drink is wanted that way
            guess = IntentGuess("give_drink", guess.probability, guess.runner_up)
            reading.guess = guess
        reading.targets = self._targets(target_words, guess.intent)
        if place_words:
            reading.place = self._span(place_words, movable=False)
        reading.phrasing = self._phrasing(reading, clause)
        if not guess.sure:
            reading.problems.append(
                f'I am not sure what "{clause}" asks: {reading.said() or guess.intent}?'
            )
        return reading

    # -- slots -----------------------------------------------------------------------------
    def _slots(self, clause: str, intent: str) -> tuple[list[str], list[str]]:
        """The words naming what is acted on, and (for put/give/throw) where it goes.

        The object phrase ends at the first preposition after it ("the soup | in the
        microwave", "the cola | from the fridge"); what follows is the place, or context.
        """
        words = _words(clause)
        takes_place = intent in ("put", "put_away", "give", "throw_away", "coffee", "cook")
        # past the verb and one word at least; "wellies on the rack" has no verb
        verb = bool(words) and _is_verb(words[0]) and not self.grounder.matches(words[0])
        first = 2 if verb else 1
        for i, word in enumerate(words):
            if i < first or word not in _PLACE_PREPS | _SOURCE_PREPS:
                continue
            rest = words[i + 1 :]
            if not takes_place or word in _SOURCE_PREPS or not rest or rest[0] in _PEOPLE:
                return words[:i], []
            return words[:i], rest
        return words, []

    def _targets(self, words: list[str], intent: str) -> list[Grounding]:
        items = split_list(words, named_pairs(self.world))
        found = []
        # shapes whose words need not name a thing here ("do me a coffee", "I'm parched")
        optional = intent in _NO_OBJECT_NEEDED
        for item in items:
            rest = _content_words(item, first=item is items[0])
            if optional and set(rest) <= _GENERIC_WANTS | _QUALITIES:
                continue  # "a bite to eat", "a cold one": the shape says what is wanted
            said = [w for w in item if w not in _FILLER]
            if said and said[-1] in PRONOUNS and set(rest) <= PRONOUNS:
                found.append(Grounding(phrase="it", text="it", how="pronoun", sure=True))
                continue
            movable = intent in ("give", "put", "put_away", "throw_away")
            # "I'm starving": without a determiner no phrase names a thing to look for
            semantic = not optional or bool(set(item) & _DETERMINERS)
            grounding = self._span(item, movable=movable, first=not found, semantic=semantic)
            if grounding is not None:
                found.append(grounding)
        return found

    def ground_phrase(self, text: str, movable: bool = False) -> Grounding | None:
        """What a phrase the grammar found names: its words from the start, up to a trailing
        "to chill" or "over here" at most (anything else left over means it is not that)."""
        words = _CONTAINER_OF.sub("", " ".join(_words(text))).split()
        for i, word in enumerate(words):
            rest = " ".join(words[i + 1 :])
            if word in _PLACE_PREPS - {"to"} and rest and self.grounder.matches(rest):
                return None  # "the toys into the toy box": a place, misread as part of a name
        start = 0
        while start < len(words) and words[start] in _DETERMINERS:
            start += 1
        for end in range(len(words), start, -1):
            if end < len(words) and words[end] not in _TRAILING_START:
                continue
            grounding = self.grounder.ground(" ".join(words[:end]), movable, semantic=False)
            if grounding.names:
                return grounding
        # the encoder, on the words before any "into the box" or "warmed up"
        head = next((i for i in range(start, len(words)) if words[i] in _TRAILING_START), None)
        phrase = trim(" ".join(words[: head if head is not None else len(words)]))
        return self.grounder.ground(phrase, movable=movable) if phrase else None

    def comfort(self, clause: str) -> str | None:
        """ "it's awfully dark in here": a complaint about the room, as the request that
        fixes it here (a light switched on), by the encoder's nearest complaint; None if the
        clause is no such complaint or nothing here fixes it."""
        encoder = self.grounder._encoder_or_none()
        if encoder is None:
            return None
        if self._complaints is None:
            said = [(need, text) for need, texts in _COMPLAINTS.items() for text in texts]
            self._complaints = ([n for n, _ in said], encoder.encode([t for _, t in said]))
        needs, vectors = self._complaints
        scores = vectors @ encoder.encode([clause.lower()])[0]
        best: dict[str, float] = {}
        for need, score in zip(needs, scores, strict=True):
            best[need] = max(best.get(need, -1.0), float(score))
        ranked = sorted(best.items(), key=lambda kv: -kv[1])
        (need, top), (_, second) = ranked[0], ranked[1]
        if top < COMPLAINT_SIMILARITY or top - second < COMPLAINT_MARGIN:
            return None
        return _fix_for(self.world, need)

    def name_in(self, text: str) -> Grounding | None:
        """The scene object the longest span of ``text`` names by its words, if any."""
        return self._span(_words(text), movable=False, semantic=False)

    def fix_typos(self, clause: str) -> str:
        """Misspelt verbs ("brng me ...") corrected, so the grammar can read the clause."""
        from rapidfuzz import fuzz, process

        english = english_words()
        words = clause.split()
        # "i've" is no misspelt "give": only plain words are corrected
        if not words or not words[0].isalpha() or words[0] in VERBS or words[0] in english:
            return clause
        if len(words[0]) < 4:
            # "opn the box": a short verb with one letter dropped, when only one verb fits
            dropped = sorted(
                v
                for v in VERBS
                if len(v) == len(words[0]) + 1
                and any(v[:i] + v[i + 1 :] == words[0] for i in range(len(v)))
            )
            fits = len(words[0]) == 3 and len(dropped) == 1
            return " ".join([dropped[0], *words[1:]]) if fits else clause
        best = process.extractOne(words[0], sorted(VERBS), scorer=fuzz.ratio, score_cutoff=75)
        return " ".join([best[0], *words[1:]]) if best else clause

    def _span(
        self, words: list[str], movable: bool, first: bool = False, semantic: bool = True
    ) -> Grounding | None:
        """The grounded span of ``words`` that covers most of them (cheap matches first)."""
        words = _CONTAINER_OF.sub("", " ".join(w for w in words if w not in (",", "&"))).split()
        if not words:
            return None
        best: tuple[int, int, Grounding] | None = None
        content = [bool(tokens(w)) and w not in _FILLER and w not in _DETERMINERS for w in words]
        skip_verb = first and len(words) > 1 and _is_verb(words[0])
        for i in range(1 if skip_verb else 0, len(words)):
            for j in range(len(words), i, -1):
                if not (content[i] and content[j - 1]):
                    continue
                phrase = " ".join(words[i:j])
                grounding = self.grounder.ground(phrase, movable=movable, semantic=False)
                # longest span; among equals the last: a compound's head noun is its last word
                if grounding.names and (best is None or j - i >= best[1] - best[0]):
                    best = (i, j, grounding)
        if best is None and skip_verb:  # "light on": no verb after all
            return self._span(words, movable, first=False, semantic=semantic)
        if best is not None:
            start, end, grounding = best
            covered = sum(content[start:end])
            left_out = covered < sum(content[1 if skip_verb else 0 :])
            if semantic and left_out and len(grounding.names) > 1:
                # "a diet coke": words the match left out may pick out one of the matches
                whole = self.grounder.ground(
                    trim(" ".join(_object_words(words, first))), movable=movable
                )
                if whole.sure and len(whole.names) == 1 and whole.names[0] in grounding.names:
                    return whole
            return _with_determiner(words, start, grounding)
        if not semantic:
            return None
        # nothing matched by words: the encoder, on the phrase minus the verb and the filler
        phrase = trim(" ".join(_object_words(words, first)))
        if not split_determiner(phrase)[1]:
            return None
        return self.grounder.ground(phrase, movable=movable)

    # -- the plain phrasing ----------------------------------------------------------------
    def _phrasing(self, r: ClauseReading, clause: str) -> str | None:
        intent = r.intent or ""
        sure = [g for g in r.targets if g.sure]
        objs = _listed([g.text for g in sure]) if sure else ""
        unsure_place = r.place is not None and not r.place.sure
        if intent == "throw_away" and r.place and unsure_place and _names_a_bin(r.place.phrase):
            r.place = None  # "in the garbage": whichever bin is here
        place = r.place.text if r.place is not None and r.place.sure else ""
        if any(not g.sure for g in r.targets) or (r.place is not None and not r.place.sure):
            r.problems += [_not_here(g) for g in [*r.targets, r.place] if g and not g.sure]
            return None
        if intent in ("give_drink", "give_snack", "give"):
            default = {"give_drink": "a drink", "give_snack": "a snack"}.get(intent, "")
            thing = objs or default
            if not thing:
                r.problems.append(f'what should I bring for "{clause}"?')
                return None
            return f"bring me {thing}" + (f" to {place}" if place else "")
        if intent in ("put", "put_away") and objs and place:
            return f"put {objs} in {place}"  # a place was named: put it there
        if intent == "put":
            if objs and place:
                return f"put {objs} in {place}"
            return f"put away {objs}" if objs else None
        if intent == "put_away":
            return f"put away {objs}".strip() if objs or not r.place else f"tidy up {place}"
        if intent == "throw_away":
            return self._throw(r, objs)
        if intent == "boil":
            vessel = [g.text for g in sure if "water" not in g.text]
            return f"boil water in {vessel[0]}" if vessel else "boil water"
        if intent == "coffee":
            return f"make coffee in {place}" if place else "make coffee"
        if intent == "toast":
            return f"toast {objs}" if objs else "make toast"
        if intent == "secure":
            return "make the room safe"
        if intent == "cook" and _FRY.search(clause):
            return f"saute {objs}" if objs else None
        verbs = {"switch_on": "switch on", "switch_off": "switch off"}
        if not objs:
            r.problems.append(f'what should I {SAID.get(intent, intent).split()[0]} in "{clause}"?')
            return None
        return f"{verbs.get(intent, intent)} {objs}"

    def _bins(self) -> list[str]:
        found: list[str] = []
        for word in _BINS:  # a bin holds things: "waste" also names the banana peel
            found += [
                n
                for n in self.grounder.ground(word, semantic=False).names
                if "container" in self.world.objects[n].affordances and n not in found
            ]
        return _rubbish_first(self.grounder, found)

    def _throw(self, r: ClauseReading, objs: str) -> str | None:
        if objs and r.place is not None:  # "bung the bottle in the recycling crate"
            return f"put {objs} in {r.place.text}"
        bins = self._bins()
        if bins:
            return f"put {objs} in the {bins[0]}" if objs else None
        r.problems.append("there is no bin here to throw things away in")
        return None


# complaints about the room, in plain words; a clause is matched to them by the encoder
_COMPLAINTS = {  # a few ways each is said: the encoder's nearest one decides
    "dark": (
        "it is too dark in here",
        "i can not see anything, it is dark",
        "it is gloomy in here",
        "it's pitch black",
        "it's so dim in here",
        "i can barely read in this light",
        "it's getting dark in here",
    ),
    "cold": (
        "it is cold in here",
        "i am freezing",
        "it's chilly in here",
        "there's a draught",
        "it's nippy in here",
        "i'm frozen stiff",
        "it's perishing in here",
    ),
    "hot": (
        "it is too hot in here",
        "i am boiling hot, it is stuffy",
        "it's roasting in here",
        "it's sweltering",
        "it's stuffy in here",
        "it's like a sauna in here",
        "it's all steamed up and muggy",
        "i'm melting",
    ),
}
COMPLAINT_SIMILARITY = 0.58  # cosine to the nearest complaint (all-MiniLM-L6-v2)
COMPLAINT_MARGIN = 0.08  # over the next need (hot and cold lie close together)


def _fix_for(world: WorldState, need: str) -> str | None:
    """What fixes the complaint here: a light off -> on; cold: an open window or door shut,
    else a heater on; hot: a fan on, else a shut window opened."""

    def named(words: tuple[str, ...], flag: str, on: bool | None = None) -> list[str]:
        found = []
        for name, obj in sorted(world.objects.items()):
            if flag not in obj.affordances or not any(w in name.lower() for w in words):
                continue
            if flag == "switchable" and on is not None and (name in world.switched_on) != on:
                continue
            if flag == "openable" and on is not None and world.is_open(name) != on:
                continue
            found.append(name)
        return found

    if need == "dark":
        lights = named(("light", "lamp"), "switchable", on=False)
        lights.sort(key=lambda n: ("ceiling" not in n and "main" not in n, n))
        return f"switch on the {lights[0]}" if lights else None
    if need == "cold":
        opened = named(("window", "door"), "openable", on=True)
        if opened:
            return f"close the {opened[0]}"
        heaters = named(("heater", "radiator", "fire"), "switchable", on=False)
        return f"switch on the {heaters[0]}" if heaters else None
    fans = [  # a fan heater warms: no fix for the heat
        n
        for n in named(("fan", "air con", "air conditioner"), "switchable", on=False)
        if "heater" not in world.objects[n].affordances and "heater" not in n.lower()
    ]
    if fans:
        return f"switch on the {fans[0]}"
    shut = named(("window",), "openable", on=False)
    return f"open the {shut[0]}" if shut else None


def _names_a_bin(phrase: str) -> bool:
    return bool(set(_words(phrase)) & set(_BINS))


def _rubbish_first(grounder: Grounder, names: list[str]) -> list[str]:
    """The bin for rubbish before a bread bin: by the encoder, when there is a choice."""
    encoder = grounder._encoder_or_none()
    if len(names) < 2 or encoder is None:
        return names
    labels = encoder.encode([object_label(grounder.world, n) for n in names])
    scores = labels @ encoder.encode(["garbage waste rubbish trash"])[0]
    # kitchenware holds food (a bread bin): after any other bin
    kitchen = [grounder.world.objects[n].category in _KITCHENWARE for n in names]
    return [n for *_, n in sorted(zip(kitchen, -scores, names, strict=True))]


_KITCHENWARE = {"kitchenware", "tableware", "cookware", "kitchen utensils", "food"}


def _with_determiner(words: list[str], start: int, grounding: Grounding) -> Grounding:
    before = [w for w in words[:start] if w in _DETERMINERS]
    if before and not split_determiner(grounding.text)[0]:
        det = before[-1]
        if not grounding.text.startswith(det + " "):
            grounding.text = f"{det} {grounding.text}"
            grounding.phrase = f"{det} {grounding.phrase}"
    return grounding


def _content_words(item: list[str], first: bool) -> list[str]:
    """The words of an item past its verb, people, determiners and filler."""
    skip = 1 if first and len(item) > 1 and _is_verb(item[0]) else 0
    return [w for w in item[skip:] if w not in _LEADING | _DETERMINERS | _FILLER | _PEOPLE]


def _object_words(words: list[str], first: bool) -> list[str]:
    """From the first determiner on, else past the verb and any "me"/"us"."""
    for i, word in enumerate(words):
        if word in _DETERMINERS:
            return words[i:]
    start = 1 if first and len(words) > 1 and _is_verb(words[0]) else 0
    while start < len(words) - 1 and words[start] in _LEADING:
        start += 1
    end = len(words)
    while end > start + 1 and words[end - 1] in _FILLER:
        end -= 1
    return words[start:end]


def _is_verb(word: str) -> bool:
    """The clause's verb, as people say it ("pop", "chuck", "nuke" as well as "put")."""
    return word in VERBS or word in _COLLOQUIAL_VERBS or word not in english_words()


def _not_here(g: Grounding) -> str:
    core = split_determiner(g.phrase)[1] or g.phrase
    if g.names:  # similar, not similar enough to act on
        return f'I am not sure "{core}" means the {g.names[0]}, and see no other {core} here'
    return f"there is no {core} here"


def offers(world: WorldState, reading: ClauseReading, grounder: Grounder) -> list[str]:
    """What the robot could do instead: objects of the kind asked for that the scene has."""
    movable = reading.intent in ("give", "give_drink", "give_snack", "put", "throw_away")
    pool = sorted(
        n
        for n, o in world.objects.items()
        if not o.implicit and (not movable or "movable" in o.affordances)
    )
    asked = [g for g in reading.targets if not g.sure and g.names]
    if asked:  # the unsure best guesses, and things of their kind
        category = world.objects[asked[0].names[0]].category
        near = [n for n in pool if category and world.objects[n].category == category]
        return list(dict.fromkeys([*asked[0].names, *near]))[:6]
    kind = {"give_drink": "drink", "give_snack": "snack"}.get(reading.intent or "")
    if kind:
        return grounder.matches(kind, movable=True)[:6]
    return pool[:6]
