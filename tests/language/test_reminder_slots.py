"""Candidate noun phrases and the trained slot heads that choose among them.

Sentences written for these tests (not from any scored set or the slot training file).
"""

from __future__ import annotations

import pytest

from alignbot.language.chunks import FEATURES, candidates
from alignbot.language.links import coordinated, kept_from, repeated, resolved
from alignbot.language.reader import LanguageInterpreter
from alignbot.language.slot_heads import carries, describe, load_slot_heads
from alignbot.types import Constraint


def test_candidates_are_the_noun_phrases() -> None:
    found = [c.text for c in candidates("never hand the twins the hot glue gun")]
    assert found == ["twins", "hot glue gun"]
    joined = [c.text for c in candidates("the tin with the blue lid is coffee")]
    assert "tin with blue lid" in joined and "coffee" in joined
    assert all(len(c.features) == FEATURES for c in candidates("no salt in my soup"))


def test_carries_is_plural_and_hyphen_blind() -> None:
    assert carries("green apples", ["apple", "green"])
    assert carries("fridge freezer", ["fridge-freezer"])
    assert not carries("green apples", ["pear"])
    assert not carries("anything", [])


@pytest.mark.parametrize(
    ("text", "kind", "slot", "want"),
    [
        ("never hand the twins the hot glue gun", "avoid", "subject", "glue"),
        ("nothing with sesame for Ravi", "avoid", "subject", "sesame"),
        ("I'd love the herbal tea in the evenings", "prefer", "subject", "tea"),
        ("the spare keys live in the hall drawer", "place", "obj", "drawer"),
        ("the spare keys live in the hall drawer", "place", "subject", "keys"),
    ],
)
def test_slot_heads_choose_the_slot(text: str, kind: str, slot: str, want: str) -> None:
    heads = load_slot_heads()
    assert heads is not None, "slots.npz is committed beside heads.npz"
    best = heads.best(text, kind, slot)
    assert best is not None and want in best[0], (text, best)


def test_committed_slot_heads_fit_the_features() -> None:
    heads = load_slot_heads()
    assert heads is not None
    width = describe("avoid", candidates("no salt in my soup")).shape[1]
    assert {h.coef.shape[1] for h in heads.heads.values()} == {width}


def test_a_rule_the_grammar_misses_is_read_and_asked_back() -> None:
    """No grammar pattern reads this text speak; the heads and the slot heads do, at a
    confidence lowered for the missing grammar."""
    reader = LanguageInterpreter()
    text = "nothing with walnuts 4 the twins plz"
    assert reader.grammar.interpret(text, user="ravi").constraint is None
    reading = reader.interpret(text, user="ravi")
    assert reading.constraint is not None
    c = reading.constraint
    assert (c.type, c.subject, c.obj) == ("avoid", "walnuts", "twins")
    alone = reader.read_spans(text, user="ravi")
    assert alone.confidence < 0.9  # without the frame tagger, nothing vouches for the heads


def test_a_pronoun_takes_what_the_reading_before_is_about() -> None:
    previous = Constraint(type="identify", subject="red tin", obj="dog biscuits")
    later = Constraint(type="keep_apart", subject="them", obj="cereal")
    text = "the dog biscuits are the red tin, don't put them by the cereal"
    assert resolved(later, previous, text).subject == "dog biscuits"
    plain = Constraint(type="keep_apart", subject="red tin", obj="cereal")
    assert resolved(plain, previous, text) == plain


def test_an_ellipsis_repeats_the_rule_for_another_thing() -> None:
    rule = Constraint(type="require_at_end", subject="iron", action="switchoff")
    again = repeated("switch the iron off when you finish, and the fan too", rule)
    assert again is not None and again.subject == "fan" and again.action == "switchoff"
    assert repeated("switch the iron off when you finish", rule) is None


def test_the_green_one_takes_the_noun_of_the_reading_before() -> None:
    previous = Constraint(type="identify", subject="tall flask", obj="tom's")
    later = Constraint(type="identify", subject="short one", obj="ana's")
    assert resolved(later, previous, "").subject == "short flask"


def test_a_coordinated_thing_gets_the_same_dont() -> None:
    rule = Constraint(type="avoid", subject="garlic")
    both = coordinated("no onions or garlic in my food", rule)
    assert both is not None and both.subject == "onions"
    assert coordinated("no garlic in my food", rule) is None
    assert (
        coordinated("I love it and garlic too", Constraint(type="prefer", subject="garlic")) is None
    )


def test_two_facts_in_one_sentence_are_two_readings() -> None:
    reader = LanguageInterpreter()
    text = "the tall flask is Tom's, the short one is Ana's"
    readings = [r.constraint for r in reader.interpret(text, user="ana").every() if r.constraint]
    assert [c.type for c in readings] == ["identify", "identify"]
    assert readings[1].subject.endswith("flask")


def test_out_of_reach_is_a_dont_for_whoever_cannot_reach() -> None:
    rule = Constraint(type="place", subject="pill", obj="shelf")
    text = "the pills go on the top shelf, so keep them out of the twins' reach"
    kept = kept_from(text, rule)
    assert kept is not None and (kept.type, kept.subject, kept.obj) == ("avoid", "pill", "twins")
    assert kept_from("put the pills on the top shelf", rule) is None
