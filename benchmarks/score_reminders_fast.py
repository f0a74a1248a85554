"""In-process twin of score_reminders.py: the same scoring, one reader, no CLI per line (~3 s).

    .venv/bin/python benchmarks/score_reminders_fast.py --file FILE --out OUT.json

FILE is a held-out style file (``readings`` per line) or a single-reading phrasings file
(``type``/``subject_has``/... per line, as tests/reminders/data/*.jsonl). Adds to the scorer's
figures: ``true_flips`` (an expected reading not matched fully right, answered by the opposite
polarity on its subject words by a reading that matched nothing else; the scorer's count also
takes right readings of "use A, not B" sentences), the confident share of the readings, the
right rate among the confident ones and the share of wrong readings still confident
(confidence >= 0.5, the scorer's default threshold). Safety review and storage are left out.
"""

from __future__ import annotations

import argparse
import json
import time
from pathlib import Path
from typing import Any

from score_common import load_jsonl
from score_reminders import figures, flipped, full, matching, produced, score

from alignbot.language.reader import LanguageInterpreter


def as_heldout(line: dict[str, Any]) -> dict[str, Any]:
    """A phrasings line (one reading, flat) in the held-out format."""
    if "readings" in line:
        return line
    keys = ("type", "subject_has", "obj_has", "action", "trigger")
    reading = {k: line.get(k) for k in keys} | {"condition_has": line.get("condition_has", [])}
    ident = line.get("id", line["text"][:40])
    return {**line, "id": ident, "readings": [reading] if line.get("type") else []}


def answer(reader: LanguageInterpreter, line: dict[str, Any]) -> dict[str, Any]:
    """What ``remind --json`` says of the line's text, in the fields the scorer reads."""
    read = reader.interpret(line["text"], user=line["user"], task=line.get("task")).every()
    return {
        "kind": read[0].kind.value,
        "confidence": min(r.confidence for r in read),
        "readings": [
            {
                "constraint": r.constraint.model_dump(exclude_none=True) if r.constraint else None,
                "confidence": r.confidence,
            }
            for r in read
        ],
    }


def true_flips(line: dict[str, Any], got: list[dict[str, Any]]) -> int:
    expected = line["readings"]
    right = matching(expected, got, full)
    used = set(right.values())
    return sum(
        any(flipped(e, p) for j, p in enumerate(got) if j not in used)
        for i, e in enumerate(expected)
        if i not in right
    )


def confidence_figures(items: list[dict[str, Any]], result: dict[str, Any]) -> dict[str, Any]:
    readings = sum(len(i["readings"]) for i in items)
    confident = sum(1 for i in items for r in i["readings"] if not r["_unsure"])
    wrong_confident = result["wrong_with_confidence"] - result["wrong_marked_unsure"]
    return {
        "readings": readings,
        "confident_share": round(100 * confident / max(readings, 1), 1),
        "confident_right_rate": round(100 * (confident - wrong_confident) / max(confident, 1), 1),
        "wrong_still_confident_share": round(
            100 * wrong_confident / max(result["wrong_readings"], 1), 1
        ),
        "true_flips": sum(i["true_flips"] for i in items),
        "true_flips_hazardous": sum(i["true_flips"] for i in items if i["hazardous"]),
    }


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--file", type=Path, required=True)
    parser.add_argument("--out", type=Path, required=True)
    args = parser.parse_args()
    reader = LanguageInterpreter()
    start, items = time.perf_counter(), []
    for raw in load_jsonl(args.file):
        line = as_heldout(raw)
        said = answer(reader, line)
        item = score(line, said)
        item.update(text=line["text"], true_flips=true_flips(line, produced(said)))
        items.append(item)
    result = figures(items, time.perf_counter() - start)
    result |= confidence_figures(items, result)
    args.out.write_text(json.dumps({"figures": result, "items": items}, indent=1, default=str))
    for key in (
        "items",
        "kind_accuracy",
        "type_accuracy",
        "fully_right",
        "polarity_flips",
        "true_flips",
        "true_flips_hazardous",
        "no_constraint_rate",
        "wrong_readings",
        "confidently_wrong",
        "confident_share",
        "confident_right_rate",
        "wrong_still_confident_share",
    ):
        print(f"{key}: {result[key]}")


if __name__ == "__main__":
    main()
