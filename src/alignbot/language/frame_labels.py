"""Word tags for the frame tagger, derived from labelled readings.

A labelled line (the held-out format of benchmarks/heldout/FORMAT.md: ``text``, ``user`` and
``readings``, each with ``type``, ``subject_has``, ``obj_has``, ``condition_has``) names the key
words of each reading's subject, obj and condition, not their positions. Each word is found in
the text (exactly, as a singular/plural, or as a misspelling of it); the words of one slot and
what lies between them become one span. The tags are BIO: ``B-S`` / ``I-S`` for a reading's
subject (whose type is kept beside the tags, for the span-type head), ``B-OBJ`` / ``I-OBJ`` for
an obj, ``B-COND`` / ``I-COND`` for a condition, ``O`` elsewhere. The member's own name as an
obj is found as "me", "my", "I"; a condition is widened to the marker before it ("after 9pm",
"if the kids are here").
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

from alignbot.language.frame_words import FIRST_PERSON, Word, norm, split_words

OUTSIDE = "O"
MAX_SPAN = 7  # words: a longer stretch between two key words is two mentions, not one span
_MARKERS = frozenset(
    ["if", "when", "whenever", "after", "before", "unless", "while", "during", "until", "once"]
)


def singular(word: str) -> str:
    w = norm(word).replace("-", "")
    for suffix, cut in (("ies", "y"), ("ves", "f"), ("oes", "o"), ("ses", "s"), ("s", "")):
        if w.endswith(suffix) and len(w) > len(suffix) + 2:
            return w[: -len(suffix)] + cut
    return w


def _same(label: str, word: str) -> bool:
    a, b = singular(label), singular(word)
    if a == b or norm(label) == norm(word):
        return True
    if min(len(a), len(b)) < 4:
        return False
    from rapidfuzz.distance import Levenshtein

    return bool(Levenshtein.distance(a, b) <= (1 if len(a) < 7 else 2))


def _key_words(words: Sequence[str]) -> list[str]:
    out: list[str] = []
    for w in words:
        out.extend(p for p in str(w).split() if p)
    return out


def _positions(key: str, words: list[Word], user: str | None) -> list[int]:
    found = [i for i, w in enumerate(words) if _same(key, w.text)]
    if not found and user and key == user.lower():
        found = [i for i, w in enumerate(words) if w.norm in FIRST_PERSON]
    return found


def _span(keys: list[str], words: list[Word], taken: set[int], user: str | None) -> list[int]:
    """Word indexes of one slot: each key word's nearest free occurrence, joined when close."""
    choices = [[i for i in _positions(k, words, user) if i not in taken] for k in keys]
    choices = [c for c in choices if c]
    if not choices:
        return []
    anchor = choices[0][0]
    picked = [min(c, key=lambda i: abs(i - anchor)) for c in choices]
    low, high = min(picked), max(picked)
    if high - low < MAX_SPAN and not any(i in taken for i in range(low, high + 1)):
        return list(range(low, high + 1))
    return sorted(set(picked))


def _widen_condition(span: list[int], words: list[Word]) -> list[int]:
    low = span[0]
    for back in range(low - 1, max(-1, low - 5), -1):
        if words[back].norm in _MARKERS:
            return list(range(back, span[-1] + 1))
        if not words[back].text[:1].isalnum():
            break
    return span


def _mark(tags: list[str], span: list[int], label: str) -> None:
    previous = None
    for i in span:
        tags[i] = ("I-" if previous == i - 1 else "B-") + label
        previous = i


@dataclass(frozen=True)
class Tagging:
    words: list[Word]
    tags: list[str]  # one a word
    subjects: list[tuple[int, int, str]]  # each reading's subject span (start, end) and type


def word_tags(line: dict[str, Any]) -> Tagging:
    """The words of a labelled line, one tag per word, and the type of each subject span."""
    words = split_words(line["text"])
    tags = [OUTSIDE] * len(words)
    taken: set[int] = set()
    subjects = []
    user = line.get("user")
    for reading in line.get("readings") or []:
        slots = (
            (reading.get("subject_has"), "S"),
            (reading.get("obj_has"), "OBJ"),
            (reading.get("condition_has"), "COND"),
        )
        for keys, label in slots:
            span = _span(_key_words(keys or []), words, taken, user)
            if not span:
                continue
            if label == "COND":
                span = [i for i in _widen_condition(span, words) if i not in taken]
            _mark(tags, span, label)
            taken.update(span)
            if label == "S":
                subjects.append((span[0], span[-1] + 1, str(reading["type"])))
    return Tagging(words, tags, subjects)


TAGS = [OUTSIDE, "B-S", "I-S", "B-OBJ", "I-OBJ", "B-COND", "I-COND"]
