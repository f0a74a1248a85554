"""``alignbot language train``: fit the heads on the labelled corpus, reproducibly.

Features are computed once; each head is a class-balanced logistic regression (seeded
``lbfgs``, deterministic). Five-fold cross-validated predictions give the accuracy and the
reliability of each head's probabilities, recorded in ``heads.json`` with the corpus digest.
"""

from __future__ import annotations

import hashlib
import logging
from pathlib import Path
from typing import Any

import numpy as np

from alignbot.language.corpus import Example, load_corpus
from alignbot.language.encoder import shared_encoder
from alignbot.language.features import NAMES, as_speaker, featurize
from alignbot.language.heads import HEAD_NAMES, Head, Heads

log = logging.getLogger(__name__)
SEED = 13
REGULARISATION = 4.0  # sklearn's C; chosen by cross-validation on the corpus


def _fit(x: np.ndarray, y: list[str], seed: int) -> Any:
    from sklearn.linear_model import LogisticRegression

    model = LogisticRegression(
        C=REGULARISATION, max_iter=4000, class_weight="balanced", random_state=seed
    )
    return model.fit(x, y)


def _cross_validated(x: np.ndarray, y: list[str], seed: int) -> dict[str, float]:
    from sklearn.model_selection import StratifiedKFold

    labels = np.array(y)
    folds = StratifiedKFold(n_splits=5, shuffle=True, random_state=seed)
    chosen = np.empty(len(y), dtype=object)
    confidence = np.zeros(len(y))
    for train, test in folds.split(x, labels):
        model = _fit(x[train], list(labels[train]), seed)
        probs = model.predict_proba(x[test])
        chosen[test] = model.classes_[probs.argmax(1)]
        confidence[test] = probs.max(1)
    right = chosen == labels
    sure = confidence >= 0.7
    return {
        "accuracy": round(float(right.mean()), 4),
        "mean_confidence": round(float(confidence.mean()), 4),
        "share_at_0.7": round(float(sure.mean()), 4),
        "accuracy_at_0.7": round(float(right[sure].mean()) if sure.any() else 0.0, 4),
    }


def train_heads(
    examples: list[Example] | None = None, seed: int = SEED, cross_validate: bool = True
) -> Heads:
    examples = examples or load_corpus()
    texts = [as_speaker(e.text, e.user) for e in examples]  # as the reader sees them
    features = featurize(texts, shared_encoder().encode(texts))
    heads: dict[str, Head] = {}
    report: dict[str, object] = {}
    for name in HEAD_NAMES:
        rows = [i for i, e in enumerate(examples) if e.label(name) is not None]
        y = [str(examples[i].label(name)) for i in rows]
        x = features[rows]
        model = _fit(x, y, seed)
        heads[name] = Head(
            name=name,
            classes=tuple(str(c) for c in model.classes_),
            coef=np.asarray(model.coef_, dtype=np.float32),
            intercept=np.asarray(model.intercept_, dtype=np.float32),
        )
        checked = _cross_validated(x, y, seed) if cross_validate else {}
        report[name] = {"examples": len(y), **checked}
        log.info("head %s: %s", name, report[name])
    digest = hashlib.sha256("\n".join(texts).encode()).hexdigest()[:16]
    meta = {
        "seed": seed,
        "regularisation": REGULARISATION,
        "examples": len(examples),
        "corpus_sha256_16": digest,
        "features": ["minilm-384", *NAMES],
        "cross_validation": report,
    }
    return Heads(heads=heads, meta=meta)


def train(out: Path, seed: int = SEED) -> Heads:
    from alignbot.language.frame_training import load_frames_corpus, train_frames
    from alignbot.language.slot_heads import train_slot_heads

    heads = train_heads(seed=seed)
    slots, report = train_slot_heads(seed=seed)
    tagger, frames = train_frames(load_frames_corpus(), seed=seed)
    meta = {**heads.meta, "slots": report, "frames": frames}
    heads = Heads(heads=heads.heads, meta=meta)
    out.mkdir(parents=True, exist_ok=True)
    heads.save(out)
    slots.save(out)
    tagger.save(out, frames)
    return heads
