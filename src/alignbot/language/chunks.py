"""Candidate noun phrases of a reminder, with where each stands in the sentence.

A simple chunker: the maximal runs of words that are not verbs, function words, negators or
fillers, with their determiners dropped ("never give the kids the big scissors" -> "kids",
"big scissors"), plus "X with Y" joined ("jar with the red lid"). Each candidate carries
position features (first or last, after a negator, after a place or a for/to preposition,
before or after a copula, a known household noun in it) that the slot heads (slots_head.py)
weigh together with the candidate's encoder vector.
"""

from __future__ import annotations

import itertools
import re
from dataclasses import dataclass

import numpy as np

from alignbot.reminders.lexicon import (
    COLOURS,
    DISLIKE_VERBS,
    GIVE_VERBS,
    KNOWN_NOUNS,
    LIKE_VERBS,
    PLACE_VERBS,
    RECIPIENTS,
    USE_VERBS,
    word_set,
)
from alignbot.reminders.morph import singular_word

_TOKEN = re.compile(r"[a-z0-9][a-z0-9'-]*|[,.;!?]")
_NEGATORS = word_set(
    "no not never don't dont do does doesn't didn't nothing none without stop avoid skip "
    "nobody can't cannot won't mustn't shouldn't nevr nuthin nothin nuffin"
)
_PLACE_PREPS = word_set("in on into onto inside under above beside near next by behind off")
_FOR_TO = word_set("for to 4 2")  # text speak: "4 me", "give it 2 him"
_COPULA = word_set("is are was were be 's isn't aren't looks look means")
_DETERMINERS = word_set(
    "the a an my your our his her their its this that these those some any all every each "
    "another other both either"
)
_BREAK = (
    _NEGATORS
    | _PLACE_PREPS
    | _FOR_TO
    | _COPULA
    | GIVE_VERBS
    | USE_VERBS
    | PLACE_VERBS
    | LIKE_VERBS
    | DISLIKE_VERBS
    | word_set(
        "i me you u we us he him she they them it and or but so because cos coz if when while "
        "before after then with from at of please pls plz thx thanks always only just ever "
        "again also really too very ok okay yeah well like what which who where why how "
        "would could should can will must may might shall 'd 'll i'm im i'd id it's its "
        "here there goes gone going went go stays stay sits sit lives live belongs belong "
        "got get gets giving bringing putting keeping leaving using taking handing wanted "
        "rather instead than ever thing things stuff anything something everything away "
        "back out up down over around straight right now later"
    )
)
_WITH = word_set("with of")
_BELONG = word_set("go goes belong belongs live lives stay stays")
_REPORTERS = word_set("you u")
FEATURES = 18


@dataclass(frozen=True)
class Candidate:
    text: str
    start: int  # token offsets in the sentence
    end: int
    features: np.ndarray  # FEATURES floats


def _tokens(text: str) -> list[str]:
    return _TOKEN.findall(text.lower().replace("\u2019", "'"))


def _runs(tokens: list[str]) -> list[tuple[int, int]]:
    runs, start = [], None
    for i, t in enumerate([*tokens, "."]):
        content = t not in _BREAK and t not in _DETERMINERS and t[0].isalnum()
        if content and start is None:
            start = i
        elif not content and start is not None:
            end = i
            while end - start > 1 and tokens[end - 1].endswith("ed"):
                end -= 1  # "the fruit bowl stayed": a past verb after the noun, not part of it
            runs.append((start, end))
            start = None
    return runs


def _joined(tokens: list[str], runs: list[tuple[int, int]]) -> list[tuple[int, int]]:
    """ "jar" + "with" + "the red lid" as one more candidate."""
    out = []
    for (a, b), (c, d) in itertools.pairwise(runs):
        between = [t for t in tokens[b:c] if t not in _DETERMINERS]
        if len(between) == 1 and between[0] in _WITH:
            out.append((a, d))
    return out


def _last(tokens: list[str], before: int, words: frozenset[str], reach: int = 4) -> float:
    window = tokens[max(0, before - reach) : before]
    return 1.0 if any(t in words for t in window) else 0.0


def _in_report(tokens: list[str], at: int) -> bool:
    """Whether the word at ``at`` stands in a clause that reports what the robot did
    ("you put the eggs on the worktop, ..."): its things are the mistake, not the wish."""
    start = at
    while start > 0 and tokens[start - 1] not in {",", ".", ";", "!", "?"}:
        start -= 1
    return start + 1 < len(tokens) and tokens[start] in _REPORTERS


def _describe(tokens: list[str], a: int, b: int, index: int, count: int) -> np.ndarray:
    words = tokens[a:b]
    singular = {singular_word(w) for w in words}
    after = tokens[b : b + 2]
    return np.asarray(
        [
            a / max(len(tokens), 1),
            1.0 if index == 0 else 0.0,
            1.0 if index == count - 1 else 0.0,
            _last(tokens, a, _NEGATORS, 6),
            _last(tokens, a, _PLACE_PREPS, 3),
            _last(tokens, a, _FOR_TO, 2),
            _last(tokens, a, GIVE_VERBS | USE_VERBS | PLACE_VERBS | LIKE_VERBS, 4),
            1.0 if any(t in _COPULA for t in after) else 0.0,
            _last(tokens, a, _COPULA, 3),
            1.0 if singular & KNOWN_NOUNS else 0.0,
            1.0 if set(words) & COLOURS else 0.0,
            1.0 if singular & RECIPIENTS else 0.0,
            min(len(words), 4) / 4.0,
            1.0 if any(t in _WITH for t in tokens[a:b]) else 0.0,
            _last(tokens, a, word_set("with of"), 2),
            1.0 if any(t in {",", ".", ";", "!", "?"} for t in after[:1]) else 0.0,
            1.0 if _in_report(tokens, a) else 0.0,
            _last(tokens, a, _BELONG, 5),
        ],
        dtype=np.float32,
    )


def candidates(text: str) -> list[Candidate]:
    """The sentence's candidate noun phrases, in order, with their position features."""
    tokens = _tokens(text)
    runs = _runs(tokens)
    spans = sorted({*runs, *_joined(tokens, runs)})
    return [
        Candidate(
            text=" ".join(t for t in tokens[a:b] if t not in _DETERMINERS),
            start=a,
            end=b,
            features=_describe(tokens, a, b, i, len(spans)),
        )
        for i, (a, b) in enumerate(spans)
    ]
