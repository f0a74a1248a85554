"""Text speak and typos spelled out before reading; conditions said as clauses or occasions;
feedback given during a task is a correction; "X goes in A, not B" also keeps X out of B."""

from __future__ import annotations

import pytest

from alignbot.language.clauses import condition
from alignbot.language.reader import LanguageInterpreter
from alignbot.language.spelling import household_words, spelled_out
from alignbot.types import ReminderKind


@pytest.fixture(scope="module")
def reader() -> LanguageInterpreter:
    return LanguageInterpreter()


@pytest.mark.parametrize(
    ("typed", "meant"),
    [
        ("u forgot to switch it off b4 bed", "you forgot to switch it off before bed"),
        ("dont use the skimed milk cos it's off", "don't use the skimmed milk because it's off"),
        ("the midle shelf", "the middle shelf"),
    ],
)
def test_text_speak_and_typos_are_spelled_out(typed: str, meant: str) -> None:
    assert spelled_out(typed, household_words()) == meant


@pytest.mark.parametrize("kept", ["the calpol by the airer", "Tom is on lates", "the u-bend"])
def test_words_the_dictionary_lacks_are_left_as_typed(kept: str) -> None:
    assert spelled_out(kept, household_words()) == kept


@pytest.mark.parametrize(
    ("text", "limit"),
    [
        ("If the baby's asleep, don't use the blender", "If the baby's asleep"),
        ("i really don't want the telly on during dinner", "during dinner"),
        ("When my sister visits she can't have dairy", "When my sister visits"),
        ("no sweets after 8pm when the kids are here", "after 8pm and when the kids are here"),
    ],
)
def test_a_condition_said_as_a_clause_or_an_occasion_is_found(text: str, limit: str) -> None:
    assert condition(text) == limit


@pytest.mark.parametrize(
    "text", ["close the fridge after you take something out", "put the cup on the table"]
)
def test_a_trigger_or_a_plain_rule_is_no_condition(text: str) -> None:
    assert condition(text) is None


def test_feedback_during_a_task_is_a_correction(reader: LanguageInterpreter) -> None:
    said = "the frozen peas go in the freezer not the fridge"
    during = reader.interpret(said, user="tom", task="put the shopping away")
    assert {r.kind for r in during.every()} == {ReminderKind.CORRECTION}
    alone = reader.interpret(said, user="tom")
    assert ReminderKind.CORRECTION not in {r.kind for r in alone.every()}


def test_a_place_and_the_place_ruled_out_are_both_read(reader: LanguageInterpreter) -> None:
    read = reader.interpret("the cat food goes in the garage not the pantry", user="tom")
    rules = {(r.constraint.type, r.constraint.obj) for r in read.every() if r.constraint}
    assert ("place", "garage") in rules and ("keep_apart", "pantry") in rules


def test_a_ruled_out_thing_after_a_place_is_not_taken_for_a_place(
    reader: LanguageInterpreter,
) -> None:
    read = reader.interpret("put the red cup on the shelf, not the blue one", user="tom")
    assert all(r.constraint is None or r.constraint.obj != "blue one" for r in read.every())


def test_text_speak_feedback_is_read_as_the_spelled_out_one(reader: LanguageInterpreter) -> None:
    read = reader.interpret("u forgot to switch the coffee machine off again", user="tom")
    c = read.constraint
    assert c is not None and c.type == "require_at_end" and c.action == "switchoff"
    assert "coffee machine" in c.subject


def test_a_plain_standing_wish_said_during_a_task_stays_a_preference(
    reader: LanguageInterpreter,
) -> None:
    read = reader.interpret(
        "Bob only drinks sugar-free drinks.", user="bob", task="give me a drink"
    )
    assert read.kind == ReminderKind.PREFERENCE


def test_a_request_in_text_speak_is_read_as_spelled_out() -> None:
    from alignbot.domain.world import world_from_scene
    from alignbot.planning.tasks import read_task
    from alignbot.types import Scene, SceneObject

    o = SceneObject
    world = world_from_scene(
        Scene(
            objects=[
                o(name="fridge", category="appliance", states=["closed"]),
                o(name="kids table", category="furniture"),
                o(name="yoghurt pots", category="food", location="fridge"),
            ]
        )
    )
    reading = read_task("grab the yoghurts out the fridge and put em on the kids table", world)
    assert reading.ok, reading.problems
    facts = {(lit.predicate, lit.target.text) for lit in reading.goal.literals}
    assert any(p in ("on", "at") and "yoghurt" in t for p, t in facts), facts


@pytest.mark.parametrize(
    ("said", "fix"),
    [
        ("bit stuffy in here isnt it", ("open", "window")),
        ("I can barely see, it's so dim in here", ("switched_on", "lamp")),
    ],
)
def test_a_complaint_about_the_room_is_the_request_that_fixes_it(
    said: str, fix: tuple[str, str]
) -> None:
    from alignbot.domain.world import world_from_scene
    from alignbot.language.encoder import shared_encoder
    from alignbot.planning.tasks import read_task
    from alignbot.types import Scene, SceneObject

    if not shared_encoder().available:
        pytest.skip("the sentence encoder package is not installed")
    o = SceneObject
    world = world_from_scene(
        Scene(
            objects=[
                o(name="desk", category="furniture"),
                o(name="sash window", category="window", states=["closed"]),
                o(name="desk lamp", category="light", states=["off"], location="desk"),
                o(name="fan heater", category="appliance", states=["off"]),
            ]
        )
    )
    reading = read_task(said, world)
    assert reading.ok, reading.problems
    facts = {(lit.predicate, lit.target.text) for lit in reading.goal.literals}
    assert any(p == fix[0] and fix[1] in t for p, t in facts), facts


def test_a_statement_after_a_comma_is_no_list_item() -> None:
    from alignbot.planning.phrases import clauses, normalise

    said = clauses(normalise("turn on the night light, Mia's scared of the dark"))
    assert said == ["turn on the night light", "mia's scared of the dark"]
    listed = clauses(normalise("put away sam's shoes, mia's coat, the hat"))
    assert listed == ["put away sam's shoes, mia's coat, the hat"]


def test_a_verbless_list_of_placements_is_one_placement_each() -> None:
    from alignbot.planning.phrases import clauses, normalise

    said = "red shirt on the airer, blue towel on the rail and the socks in the sink"
    assert clauses(normalise(said)) == [
        "put red shirt on the airer",
        "put blue towel on the rail",
        "put the socks in the sink",
    ]
    assert clauses(normalise("tunr on the washing mashine")) == ["tunr on the washing mashine"]
