"""The frame tagger: which words of a reminder are a reading's subject (and of what type), an
obj, or a condition.

A one-hidden-layer network over each word's features (language/frame_words.py) gives a
distribution over the BIO tags of language/frame_labels.py; a Viterbi pass picks the best tag
sequence that is well formed (an ``I-X`` only after ``B-X`` or ``I-X``); a span-type head
says what type of reading each subject span is. Weights: ``trained/frames.npz`` (``alignbot
language train``), read with numpy only.
"""

from __future__ import annotations

import functools
import json
from dataclasses import dataclass, replace
from pathlib import Path

import numpy as np

from alignbot.language.encoder import shared_encoder
from alignbot.language.frame_labels import OUTSIDE
from alignbot.language.frame_words import CUES, WIDTH, Word, word_features

TRAINED = Path(__file__).parent / "trained"
FILE = "frames.npz"


@dataclass(frozen=True)
class Span:
    label: str  # "S" (a reading's subject), "OBJ" or "COND"
    start: int
    end: int  # exclusive
    probability: float  # mean over its words of the chosen tag's probability
    type_share: dict[str, float]  # for a subject: p(type) of its reading (the span-type head)


@dataclass(frozen=True)
class Tagged:
    words: list[Word]
    spans: list[Span]
    features: np.ndarray


@dataclass(frozen=True)
class Softmax:
    """A linear layer + softmax over named classes."""

    coef: np.ndarray  # classes x inputs
    intercept: np.ndarray
    classes: list[str]

    def probabilities(self, x: np.ndarray) -> np.ndarray:
        logits = x @ self.coef.T + self.intercept
        logits -= logits.max(-1, keepdims=True)
        e = np.exp(logits)
        return np.asarray(e / e.sum(-1, keepdims=True))

    def best(self, x: np.ndarray) -> tuple[str, float]:
        p = self.probabilities(x[None])[0]
        return self.classes[int(p.argmax())], float(p.max())


@dataclass(frozen=True)
class FrameTagger:
    hidden_w: np.ndarray
    hidden_b: np.ndarray
    out_w: np.ndarray
    out_b: np.ndarray
    tags: list[str]
    span_type: Softmax
    known_words: frozenset[str] = frozenset()  # the corpus's slot words: typos are spelt to them

    def tag_probabilities(self, features: np.ndarray) -> np.ndarray:
        hidden = np.maximum(features @ self.hidden_w + self.hidden_b, 0.0)
        logits = hidden @ self.out_w + self.out_b
        logits -= logits.max(-1, keepdims=True)
        e = np.exp(logits)
        return np.asarray(e / e.sum(-1, keepdims=True))

    def tag(self, text: str) -> Tagged:
        words, features = word_features(text)
        if not words:
            return Tagged(words, [], features)
        probs = self.tag_probabilities(features)
        path = viterbi(np.log(probs + 1e-9), self.tags)
        found = spans(path, probs, self.tags)
        sentence = shared_encoder().encode([text])[0]
        typed = []
        for span in found:
            if span.label == "S":
                p = self.span_type.probabilities(
                    span_features(features, sentence, span.start, span.end)[None]
                )[0]
                span = replace(
                    span, type_share=dict(zip(self.span_type.classes, map(float, p), strict=True))
                )
            typed.append(span)
        return Tagged(words, typed, features)

    def save(self, path: Path, meta: dict[str, object]) -> None:
        np.savez_compressed(
            path / FILE,
            hidden_w=self.hidden_w.astype(np.float16),
            hidden_b=self.hidden_b,
            out_w=self.out_w,
            out_b=self.out_b,
            type_w=self.span_type.coef,
            type_b=self.span_type.intercept,
        )
        names = {
            "tags": self.tags,
            "span_type": self.span_type.classes,
            "known_words": sorted(self.known_words),
        }
        (path / "frames.json").write_text(json.dumps({**names, **meta}, indent=2) + "\n")

    @classmethod
    def load(cls, path: Path) -> FrameTagger:
        w = np.load(path / FILE)
        names = json.loads((path / "frames.json").read_text())
        return cls(
            hidden_w=w["hidden_w"].astype(np.float32),
            hidden_b=w["hidden_b"],
            out_w=w["out_w"],
            out_b=w["out_b"],
            tags=list(names["tags"]),
            span_type=Softmax(w["type_w"], w["type_b"], list(names["span_type"])),
            known_words=frozenset(names.get("known_words", ())),
        )


CONTEXT = 4  # words each side of a subject that tell its reading's type


def span_features(features: np.ndarray, sentence: np.ndarray, start: int, end: int) -> np.ndarray:
    """What the span-type head sees of a subject: the sentence, the span's own states, the
    words just before and after it and their word-class cues."""
    own = features[start:end, : 2 * WIDTH].mean(0)
    left = features[max(0, start - CONTEXT) : start]
    right = features[end : end + CONTEXT]

    def context(rows: np.ndarray) -> np.ndarray:
        if not len(rows):
            return np.zeros(WIDTH + CUES, dtype=np.float32)
        return np.concatenate([rows[:, WIDTH : 2 * WIDTH].mean(0), rows[:, -CUES:].sum(0)])

    return np.concatenate([sentence, own, context(left), context(right)]).astype(np.float32)


@functools.cache
def load_frame_tagger(folder: Path = TRAINED) -> FrameTagger | None:
    return FrameTagger.load(folder) if (folder / FILE).exists() else None


def _allowed(previous: str, tag: str) -> bool:
    return not tag.startswith("I-") or (previous[2:] == tag[2:] and previous != OUTSIDE)


def viterbi(log_probs: np.ndarray, tags: list[str]) -> list[str]:
    """The most probable well-formed tag sequence."""
    n, k = log_probs.shape
    allowed = np.array([[_allowed(a, b) for b in tags] for a in tags])
    start = np.array([not t.startswith("I-") for t in tags])
    score = np.where(start, log_probs[0], -np.inf)
    back = np.zeros((n, k), dtype=np.int64)
    for i in range(1, n):
        moves = np.where(allowed, score[:, None], -np.inf)
        back[i] = moves.argmax(0)
        score = moves.max(0) + log_probs[i]
    best = [int(score.argmax())]
    for i in range(n - 1, 0, -1):
        best.append(int(back[i, best[-1]]))
    return [tags[j] for j in reversed(best)]


def spans(path: list[str], probs: np.ndarray, tags: list[str]) -> list[Span]:
    out: list[Span] = []
    index = {t: i for i, t in enumerate(tags)}
    i = 0
    while i < len(path):
        if path[i] == OUTSIDE:
            i += 1
            continue
        label, j = path[i][2:], i + 1
        while j < len(path) and path[j] == f"I-{label}":
            j += 1
        chosen = [probs[w, index[path[w]]] for w in range(i, j)]
        out.append(Span(label, i, j, float(np.mean(chosen)), {}))
        i = j
    return out
