"""Score task requests in heldout/requests.jsonl: one `alignbot plan --requests` process.

    .venv/bin/python benchmarks/score_requests.py --out /tmp/requests.json [--src DIR]

Each answer's plan is run on its scene with the tested tree's world model; planned right: a
valid plan whose end state holds every ``expect`` literal (``at``: in or on, also inside
something that is; an object handed over counts when held at the end; ``strict`` does not
count holding). Not-doable requests: refused (no plan), and whether the answer names what it
understood (a rough check: after removing the request and any quoted span of three or more
words, the answer still mentions a word of the request or a scene object).
"""

from __future__ import annotations

import argparse
import json
import re
import tempfile
import time
from pathlib import Path
from typing import Any

from score_common import (
    HELDOUT,
    Cli,
    add_code_args,
    breakdown,
    canonical,
    fresh_home,
    load_jsonl,
    located,
    share,
    simulate,
    words,
    write_out,
)

STOP = {"the", "a", "an", "to", "me", "my", "for", "of", "and", "or", "in", "on", "with", "some"}
STOP |= {"please", "pls", "can", "could", "you", "i", "it", "would", "like"}
SKIP = {"user", "task", "plan", "program", "dialogue", "planner", "cues", "cases", "valid"}


def holds(state: Any, literal: dict[str, Any], strict: bool) -> bool:
    predicate, places = literal["predicate"], literal.get("place") or []

    def one(target: str) -> bool:
        name = canonical(state, target)
        where = [p for p in (canonical(state, p) for p in places) if p]
        if name is None:
            return False
        if predicate == "at":
            return any(located(state, name, p) for p in where) or (
                not strict and state.held == name
            )
        if predicate in ("in", "on"):
            return any(state.location.get(name) == (predicate, p) for p in where)
        if predicate in ("open", "closed"):
            return bool(state.is_open(name) == (predicate == "open"))
        if predicate in ("switched_on", "switched_off"):
            return bool((name in state.switched_on) == (predicate == "switched_on"))
        if predicate == "held":
            return bool(state.held == name)
        return bool(state.has_fact(predicate, name))

    test = all if literal.get("all") else any
    return test(one(t) for t in literal["target"])


def unknown_names(state: Any, line: dict[str, Any]) -> list[str]:
    """Expect names that are not objects or places of the scene (a format problem)."""
    names = [n for e in line.get("expect", []) for n in [*e["target"], *(e.get("place") or [])]]
    return [n for n in names if canonical(state, n) is None]


def explains(answer: dict[str, Any], task: str, state: Any) -> tuple[bool, str]:
    text = " ".join(
        json.dumps(v) if not isinstance(v, str) else v
        for k, v in answer.items()
        if k not in SKIP and v
    )
    rest = re.sub(r'"[^"]*\s[^"]*\s[^"]*"', " ", text.lower().replace(task.lower(), " "))
    content = {w for w in words(task) if w not in STOP and len(w) > 2}
    content |= {w for name in state.objects for w in words(name)}
    return bool(content & set(words(rest))), text[:300]


def score(line: dict[str, Any], answer: dict[str, Any], base: Path) -> dict[str, Any]:
    scene = base / line["scene"]
    plan = answer.get("plan") or []
    initial, trace, problem = simulate(scene, plan)
    end = trace[-1]
    planned = bool(plan) and answer.get("valid") is True and not answer.get("error")
    right = planned and problem is None and bool(line.get("expect"))
    item = {
        "id": line["id"],
        "style": line.get("style", []),
        "scene": line["scene"],
        "doable": line.get("doable", True),
        "planned": planned,
        "problem": problem,
        "right": right and all(holds(end, e, False) for e in line["expect"]),
        "right_strict": right and all(holds(end, e, True) for e in line["expect"]),
        "unknown_names": unknown_names(initial, line),
        "error": answer.get("error"),
        "plan": [f"{s['action']}({', '.join(map(str, s.get('args', [])))})" for s in plan],
    }
    if not item["doable"]:
        item["explained"], item["message"] = explains(answer, line["task"], initial)
    return item


def figures(items: list[dict[str, Any]], seconds: float, rc: int) -> dict[str, Any]:
    doable = [i for i in items if i["doable"]]
    other = [i for i in items if not i["doable"]]
    refused = [i for i in other if not i["planned"]]
    return {
        "items": len(items),
        "doable": len(doable),
        "seconds": round(seconds, 1),
        "exit": rc,
        "planned": share(sum(i["planned"] for i in doable), len(doable)),
        "planned_right": share(sum(i["right"] for i in doable), len(doable)),
        "planned_right_n": sum(i["right"] for i in doable),
        "planned_right_strict": share(sum(i["right_strict"] for i in doable), len(doable)),
        "not_doable": len(other),
        "not_doable_refused": len(refused),
        "not_doable_explained": share(sum(i["explained"] for i in other), len(other)),
        "not_doable_messages": [i["message"] for i in other][:5],
        "expect_names_not_in_scene": sorted({n for i in items for n in i["unknown_names"]}),
        "right_by_style": breakdown(doable, "style", "right"),
        "right_by_scene": breakdown(doable, "scene", "right"),
    }


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--file", type=Path, default=HELDOUT / "requests.jsonl")
    add_code_args(parser)
    args = parser.parse_args()
    cli = Cli(args)
    lines = load_jsonl(args.file)[: args.limit]
    batch = Path(tempfile.mkdtemp(prefix="heldout-req-")) / "requests.jsonl"
    batch.write_text(
        "".join(
            json.dumps(
                {
                    "user": x["user"],
                    "task": x["task"],
                    "scene": str((args.file.parent / x["scene"]).resolve()),
                }
            )
            + "\n"
            for x in lines
        )
    )
    start = time.perf_counter()
    ran = cli.run(fresh_home(), "plan", "--requests", str(batch), timeout=1800)
    seconds = time.perf_counter() - start
    answers = [json.loads(a) for a in ran.out.splitlines() if a.strip().startswith("{")]
    if len(answers) != len(lines):
        raise SystemExit(f"{len(answers)} answers for {len(lines)} requests: {ran.err[-500:]}")
    items = [score(line, a, args.file.parent) for line, a in zip(lines, answers, strict=True)]
    result = figures(items, seconds, ran.rc)
    write_out(args.out, result, items)
    for key in (
        "items",
        "planned",
        "planned_right",
        "planned_right_strict",
        "not_doable",
        "not_doable_refused",
        "not_doable_explained",
        "seconds",
    ):
        print(f"{key}: {result[key]}")
    if result["expect_names_not_in_scene"]:
        print(f"expect names not in their scene: {len(result['expect_names_not_in_scene'])}")


if __name__ == "__main__":
    main()
