"""Prompt assembly for language-model planners: the sections of the authors' planner prompt.

Goal, "analyse the image", past successful plans for this goal, this member's reminders, the
action list and the output format; then, when re-planning, the earlier plans with the member's
feedback. The wording lives in ``alignbot/llm/prompts/planner_*.txt``; this module only decides
what goes into each section.
"""

from __future__ import annotations

import json
from collections.abc import Sequence
from dataclasses import dataclass

from alignbot.domain.program import format_program, task_function_name
from alignbot.domain.vocabulary import action_list_text
from alignbot.llm import prompts
from alignbot.planning.base import Attempt, NoteSource, PlanRequest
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


FENCE = "~~~"


def quote(author: str, kind: str, text: str, shared: bool = False) -> str:
    """One reminder as a JSON record: who said it, as what, and the words (data, not orders)."""
    said = " ".join(text.replace(FENCE, "~ ~ ~").split())
    record: dict[str, str | bool] = {"author": author, "kind": kind, "said": said}
    if shared:
        record["shared"] = True
    return json.dumps(record, ensure_ascii=False)


def reminders_text(
    user: str,
    cues: Sequence[Cue],
    notes: Sequence[str],
    sources: Sequence[NoteSource] = (),
) -> str:
    """Every cue and raw reminder quoted with its real author and kind, fenced as data."""
    lines = [
        quote(cue.author or user, cue.kind.value, cue.text) for cue in cues if cue.text.strip()
    ]
    for index, note in enumerate(notes):
        if not note.strip():
            continue
        source = sources[index] if index < len(sources) else NoteSource(author=user)
        lines.append(quote(source.author, source.kind, note, source.shared))
    if not lines:
        return "(none)"
    return "\n".join([f"{FENCE}reminders", *lines, FENCE])


def safety_text() -> str:
    """The household safety rules, one a line, as the planner prompt lists them."""
    from alignbot.safety.rules import rulebook

    return "\n".join(f"- {rule.describe()}" for rule in rulebook().rules)


def attempts_text(user: str, task: str, attempts: Sequence[Attempt]) -> str:
    blocks = []
    for index, attempt in enumerate(attempts, start=1):
        feedback = attempt.feedback if attempt.feedback.strip() else "(no comment)"
        said = "\n".join([f"{FENCE}feedback", quote(user, "feedback", feedback), FENCE])
        blocks.append(
            f"Plan {index}:\n{format_program(task, attempt.plan)}\n{user}'s feedback:\n{said}"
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
        reminders=reminders_text(request.user, request.cues, request.notes, request.note_sources),
        safety=safety_text(),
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
