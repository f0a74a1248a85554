"""Placement wishes worded as hopes or permissions are read as the instruction they are."""

from __future__ import annotations

import pytest

from alignbot.language.reader import LanguageInterpreter
from alignbot.language.wishes import as_instruction


@pytest.mark.parametrize(
    ("said", "meant"),
    [
        ("I'd rather the jumpers went in the drawer", "put the jumpers in the drawer"),
        ("it would be nice if the keys were kept on the hook", "keep the keys on the hook"),
        ("we'd prefer it if you kept the pans in the oven drawer", "keep the pans in the oven"),
        ("it's fine to leave the bread on the counter", "keep the bread on the counter"),
        ("I'd rather have tea", "I'd rather have tea"),  # no placement: left as it is
        ("you put the cup in the sink", "you put the cup in the sink"),  # a report, no wish
    ],
)
def test_a_wish_is_worded_as_its_instruction(said: str, meant: str) -> None:
    assert as_instruction(said).startswith(meant)


def test_a_hoped_placement_is_a_place_rule_not_a_report() -> None:
    read = LanguageInterpreter().interpret("I'd rather the wellies went on the rack", user="sam")
    c = read.constraint
    assert c is not None and c.type == "place" and "rack" in (c.obj or "")


def test_a_hoped_state_is_an_instruction() -> None:
    said = "it'd be nice if the porch light was switched off by the time we're in bed"
    assert as_instruction(said).startswith("switch off the porch light")
    assert as_instruction("I'd like it if the coat got hung up on the peg").startswith(
        "hang the coat on the peg"
    )


@pytest.mark.parametrize(
    "said", ["the bread knife is fine for cutting cake", "the old pan's ok for frying eggs"]
)
def test_what_is_fine_for_a_job_is_to_be_used_for_it(said: str) -> None:
    c = LanguageInterpreter().interpret(said, user="sam").constraint
    assert c is not None and c.type == "prefer"  # not "do not use the knife"


def test_fine_for_a_person_is_left_to_the_readers() -> None:
    assert as_instruction("oat milk is fine for me") == "oat milk is fine for me"
