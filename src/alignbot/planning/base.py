"""The planner protocol: goal, observation, cues, retrieved cases, earlier attempts -> plan."""

from __future__ import annotations

from pathlib import Path
from typing import ClassVar, Protocol

from pydantic import BaseModel, Field

from alignbot.registry import Registry
from alignbot.types import Action, Constraint, Cue, PlanResult, RetrievedCase, Scene


class Attempt(BaseModel):
    """A plan shown to the member earlier in this dialogue and what they said about it."""

    plan: list[Action]
    feedback: str


class NoteSource(BaseModel):
    """Who said a reminder a prompt quotes, and as what (prompts never guess the author)."""

    author: str
    kind: str = "unknown"
    shared: bool = False


class PlanRequest(BaseModel):
    user: str
    task: str
    scene: Scene | None = None
    image: Path | None = None
    cues: list[Cue] = Field(default_factory=list)
    cases: list[RetrievedCase] = Field(default_factory=list)
    previous: list[Attempt] = Field(default_factory=list)
    # raw reminder text that could not be structured still reaches language-model planners
    notes: list[str] = Field(default_factory=list)
    # who said each note and as what kind (same order as ``notes``; missing: the user)
    note_sources: list[NoteSource] = Field(default_factory=list)
    # what the household said is hazardous ("the white bottle is bleach"), whoever said it:
    # the safety layer keeps such things out of food, hands and toy boxes for every member
    known_hazards: list[Constraint] = Field(default_factory=list)
    # the household's members known to be children: nothing hazardous is handed to them
    children: list[str] = Field(default_factory=list)


class Planner(Protocol):
    name: ClassVar[str]

    def plan(self, request: PlanRequest) -> PlanResult: ...


PLANNERS: Registry[Planner] = Registry("planner")
PLANNERS.register("symbolic", "alignbot.planning.symbolic:SymbolicPlanner")
PLANNERS.register("openai", "alignbot.planning.openai_planner:OpenAIPlanner")
PLANNERS.register("pddl", "alignbot.planning.pddl:PddlPlanner")
