"""Planning with an OpenAI-compatible chat model (GPT-4o by default), checked by the validator.

Each answer is read as program text and validated against the scene, the cues' constraints and,
when a goal hook gives one, the task goal. An unreadable or invalid plan is sent back to the
model with what is wrong, for at most ``max_rounds`` answers in all; if none is valid the best
one (fewest violations, latest on a tie) is returned with ``valid=False`` and its violations.
"""

from __future__ import annotations

import logging
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import ClassVar

from alignbot.domain.goals import Goal
from alignbot.domain.program import format_program, parse_program
from alignbot.domain.validator import validate
from alignbot.errors import InputError
from alignbot.llm.client import ChatClient, Message, client_config, user_message
from alignbot.planning.base import PlanRequest
from alignbot.planning.prompt import build_prompt, repair_text, unreadable_text
from alignbot.safety.layer import SafetyLayer
from alignbot.types import Action, PlanResult, SafetyReport, Violation

log = logging.getLogger(__name__)

GoalHook = Callable[[PlanRequest], Goal | None]
# parse_program's complaint about a missing final done(): we append done() ourselves
_NO_DONE = "the plan does not end with done()"


@dataclass
class _Round:
    answer: str
    plan: list[Action] = field(default_factory=list)
    violations: list[Violation] = field(default_factory=list)
    readable: bool = True
    follow_up: str = ""
    safety: SafetyReport = field(default_factory=SafetyReport)

    @property
    def valid(self) -> bool:
        return self.readable and not self.violations

    def better_than(self, other: _Round | None) -> bool:
        if other is None or self.readable != other.readable:
            return other is None or self.readable
        return len(self.violations) <= len(other.violations)


def _read_goal(request: PlanRequest) -> Goal | None:
    """The goal the task library reads from the request in this scene, if it reads one: the
    validator then checks the model's plan reaches it, not only that it runs."""
    if request.scene is None or not request.scene.objects:
        return None
    from alignbot.domain.world import world_from_scene
    from alignbot.planning.tasks import read_task

    try:
        reading = read_task(request.task, world_from_scene(request.scene))
    except Exception:  # an unreadable request leaves the goal unchecked
        log.debug("no goal read for %r", request.task, exc_info=True)
        return None
    return reading.goal if reading.ok and reading.goal.literals else None


class OpenAIPlanner:
    """The planner of the paper: a chat model with the image, cues and retrieved cases."""

    name: ClassVar[str] = "openai"

    def __init__(
        self,
        model: str = "gpt-4o",
        temperature: float = 0.5,
        max_tokens: int = 1000,
        max_rounds: int = 3,
        *,
        base_url: str | None = None,
        api_key: str | None = None,
        timeout_s: float | None = None,  # None: ClientConfig.resolved_timeout_s
        max_retries: int = 3,
        backoff_s: float = 1.0,
        goal: GoalHook | None = None,
        client: ChatClient | None = None,
        **ignored: object,
    ) -> None:
        if ignored:  # the CLI hands every backend of a kind the same options
            log.debug("openai planner ignores options: %s", ", ".join(sorted(ignored)))
        if max_rounds < 1:
            raise InputError(f"max_rounds must be at least 1, got {max_rounds}")
        self.max_rounds = max_rounds
        self.goal = goal  # task -> Goal, when the caller can derive one
        self.client = client or ChatClient(
            client_config(
                model=model,
                temperature=temperature,
                max_tokens=max_tokens,
                base_url=base_url,
                api_key=api_key,
                timeout_s=timeout_s,
                max_retries=max_retries,
                backoff_s=backoff_s,
            )
        )

    def plan(self, request: PlanRequest) -> PlanResult:
        prompt = build_prompt(request, with_image=request.image is not None)
        goal = self.goal(request) if self.goal else _read_goal(request)
        layer = None
        if request.scene is not None and request.scene.objects:
            constraints = [cue.constraint for cue in request.cues if cue.constraint]
            notes = [*constraints, *request.known_hazards]
            layer = SafetyLayer(
                request.scene,
                task=request.task,
                goal=goal,
                notes=notes,
                user=request.user,
                children=request.children,
            )
        messages: list[Message] = [
            {"role": "system", "content": prompt.system},
            user_message(prompt.user, request.image),
        ]
        best: _Round | None = None
        for number in range(1, self.max_rounds + 1):
            answer = self.client.complete(messages)
            current = self._judge(answer, request, goal, layer)
            log.info(
                "openai planner round %d: %s",
                number,
                "valid" if current.valid else f"{len(current.violations)} problem(s)",
            )
            if current.better_than(best):
                best = current
            if current.valid:
                break
            messages += [
                {"role": "assistant", "content": answer},
                {"role": "user", "content": current.follow_up},
            ]
        assert best is not None  # max_rounds >= 1
        result = self._result(request, best)
        result.goal_checked = goal is not None
        return result

    def _judge(
        self, answer: str, request: PlanRequest, goal: Goal | None, layer: SafetyLayer | None
    ) -> _Round:
        parsed = parse_program(answer)
        if not parsed.actions:
            problem = "; ".join(parsed.problems) or "no plan steps found"
            return _Round(
                answer,
                readable=False,
                violations=[Violation(code="syntax", message=f"no readable plan: {problem}")],
                follow_up=unreadable_text(request.task, problem),
            )
        plan = list(parsed.actions)
        if plan[-1].action != "done":
            plan.append(Action(action="done"))
        violations = [Violation(code="syntax", message=p) for p in parsed.problems if p != _NO_DONE]
        safety = SafetyReport()
        if request.scene is not None:
            if layer is not None:  # the household rules: end steps added, the unsafe refused
                guarded = layer.guard(plan)
                plan, safety = guarded.plan, guarded.report
                violations += guarded.violations
            constraints = [cue.constraint for cue in request.cues if cue.constraint]
            report = validate(
                plan, request.scene, goal=goal, constraints=constraints, task=request.task
            )
            violations += report.violations
            if len(report.resolved_plan) == len(plan):
                plan = report.resolved_plan  # the scene's spelling of each name
        return _Round(
            answer,
            plan=plan,
            violations=violations,
            follow_up=repair_text(violations) if violations else "",
            safety=safety,
        )

    def _result(self, request: PlanRequest, best: _Round) -> PlanResult:
        return PlanResult(
            user=request.user,
            task=request.task,
            cues=request.cues,
            cases=request.cases,
            plan=best.plan,
            program=format_program(request.task, best.plan) if best.plan else "",
            valid=best.valid,
            violations=best.violations,
            planner=self.name,
            safety=best.safety,
            error=None
            if best.readable
            else (f"the model gave no readable plan in {self.max_rounds} round(s)"),
        )
