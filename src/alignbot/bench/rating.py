"""Cue quality on the paper's 0-3 scale (Table II), rated against the member's ground truth.

The relevant truth for a (member, scenario) is the member's rules that apply to the task and
talk about something in the scene. A cue *covers* a rule when it states the same kind of
constraint about the same scene objects. A cue is *wrong* when it misleads: it states another
member's rule that this member does not share (members mixed up), it talks about nothing in the
scene (not grounded in the observation), or it is raw text the planner cannot act on. Other
cues (true to this member but beside the point, e.g. "close the drawer when you are done" while
the drawer stays shut) are neither credited nor penalised. The rubric:

| rating | cues |
| --- | --- |
| 3 | cover every relevant rule, nothing wrong |
| 2 | cover at least half of the relevant rules, at most one wrong cue |
| 1 | cover at least one relevant rule (or there is none to cover and at most two are wrong) |
| 0 | cover nothing that matters |
"""

from __future__ import annotations

from collections.abc import Sequence

from alignbot.domain.constraints import end_state, matching
from alignbot.domain.world import WorldState
from alignbot.sim.members import Rule, SimulatedMember
from alignbot.sim.scenarios import Scenario, truth_world
from alignbot.types import Constraint, Cue


def _objects(world: WorldState, text: str | None) -> frozenset[str]:
    return frozenset(matching(world, text)) if text else frozenset()


def same_rule(cue: Constraint, rule: Constraint, world: WorldState) -> bool:
    """Whether ``cue`` states the member's ``rule`` (both end-state forms count as one)."""
    cue_end, rule_end = end_state(cue), end_state(rule)
    if cue_end is not None and rule_end is not None:  # after opening / when done: one wish
        return cue_end[0] == rule_end[0] and bool(
            _objects(world, cue_end[1]) & _objects(world, rule_end[1])
        )
    if cue.type != rule.type:
        return False
    if (
        cue.type in ("require_before", "require_after", "require_at_end")
        and cue.action != rule.action
    ):
        return False
    subjects = _objects(world, cue.subject) & _objects(world, rule.subject)
    if not subjects and cue.type != "prefer":
        return False
    if rule.obj and cue.type in ("place", "keep_apart", "identify"):
        if cue.type == "identify":
            return bool(subjects) and bool(set((cue.obj or "").split()) & set(rule.obj.split()))
        return bool(_objects(world, cue.obj) & _objects(world, rule.obj))
    if cue.type == "prefer":
        return bool(_objects(world, cue.subject) & _objects(world, rule.subject)) or (
            (cue.subject or "").lower() == rule.subject.lower()
        )
    return True


def relevant_rules(member: SimulatedMember, scenario: Scenario) -> list[Rule]:
    world = truth_world(scenario)
    found = []
    for rule in member.rules_for(scenario.task_id):
        c = rule.constraint
        if _objects(world, c.subject) or (c.type == "prefer" and _objects(world, c.obj)):
            found.append(rule)
    return found


def _misleading(
    cue: Constraint,
    member: SimulatedMember,
    others: Sequence[SimulatedMember],
    scenario: Scenario,
    world: WorldState,
) -> bool:
    if not _objects(world, cue.subject) and not (cue.type == "prefer" and _objects(world, cue.obj)):
        return True  # about nothing in this scene
    own = member.rules_for(scenario.task_id)
    if any(same_rule(cue, rule.constraint, world) for rule in own):
        return False
    return any(
        same_rule(cue, rule.constraint, world)
        for other in others
        for rule in other.rules_for(scenario.task_id)
    )


def rate(
    cues: Sequence[Cue],
    member: SimulatedMember,
    scenario: Scenario,
    others: Sequence[SimulatedMember] = (),
) -> int:
    world = truth_world(scenario)
    truth = relevant_rules(member, scenario)
    structured = [c.constraint for c in cues if c.constraint is not None]
    covered = {r.id for r in truth for c in structured if same_rule(c, r.constraint, world)}
    strangers = [o for o in others if o.name != member.name]
    wrong = sum(1 for c in structured if _misleading(c, member, strangers, scenario, world))
    wrong += sum(1 for c in cues if c.constraint is None)
    share = len(covered) / len(truth) if truth else 1.0
    if truth and share == 1.0 and wrong == 0:
        return 3
    if not truth and wrong == 0:
        return 3
    if share >= 0.5 and wrong <= 1:
        return 2
    if covered or (not truth and wrong <= 2):
        return 1
    return 0
