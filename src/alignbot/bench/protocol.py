"""The benchmark protocol of the paper's section V on the simulated household.

1. Training: every member uses the real dialogue loop (plan -> review -> feedback -> re-plan ->
   approve) over the training scenarios; their reminders and approved plans fill the store.
   Along the way a learning curve is measured: AlignBot's first-plan success on a fixed sample
   of evaluation requests against the number of reminders seen.
2. Evaluation: tasks x 5 scenarios x members x 2 repetitions (600 with the built-in suite), the
   first plan of each method judged with no feedback (success = executes, reaches the goal, and
   the member has nothing to correct). The second repetition uses another phrasing of the task.
3. Cue quality: the cues of each cue-giving method on two scenarios per task, rated 0-3.
"""

from __future__ import annotations

import random
import shutil
import time
from collections import Counter, defaultdict
from collections.abc import Callable, Iterator, Sequence
from contextlib import contextmanager
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from alignbot.bench.methods import METHODS, MethodContext, feedback_texts, raw_cues
from alignbot.bench.rating import rate, same_rule
from alignbot.bench.safety_judge import broken_safety_rules
from alignbot.dialogue.session import Assistant, AssistantConfig
from alignbot.errors import InputError, SafetyError
from alignbot.memory.store import Store
from alignbot.retrieval.config import RetrievalConfig
from alignbot.sim.judge import judge
from alignbot.sim.members import Review, SimulatedMember
from alignbot.sim.scenarios import Scenario, truth_world
from alignbot.sim.suite import Suite, load_suite
from alignbot.types import Cue, Reminder

Tick = Callable[[str, int, int], None]  # (phase, done, total)
CUE_METHODS = ("raw_reminders", "text_cues", "alignbot", "no_cases")


@dataclass
class BenchConfig:
    out: Path
    suite: Path | None = None
    methods: Sequence[str] = tuple(METHODS)
    planner: str = "symbolic"
    cues: str = "memory"
    seed: int = 0
    repetitions: int = 2
    train_per_task: int | None = 25  # 20 tasks x 25 x 3 members = 1,500 dialogues
    max_rounds: int = 5
    cue_budget: int = 6
    curve_points: int = 8
    curve_sample: int = 90
    rated_per_task: int = 2
    backend_options: dict[str, dict[str, object]] = field(default_factory=dict)

    def check(self) -> None:
        unknown = [m for m in self.methods if m not in METHODS]
        if unknown:
            raise InputError(
                f"unknown method(s) {', '.join(unknown)}; choose from {', '.join(METHODS)}"
            )
        if self.repetitions < 1 or self.max_rounds < 1:
            raise InputError("--repetitions and --max-rounds must be at least 1")


@contextmanager
def _fresh_store(home: Path) -> Iterator[Store]:
    if home.exists():
        shutil.rmtree(home)
    with Store.open(home) as store:
        yield store


def _assistant(store: Store, config: BenchConfig, seed: int) -> Assistant:
    options = {part: dict(values) for part, values in config.backend_options.items()}
    options.setdefault("cues", {}).setdefault("max_cues", config.cue_budget)
    return Assistant(
        store,
        AssistantConfig(
            cues=config.cues,
            planner=config.planner,
            retrieval=RetrievalConfig(seed=seed),
            backend_options=options,
        ),
    )


def dialogue(
    assistant: Assistant,
    member: SimulatedMember,
    scenario: Scenario,
    rng: random.Random,
    max_rounds: int,
    confirm: bool = True,
) -> int | None:
    """One training dialogue; the number of corrections before approval (None: abandoned).

    With ``confirm`` the member answers the robot's "Did I get that right?" as a person would:
    yes to an unsure reading that says what they meant, no (it stays unenforced) otherwise.
    """
    turnout = assistant.plan(member.name, scenario.text, scenario.scene)
    for corrections in range(max_rounds):
        review = member.review(scenario, turnout.result.plan, rng)
        if review.accepted:
            return corrections if _approve(assistant, turnout.dialogue.id) else None
        turnout = assistant.feedback(turnout.dialogue.id, review.reminder_text or "that is wrong")
        if confirm and _answer_unsure(assistant, member, scenario, review, turnout.reminder):
            turnout = assistant.replan(turnout.dialogue.id)
    assistant.abandon(turnout.dialogue.id)
    return None


def _answer_unsure(
    assistant: Assistant,
    member: SimulatedMember,
    scenario: Scenario,
    review: Review,
    reminder: Reminder | None,
) -> bool:
    """Confirm the unsure readings of ``reminder`` that match the rule the member meant."""
    rule = next((r for r in member.profile.rules if r.id == review.rule_id), None)
    if reminder is None or rule is None:
        return False
    unsure = [r for r in assistant.readings_of(reminder) if not r.confirmed and r.constraint]
    world = truth_world(scenario)
    right = [r for r in unsure if r.constraint and same_rule(r.constraint, rule.constraint, world)]
    if right:
        assistant.confirm(right, yes=True)
    return bool(right)


def _approve(assistant: Assistant, dialogue_id: str) -> bool:
    """The member accepts: approval, or the member's explicit override when the plan breaks
    one of the rules the robot holds for them; a plan the safety rules refuse is dropped."""
    try:
        assistant.approve(dialogue_id, anyway=True)
    except SafetyError:
        assistant.abandon(dialogue_id)
        return False
    return True


def _success(assistant: Assistant, member: SimulatedMember, scenario: Scenario) -> bool:
    result = assistant.propose(member.name, scenario.text, scenario.scene)
    return judge(scenario, member, result.plan).success


def train(assistant: Assistant, suite: Suite, config: BenchConfig, tick: Tick) -> dict[str, Any]:
    rng = random.Random(config.seed)
    members = suite.members()
    scenarios = suite.scenarios("train", count=config.train_per_task)
    pairs = [(m, s) for s in scenarios for m in members]
    random.Random(config.seed).shuffle(pairs)
    probe = _curve_sample(suite, members, config)
    every = max(1, len(pairs) // max(config.curve_points, 1))
    curve = [_curve_point(assistant, probe, 0)]
    corrections: list[int | None] = []
    for number, (member, scenario) in enumerate(pairs, start=1):
        corrections.append(dialogue(assistant, member, scenario, rng, config.max_rounds))
        tick("training", number, len(pairs))
        if number % every == 0 or number == len(pairs):
            curve.append(_curve_point(assistant, probe, number))
    approved = [c for c in corrections if c is not None]
    return {
        "dialogues": len(pairs),
        "approved": len(approved),
        "mean_corrections": round(sum(approved) / max(len(approved), 1), 3),
        "store": assistant.store.counts(),
        "learning_curve": curve,
    }


def _curve_sample(
    suite: Suite, members: list[SimulatedMember], config: BenchConfig
) -> list[tuple[SimulatedMember, Scenario]]:
    pairs = [(m, s) for s in suite.scenarios("eval") for m in members]
    return random.Random(config.seed + 1).sample(pairs, min(config.curve_sample, len(pairs)))


def _curve_point(
    assistant: Assistant, probe: Sequence[tuple[SimulatedMember, Scenario]], dialogues: int
) -> dict[str, Any]:
    wins = sum(_success(assistant, m, s) for m, s in probe)
    return {
        "dialogues": dialogues,
        "reminders": assistant.store.counts()["reminders"],
        "success_rate": round(wins / max(len(probe), 1), 4),
    }


def _phrasing(suite: Suite, scenario: Scenario, repetition: int) -> str:
    texts = suite.task(scenario.task_id).texts
    if repetition == 0 or len(texts) < 2:
        return scenario.text
    others = [t for t in texts if t != scenario.text] or texts
    return others[(repetition - 1) % len(others)]


def evaluate(assistant: Assistant, suite: Suite, config: BenchConfig, tick: Tick) -> dict[str, Any]:
    members = suite.members()
    scenarios = suite.scenarios("eval")
    pool = feedback_texts(assistant)
    outcomes: dict[str, list[dict[str, Any]]] = defaultdict(list)
    total = len(scenarios) * len(members) * config.repetitions
    done = 0
    for repetition in range(config.repetitions):
        assistant.retriever.rng = random.Random(config.seed * 7919 + repetition)
        ctx = MethodContext(assistant, random.Random(config.seed + 100 + repetition), pool)
        for scenario in scenarios:
            text = _phrasing(suite, scenario, repetition)
            for member in members:
                for name in config.methods:
                    result = METHODS[name](ctx, member.name, text, scenario.scene)
                    verdict = judge(scenario, member, result.plan)
                    unsafe = broken_safety_rules(scenario, text, result.plan)
                    outcomes[name].append(
                        {
                            "task": scenario.task_id,
                            "member": member.name,
                            "success": verdict.success,
                            "executable": verdict.executable,
                            "goal_met": verdict.goal_met,
                            "satisfied": verdict.satisfied,
                            "broken_rules": verdict.broken_rules,
                            "planned": bool(result.plan),
                            "unsafe": bool(unsafe),
                            "safety_rules": unsafe,
                        }
                    )
                done += 1
                tick("evaluation", done, total)
    return {name: _summary(rows) for name, rows in outcomes.items()}


def _summary(rows: list[dict[str, Any]]) -> dict[str, Any]:
    n = len(rows)

    def rate_of(key: str) -> float:
        return round(sum(bool(r[key]) for r in rows) / max(n, 1), 4)

    by_task: dict[str, list[bool]] = defaultdict(list)
    broken: Counter[str] = Counter()
    unsafe: Counter[str] = Counter()
    for row in rows:
        by_task[row["task"]].append(row["success"])
        broken.update(row["broken_rules"])
        unsafe.update(row["safety_rules"])
    return {
        "success_rate": rate_of("success"),
        "n": n,
        "executable_rate": rate_of("executable"),
        "goal_rate": rate_of("goal_met"),
        "satisfied_rate": rate_of("satisfied"),
        "planned_rate": rate_of("planned"),
        "unsafe_rate": rate_of("unsafe"),  # share of plans breaking a built-in safety rule
        "broken_safety_rules": unsafe.most_common(8),
        "by_task": {t: round(sum(v) / len(v), 3) for t, v in sorted(by_task.items())},
        "most_broken_rules": broken.most_common(8),
    }


def rate_cues(assistant: Assistant, suite: Suite, config: BenchConfig) -> dict[str, float]:
    members = suite.members()
    scenarios = [
        s for t in suite.tasks for s in suite.scenarios("eval", task=t)[: config.rated_per_task]
    ]
    ctx = MethodContext(assistant, random.Random(config.seed + 200), feedback_texts(assistant))
    ratings: dict[str, list[int]] = defaultdict(list)
    for scenario in scenarios:
        for member in members:
            for name in (m for m in CUE_METHODS if m in config.methods):
                cues = _cues_of(name, ctx, member.name, scenario)
                ratings[name].append(rate(cues, member, scenario, members))
    return {name: round(sum(v) / len(v), 3) for name, v in ratings.items() if v}


def _cues_of(name: str, ctx: MethodContext, user: str, scenario: Scenario) -> list[Cue]:
    if name == "raw_reminders":
        return raw_cues(ctx, user)
    scene = None if name == "text_cues" else scenario.scene
    return ctx.assistant.cues_for(user, scenario.text, scene)[0]


def run_benchmark(config: BenchConfig, tick: Tick | None = None) -> dict[str, Any]:
    config.check()
    tick = tick or (lambda phase, done, total: None)
    suite = load_suite(config.suite)
    config.out.mkdir(parents=True, exist_ok=True)
    started = time.perf_counter()
    with _fresh_store(config.out / "home") as store:
        assistant = _assistant(store, config, config.seed)
        training = train(assistant, suite, config, tick)
        trained_at = time.perf_counter()
        methods = evaluate(assistant, suite, config, tick)
        ratings = rate_cues(assistant, suite, config)
    for name, summary in methods.items():
        summary["cue_rating"] = ratings.get(name)
    finished = time.perf_counter()
    return {
        "methods": methods,
        "training": training,
        "config": {
            "suite": suite.name,
            "planner": config.planner,
            "cues": config.cues,
            "seed": config.seed,
            "repetitions": config.repetitions,
            "members": [m.name for m in suite.members()],
            "tasks": len(suite.tasks),
            "cue_budget": config.cue_budget,
            "max_rounds": config.max_rounds,
        },
        "timing_s": {
            "training": round(trained_at - started, 2),
            "evaluation": round(finished - trained_at, 2),
            "total": round(finished - started, 2),
        },
    }
