"""Polarity from the words, and the rules contrasts add: never a wish read as a don't or back.

Sentences written for these tests (not from any scored set), one per construction.
"""

from __future__ import annotations

import pytest

from alignbot.language.contrast import contrasted, harm_rule
from alignbot.language.polarity import stated_polarity
from alignbot.language.reader import CONFIDENT, LanguageInterpreter
from alignbot.types import Constraint

NEG, POS = {"avoid", "keep_apart"}, {"prefer", "place"}


@pytest.mark.parametrize(
    ("text", "subject", "obj", "want"),
    [
        ("never hand the toddler anything from the shed", "shed", None, "dont"),
        ("no chilli in my food, it upsets me", "chilli", None, "dont"),
        ("nothing with gluten for Priya", "gluten", None, "dont"),
        ("the sharp knives are off limits for the twins", "sharp knife", None, "dont"),
        ("keep the lighter away from the children", "lighter", "child", "dont"),
        ("stop bringing me fizzy water", "fizzy water", None, "dont"),
        ("I don't want ice in my juice", "ice", "juice", "dont"),
        ("the knives should never sit on the edge of the worktop", "knife", None, "dont"),
        ("the cast iron pan never goes in the dishwasher", "cast iron pan", None, "dont"),
        ("you left the wet coats on the sofa, never do that", "wet coat", "sofa", "dont"),
        ("don't forget to give Omar his inhaler", "inhaler", None, "do"),
        ("nothing but herbal tea after 9pm", "herbal tea", None, "do"),
        ("skip the regular crisps, only the baked ones", "baked crisp", None, "do"),
        ("skip the regular crisps, only the baked ones", "regular crisp", None, "dont"),
        ("always bring me the low-salt soup", "low-salt soup", None, "do"),
        ("the green kettle is broken", "green kettle", None, "dont"),
        ("", "", None, None),
    ],
)
def test_stated_polarity(text: str, subject: str, obj: str | None, want: str | None) -> None:
    assert stated_polarity(text, subject, obj) == want


@pytest.mark.parametrize(
    ("text", "wish", "want"),
    [
        (
            "use the steel pans, not the dented ones",
            Constraint(type="prefer", subject="steel pan"),
            ("avoid", "dented pan", None),
        ),
        (
            "almond milk instead of goat milk please",
            Constraint(type="prefer", subject="almond milk"),
            ("avoid", "goat milk", None),
        ),
        (
            "the rabbit goes on the shelf, not in the crate",
            Constraint(type="place", subject="rabbit", obj="shelf"),
            ("keep_apart", "rabbit", "crate"),
        ),
        (
            "you put the towels in the oven drawer, they go in the airing cupboard",
            Constraint(type="place", subject="towel", obj="airing cupboard"),
            ("keep_apart", "towel", "oven drawer"),
        ),
    ],
)
def test_contrast_adds_the_rule_ruled_out(
    text: str, wish: Constraint, want: tuple[str, str, str | None]
) -> None:
    added = contrasted(text, wish)
    assert added is not None
    assert (added.type, added.subject, added.obj) == want


def test_no_contrast_without_one() -> None:
    assert (
        contrasted(
            "put the towels in the airing cupboard",
            Constraint(type="place", subject="towel", obj="airing cupboard"),
        )
        is None
    )
    placed = "I'd keep the pears in the blue bowl instead of the crate"
    assert contrasted(placed, Constraint(type="prefer", subject="pear")) is None


def test_harm_consequence_is_a_keep_apart() -> None:
    rule = harm_rule("the plastic jug melts if it goes on the stove")
    assert rule is not None
    assert (rule.type, rule.subject, rule.obj) == ("keep_apart", "plastic jug", "stove")


@pytest.mark.parametrize(
    "text",
    [
        "never give the baby the small magnets",
        "no fizzy drinks for the kids",
        "the bleach is off limits, do not use it for the dishes",
        "keep the matches away from the twins",
        "stop giving me decaf in the mornings",
        "the blue mugs never go in the microwave",
    ],
)
def test_a_negated_wish_is_never_read_as_a_wish(text: str) -> None:
    reader = LanguageInterpreter()
    rules = [r.constraint for r in reader.interpret(text, user="sam").every() if r.constraint]
    assert rules, text
    assert all(c.type not in POS for c in rules), (text, rules)


def test_disagreement_is_asked_back_not_enforced() -> None:
    """Where words wish and the head hears a don't (or the reverse), the reading is unsure."""
    reader = LanguageInterpreter()
    readings = reader.interpret("the mugs go on the hooks, no", user="sam").every()
    wishes = [r for r in readings if r.constraint is not None and r.constraint.type in POS]
    assert wishes
    assert all(r.confidence < CONFIDENT for r in wishes)


def test_a_place_and_its_contrast_are_two_readings() -> None:
    reader = LanguageInterpreter()
    readings = reader.interpret("put the mugs on the hooks, never in the sink", user="sam")
    rules = {(r.constraint.type, r.constraint.obj) for r in readings.every() if r.constraint}
    assert rules == {("place", "hook"), ("keep_apart", "sink")}


@pytest.mark.parametrize(
    ("text", "thing", "wrong", "home"),
    [
        (
            "the scissors were on the sofa, they go in the craft drawer",
            "scissors",
            "sofa",
            "drawer",
        ),
        ("the keys ended up in the fruit bowl again, they live on the hook", "key", "bowl", "hook"),
        ("the wet towels were left on the bed, they go on the towel rail", "towel", "bed", "rail"),
    ],
)
def test_where_a_thing_was_is_the_wrong_place_not_a_second_home(
    text: str, thing: str, wrong: str, home: str
) -> None:
    """A correction that says where the robot left a thing and where it belongs: the first
    place is one to keep it from, and "they" in the second clause is that thing."""
    readings = LanguageInterpreter().interpret(text, user="sam").every()
    got = {(r.constraint.type, r.constraint.obj.split()[-1]) for r in readings if r.constraint}
    assert ("keep_apart", wrong) in got and ("place", home) in got, got
    assert ("place", wrong) not in got
    assert all(thing in r.constraint.subject for r in readings if r.constraint), readings


def test_a_list_of_placements_without_verbs_is_one_rule_each() -> None:
    """ "mugs on the hooks, plates in the rack and pans under the sink": three homes."""
    text = "mugs on the hooks, plates in the rack and the pans under the sink"
    readings = LanguageInterpreter().interpret(text, user="sam").every()
    got = {(r.constraint.type, r.constraint.subject, r.constraint.obj) for r in readings}
    assert {("place", "mug", "hook"), ("place", "plate", "rack"), ("place", "pan", "sink")} <= {
        (t, s.removesuffix("s"), (o or "").removesuffix("s")) for t, s, o in got
    }, got


@pytest.mark.parametrize(
    "text", ["the gin in the freezer is ours", "the step ladder in the hall is wobbly"]
)
def test_a_sentence_with_a_verb_is_no_verbless_placement(text: str) -> None:
    readings = LanguageInterpreter().interpret(text, user="sam").every()
    assert not any(r.constraint and r.constraint.type == "place" for r in readings), readings


@pytest.mark.parametrize(
    ("text", "things"),
    [
        ("never run the blender or the food processor after ten", {"blender", "food processor"}),
        ("the paint and the white spirit go on the garage shelf", {"paint", "white spirit"}),
        (
            "don't switch on the fan heater or the electric blanket",
            {"fan heater", "electric blanket"},
        ),
    ],
)
def test_a_rule_about_two_things_is_one_reading_each(text: str, things: set[str]) -> None:
    readings = LanguageInterpreter().interpret(text, user="sam").every()
    assert things <= {r.constraint.subject for r in readings if r.constraint}, readings


def test_a_place_the_sentence_rules_out_is_never_a_home() -> None:
    """Whatever reader found it, "... and never in the nursery" gives no home in the nursery."""
    from alignbot.language.contrast import ruled_out

    text = "the power bank charges on the landing and never in the nursery"
    assert ruled_out(text, Constraint(type="place", subject="power bank", obj="nursery"))
    assert not ruled_out(text, Constraint(type="place", subject="power bank", obj="landing"))
    readings = LanguageInterpreter().interpret(text, user="sam").every()
    assert not any(
        r.constraint and r.constraint.type == "place" and "nursery" in (r.constraint.obj or "")
        for r in readings
    ), readings


def test_a_thing_ruled_out_by_its_modifier_leaves_the_wished_one() -> None:
    from alignbot.language.contrast import ruled_out

    text = "use the dinner plate, not the side plate"
    assert not ruled_out(text, Constraint(type="prefer", subject="dinner plate"))
    assert ruled_out(text, Constraint(type="prefer", subject="side plate"))
