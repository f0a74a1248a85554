"""The reminder-interpreter protocol: feedback text -> kind, cue sentence, constraint."""

from __future__ import annotations

from typing import ClassVar, Protocol

from pydantic import BaseModel

from alignbot.registry import Registry
from alignbot.types import Constraint, ReminderKind, Scene


class Interpretation(BaseModel):
    kind: ReminderKind = ReminderKind.UNKNOWN
    cue: str = ""  # the instruction-formatted sentence; the raw text when nothing was understood
    constraint: Constraint | None = None


class ReminderInterpreter(Protocol):
    name: ClassVar[str]

    def interpret(
        self, text: str, *, user: str, task: str | None = None, scene: Scene | None = None
    ) -> Interpretation: ...


INTERPRETERS: Registry[ReminderInterpreter] = Registry("reminder interpreter")
INTERPRETERS.register("offline", "alignbot.reminders.offline:OfflineInterpreter")
INTERPRETERS.register("openai", "alignbot.reminders.openai_interpreter:OpenAIInterpreter")
