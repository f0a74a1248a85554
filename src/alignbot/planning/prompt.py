"""Prompt assembly for language-model planners: the sections of the authors' planner prompt.

Goal, "analyse the image", past successful plans for this goal, this member's reminders, the
action list and the output format; then, when re-planning, the earlier plans with the member's
feedback. The wording lives in ``alignbot/llm/prompts/planner_*.txt``; this module only decides
what goes into each section.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

from alignbot.domain.program import format_program, task_function_name
from alignbot.domain.vocabulary import action_list_text
from alignbot.llm import prompts
from alignbot.planning.base import Attempt, PlanRequest
from alignbot.types import Cue, RetrievedCase, Violation


@dataclass(frozen=True)
class PlannerPrompt:
    system: str
    user: str  # the first user message; the image (if any) travels beside it


def _bullets(lines: Sequence[str], empty: str) -> str:
    kept = [" ".join(line.split()) for line in lines if line.strip()]
    return "\n".join(f"- {line}" for line in kept) if kept else empty


def examples_text(cases: Sequence[RetrievedCase]) -> str:
    """Retrieved cases as program text, best first (the retriever's order)."""
    if not cases:
        return "(none yet)"
    blocks = [
        f"Example {index} ({found.case.task}):\n{format_program(found.case.task, found.case.plan)}"
        for index, found in enumerate(cases, start=1)
    ]
    return "\n\n".join(blocks)


def reminders_text(user: str, cues: Sequence[Cue], notes: Sequence[str]) -> str:
    """The cues one a line, then the raw reminders that could not be structured, as said."""
    lines = [cue.text for cue in cues]
    lines += [f'{user} said: "{" ".join(note.split())}"' for note in notes if note.strip()]
    return _bullets(lines, "(none)")


def attempts_text(user: str, task: str, attempts: Sequence[Attempt]) -> str:
    blocks = []
    for index, attempt in enumerate(attempts, start=1):
        feedback = " ".join(attempt.feedback.split()) or "(no comment)"
        blocks.append(
            f"Plan {index}:\n{format_program(task, attempt.plan)}\n{user}'s feedback: {feedback}"
        )
    return "\n\n".join(blocks)


def build_prompt(request: PlanRequest, *, with_image: bool) -> PlannerPrompt:
    """The system text and first user message for ``request``."""
    analyse = prompts.load("planner_analyse_image" if with_image else "planner_analyse_words")
    user_text = prompts.render(
        "planner_user",
        user=request.user,
        task=" ".join(request.task.split()),
        analyse=analyse,
        scene=prompts.scene_text(request.scene),
        examples=examples_text(request.cases),
        reminders=reminders_text(request.user, request.cues, request.notes),
        actions=action_list_text(),
        function=task_function_name(request.task),
    )
    if request.previous:
        user_text += "\n\n" + prompts.render(
            "planner_replan",
            user=request.user,
            attempts=attempts_text(request.user, request.task, request.previous),
        )
    return PlannerPrompt(system=prompts.load("planner_system"), user=user_text)


def repair_text(violations: Sequence[Violation]) -> str:
    """The follow-up message after an invalid plan: every violation, one a line."""
    return prompts.render("planner_repair", violations=_bullets([str(v) for v in violations], ""))


def unreadable_text(task: str, problem: str) -> str:
    """The follow-up message after an answer with no readable plan."""
    return prompts.render("planner_unreadable", problem=problem, function=task_function_name(task))
