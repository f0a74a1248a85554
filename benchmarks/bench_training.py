"""Cue accuracy of a tiny LLaVA trained from scratch on the simulated household, on a CPU.

The household's members give their reminders in the first training scenario of each task (the
offline interpreter structures them, as `alignbot remind` does); later scenarios of the task
are approved without remarks. The dataset builder turns the store into D_s and D_c, the trainer
runs both phases on the tiny model, and both the trained adapter and the memory adapter are then
asked for cues on unseen evaluation scenarios (new scenes, drawn by the sim renderer). The
reference is what the member said for that task: the consolidated D_c answer. Run as

    .venv/bin/python benchmarks/bench_training.py [--tasks 4] [--train-per-task 2]
        [--eval-per-task 2] [--epochs N] [--phases grounding,cues] [--out DIR]
"""

from __future__ import annotations

import argparse
import json
import random
import tempfile
import time
from pathlib import Path
from typing import Any

from alignbot.cues.base import CueGenerator, CueRequest
from alignbot.cues.llava import LlavaCueGenerator
from alignbot.cues.memory import MemoryCueGenerator
from alignbot.memory.store import Store
from alignbot.reminders.offline import OfflineInterpreter
from alignbot.sim.suite import Suite, load_suite
from alignbot.training.build import BuildConfig, build_datasets
from alignbot.training.dataset_dc import consolidate, norm_task
from alignbot.training.evaluate import Accuracy, accuracy, score
from alignbot.training.schedule import TrainConfig
from alignbot.training.trainer import train
from alignbot.types import Reminder, ReminderKind, TurnRole

DEFAULT_TASKS = [
    "appleInFridge",
    "givesomethingdrink",
    "putthingsdrawer",
    "boilWater",
    "putFruitsBowl",
    "givesnacks",
]


def fill_store(store: Store, suite: Suite, tasks: list[str], per_task: int, seed: int) -> int:
    """Dialogues of every member on the training scenarios; reminders in the first of each."""
    rng, interpreter, count = random.Random(seed), OfflineInterpreter(), 0
    for task_id in tasks:
        text = suite.task(task_id).texts[0]
        for index, scenario in enumerate(suite.scenarios("train", task_id, per_task)):
            for member in suite.members():
                dialogue = store.start_dialogue(member.name, text, scenario.scene)
                if index == 0:
                    for rule in member.rules_for(task_id):
                        said = rng.choice(rule.phrasings)
                        turn = store.add_turn(dialogue.id, TurnRole.USER, text=said)
                        reading = interpreter.interpret(
                            said, user=member.name, task=text, scene=scenario.scene
                        )
                        store.add_reminder(
                            Reminder(
                                id="",
                                user=member.name,
                                text=said,
                                cue=reading.cue or said,
                                kind=reading.kind
                                if reading.kind != ReminderKind.UNKNOWN
                                else ReminderKind(rule.kind),
                                constraint=reading.constraint,
                                task=text,
                                turn_id=turn.id,
                            )
                        )
                        count += 1
                store.close_dialogue(dialogue.id, "approved")
    return count


def evaluate(
    store: Store, suite: Suite, tasks: list[str], per_task: int, methods: dict[str, CueGenerator]
) -> dict[str, tuple[Accuracy, float]]:
    """Each method's accuracy on the evaluation scenarios, and its seconds per request."""
    scores: dict[str, list[Any]] = {name: [] for name in methods}
    seconds = dict.fromkeys(methods, 0.0)
    for task_id in tasks:
        text = suite.task(task_id).texts[0]
        for scenario in suite.scenarios("eval", task_id, per_task):
            for member in suite.members():
                reminders = store.reminders(member.name)
                reference = consolidate(
                    [r for r in reminders if norm_task(r.task) == norm_task(text)]
                )
                request = CueRequest(
                    user=member.name, task=text, scene=scenario.scene, reminders=reminders
                )
                for name, method in methods.items():
                    started = time.perf_counter()
                    cues = method.generate(request)
                    seconds[name] += time.perf_counter() - started
                    scores[name].append(score(cues, reference))
    return {
        name: (accuracy(scores[name]), seconds[name] / max(len(scores[name]), 1))
        for name in methods
    }


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--tasks", type=int, default=4, help="how many tasks of the suite")
    parser.add_argument("--train-per-task", type=int, default=2)
    parser.add_argument("--eval-per-task", type=int, default=2)
    parser.add_argument("--epochs", type=int, default=None, help="default: the paper's schedule")
    parser.add_argument("--phases", default="grounding,cues")
    parser.add_argument("--views", type=int, default=1, help="augmented views per scene")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--out", type=Path, default=None, help="keep the data and adapter here")
    args = parser.parse_args()
    work = args.out or Path(tempfile.mkdtemp(prefix="bench-training-"))
    suite, tasks = load_suite(), DEFAULT_TASKS[: args.tasks]
    with Store.open(work / "home") as store:
        reminders = fill_store(store, suite, tasks, args.train_per_task, args.seed)
        started = time.perf_counter()
        built = build_datasets(
            store, work / "data", BuildConfig(views_per_image=args.views, seed=args.seed)
        )
        build_s = time.perf_counter() - started
        started = time.perf_counter()
        report = train(
            TrainConfig(
                data=work / "data",
                out=work / "adapter",
                epochs=args.epochs,
                phases=tuple(args.phases.split(",")),
                batch_size=8,
                seed=args.seed,
            )
        )
        train_s = time.perf_counter() - started
        methods: dict[str, CueGenerator] = {
            "memory adapter": MemoryCueGenerator(),
            "tiny LLaVA + LoRA": LlavaCueGenerator(adapter=str(work / "adapter")),
        }
        results = evaluate(store, suite, tasks, args.eval_per_task, methods)
    _print(built.counts, reminders, build_s, train_s, report.as_json(), results)
    (work / "bench_training.json").write_text(
        json.dumps(
            {
                "counts": built.counts,
                "reminders": reminders,
                "build_s": build_s,
                "train_s": train_s,
                "phases": report.as_json()["phases"],
                "results": {
                    name: {**vars(acc), "seconds_per_request": s}
                    for name, (acc, s) in results.items()
                },
            },
            indent=2,
            default=str,
        )
    )


def _print(
    counts: dict[str, int],
    reminders: int,
    build_s: float,
    train_s: float,
    report: dict[str, Any],
    results: dict[str, tuple[Accuracy, float]],
) -> None:
    print(f"data: {reminders} reminders; rows {counts}; built in {build_s:.1f} s")
    for phase in report["phases"]:
        print(
            f"  {phase['phase']}: {phase['rows']} rows x {phase['epochs']} epochs, "
            f"{phase['steps']} steps, loss {phase['loss']}, {phase['seconds']:.1f} s"
        )
    print(f"training: {train_s:.1f} s in all (CPU)\n")
    print("| cue generator | requests | exact match | constraint P | R | F1 | s/request |")
    print("| --- | --- | --- | --- | --- | --- | --- |")
    for name, (acc, seconds) in results.items():
        print(
            f"| {name} | {acc.requests} | {acc.exact_match:.3f} | {acc.precision:.3f} | "
            f"{acc.recall:.3f} | {acc.f1:.3f} | {seconds:.3f} |"
        )


if __name__ == "__main__":
    main()
