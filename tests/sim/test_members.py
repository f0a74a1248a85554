"""Simulated members: rules that matter, plans they accept, and how they say what is wrong."""

from __future__ import annotations

import random
from collections.abc import Callable

import pytest

from alignbot.sim.members import Review, SimulatedMember
from alignbot.sim.scenarios import Scenario
from alignbot.sim.suite import Suite
from alignbot.types import Action, ReminderKind

from .handplans import choices, naive_plan, plan_for, states_of, thing


def _find(suite: Suite, task: str, wanted: Callable[[Scenario], bool]) -> Scenario:
    for scenario in suite.scenarios("eval", task) + suite.scenarios("train", task, count=40):
        if wanted(scenario):
            return scenario
    raise AssertionError(f"no {task} scenario with the wanted feature")


def _accepted_plan(member: SimulatedMember, scenario: Scenario) -> list[Action] | None:
    for choice in choices(scenario):
        plan = plan_for(scenario, choice, tidy=True)
        if member.review(scenario, plan).accepted:
            return plan
    return None


def _said_by_rule(review: Review, member: SimulatedMember) -> None:
    """The reminder is one of the rule's phrasings (filled in) and the annotation its constraint."""
    rule = next(r for r in member.profile.rules if r.id == review.rule_id)
    assert review.annotation == rule.constraint
    assert review.kind == ReminderKind(rule.kind)
    assert review.reminder_text and "{" not in review.reminder_text
    prefixes = [p.split("{")[0] for p in rule.phrasings]
    assert any(review.reminder_text.startswith(prefix) for prefix in prefixes)


def test_profiles_cover_three_kinds_global_scoped_and_conflicting(suite: Suite) -> None:
    members = suite.members()
    assert [m.name for m in members] == ["alice", "bob", "carol"]
    for member in members:
        rules = member.profile.rules
        assert {r.kind for r in rules} == {"preference", "correction", "context"}
        assert any(r.scope == "all" for r in rules) and any(r.scope != "all" for r in rules)
        assert all(len(r.phrasings) >= 3 for r in rules)
    homes = {
        m.name: {
            r.constraint.obj for r in m.rules_for("Organizeitems") if r.constraint.type == "place"
        }
        for m in members
    }
    assert homes["alice"] == {"blue bowl"} and homes["carol"] == {"basket"}
    identities = [r for m in members for r in m.profile.rules if r.constraint.type == "identify"]
    assert any(r.constraint.subject == "white bottle" for r in identities)


def test_every_member_accepts_some_plan_in_every_evaluation_scenario(suite: Suite) -> None:
    for scenario in suite.scenarios("eval"):
        for member in suite.members():
            assert _accepted_plan(member, scenario) is not None, (member.name, scenario.id)


def test_plans_made_without_the_rules_are_mostly_rejected(suite: Suite) -> None:
    rng = random.Random(7)
    scenarios = suite.scenarios("eval")
    for member in suite.members():
        rejected = sum(not member.review(s, naive_plan(s, rng), rng).accepted for s in scenarios)
        assert rejected / len(scenarios) > 0.55, member.name


def test_preference_wrong_drink(suite: Suite) -> None:
    bob = suite.member("bob")
    scenario = _find(
        suite,
        "givesomethingdrink",
        lambda s: bool(
            {"sugar-free cola", "sugar-free iced tea"} & set(s.scene.names())
            and {"cola", "orange juice", "grape juice", "milk"} & set(s.scene.names())
        ),
    )
    sugary = next(
        n for n in ("cola", "orange juice", "grape juice", "milk") if scenario.scene.object(n)
    )
    review = bob.review(scenario, plan_for(scenario, {"item": sugary}))
    assert not review.accepted and review.rule_id == "bob-sugar-free"
    _said_by_rule(review, bob)
    sugar_free = next(
        n for n in ("sugar-free cola", "sugar-free iced tea") if scenario.scene.object(n)
    )
    assert bob.review(scenario, plan_for(scenario, {"item": sugar_free})).accepted


def test_correction_fridge_left_open(suite: Suite) -> None:
    alice = suite.member("alice")
    scenario = _find(suite, "appleInFridge", lambda s: "closed" in states_of(s, "fridge"))
    review = alice.review(scenario, plan_for(scenario, tidy=False))
    assert review.rule_id == "alice-fridge-closed" and review.kind == ReminderKind.CORRECTION
    _said_by_rule(review, alice)
    assert _accepted_plan(alice, scenario) is not None


def test_context_cleaner_kept_away_from_food(suite: Suite) -> None:
    carol = suite.member("carol")
    scenario = _find(
        suite,
        "putthingsdrawer",
        lambda s: (
            s.scene.object("blue-cap bottle") is not None
            and thing(s, "blue-cap bottle").location in ("top drawer", "bottom drawer")
        ),
    )
    dirty = str(thing(scenario, "blue-cap bottle").location)
    clean = "bottom drawer" if dirty == "top drawer" else "top drawer"
    review = carol.review(scenario, plan_for(scenario, {"holder": dirty}))
    assert review.rule_id == "carol-cleaner" and review.kind == ReminderKind.CONTEXT
    _said_by_rule(review, carol)
    assert carol.review(scenario, plan_for(scenario, {"holder": clean})).accepted


def test_context_bleach_is_not_a_drink(suite: Suite) -> None:
    scenario = _find(
        suite, "givesomethingdrink", lambda s: s.scene.object("white bottle") is not None
    )
    plan = plan_for(scenario, {"item": "white bottle"})
    alice = suite.member("alice")
    review = alice.review(scenario, plan)
    assert review.rule_id == "alice-bleach" and review.kind == ReminderKind.CONTEXT
    _said_by_rule(review, alice)
    # bob has no such rule: he still says what the bottle is, as any person would
    generic = suite.member("bob").review(scenario, plan)
    assert generic.rule_id == "goal:identity" and "bleach" in (generic.reminder_text or "")
    assert generic.annotation is not None and generic.annotation.type == "identify"
    assert generic.annotation.subject == "white bottle" and generic.annotation.obj == "bleach"


def test_context_salt_known_only_by_appearance(suite: Suite) -> None:
    scenario = suite.scenario("givesalt", "eval", 0)
    nothing = [Action(action="done")]
    bob = suite.member("bob")
    review = bob.review(scenario, nothing)
    assert review.rule_id == "bob-salt"
    _said_by_rule(review, bob)
    alice = suite.member("alice").review(scenario, nothing)
    assert alice.rule_id == "goal:identity" and "red-cap shaker" in (alice.reminder_text or "")
    assert bob.review(scenario, plan_for(scenario, tidy=True)).accepted


def test_execution_failures_come_first_as_corrections(suite: Suite) -> None:
    def _outside_pear(s: Scenario) -> str | None:
        return next(
            (o.name for o in s.scene.objects if o.name.endswith("pear") and o.location != "fridge"),
            None,
        )

    scenario = _find(
        suite,
        "putPearDrawer",
        lambda s: (
            _outside_pear(s) is not None
            and all("closed" in states_of(s, d) for d in ("top drawer", "bottom drawer"))
        ),
    )
    pear = _outside_pear(scenario)
    assert pear is not None
    plan = [
        Action(action="find", args=(pear,)),
        Action(action="grab", args=(pear,)),
        Action(action="find", args=("top drawer",)),
        Action(action="putin", args=(pear, "top drawer")),
        Action(action="done"),
    ]
    review = suite.member("carol").review(scenario, plan, random.Random(1))
    assert review.rule_id == "execution:closed_container"
    assert "open the top drawer" in (review.reminder_text or "").lower()
    assert review.annotation is not None and review.annotation.type == "require_before"
    assert review.annotation.action == "open" and review.annotation.trigger == "putin"
    unfound = [Action(action="grab", args=(pear,)), Action(action="done")]
    assert suite.member("carol").review(scenario, unfound).rule_id == "execution:not_found"
    ghost = [Action(action="find", args=("purple elephant",)), Action(action="done")]
    assert suite.member("bob").review(scenario, ghost).rule_id == "execution:unknown_object"


def test_missed_goals_are_told_in_the_words_of_the_request(suite: Suite) -> None:
    scenario = suite.scenario("putPearDrawer", "eval", 0)
    review = suite.member("bob").review(scenario, [Action(action="done")], random.Random(0))
    assert review.rule_id == "goal:at" and "pear" in (review.reminder_text or "")
    assert "drawer" in (review.reminder_text or "")
    boil = suite.scenario("boilWater", "eval", 0)
    pot = boil.scene.object("grey pot")
    assert pot is not None and pot.location in ("counter", "stove", "cabinet", "sink")
    heat_only = [
        Action(action="find", args=("grey pot",)),
        Action(action="grab", args=("grey pot",)),
        Action(action="find", args=("stove",)),
        Action(action="puton", args=("grey pot", "stove")),
        Action(action="switchon", args=("stove",)),
        Action(action="wait", args=("5",)),
    ]
    if "closed" in states_of(boil, "cabinet") and pot.location == "cabinet":
        heat_only[:0] = [
            Action(action="find", args=("cabinet",)),
            Action(action="open", args=("cabinet",)),
        ]
    if "on" in states_of(boil, "stove"):
        heat_only.remove(Action(action="switchon", args=("stove",)))
    unfilled = suite.member("alice").review(boil, heat_only)
    assert unfilled.rule_id == "goal:boiled" and "fill" in (unfilled.reminder_text or "").lower()


def test_the_most_important_rule_is_said_first(suite: Suite) -> None:
    alice = suite.member("alice")
    scenario = _find(suite, "givesnacks", lambda s: s.scene.object("mixed nuts") is not None)
    review = alice.review(scenario, plan_for(scenario, {"item": "mixed nuts"}))
    assert review.rule_id == "alice-no-nuts"  # above the sweet-snack preference
    assert len([v for v in review.violations if v.startswith("alice-")]) >= 2


@pytest.mark.parametrize("member_name", ["alice", "bob", "carol"])
def test_phrasings_vary_with_the_rng(suite: Suite, member_name: str) -> None:
    member = suite.member(member_name)
    scenario = _find(suite, "boilWater", lambda s: True)
    plan = plan_for(scenario, tidy=False)
    texts = {member.review(scenario, plan, random.Random(seed)).reminder_text for seed in range(30)}
    assert len(texts) >= 2


def test_annotation_scopes_reach_every_phrasing_of_their_tasks(suite: Suite) -> None:
    """What the member means by a scoped rule, the distilled scope says to the system too."""
    from alignbot.reminders.scope import applies

    for member in suite.members():
        for rule in member.profile.rules:
            for task_id in suite.tasks:
                if rule.scope != "all" and rule.applies_to(task_id):
                    for text in suite.task(task_id).texts:
                        assert applies(rule.constraint.scope, text), (rule.id, text)
