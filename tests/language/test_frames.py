"""The frame tagger, its labels and the two readers weighed together."""

from __future__ import annotations

import numpy as np
import pytest

from alignbot.language.ensemble import UNSURE, combine
from alignbot.language.frame_labels import TAGS, word_tags
from alignbot.language.frame_reader import FrameReading, read_frames
from alignbot.language.frame_tagger import load_frame_tagger, spans, viterbi
from alignbot.language.frame_words import join_words, split_words
from alignbot.reminders.base import Interpretation
from alignbot.types import Constraint, ReminderKind


def _line(text: str, *readings: dict[str, object]) -> dict[str, object]:
    return {"text": text, "user": "nadia", "readings": list(readings)}


def test_words_keep_hyphens_and_apostrophes_and_come_back_whole() -> None:
    words = split_words("no full-fat milk for Sam's tea, it's fine")
    assert [w.text for w in words][:5] == ["no", "full-fat", "milk", "for", "Sam's"]
    assert join_words(words) == "no full-fat milk for Sam's tea, it's fine"


def test_labels_find_key_words_plurals_typos_and_the_member() -> None:
    tagging = word_tags(
        _line(
            "no skimed milk for me after 9pm, only the oat ones",
            {
                "type": "avoid",
                "subject_has": ["skimmed", "milk"],
                "obj_has": ["nadia"],
                "condition_has": ["9pm"],
            },
            {"type": "prefer", "subject_has": ["oat"], "obj_has": [], "condition_has": []},
        )
    )
    tagged = {w.text: t for w, t in zip(tagging.words, tagging.tags, strict=True)}
    assert (tagged["skimed"], tagged["milk"]) == ("B-S", "I-S")  # a typo of the labelled word
    assert tagged["me"] == "B-OBJ"  # the member, said as "me"
    assert (tagged["after"], tagged["9pm"]) == ("B-COND", "I-COND")  # widened to its marker
    assert tagged["oat"] == "B-S" and tagged["no"] == "O"
    assert [t for _, _, t in tagging.subjects] == ["avoid", "prefer"]


def test_viterbi_never_starts_a_span_inside() -> None:
    # the most probable tag of every word is an I- tag, which may not open a span
    probs = np.full((3, len(TAGS)), 0.01)
    probs[:, TAGS.index("I-OBJ")] = 0.9
    probs[0, TAGS.index("B-OBJ")] = 0.05
    path = viterbi(np.log(probs), TAGS)
    assert path == ["B-OBJ", "I-OBJ", "I-OBJ"]
    found = spans(path, probs, TAGS)
    assert [(s.label, s.start, s.end) for s in found] == [("OBJ", 0, 3)]


def test_the_committed_tagger_reads_a_plain_rule() -> None:
    tagger = load_frame_tagger()
    assert tagger is not None
    readings = read_frames(tagger, "put the mugs on the top shelf", "nadia")
    assert readings and readings[0].constraint.type == "place"
    assert "mug" in readings[0].constraint.subject
    assert "shelf" in (readings[0].constraint.obj or "")


def _span(c: Constraint, confidence: float) -> Interpretation:
    return Interpretation(kind=ReminderKind.PREFERENCE, cue="", constraint=c, confidence=confidence)


def _frame(c: Constraint, confidence: float) -> FrameReading:
    return FrameReading(c, confidence, (0, 1))


def test_agreement_raises_confidence_and_keeps_the_span_readers_words() -> None:
    said = Constraint(type="prefer", subject="oat milk", obj="coffee")
    tagged = Constraint(type="prefer", subject="oat milk", condition="after 9pm")
    ((c, p),) = combine([_span(said, 0.7)], [_frame(tagged, 0.7)], "oat milk in my coffee")
    assert c.obj == "coffee" and c.condition == "after 9pm"
    assert p == pytest.approx(0.91)


def test_a_wish_against_a_dont_is_asked_back_as_the_dont() -> None:
    text = "the cola, for the kids"
    wish = Constraint(type="prefer", subject="cola")
    dont = Constraint(type="avoid", subject="cola")
    found = combine([_span(wish, 0.9)], [_frame(dont, 0.9)], text)
    assert [(c.type, c.subject) for c, _ in found] == [("avoid", "cola")]
    assert found[0][1] <= UNSURE


def test_a_reading_only_the_tagger_finds_is_asked_back_and_follows_the_words() -> None:
    text = "never give me the chocolate"
    for kind in ("avoid", "prefer"):  # a lone wish the words negate is the don't
        found = combine([], [_frame(Constraint(type=kind, subject="chocolate"), 0.9)], text)
        assert [(c.type, p <= UNSURE) for c, p in found] == [("avoid", True)]
    # words that say nothing of the thing: the tagger is never the only voice for a polarity
    lone = Constraint(type="prefer", subject="chocolate")
    assert combine([], [_frame(lone, 0.9)], "thanks, that was lovely") == []


def test_the_reader_gives_both_rules_of_a_contrast_with_two_places() -> None:
    from alignbot.language.reader import LanguageInterpreter

    readings = LanguageInterpreter().interpret(
        "put the mugs on the hooks, never in the sink", user="sam"
    )
    rules = {(r.constraint.type, r.constraint.obj) for r in readings.every() if r.constraint}
    assert ("place", "hook") in rules and ("keep_apart", "sink") in rules
