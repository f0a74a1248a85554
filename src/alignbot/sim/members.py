"""Simulated household members: ground-truth rules, and a review of each plan like a person's.

A member's profile lists rules of the paper's three kinds (preference, correction, context).
Each rule has the structured constraint it amounts to (the annotation a person would distil
from the remark), the tasks it applies to, and several ways the member says it. ``review``
runs the plan in the household's world and accepts it, or answers with one reminder about the
most important problem: first a step that cannot run, then a missed goal (a disguised object
mistaken for what it seems is told as the member's context rule), then the member's own rules
by priority.
"""

from __future__ import annotations

import random
import re
import string
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Literal

from pydantic import BaseModel, ConfigDict, Field

from alignbot.domain.constraints import check, matching
from alignbot.domain.goals import describe_fact
from alignbot.domain.matching import tokens
from alignbot.domain.world import WorldState
from alignbot.sim.outcome import Outcome, apparent, evaluate
from alignbot.sim.replies import Reply, failure_reply, goal_reply, identity_reply
from alignbot.sim.scenarios import Scenario
from alignbot.types import Action, Constraint, ReminderKind, Violation

RuleKind = Literal["preference", "correction", "context"]
_DEFAULT_PRIORITY = {"context": 3, "correction": 2, "preference": 1}
_QUOTED = re.compile(r'"([^"]+)"')


class Rule(BaseModel):
    """One thing a member wants, as they would say it and as a constraint."""

    model_config = ConfigDict(extra="forbid", frozen=True)

    id: str
    kind: RuleKind
    scope: Literal["all"] | list[str] = "all"  # task ids it applies to
    constraint: Constraint  # the annotation: what the remark amounts to
    phrasings: list[str] = Field(min_length=1)
    priority: int | None = None  # higher is said first; default by kind

    def applies_to(self, task_id: str) -> bool:
        return self.scope == "all" or task_id in self.scope

    @property
    def rank(self) -> int:
        return self.priority if self.priority is not None else _DEFAULT_PRIORITY[self.kind]


class MemberProfile(BaseModel):
    model_config = ConfigDict(extra="forbid")

    name: str
    description: str = ""
    rules: list[Rule] = Field(default_factory=list)


class Review(BaseModel):
    accepted: bool
    reminder_text: str | None = None
    rule_id: str | None = None
    annotation: Constraint | None = None
    kind: ReminderKind | None = None
    violations: list[str] = Field(default_factory=list)


@dataclass(frozen=True)
class Breach:
    """A member rule a plan breaks, with the objects involved (for the reminder's wording)."""

    rule: Rule
    violation: Violation
    obj: str | None = None
    place: str | None = None

    def describe(self) -> str:
        return f"{self.rule.id}: {self.violation}"


def binds_here(constraint: Constraint, world: WorldState) -> bool:
    """Whether a rule says anything in this scene: a person asks for what is there.

    A preference binds when one of the preferred things is there to be chosen, a place rule
    when the place exists (nobody expects fruit in a basket the room lacks).
    """
    if constraint.type == "prefer":
        words = tokens(constraint.subject)
        pool_text = constraint.obj or (words[-1] if words else constraint.subject)
        return bool(matching(world, constraint.subject) & matching(world, pool_text))
    if constraint.type == "place":
        return bool(matching(world, constraint.obj) - matching(world, constraint.subject))
    return True


def _involved(outcome: Outcome, violation: Violation) -> tuple[str | None, str | None]:
    if violation.step is not None and violation.step < len(outcome.steps):
        args = outcome.steps[violation.step].args
        return (args[0] if args else None), (args[1] if len(args) > 1 else None)
    quoted = _QUOTED.findall(violation.message)
    return (quoted[0] if quoted else None), None


def _fields(text: str) -> set[str]:
    return {name for _, name, _, _ in string.Formatter().parse(text) if name}


def phrase(rule: Rule, rng: random.Random, **values: str | None) -> str:
    """One of the rule's phrasings, filled with the objects involved where it names them."""
    known = {key: value for key, value in values.items() if value}
    usable = [p for p in rule.phrasings if _fields(p) <= set(known)]
    return rng.choice(usable or rule.phrasings).format_map(_Blank(known))


class _Blank(dict[str, str]):
    def __missing__(self, key: str) -> str:
        return "it"


class SimulatedMember:
    """A household member who reviews plans against their rules."""

    def __init__(self, profile: MemberProfile) -> None:
        self.profile = profile

    @property
    def name(self) -> str:
        return self.profile.name

    def __repr__(self) -> str:
        return f"SimulatedMember({self.name!r}, {len(self.profile.rules)} rules)"

    def rules_for(self, task_id: str) -> list[Rule]:
        return [rule for rule in self.profile.rules if rule.applies_to(task_id)]

    def breaches(self, outcome: Outcome) -> list[Breach]:
        """The member's applicable rules an executed plan breaks, most important first."""
        if outcome.final is None or not outcome.executable:
            return []
        found: list[Breach] = []
        for rule in self.rules_for(outcome.scenario.task_id):
            constraint = rule.constraint
            if constraint.type == "identify":
                continue  # identities decide the goal: see Outcome.misused
            if not binds_here(constraint, outcome.initial):
                continue
            violations = check(
                [constraint],
                outcome.initial,
                outcome.steps,
                outcome.final,
                outcome.scenario.text,
                trace=outcome.trace,
            )
            for violation in violations:
                obj, place = _involved(outcome, violation)
                found.append(Breach(rule, violation, obj, place))
        order = {rule.id: i for i, rule in enumerate(self.profile.rules)}
        return sorted(found, key=lambda b: (-b.rule.rank, order[b.rule.id]))

    def _identity_rule(self, outcome: Outcome, obj: str) -> Rule | None:
        seen = apparent(outcome.initial)
        for rule in self.rules_for(outcome.scenario.task_id):
            if rule.constraint.type == "identify" and obj in matching(
                seen, rule.constraint.subject
            ):
                return rule
        return None

    def _goal_reply(self, outcome: Outcome, rng: random.Random) -> Reply | None:
        truth = outcome.scenario.truth
        for problems, misused in ((outcome.misused, True), (outcome.unseen, False)):
            for obj, seemed in problems:
                rule = self._identity_rule(outcome, obj)
                if rule is not None:
                    text = phrase(rule, rng, object=obj)
                    return Reply(text, rule.id, ReminderKind.CONTEXT, rule.constraint)
                return identity_reply(obj, seemed, truth[obj], misused, rng)
        if outcome.lacking and outcome.final is not None:
            return goal_reply(
                outcome.lacking[0], outcome.scenario.goal, outcome.initial, outcome.final, rng
            )
        if outcome.missing:
            text = f"I can't see any {outcome.missing[0]} here."
            return Reply(text, "goal:missing", ReminderKind.CORRECTION, None)
        return None

    def review(
        self, scenario: Scenario, plan: Sequence[Action], rng: random.Random | None = None
    ) -> Review:
        """Accept the plan, or answer with one reminder about its most important problem."""
        rng = rng or random.Random(0)
        outcome = evaluate(scenario, plan)
        problems = problem_list(outcome)
        breaches = self.breaches(outcome)
        problems += [breach.describe() for breach in breaches]
        reply: Reply | None = None
        if outcome.failure is not None:
            reply = failure_reply(outcome.failure, rng)
        elif not outcome.goal_met:
            reply = self._goal_reply(outcome, rng)
        elif breaches:
            top = breaches[0]
            text = phrase(top.rule, rng, object=top.obj, place=top.place)
            reply = Reply(text, top.rule.id, ReminderKind(top.rule.kind), top.rule.constraint)
        if reply is None:
            return Review(accepted=True, violations=problems)
        return Review(
            accepted=False,
            reminder_text=reply.text,
            rule_id=reply.rule_id,
            annotation=reply.annotation,
            kind=reply.kind,
            violations=problems,
        )


def problem_list(outcome: Outcome) -> list[str]:
    """Readable execution and goal problems of an outcome (rule breaches are added apart)."""
    problems: list[str] = []
    if outcome.failure is not None:
        problems.append(f"step {outcome.failure.step + 1}: {outcome.failure.message}")
        return problems
    truth = outcome.scenario.truth
    problems += [f'"{o}" is {truth[o].identity}, not {s}' for o, s in outcome.misused]
    problems += [f'the {s} is "{o}" (not shown as such)' for o, s in outcome.unseen]
    problems += [f"goal not reached: {describe_fact(*fact)}" for fact in outcome.lacking]
    problems += [f'goal not reached: nothing matches "{text}"' for text in outcome.missing]
    return problems
