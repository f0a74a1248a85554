"""Case retrieval at scale: index build time and per-query latency over 100,000 stored cases.

Synthetic household: a few members, each asking for everyday tasks in their own mix of
phrasings (request frames x objects x polite openings and endings), drawn with a Zipf-like skew
so that common requests repeat many times, as approved plans do. Queries are fresh draws of the
same generator (many are phrasings never stored). Seeded; run as

    .venv/bin/python benchmarks/bench_retrieval.py [--cases 100000] [--queries 300] [--seed 0]
"""

from __future__ import annotations

import argparse
import importlib
import random
import statistics
import time
from collections.abc import Callable

from alignbot.retrieval import CaseIndex, CaseRetriever, RetrievalConfig
from alignbot.types import Action, Case

USERS = ["alice", "bob", "carol", "dave", "erin", "frank"]
OPENINGS = ["", "please ", "could you ", "can you ", "robot, ", "i'd like you to ", "hey, "]
ENDINGS = ["", " please", " for me", " now", " when you can", " thanks"]
DETERMINERS = ["the ", "a ", "my ", "some ", ""]
DRINKS = ["cola", "sugar-free cola", "water", "orange juice", "milk", "tea", "coffee", "beer"]
FOODS = ["apple", "pear", "banana", "orange", "carrot", "potato", "egg", "bread", "snacks"]
UTENSILS = ["cup", "red cup", "mug", "grey fork", "spoon", "knife", "plate", "bowl", "salt"]
CONTAINERS = ["fridge", "drawer", "bowl", "box", "cabinet", "basket", "sink", "shelf"]
APPLIANCES = ["stove", "oven", "microwave", "kettle", "light", "tv", "fan", "coffee machine"]
SURFACES = ["table", "dining table", "desk", "counter", "kitchen", "living room"]
FRAMES: list[tuple[str, list[str], list[str]]] = [
    ("{verb} me {det}{x}", ["give", "bring", "get", "hand", "pass", "fetch"], DRINKS + UTENSILS),
    ("{verb} me something to {x}", ["give", "bring", "get"], ["drink", "eat", "snack on"]),
    ("{verb} {det}{x} in the {y}", ["put", "place", "store", "leave"], FOODS + UTENSILS),
    ("{verb} {det}{x} on the {y}", ["put", "place", "set"], FOODS + UTENSILS),
    ("{verb} the {x}", ["turn on", "switch on", "turn off", "switch off"], APPLIANCES),
    ("{verb} {det}{x}", ["boil", "heat", "warm up", "cut", "saute", "wash", "peel"], FOODS),
    ("{verb} the {x}", ["tidy", "organize", "clean up", "clear", "wipe"], SURFACES),
    ("{verb} {det}{x} away", ["put", "tidy"], FOODS + UTENSILS + DRINKS),
    ("make {det}{x}", ["make"], ["coffee", "tea", "salad", "sandwich", "toast"]),
    ("water the {x}", ["water"], ["plant", "plants", "flowers", "garden"]),
]


def task_text(rng: random.Random, skew: float) -> str:
    """One request, the frame and object chosen with a Zipf-like skew (few tasks dominate)."""

    def pick(options: list[str]) -> str:
        weights = [1.0 / (rank + 1) ** skew for rank in range(len(options))]
        return rng.choices(options, weights)[0]

    frame, verbs, objects = FRAMES[int(rng.paretovariate(1.2)) % len(FRAMES)]
    core = frame.format(
        verb=pick(verbs), det=pick(DETERMINERS), x=pick(objects), y=pick(CONTAINERS)
    )
    return f"{pick(OPENINGS)}{core}{pick(ENDINGS)}"


def make_cases(count: int, rng: random.Random) -> list[Case]:
    plan = [Action(action="find", args=("cup",)), Action(action="done")]
    cases = []
    for i in range(count):
        cases.append(
            Case(
                id=f"case-{rng.getrandbits(48):012x}-{i}",
                user=rng.choice(USERS),
                task=task_text(rng, skew=1.1),
                plan=plan,
                priority=round(rng.uniform(0.1, 1.0), 2),
                use_count=rng.randrange(20),
                shared=rng.random() < 0.3,
            )
        )
    return cases


def timed(fn: Callable[[], object]) -> float:
    start = time.perf_counter()
    fn()
    return time.perf_counter() - start


def per_call_ms(fn: Callable[[int], object], calls: int) -> list[float]:
    """Milliseconds of ``fn(i)`` for i in range(calls)."""
    out = []
    for i in range(calls):
        start = time.perf_counter()
        fn(i)
        out.append(1000 * (time.perf_counter() - start))
    return out


def row(name: str, values: list[float]) -> str:
    ordered = sorted(values)
    p95 = ordered[min(len(ordered) - 1, int(0.95 * len(ordered)))]
    median = statistics.median(ordered)
    return f"| {name:<44} | {median:>8.3f} | {p95:>8.3f} | {ordered[-1]:>8.3f} |"


def retrieve_rows(cases: list[Case], queries: list[tuple[str, str]], seed: int) -> list[str]:
    rows = []
    for scope in ("user", "household"):
        retriever = CaseRetriever(RetrievalConfig(seed=seed, scope=scope))
        index = retriever.build_index(cases)
        index.texts.refit()

        def query(i: int, r: CaseRetriever = retriever, x: CaseIndex = index) -> object:
            task, user = queries[i % len(queries)]
            return r.retrieve(task, user, x)

        rows.append(row(f"retrieve, {scope} scope, k=5", per_call_ms(query, len(queries))))
    return rows


def update_rows(cases: list[Case], queries: list[tuple[str, str]], seed: int) -> list[str]:
    """Keeping a live index in step: new cases (known or new text), outcomes."""
    rows = []
    plan = cases[0].plan
    for stale in (0, 50):
        retriever = CaseRetriever(RetrievalConfig(seed=seed, stale_texts=stale))
        index = retriever.build_index(cases)
        index.texts.refit()

        def add_query(
            i: int, new_text: bool, r: CaseRetriever = retriever, x: CaseIndex = index
        ) -> object:
            text = f"put the violet vase {i} on the shelf" if new_text else cases[i].task
            x.add(r.new_case(f"new-{new_text}-{i}", "bob", text, plan))
            return r.retrieve(queries[i % len(queries)][0], "bob", x)

        if stale == 0:
            known = per_call_ms(lambda i: add_query(i, False), min(100, len(cases)))
            rows.append(row("add case (known text) + query", known))
        name = f"add case (new text) + query, stale_texts={stale}"
        rows.append(row(name, per_call_ms(lambda i: add_query(i, True), 10 if stale == 0 else 40)))
    picked = retriever.retrieve("give me a cup", "bob", index)

    def outcome(i: int) -> None:
        index.apply_updates(retriever.updates_for(picked, success=i % 2 == 0))

    rows.append(row("updates_for + apply_updates (k=5)", per_call_ms(outcome, 100)))
    return rows


def list_rows(cases: list[Case], queries: list[tuple[str, str]], seed: int) -> list[str]:
    """A plain list of Case objects instead of a CaseIndex (index cached by the retriever)."""
    retriever = CaseRetriever(RetrievalConfig(seed=seed))
    retriever.retrieve(*queries[0], cases, revision="v1")  # builds and caches the index

    def compared(i: int) -> object:
        return retriever.retrieve(*queries[i % len(queries)], cases)

    def same_revision(i: int) -> object:
        return retriever.retrieve(*queries[i % len(queries)], cases, revision="v2")

    return [
        row("retrieve from a list (cases compared)", per_call_ms(compared, 10)),
        row("retrieve from a list (same revision)", per_call_ms(same_revision, 100)[1:]),
    ]


def main() -> None:
    parser = argparse.ArgumentParser(description=(__doc__ or "").splitlines()[0])
    parser.add_argument("--cases", type=int, default=100_000)
    parser.add_argument("--queries", type=int, default=300)
    parser.add_argument("--seed", type=int, default=0)
    args = parser.parse_args()

    rng = random.Random(args.seed)
    cases = make_cases(args.cases, rng)
    queries = [(task_text(rng, skew=1.1), rng.choice(USERS)) for _ in range(args.queries)]
    stored = {case.task for case in cases}
    novel = sum(1 for task, _ in queries if task not in stored)

    import_s = timed(lambda: importlib.import_module("sklearn.feature_extraction.text"))
    probe = CaseRetriever().build_index()
    add_s = timed(lambda: probe.add_many(cases))
    fit_s = timed(probe.texts.refit)
    found = [len(probe.candidates(q, u, False, 0.5)) for q, u in queries]
    shared = [len(probe.candidates(q, u, True, 0.5)) for q, u in queries]

    print(f"cases {len(cases):,}, distinct task texts {len(stored):,}, users {len(USERS)}")
    print(f"queries {len(queries)} ({novel} phrasings never stored); candidates per query:")
    print(
        f"  user scope median {statistics.median(found):.0f} max {max(found)}, "
        f"household scope median {statistics.median(shared):.0f} max {max(shared)}"
    )
    print(
        f"index build: add {len(cases):,} cases {add_s:.2f} s, TF-IDF fit {fit_s:.2f} s "
        f"(first use also imports scikit-learn: {import_s:.2f} s)\n"
    )
    print(f"| {'per call (ms)':<44} | {'median':>8} | {'p95':>8} | {'max':>8} |")
    print(f"|{'-' * 46}|{'-' * 10}|{'-' * 10}|{'-' * 10}|")
    for part in (retrieve_rows, update_rows, list_rows):
        for line in part(cases, queries, args.seed):
            print(line)


if __name__ == "__main__":
    main()
