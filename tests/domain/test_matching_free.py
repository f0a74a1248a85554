"""What a food is free of is one token: "gluten-free bread" is no "gluten", and "sugar-free
drinks" are what a "zero sugar" label says."""

from __future__ import annotations

import pytest

from alignbot.domain.matching import match_score, object_tokens, tokens


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        ("gluten-free bread", ["free_gluten", "bread"]),
        ("free of nuts", ["free_nut"]),
        ("zero sugar", ["free_sugar"]),
        ("no added sugar", ["free_sugar"]),
        ("free range eggs", ["free", "range", "egg"]),  # not "free of" anything
        ("no dairy for me", ["no", "dairy"]),  # a wish keeps its words
    ],
)
def test_free_of_is_one_token(text: str, expected: list[str]) -> None:
    assert tokens(text) == expected


def test_avoiding_a_thing_does_not_hit_what_is_free_of_it() -> None:
    bread = object_tokens("gluten-free bread", "food")
    assert match_score("gluten", "gluten-free bread", bread) == 0.0
    assert match_score("bread", "gluten-free bread", bread) > 0.0


def test_a_label_or_a_diet_can_say_sugar_free() -> None:
    labelled = object_tokens("lemonade", "drink", {"label": "zero sugar"})
    assert match_score("sugar-free drinks", "lemonade", labelled) > 0.0
    assert match_score("sugar-free drinks", "diet cola", object_tokens("diet cola", "drink")) > 0
    assert match_score("sugar-free drinks", "cola", object_tokens("cola", "drink")) == 0.0
