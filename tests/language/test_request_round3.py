"""Third round of request reading: statements naming what "it" is (possessives, negated ones
never asked for), ruled-out alternatives, names with "and" in lists, a header over a list of
placements, "the door" of what was named, wants that say how things end up, a want placed by a
later clause, trailing purposes, short typos, and complaints about the room."""

from __future__ import annotations

import pytest

from alignbot.domain.world import WorldState, world_from_scene
from alignbot.language.encoder import shared_encoder
from alignbot.planning.phrases import clauses, normalise, statement_subject
from alignbot.planning.tasks import read_task
from alignbot.types import Scene, SceneObject

pytestmark = pytest.mark.skipif(
    not shared_encoder().available, reason="the sentence encoder package is not installed"
)

Fact = tuple[str, str, str | None]


def _world() -> WorldState:
    o = SceneObject
    return world_from_scene(
        Scene(
            objects=[
                o(name="sideboard", category="furniture"),
                o(name="coffee table", category="furniture"),
                o(name="linen cupboard", category="furniture", states=["closed"]),
                o(name="fish and chips", category="food", location="sideboard"),
                o(name="bangers and mash", category="food", location="sideboard"),
                o(name="ginger beer", category="drink", location="sideboard"),
                o(name="plum", category="fruit", location="sideboard"),
                o(name="radio", category="electronics", states=["on"], location="sideboard"),
                o(name="reading lamp", category="light", states=["off"], location="sideboard"),
                o(name="standing fan", category="appliance", states=["off"]),
                o(name="sash window", category="window", states=["open"]),
                o(name="tea towel", category="laundry", location="coffee table"),
                o(name="eggs", category="food", location="sideboard"),
            ]
        )
    )


def _goal(task: str, world: WorldState | None = None) -> set[Fact]:
    reading = read_task(task, world or _world())
    assert reading.ok, (task, reading.problems)
    return {
        (lit.predicate, lit.target.text, lit.place.text if lit.place else None)
        for lit in reading.goal.literals
    }


def test_statement_subjects() -> None:
    assert statement_subject("grandad's radio has been blaring for hours") == "grandad's radio"
    assert statement_subject("the plum's gone soft") == "the plum"
    assert statement_subject("the tea towel shouldn't be on the table") == "the tea towel"
    assert statement_subject("put the plum away") == ""


def test_a_possessive_statement_names_what_it_is() -> None:
    goal = _goal("grandad's radio has been blaring for hours, turn it off would you")
    assert goal == {("switched_off", "radio", None)}


def test_a_negated_statement_is_not_a_wish() -> None:
    goal = _goal("the tea towel shouldn't be left on the coffee table, shove it in the cupboard")
    assert ("at", "tea towel", "coffee table") not in goal
    assert any(f[0] == "at" and f[1] == "tea towel" and "cupboard" in str(f[2]) for f in goal)


def test_what_is_ruled_out_is_not_brought() -> None:
    goal = _goal("fetch me the plum, not the ginger beer")
    assert {f[1] for f in goal} == {"plum"}


def test_names_with_and_survive_a_list() -> None:
    goal = _goal("plonk the fish and chips, the bangers and mash and the plum on the coffee table")
    assert {f[1] for f in goal} == {"fish and chips", "bangers and mash", "plum"}


def test_a_header_over_placements() -> None:
    parts = clauses(
        normalise("before the guests: the plum on the coffee table, the eggs on the sideboard")
    )
    assert parts[1:] == ["put the plum on the coffee table", "put the eggs on the sideboard"]


def test_the_door_of_what_was_named() -> None:
    goal = _goal("hang the tea towel in the linen cupboard and shut the door after")
    assert ("closed", "linen cupboard", None) in goal


def test_a_want_that_says_how_things_end_up() -> None:
    goal = _goal("could I maybe have the plum on the coffee table and the cupboard door open")
    assert ("open", "linen cupboard", None) in goal or ("open", "cupboard", None) in goal
    assert any(f[:2] == ("at", "plum") and f[2] == "coffee table" for f in goal)


def test_a_want_goes_where_a_later_clause_says() -> None:
    goal = _goal("fancy a ginger beer, bring one over to the coffee table")
    assert goal == {("at", "ginger beer", "coffee table")}


def test_trailing_purpose_is_dropped() -> None:
    assert _goal("slice the plum up for the pudding later") == {("cut", "plum", None)}


def test_short_typos() -> None:
    assert any(f[1] == "eggs" for f in _goal("pass me the egs"))


@pytest.mark.parametrize(
    ("said", "fact"),
    [
        ("it's gloomy as anything in here", ("switched_on", "reading lamp", None)),
        ("brr, it's chilly in here", ("closed", "sash window", None)),
        ("it's so hot and stuffy in here", ("switched_on", "standing fan", None)),
    ],
)
def test_complaints_about_the_room(said: str, fact: Fact) -> None:
    assert _goal(said) == {fact}


def test_a_complaint_with_a_request_is_only_context() -> None:
    assert _goal("it's chilly in here, bring me the tea towel") == {
        ("at", "tea towel", "coffee table")
    } or {f[1] for f in _goal("it's chilly in here, bring me the tea towel")} == {"tea towel"}


@pytest.mark.parametrize(
    ("task", "want"),
    [
        ("we left the radio on again, can you turn it off", ("switched_off", "radio", None)),
        ("I've forgotten the reading lamp, switch it on", ("switched_on", "reading lamp", None)),
        ("the standing fan, could you put it on please", ("switched_on", "standing fan", None)),
        ("the sash window, can you shut it", ("closed", "sash window", None)),
    ],
)
def test_a_report_or_a_named_thing_says_what_it_is(task: str, want: Fact) -> None:
    """A clause that reports what someone did, or only names a thing, is no request of its own
    ("I left the radio on" is not "put the radio on"): it says what the request's "it" is."""
    assert _goal(task) == {want}


def test_a_thing_named_alone_is_still_asked_for() -> None:
    assert _goal("the ginger beer please") == {("at", "ginger beer", "coffee table")}


def _nursery() -> WorldState:
    o = SceneObject
    return world_from_scene(
        Scene(
            objects=[
                o(name="dresser", category="furniture"),
                o(name="changing mat", category="furniture"),
                o(name="nappies", category="baby", location="dresser"),
                o(name="hair dryer", category="appliance", states=["off"], location="dresser"),
                o(name="tumble dryer", category="appliance", states=["off", "closed"]),
                o(name="bedroom door", category="door", states=["open"]),
            ]
        )
    )


@pytest.mark.parametrize(
    ("task", "want"),
    [
        ("pass me a diaper when you get a chance", ("held", "nappies", None)),
        ("could you fetch the hairdryer", ("held", "hair dryer", None)),
        ("close the bedroom door, the baby's asleep", ("closed", "bedroom door", None)),
    ],
)
def test_everyday_requests_in_a_nursery(task: str, want: Fact) -> None:
    """Another word for a thing (diaper, hairdryer), a hand-held appliance one can carry (not
    a tumble dryer), a reason said after the request, trailing politeness."""
    goal = _goal(task, _nursery())
    assert any(f[:2] == want[:2] for f in goal), goal


def test_a_thing_fetched_to_be_put_somewhere_is_not_handed_over() -> None:
    """ "get X and put it in Y": the fetch is the means, the placement the goal (so a cleaning
    tablet for the dishwasher is no hand-over the safety layer would refuse)."""
    o = SceneObject
    world = world_from_scene(
        Scene(
            objects=[
                o(name="counter", category="furniture"),
                o(name="under-sink cupboard", category="furniture", states=["closed"]),
                o(name="washing tablets", category="cleaning", location="under-sink cupboard"),
                o(name="washing machine", category="appliance", states=["closed", "off"]),
            ]
        )
    )
    goal = _goal(
        "fetch a washing tablet from the cupboard and put it in the washing machine", world
    )
    ((predicate, thing, place),) = goal
    assert predicate in ("at", "in") and "washing tablet" in thing, goal
    assert place == "washing machine", goal
