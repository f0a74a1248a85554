"""Trained slot heads: which candidate noun phrase of a reminder is its subject, which its obj.

Each candidate (language/chunks.py) is described by its encoder vector, its position features,
the constraint type the type head chose, and the type crossed with the positions (the subject
of an avoid follows the negator; the obj of a place follows "in"/"on"). Two binary logistic
regressions, trained from the slot words of the labelled phrasings
(``data/reminders/slots/*.jsonl``: ``text``, ``type``, ``subject_has``, ``obj_has``), score
them; the reader uses them where the grammar gives no subject, a pronoun or a doubtful span.
"""

from __future__ import annotations

import functools
import json
import logging
from dataclasses import dataclass
from importlib import resources
from pathlib import Path
from typing import Any, get_args

import numpy as np

from alignbot.language.chunks import Candidate, candidates
from alignbot.language.encoder import shared_encoder
from alignbot.language.heads import Head
from alignbot.reminders.morph import singular_word
from alignbot.types import ConstraintType

log = logging.getLogger(__name__)
SLOTS = ("subject", "obj")
TRAINED = Path(__file__).parent / "trained"
_TYPES: tuple[str, ...] = get_args(ConstraintType)


def describe(kind: str, found: list[Candidate]) -> np.ndarray:
    """Feature rows for the candidates of one sentence read as a ``kind`` rule."""
    if not found:
        return np.zeros((0, 0), dtype=np.float32)
    vectors = shared_encoder().encode([c.text for c in found])
    one_hot = np.asarray([1.0 if t == kind else 0.0 for t in _TYPES], dtype=np.float32)
    rows = [
        np.concatenate([v, c.features, one_hot, np.outer(one_hot, c.features).ravel()])
        for v, c in zip(vectors, found, strict=True)
    ]
    return np.stack(rows).astype(np.float32)


@dataclass(frozen=True)
class SlotHeads:
    heads: dict[str, Head]

    def best(self, text: str, kind: str, slot: str, avoid: str = "") -> tuple[str, float] | None:
        """The best-scored candidate for ``slot`` (not ``avoid``) and its share of the
        sentence's candidates (how clearly it is the one)."""
        found = [c for c in candidates(text) if c.text and c.text != avoid]
        if not found or slot not in self.heads:
            return None
        head = self.heads[slot]
        logits = (describe(kind, found) @ head.coef.T + head.intercept)[:, 0]
        # one of the candidates is the slot: a softmax over them says which, and how clearly
        share = np.exp(logits - logits.max())
        share /= share.sum()
        index = int(np.argmax(share))
        return found[index].text, float(share[index])

    def save(self, folder: Path) -> Path:
        folder.mkdir(parents=True, exist_ok=True)
        arrays = {}
        for name, head in self.heads.items():
            arrays[f"{name}.coef"] = head.coef.astype(np.float32)
            arrays[f"{name}.intercept"] = head.intercept.astype(np.float32)
        np.savez_compressed(folder / "slots.npz", **arrays)  # type: ignore[arg-type]
        return folder / "slots.npz"

    @classmethod
    def load(cls, folder: Path = TRAINED) -> SlotHeads:
        data = np.load(folder / "slots.npz")
        heads = {
            name: Head(name, ("no", "yes"), data[f"{name}.coef"], data[f"{name}.intercept"])
            for name in SLOTS
            if f"{name}.coef" in data
        }
        return cls(heads=heads)


@functools.cache
def load_slot_heads(folder: Path = TRAINED) -> SlotHeads | None:
    """The committed slot heads, or None before they are trained (the reader then keeps
    the grammar's spans)."""
    return SlotHeads.load(folder) if (folder / "slots.npz").exists() else None


def _forms(word: str) -> set[str]:
    word = word.lower()
    return {word, singular_word(word), word.replace("-", "")}


def carries(candidate: str, wanted: list[str]) -> bool:
    """Whether the candidate carries every wanted word (singular/plural-insensitive)."""
    have: set[str] = set()
    for w in candidate.lower().split():
        have |= _forms(w)
    joined = candidate.lower().replace(" ", "").replace("-", "")
    return bool(wanted) and all(
        bool(_forms(w) & have) or w.lower().replace("-", "").replace(" ", "") in joined
        for w in wanted
    )


def slot_examples(folder: Path | None = None) -> list[dict[str, Any]]:
    folder = folder or Path(str(resources.files("alignbot.language") / "data" / "reminders"))
    lines = []
    for path in sorted((folder / "slots").glob("*.jsonl")):
        lines += [json.loads(x) for x in path.read_text().splitlines() if x.strip()]
    for path in sorted((folder / "frames").glob("*.jsonl")):  # one-reading lines of that format
        for raw in path.read_text().splitlines():
            item = json.loads(raw) if raw.strip() else {}
            if len(item.get("readings") or []) == 1:
                lines.append({**item, **item["readings"][0]})
    return lines


def train_slot_heads(
    seed: int = 13, folder: Path | None = None
) -> tuple[SlotHeads, dict[str, object]]:
    """Fit the two slot heads; return them with their training figures."""
    from sklearn.linear_model import LogisticRegression

    heads: dict[str, Head] = {}
    report: dict[str, object] = {}
    examples = slot_examples(folder)
    for slot in SLOTS:
        xs, ys = [], []
        for line in examples:
            wanted = list(line.get(f"{slot}_has") or [])
            found = [c for c in candidates(str(line["text"])) if c.text]
            labels = [carries(c.text, wanted) for c in found]
            if not any(labels):
                continue  # the chunker missed it: nothing to learn from this line
            xs.append(describe(str(line["type"]), found))
            ys += labels
        x, y = np.vstack(xs), np.asarray(ys, dtype=int)
        model = LogisticRegression(
            C=1.0, max_iter=4000, class_weight="balanced", random_state=seed
        ).fit(x, y)
        heads[slot] = Head(
            slot,
            ("no", "yes"),
            np.asarray(model.coef_, dtype=np.float32),
            np.asarray(model.intercept_, dtype=np.float32),
        )
        report[slot] = {"sentences": len(xs), "candidates": len(y), "positives": int(y.sum())}
        log.info("slot head %s: %s", slot, report[slot])
    return SlotHeads(heads=heads), report
