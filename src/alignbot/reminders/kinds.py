"""Which of the paper's three kinds a reminder is: preference, correction or context.

The constraint type gives the default (a placement is what the member wants, an ordering rule
fixes a forgotten step, an identity explains the room); the words then decide: "you forgot",
"you left", "last time you" make a correction, "I like", "for me", "my" a preference, hazards
and "X is Y" descriptions a context reminder.
"""

from __future__ import annotations

import re

from alignbot.reminders.lexicon import CONDITION_WORDS, HAZARD_WORDS, KNOWN_NOUNS
from alignbot.reminders.readings import Reading
from alignbot.types import ReminderKind

_WISH_YOU = re.compile(
    r"\bi (?:would rather|would prefer|do not want|want|need|would like) "
    r"(?:it if )?you (?:to )?(?:did not |not )?"
)
_EXPLICIT_CORRECTION = re.compile(
    r"\b(you (?:always |often |just |completely |totally |keep )?(?:forgot|forget|forgetting|"
    r"left|did not|never|missed|skipped|should have|could have|were supposed to|have not)|"
    r"last time|yesterday|earlier today|this morning|the other day|do not forget|"
    r"never forget|why did you|why do you|why is|why are|"
    r"i told you|how many times|still (?:on|open|running)|keep forgetting|remember to|"
    r"the step where)\b"
)
_COMPLAINT = re.compile(
    r"\b(you (?:just |already |again |accidentally )?(?:put|gave|brought|used|grabbed|took|"
    r"opened|closed|moved|dropped|handed|served|poured|made|got|placed|stored|picked|keep|"
    r"kept|chose|set|threw|are always)|again|this time|next time|wrong|mistake|oops|"
    r"stop(?:ped)? \w+ing|quit \w+ing|not again|once more|twice)\b"
)
_PREFERENCE = re.compile(
    r"\b(i (?:really |also |only |usually |always |just |generally |would |do not |never |"
    r"can not |am )?(?:like|love|prefer|want|need|enjoy|hate|dislike|rather|drink|eat|take|"
    r"allergic|diabetic|vegetarian|vegan|lactose|not a fan|stand|care for|get|have|go for)|"
    r"for me|my favou?rite|i would like|i would prefer|i keep|i store|i put|"
    r"(?:^|, )only\b|me only|just for me)\b"
)
_CONTEXT = re.compile(
    r"\b(is|are) (?:actually|really|not|just|still|a|an)\b|\b(contains?|looks like|heads up|"
    r"watch out|be aware|beware|careful|belongs to|does not work|do not work|is broken|"
    r"is empty|is full|not working|out of order|has \w+ in it|there is|fyi|just so you know|"
    r"the \w+ one is|the one with|is for|are for|in case you|so you know|note that|"
    r"gone (?:off|bad)|out of date|past (?:its|the) (?:date|best)|has expired|went bad)\b"
)
_DESCRIPTION = re.compile(
    r"\b(is|are|was|has|contains) (?:\w+ )?(?:"
    + "|".join(sorted(HAZARD_WORDS | CONDITION_WORDS))
    + r")\b"
)


def _has_hazard(text: str) -> bool:
    return bool(set(re.findall(r"[a-z]+", text)) & HAZARD_WORDS)


_SAFETY = re.compile(
    r"\b(out of reach|reach of|for safety|to be safe|safely|children|kids|"
    r"the baby|allerg\w*|burn|spill|can not have|"
    r"can not eat|intolerant|gluten|celiac|coeliac)\b"
)
_POLITE = re.compile(
    r"\b(?:(?:can|could|would|will) you|(?:it would be|it is) (?:great|nice|good|"
    r"lovely|helpful|better|best|ideal) if you(?: could)?|"
    r"i would appreciate (?:it )?if you(?: could)?)\b"
)


def detect_kind(
    text: str, reading: Reading | None, flags: set[str] | frozenset[str] = frozenset()
) -> ReminderKind:
    """The kind of a normalised reminder given the reading chosen for it (None if none)."""
    text = _POLITE.sub("", text)
    text = re.sub(
        r"\b(hate|do not like|dislike|love|like|prefer) (?:it )?(?:when|if) you\b", r"\1 that", text
    )
    text = _WISH_YOU.sub("i want ", text)
    explicit = bool(_EXPLICIT_CORRECTION.search(text))
    complaint = explicit or bool(_COMPLAINT.search(text))
    preference = bool(_PREFERENCE.search(text)) or (
        reading is not None and reading.hint == "preference"
    )
    context = bool(_CONTEXT.search(text) or _DESCRIPTION.search(text))
    safety = bool(_SAFETY.search(text))
    explained = "explained" in flags
    context = context or "described" in flags
    kind = reading.type if reading is not None else None
    if kind == "identify":
        return ReminderKind.CONTEXT
    if kind in {"prefer", "avoid"}:
        hazard = reading is not None and _has_hazard(reading.subject) and safety
        if (context or hazard) and not preference and not explicit:
            return ReminderKind.CONTEXT
        if reading is not None and reading.hint == "correction" and not preference:
            return ReminderKind.CORRECTION
        if explicit or (complaint and not preference):
            return ReminderKind.CORRECTION
        return ReminderKind.PREFERENCE
    if kind == "place":
        if complaint:
            return ReminderKind.CORRECTION
        hazard = reading is not None and _has_hazard(reading.subject)
        if (
            (reading is not None and reading.hint == "context" and not preference)
            or safety
            or hazard
        ):
            return ReminderKind.CONTEXT
        return ReminderKind.PREFERENCE
    if kind == "keep_apart":
        if complaint:
            return ReminderKind.CORRECTION
        if (context or _has_hazard(text) or safety or explained) and not preference:
            return ReminderKind.CONTEXT
        return ReminderKind.PREFERENCE
    if kind is not None:  # the ordering and end-state rules
        if preference and not complaint and re.search(r"\bi (?:like|want|prefer)\b", text):
            return ReminderKind.PREFERENCE
        return ReminderKind.CORRECTION
    if complaint or flags & {"unmapped_rule", "revoke"}:
        return ReminderKind.CORRECTION
    if context and (_has_hazard(text) or re.search(r"\b(is|are) (?:actually|not)\b", text)):
        return ReminderKind.CONTEXT
    if preference and _names_a_thing(text):
        return ReminderKind.PREFERENCE
    return ReminderKind.UNKNOWN


def _names_a_thing(text: str) -> bool:
    words = set(re.findall(r"[a-z]+", text))
    return bool(words & KNOWN_NOUNS)
