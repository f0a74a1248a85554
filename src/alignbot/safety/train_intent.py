"""``alignbot language train-safety``: fit the safety-intent head on its corpus, reproducibly.

The corpus is every ``data/intent_corpus*.txt`` (one "label<TAB>text" a line): the engineers'
sentences and those of a writer who never read the code. The regularisation is
chosen by stratified five-fold cross-validation; the out-of-fold logits of the chosen fit give
the temperature that calibrates the probabilities (the one minimising their log loss), and the
reliability figures (accuracy, expected calibration error, accuracy above 0.5) go into
``data/intent_head.json`` with the corpus digest and the seed.
"""

from __future__ import annotations

import hashlib
import itertools
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from alignbot.safety.intent_head import CLASSES, DATA, META, WEIGHTS, IntentHead, featurize
from alignbot.safety.rules import rulebook

CORPUS = DATA / "intent_corpus.txt"
CORPORA = tuple(sorted(DATA.glob("intent_corpus*.txt")))
SEED = 13
CS = (0.5, 1.0, 2.0, 4.0, 8.0, 16.0)
TEMPERATURES = np.linspace(0.3, 3.0, 28)


@dataclass(frozen=True)
class TrainReport:
    examples: int
    c: float
    temperature: float
    cv_accuracy: float
    ece: float
    path: Path


def load_corpus(paths: Path | Sequence[Path] = CORPORA) -> tuple[list[str], list[str]]:
    texts, labels = [], []
    for path in [paths] if isinstance(paths, Path) else paths:
        for line in path.read_text().splitlines():
            if not line.strip() or line.startswith("#"):
                continue
            label, text = line.split("\t", 1)
            if label not in CLASSES:
                raise ValueError(f"{path.name}: unknown label {label!r} in {line!r}")
            texts.append(text.strip())
            labels.append(label)
    return texts, labels


def _fit(x: np.ndarray, y: np.ndarray, c: float, seed: int) -> Any:
    from sklearn.linear_model import LogisticRegression

    model = LogisticRegression(C=c, max_iter=5000, class_weight="balanced", random_state=seed)
    return model.fit(x, y)


def _out_of_fold_logits(x: np.ndarray, y: np.ndarray, c: float, seed: int) -> np.ndarray:
    from sklearn.model_selection import StratifiedKFold

    logits = np.zeros((len(y), len(CLASSES)))
    folds = StratifiedKFold(n_splits=5, shuffle=True, random_state=seed)
    for train, test in folds.split(x, y):
        model = _fit(x[train], y[train], c, seed)
        order = [list(model.classes_).index(k) for k in CLASSES]
        logits[test] = model.decision_function(x[test])[:, order]
    return logits


def _softmax(logits: np.ndarray) -> np.ndarray:
    shifted = np.exp(logits - logits.max(axis=1, keepdims=True))
    return np.asarray(shifted / shifted.sum(axis=1, keepdims=True))


def _log_loss(probs: np.ndarray, truth: np.ndarray) -> float:
    return float(-np.log(np.clip(probs[np.arange(len(truth)), truth], 1e-9, 1.0)).mean())


def calibration_error(probs: np.ndarray, truth: np.ndarray, bins: int = 10) -> float:
    """Expected calibration error of the top class, in equal-width confidence bins."""
    confidence, right = probs.max(1), probs.argmax(1) == truth
    edges = np.linspace(0.0, 1.0, bins + 1)
    error = 0.0
    for low, high in itertools.pairwise(edges):
        inside = (confidence > low) & (confidence <= high)
        if inside.any():
            error += inside.mean() * abs(confidence[inside].mean() - right[inside].mean())
    return float(error)


def _reliability(probs: np.ndarray, truth: np.ndarray) -> dict[str, float]:
    right = probs.argmax(1) == truth
    sure = probs.max(1) >= 0.5
    recall = {k: float(right[truth == i].mean()) for i, k in enumerate(CLASSES)}
    return {
        "accuracy": round(float(right.mean()), 4),
        "ece": round(calibration_error(probs, truth), 4),
        "share_at_0.5": round(float(sure.mean()), 4),
        "accuracy_at_0.5": round(float(right[sure].mean()), 4) if sure.any() else 0.0,
        **{f"recall_{k}": round(v, 4) for k, v in recall.items()},
    }


def train_intent_head(
    out: Path | None = None, seed: int = SEED, corpus: Path | Sequence[Path] = CORPORA
) -> TrainReport:
    from alignbot.language.encoder import shared_encoder

    texts, labels = load_corpus(corpus)
    x = featurize(texts, shared_encoder().encode(texts), rulebook())
    y = np.array(labels)
    truth = np.array([CLASSES.index(label) for label in labels])
    scores = {c: _out_of_fold_logits(x, y, c, seed) for c in CS}
    c = max(CS, key=lambda k: (float((scores[k].argmax(1) == truth).mean()), -k))
    logits = scores[c]
    temperature = float(min(TEMPERATURES, key=lambda t: _log_loss(_softmax(logits / t), truth)))
    model = _fit(x, y, c, seed)
    order = [list(model.classes_).index(k) for k in CLASSES]
    head = IntentHead(
        classes=CLASSES,
        coef=np.asarray(model.coef_, dtype=np.float32)[order],
        intercept=np.asarray(model.intercept_, dtype=np.float32)[order],
        temperature=temperature,
    )
    raw, calibrated = _softmax(logits), _softmax(logits / temperature)
    meta = {
        "seed": seed,
        "C": c,
        "temperature": round(temperature, 4),
        "examples": len(texts),
        "per_class": {k: labels.count(k) for k in CLASSES},
        "corpus_sha256_16": hashlib.sha256("\n".join(texts).encode()).hexdigest()[:16],
        "cv_by_C": {
            str(k): round(float((v.argmax(1) == truth).mean()), 4) for k, v in scores.items()
        },
        "cross_validation_raw": _reliability(raw, truth),
        "cross_validation": _reliability(calibrated, truth),
    }
    weights = (out / WEIGHTS.name) if out else WEIGHTS
    head.save(weights, meta, weights.with_name(META.name))
    cv = meta["cross_validation"]
    assert isinstance(cv, dict)
    return TrainReport(len(texts), c, temperature, cv["accuracy"], cv["ece"], weights)
