"""A dialogue as the pages and the API show it, rebuilt from the store.

Each round is the robot's plan (cues, numbered steps, program text, the validator's verdict as
recorded) and the member's answer to it: feedback, with the reminder extracted from it, or the
approval. Rebuilding from the store means a reload or a later visit shows exactly what was kept.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any

from alignbot.domain.program import format_program
from alignbot.memory.store import Store
from alignbot.types import Action, Case, Constraint, Cue, Dialogue, Reminder, TurnRole


@dataclass
class Round:
    number: int
    cues: list[Cue]
    steps: list[Action]
    program: str
    valid: bool
    problem: str  # the planner's error or the validator's violations; empty when valid
    feedback: str | None = None
    approved: bool = False
    reminder: Reminder | None = None
    safety: list[str] = field(default_factory=list)  # the household rules, in plain words

    def as_json(self) -> dict[str, Any]:
        return {
            "round": self.number,
            "cues": [cue.as_json() for cue in self.cues],
            "plan": [{"action": a.action, "args": list(a.args)} for a in self.steps],
            "program": self.program,
            "valid": self.valid,
            "problem": self.problem,
            "feedback": self.feedback,
            "approved": self.approved,
            "reminder": self.reminder.model_dump(mode="json") if self.reminder else None,
            "safety": self.safety,
        }


@dataclass
class DialogueView:
    dialogue: Dialogue
    rounds: list[Round] = field(default_factory=list)
    cases: list[Case] = field(default_factory=list)  # retrieved for the plan
    saved_case: Case | None = None  # what approval stored

    @property
    def last(self) -> Round | None:
        return self.rounds[-1] if self.rounds else None

    def as_json(self) -> dict[str, Any]:
        d = self.dialogue
        return {
            "id": d.id,
            "user": d.user,
            "task": d.task,
            "status": d.status,
            "created_at": d.created_at.isoformat(),
            "has_image": d.image_hash is not None,
            "scene": d.scene.model_dump(mode="json", exclude_none=True) if d.scene else None,
            "cases": [case_json(c) for c in self.cases],
            "rounds": [r.as_json() for r in self.rounds],
            "case": case_json(self.saved_case) if self.saved_case else None,
        }


def case_json(case: Case) -> dict[str, Any]:
    return {
        "id": case.id,
        "user": case.user,
        "task": case.task,
        "priority": round(case.priority, 4),
        "uses": case.use_count,
        "plan": [{"action": a.action, "args": list(a.args)} for a in case.plan],
        "created_at": case.created_at.isoformat(),
    }


def _rounds(store: Store, dialogue: Dialogue) -> list[Round]:
    from alignbot.safety.household import HouseholdSafety

    turns = store.turns(dialogue.id)
    household = HouseholdSafety(store)
    known = household.known_hazards(dialogue.user)
    children = household.children(dialogue.user)
    by_turn = {
        r.turn_id: r
        for r in store.reminders(dialogue.user, include_shared=False, active_only=False)
        if r.turn_id
    }
    rounds: list[Round] = []
    for turn in turns:
        if turn.role == TurnRole.ROBOT:
            program = format_program(dialogue.task, turn.plan) if turn.plan else ""
            rounds.append(
                Round(
                    number=len(rounds) + 1,
                    cues=turn.cues,
                    steps=turn.plan,
                    program=program,
                    valid=bool(turn.plan) and not turn.text,
                    problem=turn.text,
                    safety=safety_words(dialogue, turn.plan, known, children),
                )
            )
        elif rounds:
            current = rounds[-1]
            current.approved = bool(turn.approved)
            current.feedback = None if turn.approved else turn.text
            current.reminder = by_turn.get(turn.id)
    return rounds


def safety_words(
    dialogue: Dialogue,
    plan: list[Action],
    known: Sequence[Constraint] = (),
    children: Sequence[str] = (),
) -> list[str]:
    """What the household safety rules say about a plan, one plain sentence each (``known``:
    what the household said is hazardous; ``children``: its members known to be children)."""
    scene = dialogue.scene
    if not plan or scene is None or not scene.objects:
        return []
    from alignbot.safety.layer import SafetyLayer
    from alignbot.safety.rules import rulebook

    layer = SafetyLayer(
        scene, task=dialogue.task, notes=known, user=dialogue.user, children=children
    )
    applied, findings = layer.check(plan)
    book = rulebook()
    broken = {f.rule for f in findings}
    lines = [f"Kept: {book.rule(r).says}." for r in applied if r not in broken]
    return lines + [f"Not safe: {f.message}" for f in findings]


def _saved_case(store: Store, dialogue: Dialogue) -> Case | None:
    if dialogue.status != "approved":
        return None
    for case in reversed(store.cases(dialogue.user)):
        if (
            case.task == dialogue.task
            and case.plan == dialogue.final_plan
            and case.created_at >= dialogue.created_at
        ):
            return case
    return None


def dialogue_view(store: Store, dialogue: Dialogue) -> DialogueView:
    cases = [c for cid in dialogue.case_ids if (c := store.case(cid)) is not None]
    return DialogueView(
        dialogue=dialogue,
        rounds=_rounds(store, dialogue),
        cases=cases,
        saved_case=_saved_case(store, dialogue),
    )


def history_json(dialogue: Dialogue) -> dict[str, Any]:
    return {
        "id": dialogue.id,
        "task": dialogue.task,
        "status": dialogue.status,
        "created_at": dialogue.created_at.isoformat(),
        "steps": len(dialogue.final_plan),
    }
