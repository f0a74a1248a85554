"""Whether a reminder's scope ("cooking", "making coffee", "giving drinks") applies to a task.

A scope names task families (cooking: cook, heat, boil, saute, fry, bake, warm, make coffee...;
giving: give, bring, fetch, hand...; tidying; cutting; putting things away). It applies to a task
of the same family; for families where what is handled matters (giving, putting away) the
scope's objects must also meet the task's, directly or through their category ("giving drinks"
applies to "bring me a cola", not to "give me the salt"). A scope with no family word applies
when it shares a content word with the task. ``None`` applies to every task.
"""

from __future__ import annotations

import re

from alignbot.domain.matching import content_tokens
from alignbot.reminders.lexicon import CATEGORY_OF, FAMILIES, word_set
from alignbot.reminders.morph import lemma, singular_word

_FAMILY_WORDS: dict[str, set[str]] = {}
for _family, (_phrase, _members) in FAMILIES.items():
    for _word in _members:
        _FAMILY_WORDS.setdefault(_word, set()).add(_family)
_SINGLE = frozenset(w for w in _FAMILY_WORDS if " " not in w)
_IMPLIES = {"coffee": {"cooking"}, "tea": {"cooking"}}  # making coffee is cooking, not the reverse
_OBJECT_FAMILIES = {"giving", "storing"}
_NOT_OBJECTS = word_set(
    "something anything thing stuff everything me up away things it them some to please"
)


def _words(text: str) -> list[str]:
    return re.findall(r"[a-z][a-z-]*", text.lower())


def families(text: str, implied: bool = True) -> set[str]:
    """The task families a scope or a task belongs to (with ``implied``, the families a task of
    one family also belongs to: making coffee is cooking)."""
    words = _words(text)
    found: set[str] = set()
    for first, second in zip(words, [*words[1:], ""], strict=True):
        base = lemma(first, _SINGLE) or (
            singular_word(first) if singular_word(first) in _SINGLE else None
        )
        if base:
            found |= _FAMILY_WORDS[base]
        phrase = f"{lemma(first, _PHRASAL_HEADS) or first} {second}"
        if phrase in _FAMILY_WORDS:
            found |= _FAMILY_WORDS[phrase]
    if implied:
        for family in list(found):
            found |= _IMPLIES.get(family, set())
    if "tidying" in found:
        found.discard("storing")
    return found


_PHRASAL_HEADS = frozenset(w.split()[0] for w in _FAMILY_WORDS if " " in w)


def _objects(text: str) -> set[str]:
    """The things a scope or task handles: its content words that are not family words."""
    found = set()
    for word in content_tokens(text):
        if word in _NOT_OBJECTS or lemma(word, _SINGLE) or word in _SINGLE:
            continue
        found.add(word)
    return found


def _with_categories(words: set[str]) -> set[str]:
    return words | {CATEGORY_OF[w] for w in words if w in CATEGORY_OF}


def applies(scope: str | None, task: str) -> bool:
    """Whether a reminder limited to ``scope`` applies when the robot does ``task``."""
    if scope is None or not scope.strip():
        return True
    if not task or not task.strip():
        return False
    wanted, doing = families(scope, implied=False), families(task)
    if wanted:
        shared = wanted & doing
        if not shared:
            return False
        if not shared <= _OBJECT_FAMILIES:
            return True
        things = _objects(scope)
        if not things:
            return True
        handled = _objects(task)
        return bool(_with_categories(things) & _with_categories(handled))
    return bool(content_tokens(scope) & content_tokens(task) - _NOT_OBJECTS)
