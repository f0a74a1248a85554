"""The cue-generator protocol: (user, task, observation, the user's reminders) -> cues."""

from __future__ import annotations

from pathlib import Path
from typing import ClassVar, Protocol

from pydantic import BaseModel, Field

from alignbot.registry import Registry
from alignbot.types import Cue, Reminder, Scene


class CueRequest(BaseModel):
    user: str
    task: str
    scene: Scene | None = None
    image: Path | None = None
    # the user's active reminders (plus household-shared ones); adapters that learned them may
    # ignore these, the memory adapter ranks and grounds them, the others fall back on them
    reminders: list[Reminder] = Field(default_factory=list)


class CueGenerator(Protocol):
    name: ClassVar[str]

    def generate(self, request: CueRequest) -> list[Cue]: ...


CUE_GENERATORS: Registry[CueGenerator] = Registry("cue generator")
CUE_GENERATORS.register("memory", "alignbot.cues.memory:MemoryCueGenerator")
CUE_GENERATORS.register("openai", "alignbot.cues.openai_endpoint:OpenAICueGenerator")
CUE_GENERATORS.register("llava", "alignbot.cues.llava:LlavaCueGenerator")
CUE_GENERATORS.register("none", "alignbot.cues.none:NoCueGenerator")


def with_member_rules(model_cues: list[Cue], rule_cues: list[Cue]) -> list[Cue]:
    """A model's cues plus every structured rule of the member's that they leave out: a cue
    model adds to the member's stored rules, never replaces them (a weak model that forgets
    "Bob only gets sugar-free drinks" must not bring him cola)."""
    given = {c.constraint.model_dump_json() for c in model_cues if c.constraint is not None}
    missing = [
        c
        for c in rule_cues
        if c.constraint is not None and c.constraint.model_dump_json() not in given
    ]
    return [*model_cues, *missing]
