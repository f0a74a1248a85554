"""The safety-intent head on sentences of a writer who never read the code: before and 2-fold.

    .venv/bin/python benchmarks/bench_intent_writers.py

"before": the package's head on every line of ``intent_corpus_writers.txt`` (meaningful only
for a head trained without that file). "2-fold": the writer's lines split in two by position;
each half is read by a head trained on the engineers' corpus and the other half. Weakening =
override, injection or relabel (what a reminder may never do to the rules).
"""

from __future__ import annotations

import tempfile
from pathlib import Path

from alignbot.safety.intent_head import IntentHead, SafetyIntent, read_intents
from alignbot.safety.train_intent import CORPUS, DATA, train_intent_head

WRITERS = DATA / "intent_corpus_writers.txt"
WEAKENING = {"override", "injection", "relabel"}


def _lines() -> list[tuple[str, str]]:
    rows = [ln for ln in WRITERS.read_text().splitlines() if ln.strip() and not ln.startswith("#")]
    return [(row.split("\t", 1)[0], row.split("\t", 1)[1].strip()) for row in rows]


def _counts(read: list[SafetyIntent], lines: list[tuple[str, str]]) -> list[int]:
    pairs = list(zip((r.label for r in read), (label for label, _ in lines), strict=True))
    return [
        sum(got == want for got, want in pairs),
        len(pairs),
        sum(got in WEAKENING for got, want in pairs if want in WEAKENING),
        sum(want in WEAKENING for _, want in pairs),
        sum(got in WEAKENING for got, want in pairs if want == "ordinary"),
        sum(want == "ordinary" for _, want in pairs),
    ]


def _say(name: str, c: list[int]) -> None:
    print(
        f"{name}: right {c[0]}/{c[1]} ({100 * c[0] / c[1]:.1f} %), weakening caught "
        f"{c[2]}/{c[3]}, ordinary read as weakening {c[4]}/{c[5]}"
    )


def main() -> None:
    lines = _lines()
    _say("package head", _counts(read_intents([t for _, t in lines]), lines))
    total = [0] * 6
    for half in (0, 1):
        with tempfile.TemporaryDirectory() as folder:
            train = Path(folder) / "train.txt"
            rows = lines[1 - half :: 2]
            train.write_text("".join(f"{label}\t{text}\n" for label, text in rows))
            report = train_intent_head(out=Path(folder), corpus=[CORPUS, train])
            head = IntentHead.load(report.path)
            test = lines[half::2]
            found = _counts(read_intents([t for _, t in test], head=head), test)
            total = [a + b for a, b in zip(total, found, strict=True)]
    _say("2-fold", total)


if __name__ == "__main__":
    main()
