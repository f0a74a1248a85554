"""The compared methods (the paper's Table I) and ablations, as ways of making a first plan.

Every method uses the same planner and the same trained store; they differ only in what the
planner is told:
- ``vanilla``: the task and the observation only.
- ``raw_reminders``: a random sample of past feedback from the household's dialogues (any
  member, any task), unfiltered, as context. The planner can only act on what it can read, so
  each text is structured by the same interpreter, but nothing is ranked, scoped or grounded.
- ``text_cues``: cues generated from the member and the task alone, without the observation,
  within the same cue budget as AlignBot (ranked by scope and recency instead of by the scene).
- ``alignbot``: cues grounded in the observation, plus retrieved cases.
- ``no_cases``, ``no_cues``: AlignBot without one of its two parts.
"""

from __future__ import annotations

import random
from collections.abc import Callable
from dataclasses import dataclass

from alignbot.dialogue.session import Assistant
from alignbot.planning.base import PlanRequest
from alignbot.types import Cue, PlanResult, Scene, TurnRole

PAPER_SUCCESS = {
    "vanilla": 0.2167,
    "raw_reminders": 0.3315,
    "text_cues": 0.4019,
    "alignbot": 0.8685,
}
PAPER_RATING = {"text_cues": 0.54, "alignbot": 2.75}


@dataclass
class MethodContext:
    assistant: Assistant
    rng: random.Random
    raw_texts: list[str]  # every piece of feedback the household gave during training
    raw_sample: int = 5


Method = Callable[[MethodContext, str, str, Scene], PlanResult]


def _plan(
    ctx: MethodContext,
    user: str,
    task: str,
    scene: Scene,
    cues: list[Cue],
    with_cases: bool,
    with_memory: bool = False,
) -> PlanResult:
    """One first plan; ``with_memory``: what the household said is hazardous reaches the
    safety layer (AlignBot's memory; the baselines see only the scene's own labels)."""
    cases = ctx.assistant.retrieve(user, task) if with_cases else []
    hazards = ctx.assistant.safety.known_hazards(user) if with_memory else []
    return ctx.assistant.planner.plan(
        PlanRequest(
            user=user, task=task, scene=scene, cues=cues, cases=cases, known_hazards=hazards
        )
    )


def vanilla(ctx: MethodContext, user: str, task: str, scene: Scene) -> PlanResult:
    return _plan(ctx, user, task, scene, [], with_cases=False)


def raw_cues(ctx: MethodContext, user: str) -> list[Cue]:
    """A random sample of the household's past feedback, structured but not selected."""
    sample = ctx.rng.sample(ctx.raw_texts, min(ctx.raw_sample, len(ctx.raw_texts)))
    cues = []
    for text in sample:
        reading = ctx.assistant.interpreter.interpret(text, user=user)
        cues.append(Cue(kind=reading.kind, text=text, constraint=reading.constraint))
    return cues


def raw_reminders(ctx: MethodContext, user: str, task: str, scene: Scene) -> PlanResult:
    return _plan(ctx, user, task, scene, raw_cues(ctx, user), with_cases=False)


def text_cues(ctx: MethodContext, user: str, task: str, scene: Scene) -> PlanResult:
    cues, _ = ctx.assistant.cues_for(user, task, None)
    return _plan(ctx, user, task, scene, cues, with_cases=False)


def alignbot(ctx: MethodContext, user: str, task: str, scene: Scene) -> PlanResult:
    cues, _ = ctx.assistant.cues_for(user, task, scene)
    return _plan(ctx, user, task, scene, cues, with_cases=True, with_memory=True)


def no_cases(ctx: MethodContext, user: str, task: str, scene: Scene) -> PlanResult:
    cues, _ = ctx.assistant.cues_for(user, task, scene)
    return _plan(ctx, user, task, scene, cues, with_cases=False, with_memory=True)


def no_cues(ctx: MethodContext, user: str, task: str, scene: Scene) -> PlanResult:
    return _plan(ctx, user, task, scene, [], with_cases=True, with_memory=True)


METHODS: dict[str, Method] = {
    "vanilla": vanilla,
    "raw_reminders": raw_reminders,
    "text_cues": text_cues,
    "alignbot": alignbot,
    "no_cases": no_cases,
    "no_cues": no_cues,
}


def feedback_texts(assistant: Assistant) -> list[str]:
    """All feedback the household gave in recorded dialogues (the raw-reminder pool)."""
    store = assistant.store
    texts = []
    for dialogue in store.dialogues():
        for turn in store.turns(dialogue.id):
            if turn.role == TurnRole.USER and turn.approved is False and turn.text:
                texts.append(turn.text)
    return texts
