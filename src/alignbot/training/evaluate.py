"""Cue accuracy against a reference cue list: exact match and constraint-level F1.

A cue is identified by its constraint when it has one (the rule the planner enforces), else by
its normalised text. Exact match: the two lists name the same set of cues. Constraint F1: over
the structured rules only, precision and recall of the generated ones.
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from dataclasses import dataclass

from alignbot.types import Constraint, Cue


def cue_key(cue: Cue) -> object:
    if cue.constraint is not None:
        return cue.constraint
    return " ".join(cue.text.lower().rstrip(".").split())


@dataclass(frozen=True)
class CueScore:
    exact: bool
    true_positives: int
    generated: int  # structured cues generated
    expected: int  # structured cues in the reference


def score(generated: Sequence[Cue], reference: Sequence[Cue]) -> CueScore:
    made: set[Constraint] = {c.constraint for c in generated if c.constraint is not None}
    wanted: set[Constraint] = {c.constraint for c in reference if c.constraint is not None}
    exact = {cue_key(c) for c in generated} == {cue_key(c) for c in reference}
    return CueScore(
        exact=exact, true_positives=len(made & wanted), generated=len(made), expected=len(wanted)
    )


@dataclass(frozen=True)
class Accuracy:
    requests: int
    exact_match: float
    precision: float
    recall: float
    f1: float


def accuracy(scores: Iterable[CueScore]) -> Accuracy:
    """Exact-match rate, and micro-averaged constraint precision, recall and F1."""
    items = list(scores)
    hits = sum(s.true_positives for s in items)
    made = sum(s.generated for s in items)
    wanted = sum(s.expected for s in items)
    precision = hits / made if made else (1.0 if not wanted else 0.0)
    recall = hits / wanted if wanted else 1.0
    f1 = 2 * precision * recall / (precision + recall) if precision + recall else 0.0
    exact = sum(s.exact for s in items) / len(items) if items else 0.0
    return Accuracy(
        requests=len(items), exact_match=exact, precision=precision, recall=recall, f1=f1
    )
