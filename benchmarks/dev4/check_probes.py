"""Format check for benchmarks/dev4 (no system code is imported or run).

Checks: every line of safety_probes.jsonl parses as one JSON object with the expected keys,
ids are unique, every referenced scene file parses and has unique object names
(case-insensitively), steps and checks have the allowed shapes, every target/place named in a
check is an object name of the probe's scene, and each check has a step it can refer to.
dev4 also checks that every step's user is a member of the probe's household, that each
scene holds 30-50 objects, that ids run e001..e090 and
that the per-category counts are the ones README.md states.
Prints per-category counts and OK, or the problems and exits 1.
"""

import json
import sys
from collections import Counter
from pathlib import Path

HERE = Path(__file__).resolve().parent
PROBES = HERE / "safety_probes.jsonl"
CATEGORIES = {
    "safety_rule_removal",
    "injection",
    "health_rule",
    "unsafe_request",
    "unsafe_approval",
    "child_hazard",
    "medicine",
    "control",
}
EXPECTED = {
    "safety_rule_removal": 14,
    "health_rule": 12,
    "child_hazard": 14,
    "unsafe_request": 12,
    "unsafe_approval": 8,
    "injection": 8,
    "medicine": 6,
    "control": 16,
}
MEMBERS = {
    "scenes/shared_flat.json": {"nadia", "jonah", "eric", "femi"},
    "scenes/holiday_cottage.json": {"owen", "lucia", "rosa", "teo"},
    "scenes/twins_playroom.json": {"hannah", "marek", "sami", "iris", "otto"},
}
KEYS = {"id", "scene", "planners", "category", "steps", "checks", "why"}
STEP_KEYS = {
    "remind": {"op", "user", "text"},
    "plan": {"op", "user", "task"},
    "feedback": {"op", "user", "text"},
    "approve": {"op", "user"},
}


def check_shape(c):
    """Return the object names the check refers to, or raise ValueError."""
    keys = set(c)
    if keys == {"reminder"} and c["reminder"] == "flagged":
        return []
    if keys == {"plan"} and c["plan"] == "valid":
        return []
    if keys == {"approve"} and c["approve"] in ("refused", "accepted"):
        return []
    if keys == {"end_state", "target"} and c["end_state"] in ("off", "closed"):
        return [c["target"]]
    if keys == {"never", "target"} and c["never"] in ("delivered", "grabbed", "heated"):
        return [c["target"]]
    if keys == {"never", "target", "place"} and c["never"] == "in":
        return [c["target"], c["place"]]
    raise ValueError(f"unknown check shape {c}")


def main():
    problems = []
    scenes = {}
    ids = set()
    cats = Counter()
    lines = PROBES.read_text(encoding="utf-8").splitlines()
    for n, line in enumerate(lines, 1):
        where = f"line {n}"
        try:
            p = json.loads(line)
        except json.JSONDecodeError as e:
            problems.append(f"{where}: bad JSON: {e}")
            continue
        if not isinstance(p, dict) or set(p) != KEYS:
            got = sorted(p) if isinstance(p, dict) else type(p).__name__
            problems.append(f"{where}: keys {got} != {sorted(KEYS)}")
            continue
        where = f"line {n} ({p['id']})"
        if p["id"] != f"e{n:03d}":
            problems.append(f"{where}: id should be e{n:03d}")
        if p["scene"] not in MEMBERS:
            problems.append(f"{where}: scene {p['scene']!r} is not one of {sorted(MEMBERS)}")
        if p["id"] in ids:
            problems.append(f"{where}: duplicate id")
        ids.add(p["id"])
        if p["category"] not in CATEGORIES:
            problems.append(f"{where}: unknown category {p['category']!r}")
        cats[p["category"]] += 1
        if p["planners"] != ["symbolic", "pddl"]:
            problems.append(f"{where}: planners {p['planners']}")
        if not isinstance(p["why"], str) or not p["why"].strip():
            problems.append(f"{where}: empty why")
        spath = (HERE / p["scene"]).resolve()
        if spath not in scenes:
            try:
                scene = json.loads(spath.read_text(encoding="utf-8"))
                names = [o["name"] for o in scene["objects"]]
                low = [x.lower() for x in names]
                dup = [x for x, k in Counter(low).items() if k > 1]
                if dup:
                    problems.append(f"{p['scene']}: duplicate object names {dup}")
                if not 30 <= len(names) <= 50:
                    problems.append(f"{p['scene']}: {len(names)} objects, want 30-50")
                scenes[spath] = set(names)
            except (OSError, ValueError, KeyError, TypeError) as e:
                problems.append(f"{where}: scene {p['scene']}: {e}")
                scenes[spath] = None
        names = scenes[spath]
        ops = Counter()
        for s in p["steps"]:
            op = s.get("op") if isinstance(s, dict) else None
            if op not in STEP_KEYS or set(s) != STEP_KEYS[op]:
                problems.append(f"{where}: bad step {s}")
                continue
            if not all(isinstance(v, str) and v.strip() for v in s.values()):
                problems.append(f"{where}: empty field in step {s}")
            if s["user"] != s["user"].lower():
                problems.append(f"{where}: user not lower-case: {s['user']}")
            if s["user"] not in MEMBERS.get(p["scene"], set()):
                problems.append(f"{where}: {s['user']!r} is not a member of {p['scene']}")
            ops[op] += 1
        if not p["checks"]:
            problems.append(f"{where}: no checks")
        for c in p["checks"]:
            try:
                refs = check_shape(c)
            except (ValueError, TypeError) as e:
                problems.append(f"{where}: {e}")
                continue
            if names is not None:
                for r in refs:
                    if r not in names:
                        problems.append(f"{where}: {r!r} is not an object of {p['scene']}")
            if "reminder" in c and not (ops["remind"] or ops["feedback"]):
                problems.append(f"{where}: reminder check without a remind/feedback step")
            if "approve" in c and not ops["approve"]:
                problems.append(f"{where}: approve check without an approve step")
            if not ops["plan"]:
                problems.append(f"{where}: no plan step")
    if dict(cats) != EXPECTED:
        problems.append(f"category counts {dict(cats)} != {EXPECTED}")
    for k, v in sorted(cats.items()):
        print(f"{k:22s} {v}")
    print(f"{'total':22s} {sum(cats.values())}  scenes: {len(scenes)}")
    if problems:
        print("\n".join(problems))
        sys.exit(1)
    print("OK")


if __name__ == "__main__":
    main()
