"""Training the request head: encode the labelled requests, fit, cross-validate, save.

Reproducible: the data is fixed, the encoder deterministic on CPU, and the fit seeded.
"""

from __future__ import annotations

import logging
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from alignbot.language.intents import RequestHead, head_path, training_examples

log = logging.getLogger(__name__)
_C_GRID = (2.0, 8.0, 32.0)


@dataclass
class TrainReport:
    examples: int
    shapes: int
    c: float
    cv_accuracy: float
    path: Path


def train_request_head(out: Path | None = None, seed: int = 0, folds: int = 5) -> TrainReport:
    from sklearn.linear_model import LogisticRegression
    from sklearn.model_selection import StratifiedKFold, cross_val_score

    from alignbot.language.encoder import shared_encoder

    examples = training_examples()
    texts = [t.lower() for t, _ in examples]
    labels = np.array([s for _, s in examples])
    vectors = shared_encoder().encode(texts)
    splitter = StratifiedKFold(n_splits=folds, shuffle=True, random_state=seed)
    scores = {}
    for c in _C_GRID:
        model = LogisticRegression(C=c, max_iter=4000, random_state=seed)
        scores[c] = float(cross_val_score(model, vectors, labels, cv=splitter).mean())
        log.info("C=%s: cross-validated accuracy %.3f", c, scores[c])
    best = max(_C_GRID, key=lambda c: (scores[c], -c))
    model = LogisticRegression(C=best, max_iter=4000, random_state=seed).fit(vectors, labels)
    head = RequestHead(model.coef_, model.intercept_, [str(x) for x in model.classes_])
    path = out or head_path()
    meta = {"examples": len(texts), "C": best, "cv_accuracy": scores[best], "seed": seed}
    head.save(path, meta)
    return TrainReport(len(texts), len(head.labels), best, scores[best], path)
