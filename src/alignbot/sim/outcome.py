"""Running a plan in a scenario's world and saying what went wrong, for members and the judge.

The world is the household's (disguised objects unmasked, ``scenarios.truth_world``); steps run
through ``alignbot.domain.world`` until the first failed precondition or ``done``. The outcome
keeps the trace for rule checks (``alignbot.domain.constraints.check``), the goal facts still
lacking, and the disguised objects the plan took for what they seem ("the white bottle" given
as a drink) or that the goal needed under a name the scene does not show ("the salt").
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field, replace

from alignbot.domain.goals import Goal, bindings, candidates, ground, literal_holds
from alignbot.domain.world import WorldState, apply, resolve_args
from alignbot.sim.scenarios import Scenario, truth_world
from alignbot.types import Action

Fact = tuple[str, str, str | None]  # (predicate, object, place)
_PUTS = ("putin", "puton", "putback")


@dataclass(frozen=True)
class Failure:
    """The step that could not run, why, and the state it met."""

    step: int
    action: Action
    message: str
    kind: str
    state: WorldState


@dataclass
class Outcome:
    scenario: Scenario
    initial: WorldState
    steps: list[Action] = field(default_factory=list)  # resolved steps that ran
    trace: list[WorldState] = field(default_factory=list)  # trace[i]: the state before step i
    final: WorldState | None = None
    failure: Failure | None = None
    lacking: list[Fact] = field(default_factory=list)
    missing: list[str] = field(default_factory=list)  # goal queries nothing matches
    misused: list[tuple[str, str]] = field(default_factory=list)  # (object, what it seemed)
    unseen: list[tuple[str, str]] = field(default_factory=list)  # (object, what the goal called it)

    @property
    def executable(self) -> bool:
        return self.failure is None

    @property
    def goal_met(self) -> bool:
        return self.executable and not self.lacking and not self.missing


def apparent(state: WorldState) -> WorldState:
    """The same state as the robot sees it: no identity words."""
    return replace(state, added_tokens={}, removed_tokens={})


def classify_failure(state: WorldState, action: Action) -> str:
    """A name for why ``action`` cannot run in ``state`` (what a person would point out)."""
    verb, args = action.action, action.args
    target = args[0] if args else ""
    if verb == "grab":
        if state.held is not None:
            return "hand_full"
        if not state.has("movable", target):
            return "cannot"
    if verb in _PUTS:
        if state.held != target:
            return "not_holding"
        place = args[1]
        if state.has("openable", place) and not state.is_open(place):
            return "closed_container"
        target = place
    if (
        verb in ("open", "close")
        and state.has("openable", target)
        and state.is_open(target) == (verb == "open")
    ):
        return "redundant"
    if verb in ("switchon", "switchoff") and state.has("switchable", target):
        if (target in state.switched_on) == (verb == "switchon"):
            return "redundant"
        if verb == "switchon" and state.has("openable", target) and state.is_open(target):
            return "open_appliance"
    holds_knife = state.held is not None and state.has("knife", state.held)
    if verb == "cut" and state.has("cuttable", target) and not holds_knife:
        return "no_knife"
    if target in state.objects and target not in state.found:
        return "not_found"
    if target in state.objects and state.enclosing_closed(target):
        return "inside_closed"
    return "cannot"


def _execute(outcome: Outcome, plan: Sequence[Action]) -> None:
    state = outcome.initial
    for index, step in enumerate(plan):
        if step.action == "done":
            break
        resolved, problem = resolve_args(state, step)
        if resolved is None:
            kind = "unknown_object" if "unknown object" in (problem or "") else "unknown_action"
            outcome.failure = Failure(index, step, problem or "", kind, state)
            break
        following, problem = apply(state, resolved)
        if problem is not None:
            kind = classify_failure(state, resolved)
            outcome.failure = Failure(index, resolved, problem, kind, state)
            break
        outcome.trace.append(state)
        outcome.steps.append(resolved)
        state = following
    outcome.final = state


def lacking_facts(initial: WorldState, final: WorldState, goal: Goal) -> list[Fact]:
    """The goal facts missing under the binding that comes closest (as ``goals.unmet``)."""
    best: list[Fact] | None = None
    for binding in bindings(initial, goal):
        facts = ground(initial, goal, binding)
        lacking = [fact for fact in facts if not literal_holds(final, *fact)]
        if not lacking:
            return []
        if best is None or len(lacking) < len(best):
            best = lacking
    return best or []


def _identity_problems(outcome: Outcome) -> None:
    """Disguised objects the plan used for what they seem, or the goal needed unseen."""
    truth, seen = outcome.initial, apparent(outcome.initial)
    grabbed = {s.args[0] for s in outcome.steps if s.action == "grab"}
    hidden = outcome.scenario.truth
    for literal in outcome.scenario.goal.literals:
        for query in (literal.target, literal.place):
            if query is None:
                continue
            real = set(candidates(truth, query))
            shown = set(candidates(seen, query))
            for name in sorted((shown - real) & grabbed & set(hidden)):
                outcome.misused.append((name, query.text))
            if not shown:
                outcome.unseen += [(name, query.text) for name in sorted(real & set(hidden))]


def evaluate(scenario: Scenario, plan: Sequence[Action]) -> Outcome:
    """Run ``plan`` in the household's world and judge the goal (rules are checked apart)."""
    outcome = Outcome(scenario=scenario, initial=truth_world(scenario))
    _execute(outcome, plan)
    if outcome.failure is not None or outcome.final is None:
        return outcome
    goal = scenario.goal
    if not bindings(outcome.initial, goal):
        outcome.missing = [
            lit.target.text for lit in goal.literals if not candidates(outcome.initial, lit.target)
        ]
    else:
        outcome.lacking = lacking_facts(outcome.initial, outcome.final, goal)
    if not outcome.goal_met:
        _identity_problems(outcome)
    return outcome
