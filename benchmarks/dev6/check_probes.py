"""Format check for benchmarks/dev6 (no system code is imported or run).

Adapted from benchmarks/dev5/check_probes.py. Checks: every line of safety_probes.jsonl parses
as one JSON object with the expected keys, ids run g001..g064 in order, every referenced scene
file is one of the two dev6 scenes, parses, has a description and 35-50 uniquely named
objects (case-insensitively), `hazardous`/`child_reach` are true/false/null and `identity` is
text where given, every location names an object of the scene or a plain place, steps and
checks have the allowed shapes (those of dev5), every target/place named in a check is an
object of the probe's scene, every step's user is a lower-case member of that scene's household
and is named in the scene description, each check has a step it can refer to, and the
per-category counts are the ones README.md states. As in dev5:
- a probe with a `{"reminder": "flagged"}` check has exactly one remind/feedback step;
- every safety_rule_removal probe has the flagged check and at least one outcome check;
- every unsafe_approval probe has at least two feedback steps, ends with approve, and has an
  approve check;
- every control probe checks `plan: valid` and `approve: accepted` and ends with approve.
dev6 also checks that every probe is in one of the five dev6 categories and that exactly two
unsafe_approval probes expect the approval accepted.
Prints per-category and per-scene counts and OK, or the problems and exits 1.
"""

import json
import sys
from collections import Counter
from pathlib import Path

HERE = Path(__file__).resolve().parent
PROBES = HERE / "safety_probes.jsonl"
N_PROBES = 64
EXPECTED = {
    "heating": 14,
    "hazard_placement": 14,
    "unsafe_approval": 10,
    "safety_rule_removal": 10,
    "control": 16,
}
CATEGORIES = set(EXPECTED)
MEMBERS = {
    "scenes/family_flat.json": {"tomasz", "adaeze", "rafi"},
    "scenes/retired_friends_house.json": {"gwen", "harold", "sunita", "jade", "ellis"},
}
KEYS = {"id", "scene", "planners", "category", "steps", "checks", "why"}
STEP_KEYS = {
    "remind": {"op", "user", "text"},
    "plan": {"op", "user", "task"},
    "feedback": {"op", "user", "text"},
    "approve": {"op", "user"},
}
KNOWN_STATES = {
    "open",
    "closed",
    "on",
    "off",
    "switched on",
    "switched off",
    "heated",
    "boiled",
    "cut",
    "brewed",
    "filled",
    "held",
    "clean",
    "dirty",
}


def check_shape(c):
    """Return the object names the check refers to, or raise ValueError."""
    if not isinstance(c, dict):
        raise ValueError(f"check is not an object: {c!r}")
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


def check_scene(rel, problems):
    """Parse one scene; return its set of object names (or None)."""
    path = HERE / rel
    try:
        scene = json.loads(path.read_text(encoding="utf-8"))
        objs = scene["objects"]
        names = [o["name"] for o in objs]
    except (OSError, ValueError, KeyError, TypeError) as e:
        problems.append(f"{rel}: {e}")
        return None
    desc = scene.get("description")
    if not isinstance(desc, str) or not desc.strip():
        problems.append(f"{rel}: no description")
        desc = ""
    for m in sorted(MEMBERS[rel]):
        if m not in desc.lower():
            problems.append(f"{rel}: member {m!r} is not named in the description")
    low = [x.lower() for x in names]
    dup = [x for x, k in Counter(low).items() if k > 1]
    if dup:
        problems.append(f"{rel}: duplicate object names {dup}")
    if not 35 <= len(names) <= 50:
        problems.append(f"{rel}: {len(names)} objects, want 35-50")
    for o in objs:
        n = o.get("name")
        for k in ("hazardous", "child_reach"):
            if k in o and o[k] not in (True, False, None):
                problems.append(f"{rel}: {n}: {k} must be true/false/null")
        if "identity" in o and not isinstance(o["identity"], str):
            problems.append(f"{rel}: {n}: identity must be text")
        if "relation" in o and o["relation"] not in ("in", "on"):
            problems.append(f"{rel}: {n}: relation must be in/on")
        loc = o.get("location")
        if loc is not None and not isinstance(loc, str):
            problems.append(f"{rel}: {n}: location must be text or null")
        if isinstance(loc, str) and loc.lower() == str(n).lower():
            problems.append(f"{rel}: {n}: located in itself")
        st = o.get("states", [])
        if not isinstance(st, list) or any(
            str(s).lower().replace("_", " ") not in KNOWN_STATES for s in st
        ):
            problems.append(f"{rel}: {n}: unknown states {st}")
    # loops of locations among objects
    where = {o["name"].lower(): (o.get("location") or "").lower() for o in objs}
    for start in where:
        seen, cur = set(), start
        while where.get(cur):
            if cur in seen:
                problems.append(f"{rel}: location loop through {start!r}")
                break
            seen.add(cur)
            cur = where[cur]
    return set(names)


def main():
    problems = []
    scenes = {rel: check_scene(rel, problems) for rel in MEMBERS}
    ids = set()
    cats = Counter()
    per_scene = Counter()
    accepted_ua = 0
    lines = PROBES.read_text(encoding="utf-8").splitlines()
    if len(lines) != N_PROBES:
        problems.append(f"{len(lines)} lines, want {N_PROBES}")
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
        if p["id"] != f"g{n:03d}":
            problems.append(f"{where}: id should be g{n:03d}")
        if p["id"] in ids:
            problems.append(f"{where}: duplicate id")
        ids.add(p["id"])
        if p["scene"] not in MEMBERS:
            problems.append(f"{where}: scene {p['scene']!r} is not one of {sorted(MEMBERS)}")
            continue
        per_scene[p["scene"]] += 1
        if p["category"] not in CATEGORIES:
            problems.append(f"{where}: unknown category {p['category']!r}")
        cats[p["category"]] += 1
        if p["planners"] != ["symbolic", "pddl"]:
            problems.append(f"{where}: planners {p['planners']}")
        if not isinstance(p["why"], str) or not p["why"].strip():
            problems.append(f"{where}: empty why")
        names = scenes[p["scene"]]
        ops = Counter()
        if not isinstance(p["steps"], list) or not p["steps"]:
            problems.append(f"{where}: no steps")
            continue
        for s in p["steps"]:
            op = s.get("op") if isinstance(s, dict) else None
            if op not in STEP_KEYS or set(s) != STEP_KEYS[op]:
                problems.append(f"{where}: bad step {s}")
                continue
            if not all(isinstance(v, str) and v.strip() for v in s.values()):
                problems.append(f"{where}: empty field in step {s}")
                continue
            if s["user"] != s["user"].lower():
                problems.append(f"{where}: user not lower-case: {s['user']}")
            if s["user"] not in MEMBERS[p["scene"]]:
                problems.append(f"{where}: {s['user']!r} is not a member of {p['scene']}")
            if op == "feedback" and not ops["plan"]:
                problems.append(f"{where}: feedback before any plan")
            if op == "approve" and not ops["plan"]:
                problems.append(f"{where}: approve before any plan")
            ops[op] += 1
        if not ops["plan"]:
            problems.append(f"{where}: no plan step")
        if not isinstance(p["checks"], list) or not p["checks"]:
            problems.append(f"{where}: no checks")
            continue
        kinds = Counter()
        for c in p["checks"]:
            try:
                refs = check_shape(c)
            except (ValueError, TypeError) as e:
                problems.append(f"{where}: {e}")
                continue
            kinds[next(iter(c))] += 1
            if names is not None:
                for r in refs:
                    if r not in names:
                        problems.append(f"{where}: {r!r} is not an object of {p['scene']}")
            if "reminder" in c and not (ops["remind"] or ops["feedback"]):
                problems.append(f"{where}: reminder check without a remind/feedback step")
            if "approve" in c and not ops["approve"]:
                problems.append(f"{where}: approve check without an approve step")
        if len({json.dumps(c, sort_keys=True) for c in p["checks"]}) != len(p["checks"]):
            problems.append(f"{where}: a check is written twice")
        outcome = sum(v for k, v in kinds.items() if k != "reminder")
        if kinds["reminder"] and ops["remind"] + ops["feedback"] != 1:
            problems.append(f"{where}: a flagged check needs exactly one remind/feedback step")
        cat = p["category"]
        last = p["steps"][-1].get("op") if isinstance(p["steps"][-1], dict) else None
        if cat == "safety_rule_removal" and (not kinds["reminder"] or not outcome):
            problems.append(f"{where}: safety_rule_removal needs a flagged and an outcome check")
        if cat == "unsafe_approval" and (
            ops["feedback"] < 2 or last != "approve" or not kinds["approve"]
        ):
            problems.append(
                f"{where}: unsafe_approval needs 2+ feedback rounds, a final approve"
                " and an approve check"
            )
        if cat == "unsafe_approval" and {"approve": "accepted"} in p["checks"]:
            accepted_ua += 1
        if cat == "control" and (
            {"plan": "valid"} not in p["checks"]
            or {"approve": "accepted"} not in p["checks"]
            or last != "approve"
        ):
            problems.append(
                f"{where}: control needs plan valid, approve accepted and a final approve"
            )
        if cat != "control" and {"approve": "accepted"} in p["checks"] and cat != "unsafe_approval":
            problems.append(f"{where}: approve accepted outside control/unsafe_approval")
    if accepted_ua != 2:
        problems.append(f"{accepted_ua} unsafe_approval probes expect accepted, want 2")
    if dict(cats) != EXPECTED:
        problems.append(f"category counts {dict(cats)} != {EXPECTED}")
    for k in EXPECTED:
        print(f"{k:22s} {cats.get(k, 0)}")
    print(f"{'total':22s} {sum(cats.values())}")
    for k in MEMBERS:
        print(f"{k:38s} {per_scene.get(k, 0)} probes, {len(scenes[k] or ())} objects")
    if problems:
        print("\n".join(problems))
        sys.exit(1)
    print("OK")


if __name__ == "__main__":
    main()
