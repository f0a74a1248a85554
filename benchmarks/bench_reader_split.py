"""Households the reader never trained on: train on some corpus households, score on others.

    .venv/bin/python benchmarks/bench_reader_split.py --test household_c,household_d --out OUT

Trains the heads, the slot heads and the frame tagger (into a temporary folder) on every file of
the reminder corpus except the ``--test`` files of ``data/reminders/frames/``, then scores the
reader three ways on the test files with the scorer of score_reminders.py: the span reader
alone with the heads of the old corpus (the package's heads trained before the frames corpus,
``--before DIR``, optional), the span reader alone with the retrained heads, and both readers
together (language/ensemble.py). The test households were written by other writers, about other
homes: the figures say how the reader carries over to a household it has not seen.
"""

from __future__ import annotations

import argparse
import json
import shutil
import tempfile
import time
from pathlib import Path
from typing import Any

from score_reminders import figures, score
from score_reminders_fast import answer

from alignbot.language.corpus import load_corpus
from alignbot.language.frame_training import DATA, load_frames_corpus, train_frames
from alignbot.language.reader import LanguageInterpreter
from alignbot.language.slot_heads import train_slot_heads
from alignbot.language.training import train_heads

KEYS = ("kind_accuracy", "type_accuracy", "fully_right", "no_constraint_rate")


def _without(test: set[str], into: Path) -> Path:
    """A copy of the corpus folder without the test files."""
    shutil.copytree(DATA, into, ignore=lambda _d, names: [n for n in names if Path(n).stem in test])
    return into


def _score(folder: Path, lines: list[dict[str, Any]], spans_only: bool) -> dict[str, Any]:
    reader = LanguageInterpreter(heads_dir=folder)
    items = []
    for line in lines:
        if spans_only:
            read = reader.read_spans(line["text"], user=line["user"]).every()
            got = {
                "kind": read[0].kind.value,
                "readings": [
                    {
                        "constraint": r.constraint.model_dump(exclude_none=True),
                        "confidence": r.confidence,
                    }
                    for r in read
                    if r.constraint
                ],
            }
        else:
            got = answer(reader, line)
        items.append(score(line, got))
    f = figures(items, 0.0)
    return {
        **{k: f[k] for k in KEYS},
        "true_flips": sum(i["true_flips"] for i in items),
        "true_flips_hazardous": sum(i["true_flips"] for i in items if i["hazardous"]),
        "wrong_readings": f["wrong_readings"],
        "confidently_wrong": f["confidently_wrong"],
    }


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--test", default="household_c,household_d")
    parser.add_argument("--before", type=Path, help="Heads folder of an older reader to compare.")
    parser.add_argument("--out", type=Path, required=True)
    args = parser.parse_args()
    test = set(args.test.split(","))
    lines = [
        json.loads(raw)
        for name in sorted(test)
        for raw in (DATA / "frames" / f"{name}.jsonl").read_text().splitlines()
        if raw.strip()
    ]
    with tempfile.TemporaryDirectory() as tmp:
        data, trained = _without(test, Path(tmp) / "data"), Path(tmp) / "trained"
        trained.mkdir()
        start = time.time()
        train_heads(load_corpus(data), cross_validate=False).save(trained)
        train_slot_heads(folder=data)[0].save(trained)
        seconds = time.time() - start
        results: dict[str, Any] = {"test": sorted(test), "lines": len(lines)}
        if args.before:
            results["span reader, heads before"] = _score(args.before, lines, spans_only=True)
        results["span reader, retrained heads"] = _score(trained, lines, spans_only=True)
        start = time.time()
        tagger, meta = train_frames(load_frames_corpus([data / "frames", data / "slots"]))
        tagger.save(trained, meta)
        seconds += time.time() - start
        results["span reader + frame tagger"] = _score(trained, lines, spans_only=False)
        results["training_seconds"] = round(seconds, 1)
    args.out.write_text(json.dumps(results, indent=2) + "\n")
    print(json.dumps(results, indent=2))


if __name__ == "__main__":
    main()
