"""Slots beside the grammar's subject, and a confidence that falls where readings go wrong.

Sentences written for these tests (not from any scored set).
"""

from __future__ import annotations

import pytest

from alignbot.language.confidence import heads_disagree, trust, unknown_words
from alignbot.language.heads import Prediction
from alignbot.language.reader import CONFIDENT, LanguageInterpreter
from alignbot.language.slots import described_first, recipient, subject_doubt, trim
from alignbot.types import Constraint


@pytest.mark.parametrize(
    ("text", "want"),
    [
        ("no walnuts for me please", "kim"),
        ("stop bringing me sparkling water", "kim"),
        ("never give the twins the glue", "twins"),
        ("don't hand Rosa the stapler", "rosa"),
        ("no honey in my porridge", "porridge"),
        ("never use the red cloth", None),
        ("no walnuts 4 kim ever", "kim"),
    ],
)
def test_recipient(text: str, want: str | None) -> None:
    assert recipient(text, "kim") == want


def test_trim_cuts_reasons_not_words() -> None:
    assert trim("green flask for tom cos it is light") == "green flask"
    assert trim("dirty socks") == "dirty socks"  # "so" inside a word is no reason


@pytest.mark.parametrize(
    ("subject", "obj", "want"),
    [
        (
            "almond milk",
            "carton with the green stripe",
            ("carton with the green stripe", "almond milk"),
        ),
        ("white jar", "sugar", ("white jar", "sugar")),
    ],
)
def test_identity_subject_is_the_description(subject: str, obj: str, want: tuple[str, str]) -> None:
    assert described_first(subject, obj) == want


@pytest.mark.parametrize(
    ("subject", "doubt_at_least", "doubt_at_most"),
    [
        ("", 1.0, 1.0),
        ("it", 0.9, 1.0),
        ("you left the oven glove", 0.6, 1.0),
        ("oven glove", 0.0, 0.0),
        ("tea towel", 0.0, 0.0),
    ],
)
def test_subject_doubt(subject: str, doubt_at_least: float, doubt_at_most: float) -> None:
    assert doubt_at_least <= subject_doubt(subject) <= doubt_at_most


def _prediction(label: str, p: float, margin: float) -> Prediction:
    return Prediction(label, p, margin, {label: p})


def _heads(type_label: str, margin: float, dont: float) -> dict[str, Prediction]:
    polarity = Prediction(
        "dont" if dont >= 0.5 else "do", max(dont, 1 - dont), 0.0, {"dont": dont, "do": 1 - dont}
    )
    return {"type": _prediction(type_label, 0.9, margin), "polarity": polarity}


def test_trust_falls_with_each_doubt() -> None:
    clean = Constraint(type="avoid", subject="walnut")
    sure = _heads("avoid", 0.8, 0.95)
    base = trust(clean, sure, "no walnuts for me")
    assert base == pytest.approx(1.0)
    assert trust(clean, _heads("avoid", 0.05, 0.95), "no walnuts for me") < base
    assert trust(clean, _heads("avoid", 0.8, 0.1), "no walnuts for me") < base
    assert trust(clean, sure, "no wallnutss for me") < base
    rambling = "so " + "the thing is, as I said before, " * 4 + "no walnuts for me"
    assert trust(clean, sure, rambling) < base
    assert trust(Constraint(type="avoid", subject="it"), sure, "no walnuts for me") < 0.5


def test_heads_disagree_and_unknown_words() -> None:
    assert heads_disagree(_heads("avoid", 0.5, 0.1))
    assert not heads_disagree(_heads("avoid", 0.5, 0.9))
    assert unknown_words("plase dont bring me the mlik") >= 2
    assert unknown_words("please do not bring me the milk") == 0


def test_a_pronoun_subject_is_asked_back() -> None:
    reader = LanguageInterpreter()
    readings = reader.interpret("put it on it", user="kim").every()
    assert all(r.confidence < CONFIDENT for r in readings if r.constraint is not None)
    sure = reader.interpret("never give the kids the scissors", user="kim")
    assert sure.constraint is not None and sure.confidence >= CONFIDENT
