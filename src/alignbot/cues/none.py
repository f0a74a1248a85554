"""No cues at all: the planner sees only the task and the observation (the vanilla baseline)."""

from __future__ import annotations

from typing import ClassVar

from alignbot.cues.base import CueRequest
from alignbot.types import Cue


class NoCueGenerator:
    name: ClassVar[str] = "none"

    def __init__(self, **_: object) -> None:
        pass

    def generate(self, request: CueRequest) -> list[Cue]:
        del request
        return []
