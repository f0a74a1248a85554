"""Readings from the frame tagger's spans: each subject span is one reading.

The tagger (language/frame_tagger.py) marks every word as part of a reading's subject (with the
reading's type), an obj, a condition, or nothing. Each subject span becomes a constraint of its
type; its obj is the nearest obj span between it and the next subject (after it first, else
before it), and a subject left without one in a coordination ("no nuts or sesame for Sam")
takes the obj of the next subject of its type. Conditions govern every reading of the
sentence. "me"/"my" as an obj is the member. Misspelt words of a span are written as the
nearest known word (the training corpus's slot words, saved with the tagger, and the known
nouns). An ordering or end-of-task reading has no action here: only the span reader's words
give one (language/ensemble.py).
Each reading's confidence is the product
of its spans' tag probabilities and of how much its subject's words agree on its type.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass

from alignbot.language.frame_tagger import FrameTagger, Span
from alignbot.language.frame_words import FIRST_PERSON, Word, encoder_words, join_words
from alignbot.types import Constraint

_NEEDS_OBJ = frozenset({"place", "keep_apart", "identify"})
_LEADING = frozenset(
    [
        "the",
        "a",
        "an",
        "my",
        "our",
        "your",
        "his",
        "her",
        "their",
        "some",
        "any",
        "this",
        "that",
        "these",
        "those",
    ]
)


@dataclass(frozen=True)
class FrameReading:
    constraint: Constraint
    confidence: float
    subject_span: tuple[int, int]


def _phrase(words: list[Word], span: Span, user: str, known: frozenset[str]) -> str:
    picked = words[span.start : span.end]
    while picked and picked[0].norm in _LEADING and len(picked) > 1:
        picked = picked[1:]
    if len(picked) == 1 and picked[0].norm in FIRST_PERSON:
        return user
    return join_words([_spelt(w.text, known) for w in picked]).lower()


@functools.cache
def _noun_words() -> frozenset[str]:
    from alignbot.reminders.lexicon import KNOWN_NOUNS

    return frozenset(w for noun in KNOWN_NOUNS for w in noun.lower().split() if w.isalpha())


def _spelt(word: str, known: frozenset[str]) -> str:
    """``word``, or the known word it is a misspelling of (one or two edits)."""
    low = word.lower()
    if not low.isalpha() or len(low) < 4 or low in known or low.rstrip("s") in known:
        return word
    if low in encoder_words():
        return word
    from rapidfuzz import process
    from rapidfuzz.distance import Levenshtein

    limit = 1 if len(low) < 7 else 2
    found = process.extractOne(low, known, scorer=Levenshtein.distance, score_cutoff=limit)
    return str(found[0]) if found else word


def _obj_for(index: int, subjects: list[Span], objs: list[Span]) -> Span | None:
    me = subjects[index]
    low = subjects[index - 1].end if index else 0
    high = subjects[index + 1].start if index + 1 < len(subjects) else 10**6
    after = [o for o in objs if me.end <= o.start < high]
    if after:
        return after[0]
    before = [o for o in objs if low <= o.start and o.end <= me.start]
    return before[-1] if before else None


def _type_of(span: Span) -> tuple[str, float]:
    kind = max(span.type_share, key=lambda t: span.type_share[t])
    total = sum(span.type_share.values()) or 1.0
    return kind, span.type_share[kind] / total


def read_frames(tagger: FrameTagger, text: str, user: str) -> list[FrameReading]:
    tagged = tagger.tag(text)
    known = tagger.known_words | _noun_words()
    subjects = [s for s in tagged.spans if s.label == "S"]
    objs = [s for s in tagged.spans if s.label == "OBJ"]
    conditions = [s for s in tagged.spans if s.label == "COND"]
    condition = " and ".join(join_words(tagged.words[c.start : c.end]) for c in conditions) or None
    found_objs = [_obj_for(i, subjects, objs) for i in range(len(subjects))]
    for i in range(len(subjects) - 2, -1, -1):  # "no nuts or sesame for Sam"
        same = _type_of(subjects[i])[0] == _type_of(subjects[i + 1])[0]
        if found_objs[i] is None and same and found_objs[i + 1] is not None:
            found_objs[i] = found_objs[i + 1]
    readings = []
    for span, obj in zip(subjects, found_objs, strict=True):
        kind, agreement = _type_of(span)
        confidence = span.probability * agreement
        subject = _phrase(tagged.words, span, user, known)
        fields: dict[str, object] = {"type": kind, "subject": subject}
        if obj is not None:
            fields["obj"] = _phrase(tagged.words, obj, user, known)
            confidence *= obj.probability
        elif kind in _NEEDS_OBJ:
            confidence *= 0.3
        if condition:
            fields["condition"] = condition
            confidence *= min(c.probability for c in conditions)
        readings.append(
            FrameReading(Constraint(**fields), round(confidence, 4), (span.start, span.end))
        )
    return readings
