"""Surface parts of a reminder the heads do not decide: instruction spans, conditions, in/on.

``instruction_spans`` cuts a sentence where it plainly starts a new instruction ("..., and also
...", "; ...", "... plus ...", a new sentence, "and" before an imperative); the reader keeps the
cut only when each part reads as a rule of its own. ``condition`` finds the time of day, the
people present or the occasion a rule is limited to; ``relation`` says in or on for a place.
"""

from __future__ import annotations

import re

# a word of a noun phrase: none of the verbs, negations and particles a clause turns on
NOUN_WORD = (
    r"(?!(?:is|are|was|were|be|been|do|does|dont|don't|never|not|no|stays?|go|goes|got|gets?|"
    r"left|leave|lives?|belongs?|hangs?|sits?|sat|use|used|put|keep|kept|went|ended|back|"
    r"should|must|can|will|use|uses|he|she|it|they|we|you|i|u|that|this|there)\b)[a-z'-]+"
)
_IMPERATIVE = (
    r"(?:please |pls |plz |also |and |then )*(?:never|don'?t|do not|always|only|keep|put|"
    r"close|open|switch|turn|shut|store|leave|make sure|give|bring|hand|use|serve|no|"
    r"pop|stick|place|wipe|take|get|remember)\b"
)
_CUTS = re.compile(
    r"\s*(?:;|,?\s+and also\b|,\s*also\b|,?\s+plus\b|\.\s+also\b|"
    r"(?<=[.!?])\s+(?=" + _IMPERATIVE + r")|"
    r",?\s+and\s+(?=" + _IMPERATIVE + r")|,\s+(?=(?:never|don'?t|always|and never)\b)|"
    r"(?:,|\s+and)\s+(?=(?:the|my|his|her|our)\s+(?:[\w'-]+\s+){0,3}?(?:is|are)\s+)|"
    # "towels on the rail, flannels in the basket and the mat ...": a list of placements
    r"(?:,|\s+and)\s+(?=(?:the\s+|my\s+|his\s+|her\s+|our\s+)?(?:"
    + NOUN_WORD
    + r"\s+){0,2}?"
    + NOUN_WORD
    + r"\s+(?:back\s+)?(?:in|on|into|onto|inside|under|over)\s+(?:the|a|an|my|his|her|its|our|"
    r"their)\b(?:\s+" + NOUN_WORD + r"){1,6}\s*(?:[,.]|$|\s+and\b))|"
    # "..., they go in the drawer": a new clause that says where a thing belongs
    r",\s+(?=(?:[\w'-]+\s+){1,3}?(?:should |must |can |always |only )?(?:go|goes|belong|belongs|"
    r"live|lives)\s+(?:straight\s+|right\s+)?(?:back\s+)?(?:in|on|into|onto|inside|under|at|"
    r"by|next to)\s+"
    r"(?:the|a|an|my|his|her|its|our|your|their)\b))",
    re.IGNORECASE,
)
_TIME = (
    r"(?:after|before|past|until|by|from) (?:\d{1,2}(?::\d\d)? ?(?:am|pm|o'?clock)?|noon|"
    r"midnight|dinner|lunch|breakfast|bedtime|dark)|"
    r"(?:in the|this|every) (?:morning|afternoon|evening|night)s?|at (?:night|weekends?|bedtime)|"
    r"on (?:weekends?|weekdays|school nights|sundays|mondays|fridays|saturdays)|"
    r"(?:it'?s|it is) (?:late|after \d{1,2} ?(?:am|pm)?|past \d{1,2})"
)
_PRESENCE = (
    r"(?:when|if|while|whenever) (?:we have |we'?ve got |we'?ve |we have got |there are |there'?s |"
    r"there is )?(?:guests|visitors|company|"
    r"friends|the (?:kids|children|grandkids|baby)|my \w+|grandma|grandpa|\w+'s kids)"
    r"(?: (?:are|is|come|comes|visit|visits|stay|stays|over|here|around|home|in|staying|visiting)"
    r"| (?:are|is) (?:over|here|around|home|visiting|staying))*"
)
_CONDITION = re.compile(
    r"\b(?:(?:if|when|once) )?(?:" + _TIME + r")\b|\b" + _PRESENCE + r"\b", re.IGNORECASE
)
# a subordinate clause that limits the rule ("if the baby's asleep", "whenever Gran visits"),
# up to the punctuation, the main clause's verb or "and" that ends it; "once/after you ..." is
# left to the trigger it names
_CLAUSE_ENDS = (
    r"and|then|so|but|never|don'?t|dont|do not|always|only|keep|put|close|open|switch|turn|"
    r"shut|store|leave|make|give|bring|hand|use|serve|pop|stick|place|wipe|lock|pour|please|pls"
)
_CLAUSE = re.compile(
    r"\b(?:if|when|whenever|while|whilst|unless|as long as|except when|any ?time|every time)"
    r"\s+(?P<body>[^,;.!?\s]+\s*"
    r"(?:(?!(?:" + _CLAUSE_ENDS + r"|she|he|they|we|it)\b)[^,;.!?\s]+\s*){0,4})",
    re.IGNORECASE,
)
_CLAUSE_TAIL = re.compile(r"(?:\s+(?:the|a|an|my|your|his|her|our|their))*\s*$", re.I)
# an occasion said with a preposition ("during dinner", "b4 bed", "for movie nights")
_OCCASION = re.compile(
    r"\b(?:during|before|after|at|for|over|on|b4|till|until)\s+(?:my |the |our |his |her |a )?"
    r"(?:(?:packed |school |sunday |family )?(?:dinner|lunch|breakfast|brunch|supper|tea ?time|"
    r"bed(?:time)?|nap ?time|naps?|night ?time|meals?|mealtimes?|school nights?|movie nights?|"
    r"film nights?|game nights?|date nights?|parties|party|holidays?|christmas|birthdays?|"
    r"the weekends?|weekends?|work days?|workdays?|the school run|school days?|sunset|sunrise|"
    r"bath ?time|the match|the game|the footie|the football|guests|visitors))s?\b",
    re.IGNORECASE,
)
_RELATION = {"in": "in", "into": "in", "inside": "in", "on": "on", "onto": "on", "on top of": "on"}
_NEGATIVE_DETERMINER = re.compile(
    r"^(?:no|any|nothing(?: with| that has| containing)?|anything(?: with| that has)?|"
    r"none of the|not the|never the|off(?: the| my)?)\s+",
    re.IGNORECASE,
)


def instruction_spans(text: str) -> list[str]:
    """The sentence cut at the places a new instruction plainly begins (never empty parts)."""
    parts = [p.strip(" ,.;") for p in _CUTS.split(text)]
    return [p for p in parts if len(p.split()) >= 2] or [text.strip()]


def condition(text: str) -> str | None:
    """The condition a rule is limited to ("after 8pm", "when guests are over", "if the baby's
    asleep", "during dinner"), if any; a phrase inside a longer one found counts once."""
    found = [m.group(0).strip() for m in _CONDITION.finditer(text)]
    found += [
        _CLAUSE_TAIL.sub("", m.group(0)) for m in _CLAUSE.finditer(text) if not _robot_trigger(m)
    ]
    found += [m.group(0).strip() for m in _OCCASION.finditer(text)]
    kept = [f for f in dict.fromkeys(found) if not any(f != g and f in g for g in found)]
    return " and ".join(sorted(kept, key=text.find)) or None


def _robot_trigger(match: re.Match[str]) -> bool:
    """A clause about the robot's own step ("when you take something out"): the trigger a
    require_after rule names, not a limit on when the rule holds."""
    return (
        re.match(
            r"(?:you|u)\b(?:'ve| have)?\s*(?:finish|take|open|use|turn|switch|grab|"
            r"pick|put|close|are done|'re done|done)",
            match.group("body"),
            re.I,
        )
        is not None
    )


def relation(text: str, obj: str | None) -> str | None:
    """``in`` or ``on`` as the sentence places things at ``obj`` (None when unsaid)."""
    if not obj:
        return None
    head = re.escape(obj.split()[-1].rstrip("s"))
    pattern = (
        r"\b(on top of|into|inside|onto|in|on)\s+(?:the |my |a |your |our |that )?(?:[\w-]+ ){0,3}?"
        + head
    )
    match = re.search(pattern, text, re.IGNORECASE)
    return _RELATION[match.group(1).lower()] if match else None


_FILLER = re.compile(r"^(?:(?:yeah|yes|yep|ok|okay|um|uh|so|well|oh|maybe|like|and)\s+)+", re.I)
# a report's verb or a particle the grammar's subject ran into ("tom's socks ended up",
# "screws back")
_REPORT_VERB = re.compile(
    r"\s+(?:(?:ended|wound|end) up|was|were|went|got|keeps?|kept|back)$", re.I
)


def clean_subject(subject: str) -> str:
    """A description without the negative determiner the sentence put on it ("no meat") or
    the filler words a rambling sentence left in front ("yeah the green tea")."""
    cleaned = _NEGATIVE_DETERMINER.sub("", _FILLER.sub("", _REPORT_VERB.sub("", subject.strip())))
    cleaned = (
        re.sub(r"^(?:the|a|an)\s+", "", cleaned, flags=re.I) if cleaned != subject else cleaned
    )
    return cleaned or subject


_NEGATED_CLAUSE = re.compile(
    r"\b(?:nothing|anything|no|never|don'?t|dont|do not|must not|mustn'?t|can'?t)\b"
    r"(?P<rest>[^,.;!?]*)",
    re.IGNORECASE,
)


def negated_thing(text: str, known: frozenset[str]) -> str | None:
    """The thing a negated instruction is about ("nothing containing peanuts for Lily" ->
    "peanut", "don't u dare give the dog grapes" -> "grape"): the last known household noun
    of the negated clause, where the thing given or used usually stands."""
    from alignbot.reminders.morph import singular_word

    for match in _NEGATED_CLAUSE.finditer(text):
        nouns = [
            singular_word(w)
            for w in re.findall(r"[a-z][a-z-]*", match.group("rest").lower())
            if singular_word(w) in known
        ]
        if nouns:
            return nouns[-1]
    return None


def without_condition(text: str) -> str:
    """The sentence with its condition phrase taken out (the grammar reads the rest)."""
    stripped = _CONDITION.sub("", text)
    return re.sub(r"^\W+|\s{2,}", lambda m: "" if m.start() == 0 else " ", stripped).strip()
