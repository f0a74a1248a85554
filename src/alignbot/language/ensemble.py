"""Two readers of one reminder, weighed together: agreement is confidence, disagreement a question.

The frame tagger (language/frame_reader.py) reads every word of the sentence at once; the
span reader (language/reader.py: heads over the grammar's spans) reads clause by clause. They
make different mistakes, so each reading is matched with the other reader's reading about the
same thing (a content word of the subject in common; best pairs first: the most shared words,
the same type before another):

- same type: one reading, the span reader's spans with what only the tagger found (an obj, a
  condition); its confidence is what both leave of doubt, ``1 - (1 - a)(1 - b)``, unless the
  span reader asked it back on purpose (a polarity the words and heads dispute, a pronoun);
- opposite polarity: about two different objs, both ("in the drawer, not the art bin");
  otherwise the direction the words state for the span reader's subject, and where they are
  silent the avoid of a prefer/avoid pair (not handing it over is the safe side) or the span
  reader's reading; never above ``UNSURE`` (asked back);
- another type: both readings, the span reader's marked down (``DIFFERENT``), the tagger's
  asked back (not an ordering or end-of-task rule: it would have no action; not a wish in a
  sentence that negates anything);
- found by the tagger only: kept but asked back (at most ``UNSURE``), left out under
  ``FLOOR``, when it is an ordering or end-of-task rule (it has no action), when the words do
  not say its wish or don't themselves, when it is a wish in a sentence that negates anything,
  and when a matched reading is already about its words; by the span reader only: kept as it
  was read.

The surest reading comes first (it is the sentence's main constraint).
"""

from __future__ import annotations

from alignbot.language.frame_labels import singular
from alignbot.language.frame_reader import FrameReading
from alignbot.language.frame_words import NEGATORS, norm, split_words
from alignbot.language.polarity import stated_polarity
from alignbot.reminders.base import Interpretation
from alignbot.types import Constraint

DIFFERENT = 0.7  # ... when the other reader sees the same thing as another type
UNSURE = 0.45
FLOOR = 0.35  # a reading only the tagger finds, less sure than this, is left out
_DONT = frozenset({"avoid", "keep_apart"})
_DO = frozenset({"prefer", "place"})
_TO_DONT = {"prefer": "avoid", "place": "keep_apart"}
_ORDERED = frozenset({"require_before", "require_after", "require_at_end"})
_SMALL = frozenset(["the", "a", "an", "my", "our", "of", "for", "me", "it", "them", "one", "ones"])


def _content(phrase: str | None) -> set[str]:
    return {singular(w) for w in (phrase or "").replace("-", " ").split() if w not in _SMALL}


def _side(kind: str) -> str:
    return "dont" if kind in _DONT else "do" if kind in _DO else kind


def _filled(tagger: Constraint, span: Constraint) -> Constraint:
    update = {
        k: getattr(span, k)
        for k in (
            "obj",
            "action",
            "trigger",
            "trigger_subject",
            "scope",
            "instead_of",
            "strength",
            "relation",
        )
        if getattr(tagger, k) is None and getattr(span, k) is not None
    }
    if tagger.condition is None and span.condition is not None:
        update["condition"] = span.condition
    return tagger.model_copy(update=update)


def _worded(c: Constraint, text: str) -> Constraint:
    """A tagger's wish the words negate ("skip the wine") is the don't."""
    if c.type in _TO_DONT and stated_polarity(text, c.subject, c.obj) == "dont":
        return c.model_copy(update={"type": _TO_DONT[c.type]})
    return c


def _affinity(mine: Constraint, other: Constraint) -> float:
    """How surely two readings are about the same thing: shared subject words, same type."""
    a, b = _content(mine.subject), _content(other.subject)
    if not a & b:
        return 0.0
    return len(a & b) / len(a | b) + (1.0 if mine.type == other.type else 0.0)


def _pairs(
    frames: list[Constraint], spans: list[Constraint]
) -> tuple[dict[int, int], list[int], list[int]]:
    """Tagger reading -> span reading, the best-matched pairs first; and who is left alone."""
    ranked = sorted(
        ((_affinity(f, c), i, j) for i, f in enumerate(frames) for j, c in enumerate(spans)),
        reverse=True,
    )
    paired: dict[int, int] = {}
    for score, i, j in ranked:
        if score > 0 and i not in paired and j not in paired.values():
            paired[i] = j
    alone = [i for i in range(len(frames)) if i not in paired]
    left = [j for j in range(len(spans)) if j not in paired.values()]
    return paired, alone, left


def _joined(
    mine: Constraint, a: float, other: Constraint, b: float, text: str
) -> list[tuple[Constraint, float]]:
    """One matched pair's readings (see the module docstring)."""
    if other.type == mine.type:  # a doubt the span reader spelt out (UNSURE) stands
        return [(_filled(other, mine), 1.0 - (1.0 - a) * (1.0 - b) if b > UNSURE else b)]
    if {_side(mine.type), _side(other.type)} == {"do", "dont"}:
        if mine.obj and other.obj and _content(mine.obj).isdisjoint(_content(other.obj)):
            return [(other, b), (mine, min(a, UNSURE))]  # "in the drawer, not the art bin"
        dont, do = (mine, other) if mine.type in _DONT else (_filled(other, mine), mine)
        said = stated_polarity(text, other.subject, other.obj)
        if said == "do" and do is other:
            return [(other, min(b, UNSURE))]
        if said == "dont" or {mine.type, other.type} == {"prefer", "avoid"}:
            return [(dont, min(max(a, b), UNSURE))]  # unsaid: not handing it over is safe
        return [(other, min(b, UNSURE))]
    if mine.type in _ORDERED or not _may_wish(mine, text):
        return [(other, b * DIFFERENT)]
    return [(other, b * DIFFERENT), (mine, min(a, UNSURE))]


def _worded_side(c: Constraint, text: str) -> bool:
    """Whether the words say the direction a lone reading of the tagger gives (its wish or
    don't): a lone reading is never the only voice for a polarity."""
    side = _side(c.type)
    if side not in ("do", "dont"):
        return True
    return stated_polarity(text, c.subject, c.obj) == side


def _may_wish(c: Constraint, text: str) -> bool:
    """A wish only the tagger reads is not added to a sentence that negates anything: there
    the wish may be the very thing ruled out (the dangerous flip)."""
    if c.type not in _DO:
        return True
    return not any(norm(w.text) in NEGATORS for w in split_words(text))


def combine(
    span_readings: list[Interpretation], frames: list[FrameReading], text: str
) -> list[tuple[Constraint, float]]:
    """The sentence's constraints and confidences from both readers, surest first."""
    spans = [r for r in span_readings if r.constraint is not None]
    span_rules = [r.constraint for r in spans if r.constraint is not None]
    mine = [_worded(f.constraint, text) for f in frames]
    paired, alone, left = _pairs(mine, span_rules)
    out: list[tuple[Constraint, float]] = []
    for i, j in paired.items():
        out += _joined(mine[i], frames[i].confidence, span_rules[j], spans[j].confidence, text)
    matched = [span_rules[j] for j in paired.values()]
    for i in alone:  # alone, an ordering rule would have no action; a repeat adds nothing
        lone = mine[i]
        if frames[i].confidence < FLOOR or lone.type in _ORDERED:
            continue
        if (
            _worded_side(lone, text)
            and _may_wish(lone, text)
            and not any(_content(lone.subject) & _content(m.subject) for m in matched)
        ):
            out.append((lone, min(frames[i].confidence, UNSURE)))
    out += [(span_rules[j], spans[j].confidence) for j in left]
    out.sort(key=lambda found: -found[1])
    return [(c, round(p, 4)) for c, p in out]
