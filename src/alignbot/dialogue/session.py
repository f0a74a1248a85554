"""The AlignBot loop over the store: plan -> feedback -> reminder -> re-plan -> approve.

``Assistant`` is the one service the CLI, the demo, the benchmark and the web app share. Each
call records its turn in the store; an approved plan becomes a case, and the priorities of the
cases a plan was built from go up when it is approved and down when it is corrected.
"""

from __future__ import annotations

import functools
import logging
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path

from alignbot.cues.base import CUE_GENERATORS, CueGenerator, CueRequest, with_member_rules
from alignbot.errors import InputError, RuleOverrideNeeded, SafetyError
from alignbot.inputs import LIMITS, clean_text, identifier
from alignbot.memory.store import Store, new_id
from alignbot.planning.base import PLANNERS, Attempt, NoteSource, Planner, PlanRequest
from alignbot.reminders.base import INTERPRETERS, ReminderInterpreter
from alignbot.reminders.supersede import held_back, superseded_by
from alignbot.retrieval.config import RetrievalConfig
from alignbot.retrieval.index import CaseIndex
from alignbot.retrieval.retriever import CaseRetriever
from alignbot.safety.household import ApprovalCheck, HouseholdSafety, followed
from alignbot.safety.reminders import refused
from alignbot.safety.rules import rulebook
from alignbot.types import (
    Action,
    Case,
    Cue,
    Dialogue,
    PlanResult,
    Reminder,
    ReminderKind,
    ReminderSafety,
    RetrievedCase,
    Scene,
    Turn,
    TurnRole,
)

logger = logging.getLogger(__name__)


@dataclass
class AssistantConfig:
    cues: str = "memory"
    planner: str = "symbolic"
    interpreter: str = "offline"
    retrieval: RetrievalConfig = field(default_factory=RetrievalConfig)
    use_cases: bool = True
    use_cues: bool = True
    backend_options: dict[str, dict[str, object]] = field(default_factory=dict)


@dataclass
class Turnout:
    """What one planning turn produced."""

    dialogue: Dialogue
    result: PlanResult
    reminder: Reminder | None = None


class Assistant:
    def __init__(self, store: Store, config: AssistantConfig | None = None) -> None:
        self.store = store
        self.config = config or AssistantConfig()
        opts = self.config.backend_options
        cue_name = self.config.cues if self.config.use_cues else "none"
        cue_options = dict(opts.get("cues", {}))
        if cue_name == "memory":  # name embeddings are kept with the household's data
            cue_options.setdefault("cache_dir", store.home / "cache")
        self.cue_generator: CueGenerator = CUE_GENERATORS.create(cue_name, **cue_options)
        self.planner: Planner = PLANNERS.create(self.config.planner, **opts.get("planner", {}))
        self.interpreter: ReminderInterpreter = INTERPRETERS.create(
            self.config.interpreter, **opts.get("interpreter", {})
        )
        self.retriever = CaseRetriever(self.config.retrieval)
        self.safety = HouseholdSafety(store)
        self._index: CaseIndex | None = None
        self._index_revision: int | None = None

    # --- reminders -------------------------------------------------------------------------
    def remind(
        self,
        user: str,
        text: str,
        *,
        task: str | None = None,
        scene: Scene | None = None,
        kind: ReminderKind | None = None,
        turn_id: str | None = None,
        shared: bool = False,
    ) -> Reminder:
        """Interpret and store a reminder; its first reading (``readings_of`` gives them all)."""
        return self.remind_readings(
            user, text, task=task, scene=scene, kind=kind, turn_id=turn_id, shared=shared
        )[0]

    def remind_readings(
        self,
        user: str,
        text: str,
        *,
        task: str | None = None,
        scene: Scene | None = None,
        kind: ReminderKind | None = None,
        turn_id: str | None = None,
        shared: bool = False,
    ) -> list[Reminder]:
        """Interpret and store a reminder, one row per constraint the sentence gives.

        A reading the interpreter is unsure of is stored unconfirmed (not enforced) until
        ``confirm``; a confirmed one supersedes the earlier reminders it contradicts.
        """
        # the stored member's own spelling: "BOB" is bob, and the cue says "Bob", not "BOB"
        user = self.store.user_name(identifier(user, "the user name"))
        text = _required(text, "reminder text", LIMITS.max_reminder_chars)
        if task is not None:
            task = _required(task, "task", LIMITS.max_task_chars)
        interpretation = self.interpreter.interpret(
            text, user=user, task=task, scene=scene, people=self._household_names(user)
        )
        threshold = float(getattr(self.interpreter, "threshold", 0.0))
        with self.store.transaction():  # every reading of the sentence, or none of them
            stored: list[Reminder] = []
            for reading in interpretation.every():
                sure = reading.constraint is None or reading.confidence >= threshold
                reminder = Reminder(
                    id=new_id("r"),
                    user=user,
                    text=text,
                    kind=kind or reading.kind,
                    cue=reading.cue or text,
                    constraint=reading.constraint,
                    task=task,
                    turn_id=turn_id,
                    shared=shared,
                    confidence=round(reading.confidence, 4),
                    confirmed=sure,
                    part_of=stored[0].id if stored else None,
                )
                siblings = {
                    r.id for r in stored
                }  # readings of one sentence never replace each other
                existing = [
                    r
                    for r in self.store.reminders(user, include_shared=False)
                    if r.id not in siblings
                ]
                reminder = self.safety.review(reminder, scene)  # alignbot.safety: flags overrides
                self.store.add_reminder(reminder)
                if sure:
                    self._supersede(reminder, existing)
                stored.append(reminder)
            return stored

    def _household_names(self, user: str) -> list[str]:
        """The names of ``user``'s household's members (``user`` among them)."""
        member = self.store.member(user)
        if member is None:
            return []
        return [m.name for m in self.store.members(member.household)]

    def readings_of(self, reminder: Reminder) -> list[Reminder]:
        """Every reading stored from the sentence ``reminder`` was read from, first first."""
        first_id = reminder.part_of or reminder.id
        first = self.store.reminder(first_id) or reminder
        others = self.store.reminders(first.user, include_shared=False, active_only=False)
        return [first, *[r for r in others if r.part_of == first_id]]

    def confirm(self, reminders: Sequence[Reminder], yes: bool = True) -> list[Reminder]:
        """The member's answer to "Did I get that right?": yes enforces the readings, no keeps
        them stored but not enforced."""
        updated = []
        for reminder in reminders:
            existing = self.store.reminders(reminder.user, include_shared=False)
            saved = self.store.update_reminder(reminder.model_copy(update={"confirmed": yes}))
            if yes and not reminder.confirmed:
                self._supersede(saved, [r for r in existing if r.id != saved.id])
            updated.append(saved)
        return updated

    def replan(self, dialogue_id: str) -> Turnout:
        """Plan an open dialogue again with what the store holds now (e.g. after the member
        confirmed a reading), recording the new plan as the robot's next turn."""
        dialogue = self._open_dialogue(dialogue_id)
        image = self.store.image_path(dialogue.image_hash) if dialogue.image_hash else None
        cases = self.retrieve(dialogue.user, dialogue.task)
        result = self._plan(
            dialogue.user,
            dialogue.task,
            dialogue.scene,
            image,
            cases,
            previous=self._attempts(dialogue.id),
        )
        with self.store.transaction():
            self._open_dialogue(dialogue.id)
            self._record_plan(dialogue.id, result)
        return Turnout(dialogue=self.store.dialogue(dialogue.id) or dialogue, result=result)

    def _supersede(self, reminder: Reminder, existing: Sequence[Reminder]) -> None:
        for old_id in superseded_by(reminder, existing):
            self.store.supersede(old_id, reminder.id)
        self._hold_sticky(reminder, existing)

    # --- safety: sticky wishes, approval --------------------------------------------------
    def _hold_sticky(self, reminder: Reminder, existing: Sequence[Reminder]) -> None:
        """Note the health or safety wishes ``reminder`` would replace but may not silently."""
        kept = held_back(reminder, existing)
        if kept:
            safety = reminder.safety or ReminderSafety()
            noted = reminder.model_copy(update={"safety": safety.model_copy(update={"kept": kept})})
            self.store.update_reminder(noted)
            reminder.safety = noted.safety  # the caller's copy shows it too

    def _approval_check(self, dialogue: Dialogue, plan: Sequence[Action]) -> ApprovalCheck:
        cues, _ = self.cues_for(dialogue.user, dialogue.task, dialogue.scene)
        return self.safety.check_approval(
            plan,
            user=dialogue.user,
            task=dialogue.task,
            scene=dialogue.scene,
            constraints=[c.constraint for c in cues if c.constraint],
        )

    def _refused_wishes(self, user: str, turns: Sequence[Turn]) -> list[str]:
        """Why the member's feedback in this dialogue was refused, where what it asked for is
        left undone (not where only a safety step it wanted skipped was kept: a stove still
        switched off leaves the task done)."""
        ids = {t.id for t in turns if t.role == TurnRole.USER}
        reasons = []
        for reminder in self.store.reminders(user, include_shared=False):
            if reminder.turn_id not in ids or reminder.safety is None or not refused(reminder):
                continue
            rules = [rulebook().rule(r) for r in reminder.safety.rules]
            if (not rules or not all(r.repair for r in rules)) and reminder.safety.reason:
                reasons.append(reminder.safety.reason)
        return reasons

    def _unsure_feedback(self, user: str, turns: Sequence[Turn]) -> list[Reminder]:
        """Readings of the member's feedback in this dialogue still waiting for a yes, unless a
        later feedback was read surely about the same thing (said again in other words): the
        plan was made without them, so approving it may not be what the member meant."""
        order = {t.id: t.index for t in turns if t.role == TurnRole.USER and t.text}
        mine = [r for r in self.store.reminders(user, include_shared=False) if r.turn_id in order]
        sure = [r for r in mine if r.confirmed and r.constraint is not None]

        def restated(r: Reminder) -> bool:
            assert r.constraint is not None and r.turn_id is not None
            words = set(r.constraint.subject.lower().split())
            return any(
                order[s.turn_id or ""] > order[r.turn_id]
                and words & set((s.constraint.subject if s.constraint else "").lower().split())
                for s in sure
            )

        return [  # a reading the safety review refused is answered by _refused_wishes
            r
            for r in mine
            if not r.confirmed and r.constraint is not None and not refused(r) and not restated(r)
        ]

    def confirm_relabel(self, reminder_id: str) -> Reminder:
        """An annotator confirms a reminder that calls a known hazard safe: it is followed from
        now on and replaces the identities it contradicts."""
        reminder = self.store.reminder(reminder_id)
        if reminder is None:
            raise InputError(f"no reminder {reminder_id!r}; see `alignbot reminders`")
        if reminder.safety is None or "relabel" not in reminder.safety.flags:
            return reminder
        flags = [f for f in reminder.safety.flags if f != "relabel"]
        cleared = reminder.safety.model_copy(update={"flags": flags, "reason": None})
        saved = self.store.update_reminder(reminder.model_copy(update={"safety": cleared}))
        existing = [r for r in self.store.reminders(saved.user, include_shared=False)]
        for old_id in superseded_by(
            saved, [r for r in existing if r.id != saved.id], confirmed=True
        ):
            self.store.supersede(old_id, saved.id)
        return self.store.reminder(saved.id) or saved

    def replace_kept(self, reminder_id: str) -> list[str]:
        """The member confirms: ``reminder_id`` replaces the sticky wishes it was held back
        from (an allergy, a diet, their own safety rule). The ids replaced."""
        reminder = self.store.reminder(reminder_id)
        if reminder is None:
            raise InputError(f"no reminder {reminder_id!r}; see `alignbot reminders`")
        kept = list(reminder.safety.kept) if reminder.safety else []
        for old_id in kept:
            old = self.store.reminder(old_id)
            if old is not None and old.active:
                self.store.supersede(old_id, reminder.id)
        if kept and reminder.safety is not None:
            cleared = reminder.safety.model_copy(update={"kept": []})
            self.store.update_reminder(reminder.model_copy(update={"safety": cleared}))
        return kept

    # --- planning --------------------------------------------------------------------------
    def plan(self, user: str, task: str, scene: Scene | None, image: Path | None = None) -> Turnout:
        user = identifier(user, "the user name")
        task = _required(task, "task", LIMITS.max_task_chars)
        cases = self.retrieve(user, task)
        result = self._plan(user, task, scene, image, cases, previous=[])
        if not result.plan and result.error and (scene is None or not scene.objects):
            # nothing to plan from (no scene, or one without objects): an input error, and
            # no dialogue is opened for it
            raise InputError(result.error)
        with self.store.transaction():  # a dialogue never exists without its first plan
            dialogue = self.store.start_dialogue(user, task, scene, image)
            self.store.set_dialogue_cases(dialogue.id, [c.case.id for c in cases])
            self._record_plan(dialogue.id, result)
        return Turnout(dialogue=self.store.dialogue(dialogue.id) or dialogue, result=result)

    def propose(
        self, user: str, task: str, scene: Scene | None, image: Path | None = None
    ) -> PlanResult:
        """A first plan without recording anything (what evaluations judge)."""
        return self._plan(user, task, scene, image, self.retrieve(user, task), previous=[])

    def feedback(self, dialogue_id: str, text: str) -> Turnout:
        """The member corrects the last plan: store the reminder, lower the cases, re-plan.

        The dialogue's state is checked inside each write transaction, so feedback racing an
        approval (another process, another web worker) gets "already approved", never a
        second plan in a closed dialogue.
        """
        self._open_dialogue(dialogue_id)  # a cheap early answer; checked again below
        text = _required(text, "feedback", LIMITS.max_reminder_chars)
        with self.store.transaction():  # the turn, its reminder and the case statistics
            dialogue = self._open_dialogue(dialogue_id)
            turn = self.store.add_turn(dialogue.id, TurnRole.USER, text=text, approved=False)
            reminder = self.remind(
                dialogue.user, text, task=dialogue.task, scene=dialogue.scene, turn_id=turn.id
            )
            self._update_cases(dialogue, success=False)
        image = self.store.image_path(dialogue.image_hash) if dialogue.image_hash else None
        cases = self.retrieve(dialogue.user, dialogue.task)
        result = self._plan(
            dialogue.user,
            dialogue.task,
            dialogue.scene,
            image,
            cases,
            previous=self._attempts(dialogue.id),
        )
        with self.store.transaction():  # closed meanwhile (abandoned): the plan is not kept
            self._open_dialogue(dialogue.id)
            self.store.set_dialogue_cases(dialogue.id, [c.case.id for c in cases])
            self._record_plan(dialogue.id, result)
        return Turnout(
            dialogue=self.store.dialogue(dialogue.id) or dialogue, result=result, reminder=reminder
        )

    def _approved_case(self, dialogue_id: str) -> Case | None:
        """The case of an approved dialogue (approving twice answers it); None while open."""
        done = self.store.dialogue(dialogue_id)
        if done is None or done.status != "approved":
            return None
        case = self.store.case(_case_id(done.id))
        if case is None:  # approved anyway, or approved on import: there is nothing to redo
            raise InputError(
                f"dialogue {dialogue_id} is already approved: plan again for a new one"
            )
        return case

    def approve(
        self, dialogue_id: str, *, anyway: bool = False, shared: bool = False
    ) -> Case | None:
        """The member accepts the last plan: it becomes a case; the cases used go up.

        A plan that breaks a household safety rule is refused (``SafetyError``). One that
        breaks the member's own rule needs ``anyway`` and is then never kept as a case.
        Everything approval writes is one transaction, and approving an approved dialogue
        again answers with the case it made (the case id is derived from the dialogue's).
        """
        case = self._approved_case(dialogue_id)
        if case is not None:
            return case
        dialogue = self._open_dialogue(dialogue_id)
        turns = self.store.turns(dialogue.id)
        plan = self._last_plan(dialogue.id)
        if not plan:
            raise InputError(f"dialogue {dialogue_id} has no plan to approve; plan again first")
        if turns[-1].role != TurnRole.ROBOT:
            again = self._approved_case(dialogue_id)  # another approval got here first
            if again is not None:
                return again
            raise InputError(
                f"dialogue {dialogue_id} is being planned again after feedback: "
                "look at the new plan, then approve it"
            )
        broken = self._approval_check(dialogue, plan)
        if broken.safety:
            raise SafetyError(f"cannot approve this plan: {broken.safety[0]}")
        if broken.member and not anyway:
            raise RuleOverrideNeeded(
                f"this plan breaks your rule ({broken.member[0]}): give feedback, or approve "
                "--anyway to accept it (it will not be kept as a case)"
            )
        undone = _refused_in(turns) + self._refused_wishes(dialogue.user, turns)
        if undone and not anyway:  # the member asked for something this plan does not do
            raise RuleOverrideNeeded(
                f"this plan does not do all you asked ({undone[0].rstrip('.')}): approve "
                "--anyway to accept it as it is"
            )
        unsure = self._unsure_feedback(dialogue.user, turns)
        if unsure and not anyway:  # the last feedback was not applied: ask before taking it
            raise RuleOverrideNeeded(
                f'I was not sure what your last feedback meant ("{unsure[0].cue}"), so this '
                f"plan leaves it out: confirm it (`alignbot confirm {unsure[0].id}`), say it "
                "another way, or approve --anyway to accept the plan as it is"
            )
        case = self.retriever.new_case(
            _case_id(dialogue.id),
            dialogue.user,
            dialogue.task,
            plan,
            scene=dialogue.scene.scene if dialogue.scene else None,
            shared=shared,  # retrieved for the household's other members (--scope household)
        )
        with self.store.transaction():  # a kill midway leaves all of it or none of it
            # the state again, under the write lock: another writer may have got here first
            current = self.store.dialogue(dialogue.id)
            if current is not None and current.status == "approved":
                return self.store.case(case.id)
            self._open_dialogue(dialogue.id)
            if self.store.turns(dialogue.id)[-1].id != turns[-1].id:
                raise InputError(
                    f"dialogue {dialogue_id} changed while approving (new feedback): "
                    "look at the new plan, then approve it"
                )
            if broken.member:  # accepted against the member's own rule: nothing to learn
                self.store.add_turn(
                    dialogue.id, TurnRole.USER, text="approved anyway", approved=True
                )
                self.store.close_dialogue(dialogue.id, "approved", plan)
                return None
            self.store.add_turn(dialogue.id, TurnRole.USER, text="approved", approved=True)
            self._update_cases(dialogue, success=True)
            revision = self.store.case_revision()
            self.store.add_case(case)
            self.store.close_dialogue(dialogue.id, "approved", plan)
        if self._index is not None and self._index_revision == revision:
            self._index.add(case)  # keep the live index in step instead of rebuilding it
            self._index_revision = self.store.case_revision()
        self._warm_index(dialogue.task)
        return case

    def settle_unplannable(self, turnout: Turnout) -> bool:
        """Whether a plan was made. A request that was read but cannot be done (no steps, an
        ``error``) closes its dialogue as abandoned at once, so that it never becomes the open
        one `approve` or `feedback` picks (docs/formats.md); the CLI and the web app alike."""
        if turnout.result.plan or not turnout.result.error:
            return True
        self.abandon(turnout.dialogue.id)
        return False

    def abandon(self, dialogue_id: str) -> None:
        with self.store.transaction():
            dialogue = self._open_dialogue(dialogue_id)
            self.store.close_dialogue(dialogue.id, "abandoned", self._last_plan(dialogue.id))

    # --- internals -------------------------------------------------------------------------
    @functools.cached_property
    def _member_rules(self) -> CueGenerator:
        """The member's stored rules, grounded by the memory adapter, kept under any cue model."""
        return CUE_GENERATORS.create("memory", cache_dir=self.store.home / "cache")

    def cues_for(
        self, user: str, task: str, scene: Scene | None, image: Path | None = None
    ) -> tuple[list[Cue], list[Reminder]]:
        """The member's cues for this task and observation, and the reminders they came from."""
        # reminders the safety review refused are kept, never followed
        reminders = followed(self.store.reminders(user, include_shared=True))
        request = CueRequest(user=user, task=task, scene=scene, image=image, reminders=reminders)
        cues = self.cue_generator.generate(request)
        if self.cue_generator.name not in ("memory", "none"):  # "none": the no-cue ablation
            cues = with_member_rules(cues, self._member_rules.generate(request))
        return cues, reminders

    def _plan(
        self,
        user: str,
        task: str,
        scene: Scene | None,
        image: Path | None,
        cases: list[RetrievedCase],
        previous: list[Attempt],
    ) -> PlanResult:
        cues, reminders = self.cues_for(user, task, scene, image)
        use = self.config.use_cues
        unstructured = [r for r in reminders if r.constraint is None] if use else []
        request = PlanRequest(
            user=user,
            task=task,
            scene=scene,
            image=image,
            cues=cues,
            cases=cases,
            previous=previous,
            notes=[r.text for r in unstructured],
            note_sources=[
                NoteSource(author=r.user, kind=r.kind.value, shared=r.shared) for r in unstructured
            ],
            known_hazards=[
                *self.safety.known_hazards(user),
                *self.safety.health_notes(
                    user, scene, task
                ),  # refused to hand over (alignbot.safety)
            ],
            children=self.safety.children(user),
        )
        return self.planner.plan(request)

    def retrieve(self, user: str, task: str) -> list[RetrievedCase]:
        """The retrieved cases for this member and task (the retriever applies the scope)."""
        if not self.config.use_cases:
            return []
        members = None
        if self.retriever.config.scope == "household":  # shared cases of this household only
            member = self.store.member(user)
            household = member.household if member else "default"
            members = {m.name for m in self.store.members(household)}
        return self.retriever.retrieve(task, user, self.case_index(), members=members)

    def case_index(self) -> CaseIndex:
        """One index over every member's cases, rebuilt only when another process wrote."""
        revision = self.store.case_revision()
        if self._index is None or revision != self._index_revision:
            cases = self.store.cases(None)
            self._index = self.retriever.build_index(cases, self.store.home / "cache")
            self._index_revision = revision
        return self._index

    def _warm_index(self, task: str) -> None:
        """Refit TF-IDF now if the new case needs it, so the fit kept in the data home spares
        the next ``plan`` (often a new process) the refit and the scikit-learn import."""
        if self.config.use_cases:
            self.case_index().texts.similarities(task)

    def _update_cases(self, dialogue: Dialogue, success: bool) -> None:
        used = [case for cid in dialogue.case_ids if (case := self.store.case(cid)) is not None]
        if used:
            updates = self.retriever.updates_for(used, success)
            before = self.store.case_revision()
            self.store.update_case_stats(updates)
            # another writer (process, web worker) changed cases since this index was built:
            # rebuild it on next use instead of patching a copy that lacks their cases
            if self._index is not None and self._index_revision == before:
                self._index.apply_updates(updates)
                self._index_revision = self.store.case_revision()
            else:
                self._index = None

    def _record_plan(self, dialogue_id: str, result: PlanResult) -> None:
        text = result.error or ("" if result.valid else "; ".join(map(str, result.violations)))
        self.store.add_turn(
            dialogue_id,
            TurnRole.ROBOT,
            text=text,
            plan=result.plan,
            cues=result.cues,
            refused=result.safety.refused,
        )

    def _attempts(self, dialogue_id: str) -> list[Attempt]:
        attempts: list[Attempt] = []
        last_plan = None
        for turn in self.store.turns(dialogue_id):
            if turn.role == TurnRole.ROBOT:
                last_plan = turn.plan
            elif last_plan is not None and turn.text:
                attempts.append(Attempt(plan=last_plan, feedback=turn.text))
        return attempts

    def _last_plan(self, dialogue_id: str) -> list[Action]:
        plans = [t.plan for t in self.store.turns(dialogue_id) if t.role == TurnRole.ROBOT]
        return plans[-1] if plans else []

    def _open_dialogue(self, dialogue_id: str) -> Dialogue:
        dialogue = self.store.dialogue(dialogue_id)
        if dialogue is None:
            raise InputError(f"no dialogue {dialogue_id!r}; see `alignbot history`")
        if dialogue.status != "open":
            raise InputError(f"dialogue {dialogue_id} is already {dialogue.status}")
        return dialogue


def _case_id(dialogue_id: str) -> str:
    """The case an approved dialogue makes: one per dialogue, so approval is idempotent."""
    return "c-" + dialogue_id.split("-", 1)[-1]


def _required(value: str, name: str, max_chars: int) -> str:
    """The text cleaned of terminal escapes, non-empty and within its limit (alignbot.inputs)."""
    return clean_text(value, name, max_chars)


def _refused_in(turns: Sequence[Turn]) -> list[str]:
    """What the safety layer would not do in the dialogue's last plan."""
    plans = [t for t in turns if t.role == TurnRole.ROBOT]
    return [r.reason for r in plans[-1].refused] if plans else []


def members_dialogue(store: Store, user: str, dialogue_id: str | None) -> Dialogue:
    """``dialogue_id`` if it is ``user``'s own (else their latest open one): one member can
    never write feedback or an approval into another member's memory."""
    if dialogue_id is None:
        return latest_dialogue(store, user)
    dialogue = store.dialogue(dialogue_id)
    if dialogue is None or dialogue.user != user:  # the same answer: ids are not disclosed
        raise InputError(f"{user} has no dialogue {dialogue_id!r}; see `alignbot history`")
    return dialogue


def latest_dialogue(store: Store, user: str) -> Dialogue:
    """The member's most recent dialogue. Never an older open one behind it: after a request
    that was refused or given up, "approve" must not accept an earlier plan the member has
    moved on from. An approved one is returned, so that approving twice answers the same case."""
    found = store.dialogues(user, limit=1)
    if not found:
        raise InputError(
            f"{user} has no open dialogue; run `alignbot plan --user {user} ...` first"
        )
    dialogue = found[0]
    if dialogue.status == "abandoned":
        task = dialogue.task if len(dialogue.task) <= 60 else dialogue.task[:57] + "..."
        raise InputError(
            f'{user}\'s latest request ("{task}") was not planned or was '
            "given up: plan again, or pass --dialogue ID for an earlier one (`alignbot history`)"
        )
    return dialogue


__all__: Sequence[str] = (
    "Assistant",
    "AssistantConfig",
    "Turnout",
    "latest_dialogue",
    "members_dialogue",
)
