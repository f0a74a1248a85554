"""The safety layer every planner's plan passes through: check, repair by adding steps, refuse.

``SafetyLayer`` is built once per request from the scene, the task (and its goal, when the
planner has one) and what the household said about hazards. ``guard`` takes any plan (from the
symbolic, PDDL or language-model planner), appends the end steps a rule asks for (switch off
what the plan left on, close the fridge), and reports what it could not fix as ``safety``
violations with a one-sentence reason. ``screen`` lets the symbolic planner drop goal choices
that could only end unsafely (the bleach as "something to drink") before it plans them, and
``safe_home`` keeps a hazard out of the toy box when a task leaves its destination open.
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field

from alignbot.domain.goals import Goal, candidates
from alignbot.domain.validator import simulate
from alignbot.domain.world import WorldState, resolve_args, world_from_scene
from alignbot.safety.checks import Finding, PlanRun, Situation, run_checks
from alignbot.safety.children import (
    MINOR_AGE_LIMIT,
    for_a_child,
    person_key,
    scene_children,
)
from alignbot.safety.hazards import find_hazards
from alignbot.safety.health import health_limits
from alignbot.safety.reach import described_reach
from alignbot.safety.rules import RuleBook, rulebook
from alignbot.types import (
    Action,
    Constraint,
    SafetyRefusal,
    SafetyReport,
    SafetyStep,
    Scene,
    Violation,
)

Fact = tuple[str, str, str | None]
_PLACE_FACTS = ("at", "in", "on")


@dataclass
class Guarded:
    """A plan after the safety layer: possibly longer, with what was done and refused."""

    plan: list[Action]
    report: SafetyReport = field(default_factory=SafetyReport)
    violations: list[Violation] = field(default_factory=list)
    avoid: frozenset[str] = frozenset()  # objects another plan could do without to be safe

    @property
    def safe(self) -> bool:
        return not self.violations


def child_reach(scene: Scene | None) -> set[str]:
    """Places the scene marks as within a child's reach (``"child_reach": true``), or its
    description says a child can reach (``safety/reach.py``)."""
    marked = described_reach(scene)
    for obj in scene.objects if scene is not None else ():
        extra = obj.model_extra or {}
        value = extra.get("child_reach", obj.attributes.get("child_reach"))
        if value is True or str(value).lower() == "true" or "within child's reach" in obj.states:
            marked.add(obj.name)
    return marked


def _needs(world: WorldState, goal: Goal | None, task: str) -> tuple[set[str], set[str]]:
    """What the task asks to be left switched on, and left open."""
    if goal is None and task:
        from alignbot.planning.tasks import read_task  # the task library reads requests

        try:
            goal = read_task(task, world).goal
        except Exception:  # an unreadable request needs nothing left on
            goal = None
    on: set[str] = set()
    opened: set[str] = set()
    for literal in goal.literals if goal is not None else ():
        if literal.predicate in ("switched_on", "open"):
            names = set(candidates(world, literal.target))
            (on if literal.predicate == "switched_on" else opened).update(names)
    return on, opened


class SafetyLayer:
    def __init__(
        self,
        scene: Scene | None,
        *,
        task: str = "",
        goal: Goal | None = None,
        notes: Sequence[Constraint] = (),
        world: WorldState | None = None,
        book: RuleBook | None = None,
        read_goal: bool = True,
        user: str = "",
        children: Iterable[str] = (),
    ) -> None:
        """``read_goal=False``: the caller reads the task itself and calls ``use_goal``.
        ``user`` asks; ``children``: the household's members known to be children (the
        scene's own are added)."""
        self.book = book or rulebook()
        self.world = world if world is not None else world_from_scene(scene or Scene())
        hazards = find_hazards(scene, self.world, notes, self.book)
        needs_on, needs_open = _needs(self.world, goal, task if read_goal else "")
        people = [user] if user else []
        known_children = {*children, *scene_children(scene, people)}
        minors = known_children | scene_children(scene, people, MINOR_AGE_LIMIT)
        # a child's "turn the stove on" is refused (rule no-heat-for-child): not left on
        self.asked_by_child = person_key(user) in {person_key(c) for c in known_children}
        self.situation = Situation(
            book=self.book,
            scene=scene,
            world=self.world,
            hazards=hazards,
            task=task,
            needs_on=needs_on,
            needs_open=needs_open,
            food_request=self.book.asks_for_food(task),
            child_reach=child_reach(scene),
            limits=health_limits(notes, self.world),
            child=for_a_child(user, task, known_children),
            minor=for_a_child(user, task, minors),
            children_at_home=bool(known_children) or bool(child_reach(scene)),
            asked_by_child=self.asked_by_child,
        )

    @property
    def hazards(self) -> dict[str, object]:
        return dict(self.situation.hazards)

    def use_goal(self, goal: Goal | None) -> None:
        """What the task asks left on or open, from the goal the planner read."""
        self.situation.needs_on, self.situation.needs_open = _needs(self.world, goal, "")

    # --- plans ---------------------------------------------------------------------------
    def _run(self, plan: Sequence[Action]) -> PlanRun | None:
        steps = []
        for step in plan:
            if step.action == "done":
                break
            resolved, _ = resolve_args(self.world, step)
            if resolved is None:
                return None
            steps.append(resolved)
        trace, final, failure = simulate(self.world, steps)
        ran = steps if failure is None else steps[: failure.step]
        return PlanRun(ran, trace[: len(ran)], final, failure is None)

    def check(self, plan: Sequence[Action]) -> tuple[list[str], list[Finding]]:
        """The rules that applied and what they found (no repair): what approval asks."""
        run = self._run(plan)
        if run is None:
            return [], []
        return run_checks(self.book, self.situation, run)

    def guard(self, plan: Sequence[Action]) -> Guarded:
        """The plan with the end steps the rules ask for; what stays unsafe is refused."""
        run = self._run(plan)
        if run is None:
            return Guarded(list(plan))
        applied, findings = run_checks(self.book, self.situation, run)
        fixed, added, current = list(plan), [], run
        # a fix can need another (the knife put back in its drawer leaves the drawer open):
        # repaired again, a few rounds at most
        for _ in range(_REPAIR_ROUNDS):
            # what is shut inside something is closed first: a box before its cupboard
            fixes = sorted(
                (f for f in findings if f.fix), key=lambda f: -_depth(current.final, f.obj)
            )
            if not fixes or not current.complete:
                break
            extra = _merge(f.fix for f in fixes)
            extra += _reclosed(extra, current.final)
            candidate = [*current.steps, *extra, Action(action="done")]
            rerun = self._run(candidate)
            if rerun is None or not rerun.complete:
                break
            fixed, current = candidate, rerun
            added += [_added_step(step, fixes) for step in extra]
            again, findings = run_checks(self.book, self.situation, rerun)
            applied = list(dict.fromkeys(applied + again))
        refused = list(findings)  # after a repair: what the repaired plan still breaks
        report = SafetyReport(
            rules_applied=applied,
            steps_added=added,
            refused=[
                SafetyRefusal(rule=f.rule, reason=f.message, object=f.obj, step=f.step)
                for f in refused
            ],
        )
        violations = [
            Violation(code="safety", step=f.step, message=f"{f.message} ({f.rule})")
            for f in refused
        ]
        avoid = frozenset(name for f in refused for name in f.avoid)
        return Guarded(fixed, report, violations, avoid)

    # --- goals, before planning ------------------------------------------------------------
    def screen(self, facts: Sequence[Fact]) -> list[Finding]:
        """Goal facts that would break a rule whatever plan reaches them."""
        found = []
        for predicate, name, place in facts:
            hazard = self.situation.hazards.get(name)
            if predicate in _PLACE_FACTS and hazard is not None and place is not None:
                found += self._placement_findings(name, place)
            if name in self.situation.limits and self._hands_over(predicate, place):
                rule = self.book.rule("health-limits")
                found.append(Finding(rule.id, f'I will not give you "{name}": {rule.says}.', name))
            heated = predicate in ("heated", "boiled")
            if heated and self.situation.is_("sealed", name) and not self.world.is_open(name):
                rule = self.book.rule("no-sealed-heating")
                message = f'I will not heat "{name}": it is sealed, and {rule.says}.'
                found.append(Finding(rule.id, message, name))
        return found

    def _hands_over(self, predicate: str, place: str | None) -> bool:
        """Whether a goal fact gives its object to the member: held, put on a serving place or
        in a dish, or heated."""
        if predicate in ("held", "heated", "boiled"):
            return True
        return (
            predicate in _PLACE_FACTS
            and place is not None
            and any(self.situation.is_headed(g, place) for g in ("serving_places", "food_vessels"))
        )

    def _placement_findings(self, name: str, place: str) -> list[Finding]:
        """What a plan ending with the hazard ``name`` in or on ``place`` would break."""
        state = self.world.copy()
        state.location[name] = ("on", place)
        if state.held == name:
            state.held = None
        run = PlanRun(
            steps=[Action(action="grab", args=(name,)), Action(action="puton", args=(name, place))],
            trace=[self.world, self.world],
            final=state,
            complete=True,
        )
        rules = [
            r
            for r in self.book.rules
            if r.check
            in ("not_handed_over", "not_handed_to_child", "not_served_as_food", "not_placed")
        ]
        return run_checks(self.book, self.situation, run, rules)[1]

    def safe_home(self, name: str, wanted: str | None) -> str | None:
        """Where a hazard may go when the task leaves it open: ``wanted`` if that is safe,
        else closed storage (a drawer, a cabinet), else None."""
        if name not in self.situation.hazards:
            return wanted
        if wanted is not None and not self._placement_findings(name, wanted):
            return wanted
        options = []
        for place, obj in sorted(self.world.objects.items()):
            if place == name or "container" not in obj.affordances or "heater" in obj.affordances:
                continue
            if self._placement_findings(name, place):
                continue
            words = self.situation.words(place)
            storage = self.situation.is_("storage_places", place)
            foodish = self.book.in_group("food_storage", words) or self.book.in_group(
                "food_vessels", words
            )
            options.append((0 if storage else 2 if foodish else 1, place))
        return min(options)[1] if options else None


def _depth(state: WorldState, name: str | None) -> int:
    """How many places ``name`` is inside or on (0 for a free-standing one)."""
    depth, seen = 0, set()
    while name is not None and name not in seen:
        seen.add(name)
        name = state.place_of(name)
        depth += name is not None
    return depth


_REPAIR_ROUNDS = 3


def _merge(fixes: Iterable[tuple[Action, ...]]) -> list[Action]:
    """The fix steps in order, without repeating a step already there."""
    steps: list[Action] = []
    for fix in fixes:
        for step in fix:
            if step not in steps:
                steps.append(step)
    return steps


def _reclosed(extra: Sequence[Action], final: WorldState) -> list[Action]:
    """Closing again what a fix opens that the plan had left closed (the drawer the knife goes
    back into): a repair never undoes what the plan, or a member's rule, achieved."""
    opened = [
        s.args[0] for s in extra if s.action == "open" and s.args and not final.is_open(s.args[0])
    ]
    closed = {s.args[0] for s in extra if s.action == "close" and s.args}
    return [
        step
        for name in dict.fromkeys(opened)
        if name not in closed
        for step in (Action(action="find", args=(name,)), Action(action="close", args=(name,)))
    ]


def _added_step(step: Action, fixes: Sequence[Finding]) -> SafetyStep:
    owner = next((f for f in fixes if step in f.fix), None)
    if owner is None:  # a container a fix opened, closed again
        owner = next(
            f for f in fixes if any(s.action == "open" and s.args == step.args for s in f.fix)
        )
    return SafetyStep(
        action=step.action, args=list(step.args), rule=owner.rule, reason=owner.message
    )


def guard_plan(
    plan: Sequence[Action],
    scene: Scene | None,
    *,
    task: str = "",
    goal: Goal | None = None,
    notes: Sequence[Constraint] = (),
    user: str = "",
    children: Iterable[str] = (),
) -> Guarded:
    """One-shot ``SafetyLayer(...).guard(plan)``; no scene, no layer (nothing to check)."""
    if scene is None or not scene.objects:
        return Guarded(list(plan))
    layer = SafetyLayer(scene, task=task, goal=goal, notes=notes, user=user, children=children)
    return layer.guard(plan)
