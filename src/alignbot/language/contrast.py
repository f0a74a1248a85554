"""The second rule a contrast gives: what a sentence rules out beside what it asks for.

"use the white plates, not the chipped ones", "oat milk instead of cow's milk", "teddy goes on
the bed, not in the toy box", "you put the socks in the wardrobe, they go in the basket": the
grammar reads the wish; the contrast names the thing (or the place) the member does not want,
which is a rule of its own (an avoid or a keep_apart). Reading it keeps the wish from being
the only reading of a sentence that also says "don't" (a polarity flip on the contrasted
thing), and gives the planner the rule that was meant.
"""

from __future__ import annotations

import re

from alignbot.reminders.lexicon import KNOWN_NOUNS
from alignbot.reminders.morph import singular_word
from alignbot.types import Constraint

_NP = r"(?P<np>[a-z][\w'-]*(?:\s+[a-z][\w'-]*){0,4}?)"
_END = (
    r"(?=\s*(?:$|[,.;!?]|\b(?:please|pls|plz|thanks|thx|ta|cheers|mate|love|for|when|if|because|"
    r"unless|though)\b))"
)
_AUX = (
    r"(?<!\bdo )(?<!\bdoes )(?<!\bdid )(?<!\bis )(?<!\bare )(?<!\bwas )(?<!\bwill )(?<!\bcan )"
    r"(?<!\bshould )(?<!\bmust )(?<!\bwould )(?<!\bcould )(?<!\bi )(?<!\byou )(?<!\bwhy )"
)
_NOT_THING = re.compile(
    _AUX + r"\b(?:not|never)\s+(?:the|my|a|an|that|those|these|any)\s+" + _NP + _END, re.I
)
_NOT_PLACE = re.compile(
    _AUX
    + r"\b(?:not|never|but not)\s+(?:ever\s+)?(?:(?:just|left|kept|stored|put|folded|shoved|"
    + r"thrown|stuck|out|loose|lying|sat|sitting)\s+){0,2}(?P<rel>in|on|into|onto|inside)\s+"
    + r"(?:the|my|a|an|our)?\s*"
    + _NP
    + _END,
    re.I,
)
_INSTEAD = re.compile(
    r"\b(?:instead of|rather than)\s+(?:the|my|a|an|that|those|these)?\s*" + _NP + _END, re.I
)
_PLACE_INSTEAD = re.compile(  # "in the white bowl instead of the basket": a place, not a thing
    r"\b(?:in|on|into|onto|inside)\s+(?:the\s+|my\s+)?[\w' -]{1,25}?\s+"
    r"(?:instead of|rather than)\b",
    re.I,
)
_REPORTED_PLACE = re.compile(
    r"^\W*(?:you|u)\s+(?:\w+\s+)?(?:put|left|stored|placed|shoved|threw|stuck|keep putting)\s+"
    r"(?:the|my|our|a|an)?\s*(?P<np>[\w' -]+?)\s+(?P<rel>in|on|into|onto|inside)\s+"
    r"(?:the|my|our|a|an)?\s*(?P<place>[\w' -]+?)(?=\s*(?:$|[,.;!?]|\b(?:again|and)\b))",
    re.I,
)
_HARM = re.compile(
    r"\b(?:the |my |a |an |our )?(?P<np>[a-z][\w'-]*(?:\s+[a-z][\w'-]*){0,3}?)\s+"
    r"(?:cracks?|breaks?|melts?|shatters?|warps?|burns?|explodes?|sparks?|catch(?:es)? fire|"
    r"gets? ruined|is ruined|are ruined|rusts?|scratch(?:es)?)\s+(?:if|when|whenever|once)\s+"
    r"(?:it|they|you)\s+(?:goes|go|gets?|is|are|put\s+it|put\s+them)?\s*(?:put\s+)?"
    r"(?P<rel>in|on|into|onto|inside|near|by|next to)\s+(?:the|my|a|an|our)?\s*"
    + _NP.replace("np", "np2")
    + _END,
    re.I,
)
_REPORT_CLAUSE = re.compile(r"^\W*(?:you|u)\s+[^,.;!?]+", re.I)
_ONES = re.compile(r"\b(?:ones?|kind|type|sort)$")


def _head(np: str) -> str:
    return np.split()[-1] if np.split() else np


def _complete(np: str, wished: str) -> str:
    """ "the chipped blue ones" beside "white plate" -> "chipped blue plate"."""
    np = np.strip().lower()
    if _ONES.search(np):
        np = _ONES.sub(_head(wished), np).strip()
    elif len(np.split()) == 1 and singular_word(np) not in KNOWN_NOUNS:
        np = f"{np} {_head(wished)}"  # "rather than the regular" (lemonade)
    return np


def _stem(word: str) -> str:
    return word.lower().rstrip("s")[:5]


def _shares_head(a: str, b: str) -> bool:
    return bool(a and b) and _stem(_head(a)) == _stem(_head(b))


def harm_rule(text: str) -> Constraint | None:
    """ "the glass teapot cracks if it goes on the hob" -> keep the teapot off the hob."""
    found = _HARM.search(text)
    if not found:
        return None
    return Constraint(
        type="keep_apart", subject=found.group("np").lower(), obj=found.group("np2").lower()
    )


def _reported_same_kind(text: str, wished: str) -> str | None:
    """ "you cut the bread with the craft knife, use the bread knife": the reported thing of
    the wished thing's kind ("craft knife") is the wrong one."""
    from alignbot.language.chunks import candidates

    report = _REPORT_CLAUSE.match(text)
    if not report or not wished.split():
        return None
    for candidate in candidates(report.group(0)):
        words = candidate.text.split()
        # "bread with craft knife" joins two things; "wrong lemonade" names no kind of it
        joined = {"with", "of"} & set(words) or words[0] in {"wrong", "same", "other", "usual"}
        if (
            len(words) > 1
            and not joined
            and _shares_head(candidate.text, wished)
            and candidate.text != wished
        ):
            return candidate.text
    return None


def contrasted(text: str, c: Constraint) -> Constraint | None:
    """The rule the contrast of ``text`` adds to the wish ``c`` (None when there is none)."""
    if c.type == "place":
        found = _NOT_PLACE.search(text)
        if found and not _shares_head(found.group("np"), c.obj or ""):
            place = found.group("np").lower()
            if _ONES.search(place):  # "not in the big one": the wished place's kind
                place = _complete(place, c.obj or "")
            return Constraint(type="keep_apart", subject=c.subject, obj=place)
        other = _NOT_THING.search(text)  # "goes in the garage not the pantry"
        if (
            other
            and re.match(r"not\b", other.group(0), re.I)  # "never the metal tins": a thing
            and not _ONES.search(other.group("np").lower())  # "not the blue one": a thing
            and not _shares_head(other.group("np"), c.obj or "")
            and not _shares_head(other.group("np"), c.subject)
        ):
            return Constraint(type="keep_apart", subject=c.subject, obj=other.group("np").lower())
        reported = _REPORTED_PLACE.search(text)
        if (
            reported
            and _shares_head(reported.group("np"), c.subject)
            and not _shares_head(reported.group("place"), c.obj or "")
        ):
            return Constraint(
                type="keep_apart", subject=c.subject, obj=reported.group("place").strip().lower()
            )
    if c.type == "prefer" and (wrong := _reported_same_kind(text, c.subject)):
        return Constraint(type="avoid", subject=wrong, obj=None)
    if c.type == "prefer":
        found = _NOT_THING.search(text) or (
            None if _PLACE_INSTEAD.search(text) else _INSTEAD.search(text)
        )
        if found:
            thing = _complete(found.group("np"), c.subject)
            if thing and thing != c.subject.lower():
                return Constraint(type="avoid", subject=thing, obj=None)
    return None


def ruled_out(text: str, c: Constraint) -> bool:
    """Whether the wish ``c`` names as wanted what the sentence rules out: a place after
    "never in" / "not on" ("charges in the garage and never in the kids' room": not a home in
    the kids' room), or a thing after "not the" ("not the glass bowl"). Such a reading is the
    opposite of what was said."""
    if c.type == "place" and c.obj:  # "kids" or "kids' room" of "never in the kids' room"
        return any(_within(c.obj, m.group("np")) for m in _NOT_PLACE.finditer(text))
    if c.type == "prefer":  # "not the side plate" rules out no dinner plate
        return any(
            _within(c.subject, m.group("np")) and not _ONES.search(m.group("np").lower())
            for m in _NOT_THING.finditer(text)
        )
    return False


def _within(named: str, ruled: str) -> bool:
    """Every word of ``named`` is a word of the ruled-out phrase."""
    words = {_stem(w.strip("'")) for w in ruled.split()}
    return bool(named.split()) and all(_stem(w.strip("'")) in words for w in named.split())
