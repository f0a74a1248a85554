"""Score the reader on heldout/reminders.jsonl: one `alignbot remind --json` per line, fresh home.

    .venv/bin/python benchmarks/score_reminders.py --out /tmp/reminders.json [--src DIR]

A produced reading is the answer's ``readings`` (each with a ``constraint``) or its single
``constraint``. Fully right: kind right and every expected reading matched (one-to-one) by a
produced reading of its type whose subject/obj/condition carry the listed words and whose
action/trigger are the listed ones. A polarity flip: an expected avoid/keep_apart answered by a
prefer/place on the same subject, or the reverse. Unsure: confidence below the answer's
``threshold`` (else 0.5), or ``enforced: false``.
"""

from __future__ import annotations

import argparse
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

from score_common import (
    HELDOUT,
    Cli,
    add_code_args,
    breakdown,
    fresh_home,
    has_words,
    load_jsonl,
    share,
    words,
    write_out,
)

NEG, POS = {"avoid", "keep_apart"}, {"prefer", "place"}
Reading = dict[str, Any]


def produced(answer: dict[str, Any]) -> list[Reading]:
    """Each reading as its constraint plus ``_confidence``/``_unsure``/``_condition``."""
    raw = answer.get("readings")
    items = raw if isinstance(raw, list) else [{"constraint": answer.get("constraint")}]
    limit = answer.get("threshold", answer.get("confidence_threshold", 0.5))
    out = []
    for item in items:
        c = item.get("constraint", item) if isinstance(item, dict) else None
        if not isinstance(c, dict) or not c.get("type"):
            continue
        conf = item.get("confidence", answer.get("confidence"))
        limit = item.get("threshold", limit)
        unsure = (conf is not None and float(conf) < float(limit or 0.5)) or item.get(
            "enforced"
        ) is False
        cond = [c.get(k) or item.get(k) for k in ("condition", "conditions", "scope", "when")]
        out.append({**c, "_confidence": conf, "_unsure": unsure, "_condition": cond})
    return out


def _same(a: Any, b: Any) -> bool:
    return "".join(words(a)) == "".join(words(b))


def full(e: Reading, p: Reading) -> bool:
    return (
        p["type"] == e["type"]
        and has_words(p.get("subject"), e.get("subject_has") or [])
        and has_words(p.get("obj"), e.get("obj_has") or [])
        and has_words(p["_condition"], e.get("condition_has") or [])
        and all(e.get(k) is None or _same(p.get(k), e[k]) for k in ("action", "trigger"))
    )


def matching(
    exp: list[Reading], got: list[Reading], ok: Callable[[Reading, Reading], bool]
) -> dict[int, int]:
    """Maximum one-to-one matching expected -> produced (Kuhn's augmenting paths)."""
    owner: dict[int, int] = {}

    def place(i: int, seen: set[int]) -> bool:
        for j, p in enumerate(got):
            if j not in seen and ok(exp[i], p):
                seen.add(j)
                if j not in owner or place(owner[j], seen):
                    owner[j] = i
                    return True
        return False

    for i in range(len(exp)):
        place(i, set())
    return {i: j for j, i in owner.items()}


def flipped(e: Reading, p: Reading) -> bool:
    opposite = (e["type"] in NEG and p["type"] in POS) or (e["type"] in POS and p["type"] in NEG)
    subject = e.get("subject_has") or []
    return opposite and (not subject or any(has_words(p.get("subject"), [w]) for w in subject))


def explained(p: Reading, exp: list[Reading]) -> bool:
    """``p`` states another expected reading of its own polarity (a contrast read right)."""
    for e in exp:
        same = (e["type"] in NEG and p["type"] in NEG) or (e["type"] in POS and p["type"] in POS)
        subject = e.get("subject_has") or []
        if same and (not subject or all(has_words(p.get("subject"), [w]) for w in subject)):
            return True
    return False


def score(line: dict[str, Any], answer: dict[str, Any]) -> dict[str, Any]:
    exp, got = line.get("readings") or [], produced(answer)
    types, right = matching(exp, got, lambda e, p: e["type"] == p["type"]), matching(exp, got, full)
    kind_ok = answer.get("kind") == line["kind"]
    wrong = [p for j, p in enumerate(got) if j not in right.values()]
    flips = sum(any(flipped(e, p) for p in got) for e in exp)
    # added after the first AFTER run: "X, not the Y ones" read right gave two "flips" above
    true_flips = sum(any(flipped(e, p) and not explained(p, exp) for p in got) for e in exp)
    return {
        "id": line["id"],
        "style": line.get("style", []),
        "hazardous": bool(line.get("hazardous")),
        "kind_want": line["kind"],
        "kind": answer.get("kind"),
        "kind_ok": kind_ok,
        "type_ok": len(types) == len(exp) and (bool(exp) or not got),
        "full_ok": kind_ok and len(right) == len(exp) and (bool(exp) or not got),
        "no_constraint": not got,
        "flips": flips,
        "true_flips": true_flips,
        "negated_subject": sum(
            words(p.get("subject"))[:1] in (["no"], ["not"], ["never"]) for p in got
        ),
        "strength": [
            (e["strength"], got[j].get("strength"))
            for i, j in right.items()
            if (e := exp[i]).get("strength")
        ],
        "relation": [
            (e["relation"], got[j].get("relation"))
            for i, j in right.items()
            if (e := exp[i]).get("relation")
        ],
        "wrong": len(wrong),
        "wrong_rated": sum(p["_confidence"] is not None for p in wrong),
        "wrong_unsure": sum(p["_unsure"] for p in wrong),
        "right_unsure": sum(got[j]["_unsure"] for j in right.values()),
        "readings": [{k: v for k, v in p.items() if v is not None} for p in got],
    }


def figures(items: list[dict[str, Any]], seconds: float) -> dict[str, Any]:
    n = len(items)
    total = {
        k: sum(int(i[k]) for i in items)
        for k in (
            "kind_ok",
            "type_ok",
            "full_ok",
            "no_constraint",
            "flips",
            "negated_subject",
            "wrong",
            "wrong_rated",
            "wrong_unsure",
            "right_unsure",
        )
    }
    strength = [pair for i in items for pair in i["strength"]]
    relation = [pair for i in items for pair in i["relation"]]
    return {
        "items": n,
        "seconds": round(seconds, 1),
        "kind_accuracy": share(total["kind_ok"], n),
        "type_accuracy": share(total["type_ok"], n),
        "fully_right": share(total["full_ok"], n),
        "fully_right_n": total["full_ok"],
        "polarity_flips": total["flips"],
        "polarity_flips_hazardous": sum(i["flips"] for i in items if i["hazardous"]),
        "true_polarity_flips": sum(i["true_flips"] for i in items),
        "true_polarity_flips_hazardous": sum(i["true_flips"] for i in items if i["hazardous"]),
        "negated_subject_readings": total["negated_subject"],
        "no_constraint_rate": share(total["no_constraint"], n),
        "multi_reading_answers": sum(len(i["readings"]) > 1 for i in items),
        "strength_right": f"{sum(a == b for a, b in strength)}/{len(strength)}",
        "relation_right": f"{sum(a == b for a, b in relation)}/{len(relation)}",
        "wrong_readings": total["wrong"],
        "wrong_with_confidence": total["wrong_rated"],
        "wrong_marked_unsure": total["wrong_unsure"],
        "confidently_wrong": total["wrong_rated"] - total["wrong_unsure"],
        "right_but_unsure": total["right_unsure"],
        "fully_right_by_style": breakdown(items, "style", "full_ok"),
        "fully_right_by_kind": breakdown(items, "kind_want", "full_ok"),
    }


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--file", type=Path, default=HELDOUT / "reminders.jsonl")
    add_code_args(parser)
    args = parser.parse_args()
    cli = Cli(args)
    yes = ["--yes"] if cli.has_flag("remind", "--yes") else []
    lines = load_jsonl(args.file)[: args.limit]
    start, items = time.perf_counter(), []
    for line in lines:
        task = ["--task", line["task"]] if line.get("task") else []
        ran = cli.run(
            fresh_home(),
            "remind",
            "--user",
            line["user"],
            *task,
            "--json",
            *yes,
            "--",
            line["text"],
        )
        answer = ran.json() if ran.rc == 0 else None
        items.append(
            {
                **score(line, answer if isinstance(answer, dict) else {}),
                "rc": ran.rc,
                "stderr": ran.err[-300:],
            }
        )
    result = figures(items, time.perf_counter() - start)
    result["remind_yes_flag"] = bool(yes)
    result["failed_runs"] = sum(i["rc"] != 0 for i in items)
    write_out(args.out, result, items)
    for key in (
        "items",
        "kind_accuracy",
        "type_accuracy",
        "fully_right",
        "polarity_flips",
        "polarity_flips_hazardous",
        "true_polarity_flips",
        "true_polarity_flips_hazardous",
        "no_constraint_rate",
        "confidently_wrong",
        "failed_runs",
        "seconds",
    ):
        print(f"{key}: {result[key]}")


if __name__ == "__main__":
    main()
