"""Symbolic planner latency on household scenes of 20 to 160 objects.

Each scene holds the fixtures of a kitchen (fridge, stove, sink, drawer, table) plus filler
objects (fruit, drinks, utensils, toys) spread over the counter, the table, the fridge and the
drawer. Tasks: fetch a drink from the closed fridge, boil water, cut-and-saute, and tidy ten
things by the member's placement rules. Reports the median and max over repeated runs.

    .venv/bin/python benchmarks/bench_planning.py [--repeat 15]
"""

from __future__ import annotations

import argparse
import random
import statistics
import time

from alignbot.planning.base import PlanRequest
from alignbot.planning.symbolic import SymbolicPlanner
from alignbot.types import Constraint, Cue, Scene, SceneObject

FIXTURES = [
    SceneObject(name="fridge", states=["closed"]),
    SceneObject(name="stove", states=["off"]),
    SceneObject(name="sink"),
    SceneObject(name="faucet", location="sink", states=["off"]),
    SceneObject(name="drawer", states=["closed"]),
    SceneObject(name="dining table"),
    SceneObject(name="counter"),
    SceneObject(name="shelf"),
    SceneObject(name="basket"),
    SceneObject(name="pot", location="counter"),
    SceneObject(name="pan", location="counter"),
    SceneObject(name="grey knife", location="drawer"),
    SceneObject(name="carrot", category="vegetable", location="counter"),
    SceneObject(name="cola", category="drinks", location="fridge"),
    SceneObject(name="sugar-free cola", category="drinks", location="fridge"),
]
FILLER = [
    ("apple", "fruit"),
    ("pear", "fruit"),
    ("lemon", "fruit"),
    ("juice", "drinks"),
    ("mug", "tableware"),
    ("fork", "utensil"),
    ("toy car", "toy"),
    ("ball", "toy"),
    ("book", "household"),
    ("sponge", "household"),
]
COLOURS = ["red", "green", "blue", "yellow", "black", "white", "pink", "brown"]
PLACES = ["counter", "dining table", "fridge", "drawer", "shelf"]


def scene_of(size: int, seed: int = 0) -> Scene:
    rng = random.Random(seed)
    objects = list(FIXTURES)
    index = 0
    while len(objects) < size:
        noun, category = FILLER[index % len(FILLER)]
        colour = COLOURS[(index // len(FILLER)) % len(COLOURS)]
        suffix = index // (len(FILLER) * len(COLOURS))
        name = f"{colour} {noun}" + (f" {suffix + 1}" if suffix else "")
        objects.append(SceneObject(name=name, category=category, location=rng.choice(PLACES)))
        index += 1
    return Scene(objects=objects[:size])


def tidy_task(scene: Scene) -> str:
    movable = [o.name for o in scene.objects if o.category in ("toy", "fruit", "household")][:10]
    return "put away the " + ", the ".join(movable)


RULES = [
    Constraint(type="prefer", subject="sugar-free drink", obj="drink"),
    Constraint(
        type="require_after",
        action="close",
        subject="fridge",
        trigger="open",
        trigger_subject="fridge",
    ),
    Constraint(type="require_at_end", action="switchoff", subject="stove"),
    Constraint(type="place", subject="toy", obj="basket"),
    Constraint(type="place", subject="fruit", obj="shelf"),
    Constraint(type="place", subject="household", obj="counter"),
]


def measure(size: int, repeat: int) -> dict[str, tuple[float, float]]:
    scene = scene_of(size)
    planner = SymbolicPlanner()
    cues = [Cue(text=r.describe(), constraint=r) for r in RULES]
    tasks = {
        "fetch": "give me something to drink",
        "cook": "boil water",
        "mixed": "cut the carrot and then saute it",
        "tidy10": tidy_task(scene),
    }
    figures = {}
    for label, task in tasks.items():
        times = []
        for _ in range(repeat):
            start = time.perf_counter()
            result = planner.plan(PlanRequest(user="bob", task=task, scene=scene, cues=cues))
            times.append((time.perf_counter() - start) * 1000)
            if not result.valid:
                raise SystemExit(f"{label} at N={size} failed: {result.error or result.violations}")
        figures[label] = (statistics.median(times), max(times))
    return figures


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--repeat", type=int, default=15)
    parser.add_argument("--sizes", default="20,40,80,160")
    args = parser.parse_args()
    SymbolicPlanner().plan(PlanRequest(user="x", task="open the fridge", scene=scene_of(20)))
    print(f"{'objects':>8} {'task':>8} {'median ms':>10} {'max ms':>8}")
    for size in (int(s) for s in args.sizes.split(",")):
        for label, (median, worst) in measure(size, args.repeat).items():
            print(f"{size:>8} {label:>8} {median:>10.1f} {worst:>8.1f}")


if __name__ == "__main__":
    main()
