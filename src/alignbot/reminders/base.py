"""The reminder-interpreter protocol: feedback text -> kind, cue sentence, constraint."""

from __future__ import annotations

from collections.abc import Sequence
from typing import ClassVar, Protocol

from pydantic import BaseModel, Field

from alignbot.registry import Registry
from alignbot.types import Constraint, ReminderKind, Scene


class Interpretation(BaseModel):
    kind: ReminderKind = ReminderKind.UNKNOWN
    cue: str = ""  # the instruction-formatted sentence; the raw text when nothing was understood
    constraint: Constraint | None = None
    confidence: float = 1.0  # how sure the reader is of this reading (0..1)
    # every reading of the sentence, this one first, when it gives several constraints
    readings: list[Interpretation] = Field(default_factory=list)

    def every(self) -> list[Interpretation]:
        """This reading and the sentence's others (each without nested readings)."""
        if not self.readings:
            return [self]
        return [r.model_copy(update={"readings": []}) for r in self.readings]


class ReminderInterpreter(Protocol):
    name: ClassVar[str]

    def interpret(
        self,
        text: str,
        *,
        user: str,
        task: str | None = None,
        scene: Scene | None = None,
        people: Sequence[str] = (),
    ) -> Interpretation:
        """Read one reminder of ``user``; ``people``: the household's other members, whose
        names are names, never words to mend."""
        ...


INTERPRETERS: Registry[ReminderInterpreter] = Registry("reminder interpreter")
INTERPRETERS.register("offline", "alignbot.language.reader:LanguageInterpreter")
INTERPRETERS.register("grammar", "alignbot.reminders.offline:OfflineInterpreter")
INTERPRETERS.register("openai", "alignbot.reminders.openai_interpreter:OpenAIInterpreter")
