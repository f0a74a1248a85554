"""Score reminder readers on a phrasing file (tests/reminders/phrasings.py schema).

    python benchmarks/bench_reminder_reader.py [FILE ...] [--reader offline|grammar]

Per file and reader: kind, type, fully right (kind + type + subject/object words), polarity
flips (a "don't" read as a "do" or the reverse), the share of readings at or above the
confidence threshold and how often those are fully right, and the time per reading.
"""

from __future__ import annotations

import argparse
import json
import statistics
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tests"))

from alignbot.reminders.base import INTERPRETERS  # noqa: E402
from reminders.phrasings import load, words_ok  # noqa: E402

DONT = {"avoid", "keep_apart"}
DO = {"prefer", "place", "require_before", "require_after", "require_at_end"}
FILES = [
    ROOT / "tests/reminders/data/heldout_phrasings.jsonl",
    ROOT / "tests/reminders/data/phrasings_dev.jsonl",
]


def paper_kinds(rows: list[dict[str, object]]) -> list[dict[str, object]]:
    """The rows with kinds relabelled by the paper's definitions (scripts/language_corpus.py)."""
    import importlib.util

    spec = importlib.util.spec_from_file_location("corpus", ROOT / "scripts/language_corpus.py")
    assert spec is not None and spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return [{**r, "kind": module._kind(r["kind"], r["text"])} for r in rows]


def score_file(
    path: Path, reader_name: str, threshold: float, paper: bool = False
) -> dict[str, object]:
    reader = INTERPRETERS.create(reader_name)
    rows = paper_kinds(load(path)) if paper else load(path)
    reader.interpret("warm up the model", user="sam")  # loading is not a reading
    tally = {"kind": 0, "type": 0, "full": 0, "flips": 0, "sure": 0, "sure_full": 0}
    tally |= {"rule": 0, "sure_rule": 0}
    times = []
    flips = []
    for row in rows:
        start = time.perf_counter()
        got = reader.interpret(row["text"], user=row["user"], task=row.get("task"))
        times.append(time.perf_counter() - start)
        got_type = got.constraint.type if got.constraint else None
        full = got.kind.value == row["kind"] and got_type == row["type"] and words_ok(row, got)
        tally["kind"] += got.kind.value == row["kind"]
        tally["type"] += got_type == row["type"]
        tally["full"] += full
        rule = got_type == row["type"] and words_ok(row, got)  # what enforcement depends on
        tally["rule"] += rule
        flip = (row["type"] in DONT and got_type in DO) or (row["type"] in DO and got_type in DONT)
        if flip:
            tally["flips"] += 1
            flips.append(
                f"{row['text']!r} -> {got_type} {got.constraint and got.constraint.subject}"
            )
        sure = got.confidence >= threshold
        tally["sure"] += sure
        tally["sure_full"] += sure and full
        tally["sure_rule"] += sure and rule
    n = len(rows)
    return {
        "file": path.name + (" (paper kinds)" if paper else ""),
        "reader": reader_name,
        "n": n,
        **{k: round(tally[k] / n, 3) for k in ("kind", "type", "rule", "full")},
        "polarity_flips": tally["flips"],
        "confident_share": round(tally["sure"] / n, 3),
        "confident_fully_right": round(tally["sure_full"] / max(tally["sure"], 1), 3),
        "confident_rule_right": round(tally["sure_rule"] / max(tally["sure"], 1), 3),
        "ms_median": round(1000 * statistics.median(times), 2),
        "ms_p95": round(1000 * sorted(times)[int(0.95 * (n - 1))], 2),
        "flip_examples": flips[:10],
    }


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("files", nargs="*", type=Path)
    parser.add_argument("--reader", action="append")
    parser.add_argument("--threshold", type=float, default=0.6)
    parser.add_argument("--paper-kinds", action="store_true", help="relabel kinds first")
    args = parser.parse_args()
    for path in args.files or FILES:
        for name in args.reader or ["offline", "grammar"]:
            print(json.dumps(score_file(path, name, args.threshold, args.paper_kinds)))


if __name__ == "__main__":
    main()
