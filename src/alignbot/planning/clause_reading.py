"""One clause of a request, read: the grammar first, its words regrounded when they name
nothing here, then the trained reader (shape head + grounding) rephrased for the grammar.

``planning.tasks`` builds goals clause by clause with a ``GoalBuilder``; this module decides,
for one clause, which reader's goal stands, and keeps what "it" and "them" stand for in step
with the words grounding settled on.
"""

from __future__ import annotations

import re
from typing import TYPE_CHECKING

from alignbot.domain.goals import GoalLiteral, ObjectQuery, candidates
from alignbot.domain.matching import modifier_only
from alignbot.domain.world import WorldState
from alignbot.language.grounding import split_determiner
from alignbot.language.requests import SHAPES_OF, ClauseReading, RequestReader, trim
from alignbot.planning.phrases import (
    is_context,
    is_statement,
    negated,
    statement_subject,
    without_room,
)

if TYPE_CHECKING:
    from alignbot.planning.tasks import GoalBuilder


def missing(world: WorldState, literals: list[GoalLiteral]) -> list[str]:
    queries = [q for lit in literals for q in (lit.target, lit.place) if q is not None]
    return [f"there is no {q.text} here" for q in queries if not candidates(world, q)]


def _grounded(world: WorldState, literals: list[GoalLiteral]) -> bool:
    return bool(literals) and all(
        candidates(world, q) for lit in literals for q in (lit.target, lit.place) if q is not None
    )


def _meant(literal: GoalLiteral, language: RequestReader) -> GoalLiteral:
    """A phrase that matches only by a modifier ("the bread": the bread knife, the bread bin)
    is taken as the thing the encoder is sure it means, when that is another (the loaf)."""

    def fix(query: ObjectQuery | None) -> ObjectQuery | None:
        world = language.world
        found = candidates(world, query) if query is not None else []
        if query is None or not found:
            return query
        if not all(modifier_only(query.text, n, world.tokens_of(n)) for n in found):
            return query
        meant = language.grounder.ground(query.text, movable=query.movable)
        if meant.how in ("weak", "none") or not meant.sure or set(meant.names) & set(found):
            return query
        return query.model_copy(update={"text": split_determiner(meant.text)[1]})

    return literal.model_copy(update={"target": fix(literal.target), "place": fix(literal.place)})


def read_clause(reader: GoalBuilder, language: RequestReader, clause: str) -> ClauseReading | None:
    """Grammar, then grammar with grounded words, then the trained reader; None when read."""
    mark, problems, last = len(reader.literals), len(reader.problems), reader.mentions.snapshot()
    clause = without_room(without_purpose(trim(clause), language), reader.world)
    topic = _is_topic(language, clause)
    if _REPORT.match(clause) or topic:
        # "I left the kettle on", "the iron,": what happened or what is meant, not a request;
        # it says what a later "it" is
        if (named := _named_thing(language, clause)) is not None:
            reader.mentions.objects([named])
        # said alone, a thing named is asked for ("the kettle please"), as _bare_thing reads it
        alone = f"bring me {clause}" if topic else None
        return ClauseReading(clause=clause, guess=None, phrasing=alone, aside=True)
    grammar: tuple[list[GoalLiteral], list[str]] | None = None
    if reader.clause(clause) or reader.clause(clause := language.fix_typos(clause)):
        new = reader.literals[mark:]
        if (not new or _grounded(reader.world, new)) and len(reader.problems) == problems:
            reader.literals[mark:] = [_meant(lit, language) for lit in new]
            return None  # read, and what it names is here ("pick up the toys" adds nothing)
        fixes = [_reground(lit, language) for lit in new]
        regrounded = [lit for lit, _ in fixes]
        cheap = all(whole for _, whole in fixes)
        if _grounded(reader.world, regrounded) and (
            cheap or _head_agrees(language, clause, regrounded)
        ):
            for before, after in zip(new, regrounded, strict=True):
                _rename(reader, before, after)
            reader.literals[mark:] = regrounded
            del reader.problems[problems:]
            return None
        grammar = (reader.literals[mark:], reader.problems[problems:])
    del reader.literals[mark:], reader.problems[problems:]
    reader.mentions.restore(last)
    reading = language.read(clause)
    if is_context(clause) and (fix := language.comfort(clause)) is not None:
        # "it's freezing in here": the window shut, if nothing else is asked
        return ClauseReading(clause=clause, guess=reading.guess, phrasing=fix, aside=True)
    about = _statement_about(language, clause, reading)
    if about:
        # "the towel's soaking, hang it up": it names what "it" is, and asks only if alone
        reader.mentions.objects(about)
        reading.aside = True
        if negated(clause):  # "X shouldn't be on the machine": no wish to put it there
            reading.phrasing = None
    if reading.indirect and not reading.problems:
        return reading  # "I'm parched": used only if no other clause asks for something
    if reading.phrasing and not reading.problems and reader.clause(reading.phrasing):
        if _grounded(reader.world, reader.literals[mark:]):
            return None
        reading.problems += missing(reader.world, reader.literals[mark:])
    del reader.literals[mark:], reader.problems[problems:]
    if reading.intent in (None, "none") and _bare_thing(reader, language, clause):
        return None  # "hairdryer please": a thing named alone is asked for
    if grammar is not None and grammar[1]:
        # the grammar read it and said what is missing ("no reminder says where ..."): keep that
        reader.literals += grammar[0]
        reader.problems += grammar[1]
        return None
    reader.mentions.restore(last)
    if about:
        reader.mentions.objects(about)
    elif (named := _named_thing(language, clause)) is not None:
        # "I left the kettle on, can you turn it off": no request, but it says what "it" is
        reader.mentions.objects([named])
    return reading


# a report of what someone did: "I left the kettle on", "we've forgotten the lights"
_REPORT = re.compile(
    r"^(?:i|we|someone|somebody|the kids|he|she|they)(?:'ve| have| had)?\s+"
    r"(?:just\s+)?(?:left|forgot|forgotten|put|dropped|spilt|spilled)\b"
)
_DETERMINED = re.compile(r"^(?:the|my|that|this|your|our)\s")


def _is_topic(language: RequestReader, clause: str) -> bool:
    """A clause that is only the name of a scene object ("the iron, turn it on"): the thing
    the request that follows speaks of."""
    if not _DETERMINED.match(clause):
        return False
    found = language.name_in(clause)
    return found is not None and found.sure and found.phrase == clause


def _named_thing(language: RequestReader, clause: str) -> str | None:
    """The scene object a clause names surely by its words, if any."""
    found = language.name_in(clause)
    if found is None or not found.sure or found.how in ("weak", "semantic"):
        return None
    return split_determiner(found.text)[1]


_MESS = re.compile(
    r"\b(?:covered|full|littered|strewn|cluttered|buried|piled high|heaving)\s+(?:in|with|of)\s+"
    r"(?P<what>.+)$"
)


def _statement_about(language: RequestReader, clause: str, reading: ClauseReading) -> list[str]:
    """What a statement ("josh's console has been on all night") is about, if it is one."""
    if not is_statement(clause):
        return []
    if (mess := _MESS.search(clause)) is not None:  # "the floor's covered in toys": the toys
        found = language.name_in(mess.group("what"))
        if found is not None and found.sure and found.how not in ("weak", "semantic"):
            return [split_determiner(found.text)[1]]
    if reading.targets and not reading.problems:  # "the towel's soaking": the wet towel
        return [split_determiner(g.text)[1] for g in reading.targets if g.sure]
    subject = statement_subject(clause)
    if not subject:
        return []
    found = language.name_in(subject)
    if found is None or not found.sure or found.how in ("weak", "semantic"):
        return []
    return [split_determiner(found.text)[1]]


# "cut it up for sarnies", "put the shirt in the sink to soak", "... before gran comes"
_PURPOSE = re.compile(
    r"\s+(?P<prep>for|before|after|so|because|while|as|ready for|in time for|to|till|until)\s+"
    r"(?P<rest>\S.*)$"
)
_NOT_PURPOSE = frozenset({"the", "a", "an", "my", "your", "his", "her", "our", "their", "one"})
_NOT_PURPOSE |= frozenset({"me", "us", "him", "them", "this", "that", "it", "some", "each"})


def without_purpose(clause: str, language: RequestReader) -> str:
    """The clause without a trailing purpose or time ("for sarnies", "to soak", "before
    school"), when that names nothing here; "to the table" and "for the cat's bowl" stay."""
    for match in _PURPOSE.finditer(clause):
        if len(clause[: match.start()].split()) < 2:
            continue
        prep, rest = match.group("prep"), match.group("rest")
        first = rest.split()[0]
        if prep == "to" and first in _NOT_PURPOSE:
            continue
        named = language.name_in(rest)
        if named is not None and named.sure and prep in ("to", "for"):
            continue
        return clause[: match.start()]
    return clause


def _bare_thing(reader: GoalBuilder, language: RequestReader, clause: str) -> bool:
    """A clause that is only the name of a thing here, which the robot can bring."""
    found = language.grounder.ground(clause, movable=True)
    if not found.sure or found.how == "weak" or found.how == "semantic":
        return False
    mark = len(reader.literals)
    if reader.clause(f"bring me {found.text}") and _grounded(reader.world, reader.literals[mark:]):
        return True
    del reader.literals[mark:]
    return False


def _rename(reader: GoalBuilder, old: GoalLiteral, new: GoalLiteral) -> None:
    """Later pronouns and tentative fetches follow what a phrase was grounded as."""
    for before, after in ((old.target, new.target), (old.place, new.place)):
        if before is not None and after is not None and before.text != after.text:
            reader.mentions.rename(before.text, after.text)
    reader.tentative = [new if lit == old else lit for lit in reader.tentative]


def _head_agrees(language: RequestReader, clause: str, literals: list[GoalLiteral]) -> bool:
    """A grammar reading that needed its words regrounded stands unless the head is sure of
    another shape ("get the soup warmed up": heat, not fetch)."""
    guess = language.guess(clause)
    if guess is None or not guess.sure:
        return True
    return any(guess.intent in SHAPES_OF.get(lit.predicate, set()) for lit in literals)


def _reground(literal: GoalLiteral, language: RequestReader) -> tuple[GoalLiteral, bool]:
    """The literal with phrases that match nothing here replaced by what they name, and
    whether every phrase was matched whole by its words (an everyday word, a typo)."""
    whole = True

    def fix(query: ObjectQuery | None) -> ObjectQuery | None:
        nonlocal whole
        if query is None or candidates(language.world, query):
            return query
        found = language.grounder.ground(query.text, movable=query.movable, semantic=False)
        if not found.names:
            whole = False  # trimmed, or the encoder's: the head checks the reading
            found = language.ground_phrase(query.text, movable=query.movable) or found
        if not found.sure:
            return query
        return query.model_copy(update={"text": split_determiner(found.text)[1]})

    fixed = literal.model_copy(update={"target": fix(literal.target), "place": fix(literal.place)})
    return fixed, whole
