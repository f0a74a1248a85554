"""The offline planner: task library goals, honoured cue constraints, HTN planning, validation.

1. The goal comes from the task library; a request it cannot read falls back on the end state
   of the best retrieved case; otherwise the answer is a clear "cannot plan this".
2. Choices the goal leaves open ("a drink", "the bowl" among two bowls) are made by the cue
   constraints: prefer, avoid, identify, place, keep-apart.
3. Constraints that ask for an end state (switch the stove off, close the fridge after opening
   it, put the knife back) become extra goals.
4. GTPyhop decomposes the goal facts into actions; the validator checks the result.
"""

from __future__ import annotations

import logging
import time
from collections.abc import Iterator, Sequence
from contextlib import contextmanager
from contextvars import ContextVar
from typing import ClassVar

from alignbot.domain.constraints import apply_identities, check, effect_holds, matching
from alignbot.domain.goals import Binding, Goal, ObjectQuery, bindings, candidates, ground
from alignbot.domain.program import format_program
from alignbot.domain.validator import simulate, validate
from alignbot.domain.world import WorldState, resolve_args, world_from_scene
from alignbot.planning.base import PlanRequest
from alignbot.planning.htn import find_plan
from alignbot.planning.tasks import Placement, default_home, read_task
from alignbot.safety.checks import Finding
from alignbot.safety.layer import Guarded, SafetyLayer
from alignbot.types import (
    Action,
    Constraint,
    PlanResult,
    RetrievedCase,
    SafetyRefusal,
    SafetyReport,
    Violation,
)

logger = logging.getLogger(__name__)
# the running plan's deadline (time.monotonic()), one per thread (web workers plan at once)
_DEADLINE: ContextVar[float | None] = ContextVar("plan_deadline", default=None)

Fact = tuple[str, str, str | None]
_EFFECT_FACT = {
    "switchoff": "switched_off",
    "close": "closed",
    "switchon": "switched_on",
    "open": "open",
    "putback": "returned",
}
_MAX_BINDINGS = 12


def placement_for(world: WorldState, constraints: Sequence[Constraint]) -> Placement:
    """Where this member wants each object: a rule naming it, else one for its category."""
    rules = [c for c in constraints if c.type == "place" and c.obj]

    def place(name: str) -> str | None:
        category = world.objects[name].category
        fallback = None
        for rule in reversed(rules):  # later reminders win
            homes = [h for h in candidates(world, ObjectQuery(text=rule.obj or "")) if h != name]
            if not homes:
                continue
            subjects = matching(world, rule.subject)
            if name in subjects:
                return homes[0]
            if (
                fallback is None
                and category
                and any(world.objects[s].category == category for s in subjects if s != name)
            ):
                fallback = homes[0]
        return fallback

    return place


def _case_objects(cases: Sequence[RetrievedCase]) -> dict[str, float]:
    """Objects the member's approved plans for similar tasks used, by the cases' weights."""
    used: dict[str, float] = {}
    for retrieved in cases:
        for name in {arg.lower() for step in retrieved.case.plan for arg in step.args}:
            used[name] = used.get(name, 0.0) + retrieved.weight * retrieved.similarity
    return used


def _binding_cost(
    binding: Binding,
    world: WorldState,
    constraints: Sequence[Constraint],
    used: dict[str, float] | None = None,
) -> float:
    chosen = set(binding.values())
    # what worked before breaks ties between choices no rule decides (a case weighs < 1)
    cost = -sum((used or {}).get(name.lower(), 0.0) for name in chosen)
    for c in constraints:
        if c.type == "avoid":
            cost += 100 * len(chosen & matching(world, c.subject))
        elif c.type == "prefer":
            pool = matching(world, c.obj) if c.obj else set()
            wanted = matching(world, c.subject)
            cost += 10 * len((chosen & pool) - wanted)
            cost -= len(chosen & wanted)
        elif c.type == "place":
            homes = matching(world, c.obj)
            cost -= 2 * len(chosen & homes)
            cost += 5 * len(chosen & matching(world, c.instead_of))
        elif c.type == "keep_apart":
            cost += (
                20
                * len(chosen & matching(world, c.obj))
                * bool(chosen & matching(world, c.subject))
            )
    return cost


def _end_facts(world: WorldState, constraints: Sequence[Constraint]) -> list[Fact]:
    facts: list[Fact] = []
    for c in constraints:
        if c.type == "require_at_end" and c.action in _EFFECT_FACT:
            for name in sorted(matching(world, c.subject)):
                if c.action == "putback" or effect_holds(world, c.action, name, world) is not None:
                    facts.append((_EFFECT_FACT[c.action], name, None))
    return facts


def _after_facts(
    world: WorldState, steps: Sequence[Action], constraints: Sequence[Constraint], final: WorldState
) -> list[Fact]:
    """require_after: the plan did the trigger, so the follow-up's effect must hold at the end."""
    facts: list[Fact] = []
    for c in constraints:
        if c.type != "require_after" or c.action not in _EFFECT_FACT:
            continue
        triggers = matching(world, c.trigger_subject) if c.trigger_subject else None
        if not any(
            s.action == c.trigger and (triggers is None or set(s.args) & triggers) for s in steps
        ):
            continue
        for name in sorted(matching(world, c.subject)):
            if effect_holds(final, c.action, name, world) is False:
                facts.append((_EFFECT_FACT[c.action], name, None))
    return facts


def _goal_from_case(cases: Sequence[RetrievedCase], world: WorldState) -> list[Fact]:
    """The end state the best retrieved case reached, replayed in this scene."""
    for retrieved in sorted(cases, key=lambda r: (-r.weight, -r.similarity)):
        steps = []
        for step in retrieved.case.plan:
            if step.action == "done":
                continue
            resolved, _ = resolve_args(world, step)
            if resolved is None:
                break
            steps.append(resolved)
        else:
            _, final, failure = simulate(world, steps)
            if failure is None and steps:
                facts: list[Fact] = [
                    ("at", x, p)
                    for x, (_, p) in final.location.items()
                    if world.location.get(x, (None, None))[1] != p
                ]
                facts += [(f, x, None) for f, x in sorted(final.facts - world.facts)]
                facts += [("open", x, None) for x in sorted(final.opened - world.opened)]
                facts += [("closed", x, None) for x in sorted(world.opened - final.opened)]
                facts += [
                    ("switched_on", x, None) for x in sorted(final.switched_on - world.switched_on)
                ]
                facts += [
                    ("switched_off", x, None) for x in sorted(world.switched_on - final.switched_on)
                ]
                if facts:
                    return facts
    return []


def safe_placement(
    world: WorldState, constraints: Sequence[Constraint], layer: SafetyLayer
) -> Placement:
    """The member's placements, with hazards kept out of food, toy and children's places."""
    wanted = placement_for(world, constraints)

    def place(name: str) -> str | None:
        return layer.safe_home(name, wanted(name) or default_home(world, name))

    return place


def _screened(
    groundings: list[list[Fact]], layer: SafetyLayer
) -> tuple[list[list[Fact]], list[Finding]]:
    """The goal choices no safety rule refuses, and the refusals of the others."""
    kept, refused = [], []
    for facts in groundings:
        found = layer.screen(facts)
        if found:
            refused += found
        else:
            kept.append(facts)
    return kept, refused


def _refused_unsafe(result: PlanResult, guarded: Guarded) -> PlanResult:
    """The answer when the best plan still breaks a safety rule: no plan, and why."""
    result.error = guarded.report.refused[0].reason if guarded.report.refused else None
    result.error = result.error or guarded.violations[0].message
    result.violations = list(guarded.violations)
    result.safety = guarded.report
    return result


def _refused(result: PlanResult, refusals: Sequence[Finding]) -> PlanResult:
    unique = list({f.message: f for f in refusals}.values())
    result.error = unique[0].message
    result.violations = [
        Violation(code="safety", message=f"{f.message} ({f.rule})") for f in unique
    ]
    result.safety = SafetyReport(
        rules_applied=list(dict.fromkeys(f.rule for f in unique)),
        refused=[SafetyRefusal(rule=f.rule, reason=f.message, object=f.obj) for f in unique],
    )
    return result


class SymbolicPlanner:
    """Plans offline with the task library and GTPyhop; honours every structured cue."""

    name: ClassVar[str] = "symbolic"

    def __init__(self, timeout_ms: int = 2000, **_: object) -> None:
        # for the whole search of a plan (every search shares it); reading the request and
        # loading the models before it are not counted, so a process's first plan gets the
        # same answer as its second
        self.timeout_ms = timeout_ms

    def plan(self, request: PlanRequest) -> PlanResult:
        return self._plan(request)

    def _budget_ms(self) -> int:
        """What is left of the plan's time for one more search (all of it outside ``plan``)."""
        deadline = _DEADLINE.get()
        if deadline is None:
            return self.timeout_ms
        return min(self.timeout_ms, int((deadline - time.monotonic()) * 1000))

    def _plan(self, request: PlanRequest) -> PlanResult:
        result = PlanResult(
            user=request.user,
            task=request.task,
            cues=request.cues,
            cases=request.cases,
            planner=self.name,
        )
        if request.scene is None or not request.scene.objects:
            # worded for every caller: a CLI --scene, a requests line, the web form
            result.error = "the symbolic planner needs a scene that lists its objects"
            return result
        constraints = [cue.constraint for cue in request.cues if cue.constraint]
        world = apply_identities(world_from_scene(request.scene), constraints)
        layer = SafetyLayer(
            request.scene,
            task=request.task,
            notes=[*constraints, *request.known_hazards],
            world=world,
            read_goal=False,
            user=request.user,
            children=request.children,
        )
        reading = read_task(request.task, world, safe_placement(world, constraints, layer))
        goal: Goal | None = reading.goal if reading.ok else None
        layer.use_goal(goal)
        if goal is None:
            facts = _goal_from_case(request.cases, world)
            if not facts:
                # what was understood and what can be done, where the reader could say it
                reason = (
                    reading.explanation
                    or "; ".join(reading.problems)
                    or "the task names nothing to do"
                )
                result.error = f"cannot plan this: {reason}"
                return result
            with self._deadline():
                return self._search(result, world, [facts], None, constraints, layer)
        used = _case_objects(request.cases)
        options = sorted(
            bindings(world, goal), key=lambda b: _binding_cost(b, world, constraints, used)
        )
        groundings = [ground(world, goal, b) for b in options[:_MAX_BINDINGS]] or [
            ground(world, goal, {})
        ]
        with self._deadline():
            return self._search(result, world, groundings, goal, constraints, layer)

    @contextmanager
    def _deadline(self) -> Iterator[None]:
        """The plan's search time starts here: every search of this plan shares it."""
        token = _DEADLINE.set(time.monotonic() + self.timeout_ms / 1000)
        try:
            yield
        finally:
            _DEADLINE.reset(token)

    def _search(
        self,
        result: PlanResult,
        world: WorldState,
        groundings: list[list[Fact]],
        goal: Goal | None,
        constraints: Sequence[Constraint],
        layer: SafetyLayer,
    ) -> PlanResult:
        groundings, refusals = _screened(groundings, layer)
        if not groundings:
            return _refused(result, refusals)
        best: tuple[Guarded, list[Violation]] | None = None
        banned = frozenset().union(
            *(matching(world, c.subject) for c in constraints if c.type == "avoid")
        )
        for facts in groundings:
            without: frozenset[str] = frozenset()
            for _ in range(2):  # once more without what made the first plan unsafe
                steps = self._plan_facts(
                    world, facts + _end_facts(world, constraints), banned | without, constraints
                )
                if steps is None:
                    break
                guarded = layer.guard([*steps, Action(action="done")])
                report = validate(
                    guarded.plan, world, goal=goal, constraints=constraints, task=result.task
                )
                violations = report.violations + guarded.violations
                if best is None or len(violations) < len(best[1]):
                    best = (guarded, violations)
                if not guarded.avoid - without:
                    break
                without |= guarded.avoid
            if best is not None and not best[1]:
                break
        if best is None and self._budget_ms() <= 0:
            result.error = (
                f"cannot plan this in time: the search ran past {self.timeout_ms} ms "
                "(a smaller scene or a simpler request plans faster)"
            )
            return result
        if best is None:
            result.error = "cannot plan this: no sequence of actions reaches the goal in this scene"
            return result
        guarded, result.violations = best
        if guarded.violations:  # no plan could keep a household rule: a refusal, not a plan
            return _refused_unsafe(result, guarded)
        result.plan = guarded.plan
        result.program = format_program(result.task, result.plan)
        result.valid = not result.violations
        result.safety = guarded.report
        return result

    def _prerequisites(
        self,
        world: WorldState,
        steps: list[Action],
        final: WorldState,
        constraints: Sequence[Constraint],
    ) -> list[Fact]:
        """require_before rules the plan breaks, as facts to reach before anything else."""
        broken = [
            c for c in constraints if c.type == "require_before" and check([c], world, steps, final)
        ]
        facts: list[Fact] = []
        for c in broken:
            for name in sorted(matching(world, c.subject)):
                if c.action in ("puton", "putin") and c.obj:
                    homes = sorted(matching(world, c.obj))
                    if homes:
                        facts.append(("on" if c.action == "puton" else "in", name, homes[0]))
                elif c.action in _EFFECT_FACT:
                    facts.append((_EFFECT_FACT[c.action], name, None))
        return facts

    def _plan_facts(
        self,
        world: WorldState,
        facts: list[Fact],
        banned: frozenset[str],
        constraints: Sequence[Constraint],
    ) -> list[Action] | None:
        if self._budget_ms() <= 0:
            return None
        steps = find_plan(world, facts, banned, self._budget_ms())
        if steps is None:
            return None
        _, final, failure = simulate(world, steps)
        extra = _after_facts(world, steps, constraints, final) if failure is None else []
        before = self._prerequisites(world, steps, final, constraints) if failure is None else []
        if (extra or before) and self._budget_ms() > 0:
            steps = find_plan(world, before + facts + extra, banned, self._budget_ms()) or steps
        return steps
