"""Fit the frame tagger (language/frame_tagger.py) on labelled readings, reproducibly.

Corpus: every ``*.jsonl`` under ``data/reminders/frames/`` (the held-out format: ``text``,
``user``, ``readings``) and the single-reading phrasings of ``data/reminders/slots/``. The tagger
is scikit-learn's ``MLPClassifier`` (one hidden layer, seeded, early stopping on a tenth of the
words); the span-type head is a logistic regression. Only the weights are saved.
"""

from __future__ import annotations

import hashlib
import json
import logging
from pathlib import Path
from typing import Any

import numpy as np

from alignbot.language.encoder import shared_encoder
from alignbot.language.frame_labels import TAGS, word_tags
from alignbot.language.frame_tagger import FrameTagger, Softmax, span_features
from alignbot.language.frame_words import word_features

log = logging.getLogger(__name__)
DATA = Path(__file__).parent / "data" / "reminders"
SEED = 13
HIDDEN = 256


def _as_lines(raw: dict[str, Any]) -> dict[str, Any]:
    if "readings" in raw:
        return raw
    reading = {k: raw.get(k) for k in ("type", "subject_has", "obj_has", "action", "trigger")}
    return {**raw, "readings": [reading] if raw.get("type") else []}


def load_frames_corpus(folders: list[Path] | None = None) -> list[dict[str, Any]]:
    lines: list[dict[str, Any]] = []
    for folder in folders or [DATA / "frames", DATA / "slots"]:
        for path in sorted(folder.glob("*.jsonl")):
            with path.open(encoding="utf-8") as handle:
                lines += [_as_lines(json.loads(raw)) for raw in handle if raw.strip()]
    return lines


def slot_words(lines: list[dict[str, Any]]) -> frozenset[str]:
    """Every word the corpus names as a subject, obj or condition (what a typo is spelt to)."""
    known: set[str] = set()
    for line in lines:
        for reading in line.get("readings") or []:
            for key in ("subject_has", "obj_has", "condition_has"):
                known.update(str(w).lower() for w in reading.get(key) or [])
    return frozenset(w for w in known if w.isalpha())


def _softmax_head(x: np.ndarray, y: list[str], seed: int) -> Softmax:
    from sklearn.linear_model import LogisticRegression

    if len(set(y)) < 2:  # one class only: a constant head
        return Softmax(np.zeros((2, x.shape[1])), np.array([10.0, 0.0]), [y[0], "none"])
    model = LogisticRegression(C=2.0, max_iter=3000, random_state=seed).fit(x, y)
    coef = model.coef_ if len(model.classes_) > 2 else np.vstack([-model.coef_, model.coef_])
    bias = (
        model.intercept_
        if len(model.classes_) > 2
        else np.array([-model.intercept_[0], model.intercept_[0]])
    )
    return Softmax(
        coef.astype(np.float32), bias.astype(np.float32), [str(c) for c in model.classes_]
    )


def train_frames(
    lines: list[dict[str, Any]], seed: int = SEED
) -> tuple[FrameTagger, dict[str, Any]]:
    from sklearn.neural_network import MLPClassifier

    names = TAGS
    xs, ys, typed, types = [], [], [], []
    for line in lines:
        tagging = word_tags(line)
        words, features = word_features(line["text"])
        if not words:
            continue
        xs.append(features)
        ys += tagging.tags
        sentence = shared_encoder().encode([line["text"]])[0]
        for start, end, kind in tagging.subjects:
            typed.append(span_features(features, sentence, start, end))
            types.append(kind)
    x = np.vstack(xs)
    model = MLPClassifier(
        hidden_layer_sizes=(HIDDEN,),
        alpha=1e-3,
        early_stopping=True,
        validation_fraction=0.1,
        max_iter=200,
        random_state=seed,
    ).fit(x, ys)
    # the network knows only the tags it saw; unseen ones get no probability
    out_w = np.full((HIDDEN, len(names)), 0.0, dtype=np.float32)
    out_b = np.full(len(names), -30.0, dtype=np.float32)
    for j, tag in enumerate(model.classes_):
        out_w[:, names.index(tag)] = model.coefs_[1][:, j]
        out_b[names.index(tag)] = model.intercepts_[1][j]
    span_type = _softmax_head(np.stack(typed), types, seed)
    tagger = FrameTagger(
        model.coefs_[0].astype(np.float32),
        model.intercepts_[0].astype(np.float32),
        out_w,
        out_b,
        names,
        span_type,
        slot_words(lines),
    )
    digest = hashlib.sha256(json.dumps([line["text"] for line in lines]).encode()).hexdigest()[:16]
    meta = {
        "seed": seed,
        "lines": len(lines),
        "words": int(x.shape[0]),
        "corpus_sha256_16": digest,
        "validation_accuracy": round(float(model.best_validation_score_), 4),
    }
    return tagger, meta
