"""Trained heads on sentence features: kind, constraint type, polarity, strength, condition.

Each head is a multinomial logistic regression (scikit-learn at training time); its weights are
saved to one ``.npz`` so that reading needs numpy only. ``predict`` gives every class with its
probability; the probabilities are calibrated enough to gate enforcement (docs/language.md has
the cross-validated reliability figures).
"""

from __future__ import annotations

import json
from dataclasses import dataclass
from pathlib import Path

import numpy as np

HEAD_NAMES = ("kind", "type", "polarity", "strength", "condition")
NONE = "none"  # the class label of "no constraint" / "no strength" / "no condition"


@dataclass(frozen=True)
class Head:
    name: str
    classes: tuple[str, ...]
    coef: np.ndarray  # classes x features (one row for a binary head)
    intercept: np.ndarray

    def proba(self, features: np.ndarray) -> np.ndarray:
        logits = features @ self.coef.T + self.intercept
        if len(self.classes) == 2 and logits.shape[1] == 1:
            p = 1.0 / (1.0 + np.exp(-logits[:, 0]))
            return np.stack([1.0 - p, p], axis=1)
        logits = logits - logits.max(axis=1, keepdims=True)
        e = np.exp(logits)
        return e / e.sum(axis=1, keepdims=True)


@dataclass(frozen=True)
class Prediction:
    label: str
    probability: float
    margin: float  # over the runner-up class
    distribution: dict[str, float]

    def p(self, label: str) -> float:
        return self.distribution.get(label, 0.0)


@dataclass(frozen=True)
class Heads:
    heads: dict[str, Head]
    meta: dict[str, object]

    def predict(self, features: np.ndarray) -> list[dict[str, Prediction]]:
        """Per row of ``features``: head name -> prediction."""
        rows: list[dict[str, Prediction]] = [{} for _ in range(features.shape[0])]
        for name, head in self.heads.items():
            probs = head.proba(features)
            for row, dist in zip(rows, probs, strict=True):
                order = np.argsort(-dist)
                runner = float(dist[order[1]]) if len(order) > 1 else 0.0
                row[name] = Prediction(
                    label=head.classes[order[0]],
                    probability=float(dist[order[0]]),
                    margin=float(dist[order[0]]) - runner,
                    distribution={c: float(p) for c, p in zip(head.classes, dist, strict=True)},
                )
        return rows

    def save(self, folder: Path) -> Path:
        folder.mkdir(parents=True, exist_ok=True)
        arrays: dict[str, np.ndarray] = {}
        for name, head in self.heads.items():
            arrays[f"{name}.coef"] = head.coef.astype(np.float32)
            arrays[f"{name}.intercept"] = head.intercept.astype(np.float32)
            arrays[f"{name}.classes"] = np.array(head.classes)
        np.savez_compressed(folder / "heads.npz", **arrays)  # type: ignore[arg-type]
        (folder / "heads.json").write_text(json.dumps(self.meta, indent=2, sort_keys=True) + "\n")
        return folder

    @classmethod
    def load(cls, folder: Path) -> Heads:
        data = np.load(folder / "heads.npz")
        heads = {}
        for name in HEAD_NAMES:
            if f"{name}.coef" in data:
                heads[name] = Head(
                    name=name,
                    classes=tuple(str(c) for c in data[f"{name}.classes"]),
                    coef=data[f"{name}.coef"],
                    intercept=data[f"{name}.intercept"],
                )
        meta = json.loads((folder / "heads.json").read_text())
        return cls(heads=heads, meta=meta)
