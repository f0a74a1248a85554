"""Checking a plan against a scene: vocabulary, objects, preconditions, goal, cue constraints.

Every problem comes back as a readable ``Violation`` a person or a language model can act on
("step 3: "fridge" is closed: open ("fridge") before putting "milk" in").
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field

from alignbot.domain import constraints as constraint_checks
from alignbot.domain.goals import Goal, unmet
from alignbot.domain.world import WorldState, apply, resolve_args, world_from_scene
from alignbot.types import Action, Constraint, Scene, Violation


@dataclass
class ValidationReport:
    violations: list[Violation] = field(default_factory=list)
    resolved_plan: list[Action] = field(default_factory=list)
    final_state: WorldState | None = None
    executable: bool = False
    goal_met: bool | None = None  # None when no goal was given

    @property
    def valid(self) -> bool:
        return not self.violations

    def messages(self) -> list[str]:
        return [str(v) for v in self.violations]


def _resolve(world: WorldState, plan: Sequence[Action], report: ValidationReport) -> bool:
    ok = True
    for index, step in enumerate(plan):
        resolved, problem = resolve_args(world, step)
        if resolved is None:
            code = (
                "unknown_action"
                if problem and problem.startswith("unknown action")
                else ("unknown_object" if problem and "unknown object" in problem else "arity")
            )
            report.violations.append(Violation(code=code, step=index, message=problem or ""))
            ok = False
        else:
            report.resolved_plan.append(resolved)
    if plan and plan[-1].action != "done":
        report.violations.append(Violation(code="syntax", message="the plan must end with done()"))
    for index, step in enumerate(plan[:-1]):
        if step.action == "done":
            report.violations.append(
                Violation(code="syntax", step=index, message="done() before the last step")
            )
    if not plan:
        report.violations.append(Violation(code="syntax", message="the plan is empty"))
    return ok


def simulate(
    world: WorldState, steps: Sequence[Action]
) -> tuple[list[WorldState], WorldState, Violation | None]:
    """Run resolved steps; stop at the first failed precondition."""
    trace: list[WorldState] = []
    state = world
    for index, step in enumerate(steps):
        trace.append(state)
        state, problem = apply(state, step)
        if problem is not None:
            return trace, state, Violation(code="precondition", step=index, message=problem)
    return trace, state, None


def validate(
    plan: Sequence[Action],
    scene: Scene | WorldState,
    *,
    goal: Goal | None = None,
    constraints: Sequence[Constraint] = (),
    task: str | None = None,
) -> ValidationReport:
    """Validate ``plan``; ``constraints`` must already be filtered to those that apply."""
    world = scene if isinstance(scene, WorldState) else world_from_scene(scene)
    world = constraint_checks.apply_identities(world, constraints)
    report = ValidationReport()
    if not _resolve(world, plan, report):
        return report
    trace, final, failure = simulate(world, report.resolved_plan)
    report.final_state = final
    if failure is not None:
        report.violations.append(failure)
        return report
    report.executable = True
    if goal is not None:
        lacking = unmet(final, goal, initial=world)
        report.goal_met = not lacking
        report.violations += [
            Violation(code="goal", message=f"goal not reached: {m}") for m in lacking
        ]
    report.violations += constraint_checks.check(
        constraints, world, report.resolved_plan, final, task, trace=trace
    )
    return report
