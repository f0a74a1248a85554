"""Words of a reminder and what the frame tagger sees of each: contextual states and cues.

A word is a run of letters/digits (with an inner apostrophe or hyphen: "don't", "sam's",
"full-fat") or one punctuation mark. Each word is described by the encoder's hidden states of its
word pieces (mean, after layers ``LAYERS``), its neighbours' states, and a few word-class cues
that no amount of context makes up for (a negator two words back, an in/on before it).
"""

from __future__ import annotations

import functools
import re
from dataclasses import dataclass

import numpy as np

from alignbot.language.encoder import shared_encoder

LAYERS = (3, 6)  # a middle layer keeps more of the word; the last more of the sentence
WIDTH = 384
_WORD = re.compile(r"[A-Za-z0-9]+(?:['\u2019-][A-Za-z0-9]+)*|[^\sA-Za-z0-9]")
NEGATORS = frozenset(
    [
        "no",
        "not",
        "never",
        "dont",
        "don't",
        "nothing",
        "without",
        "stop",
        "none",
        "nobody",
        "nor",
        "cant",
        "can't",
        "shouldnt",
        "shouldn't",
        "mustn't",
        "mustnt",
        "wont",
        "won't",
        "isn't",
        "isnt",
        "aren't",
        "arent",
        "doesnt",
        "doesn't",
        "didnt",
        "didn't",
        "nevr",
        "nver",
    ]
)
FIRST_PERSON = frozenset(["i", "me", "my", "mine", "myself", "us", "our", "ours", "we"])
_IN_ON = frozenset(["in", "into", "inside", "on", "onto", "in_to"])
_FOR_TO = frozenset(["for", "to", "with"])
_MARKERS = frozenset(
    [
        "if",
        "when",
        "whenever",
        "after",
        "before",
        "unless",
        "while",
        "during",
        "on",
        "at",
        "until",
        "once",
    ]
)
_FUNCTION = frozenset(
    [
        "a",
        "an",
        "the",
        "this",
        "that",
        "these",
        "those",
        "it",
        "its",
        "is",
        "are",
        "was",
        "were",
        "be",
        "been",
        "am",
        "and",
        "or",
        "but",
        "so",
        "because",
        "cos",
        "of",
        "to",
        "in",
        "on",
        "at",
        "for",
        "with",
        "from",
        "by",
        "as",
        "if",
        "when",
        "then",
        "than",
        "please",
        "pls",
        "just",
        "really",
        "very",
    ]
)
CUES = 12


@dataclass(frozen=True)
class Word:
    text: str
    start: int
    end: int

    @property
    def norm(self) -> str:
        return norm(self.text)


def norm(word: str) -> str:
    """Lower case, no possessive, curly apostrophes straightened."""
    w = word.lower().replace("\u2019", "'")
    return w[:-2] if w.endswith("'s") else w


@functools.cache
def encoder_words() -> frozenset[str]:
    """The encoder's whole-word vocabulary, read once."""
    return shared_encoder().vocabulary()


def split_words(text: str) -> list[Word]:
    return [Word(m.group(), m.start(), m.end()) for m in _WORD.finditer(text)]


def join_words(words: list[Word] | list[str]) -> str:
    """Words written back: no space before punctuation."""
    out = ""
    for w in words:
        t = w.text if isinstance(w, Word) else w
        if not out or t in ",.;:!?)'":
            out += t
        else:
            out += " " + t
    return out


def _cues(words: list[Word], vocabulary: frozenset[str]) -> np.ndarray:
    n = len(words)
    rows = np.zeros((n, CUES), dtype=np.float32)
    lows = [w.norm for w in words]
    for i, w in enumerate(lows):
        before = lows[max(0, i - 3) : i]
        previous = lows[i - 1] if i else ""
        rows[i] = [
            w in NEGATORS,
            any(b in NEGATORS for b in before),
            previous in _IN_ON,
            previous in _FOR_TO,
            w in _FUNCTION,
            w in FIRST_PERSON,
            not w[:1].isalnum(),
            i / max(n - 1, 1),
            bool(re.search(r"\d|^(?:am|pm)$", w)),
            any(b in _MARKERS for b in lows[max(0, i - 2) : i]),
            w.isalpha() and len(w) > 2 and w not in vocabulary,
            words[i].text[:1].isupper() and i > 0,
        ]
    return rows


def word_features(text: str) -> tuple[list[Word], np.ndarray]:
    """The words of ``text`` and one feature row per word (see the module docstring)."""
    words = split_words(text)
    vocabulary = encoder_words()
    if not words:
        return words, np.zeros((0, 0), dtype=np.float32)
    states, offsets = shared_encoder().token_states(text, LAYERS)
    own = np.zeros((len(words), states.shape[1]), dtype=np.float32)
    for i, w in enumerate(words):
        pieces = [j for j, (a, b) in enumerate(offsets) if b > a and a < w.end and b > w.start]
        if pieces:
            own[i] = states[pieces].mean(0)
    last = own[:, -WIDTH:]
    left = np.vstack([np.zeros((1, WIDTH), np.float32), last[:-1]])
    right = np.vstack([last[1:], np.zeros((1, WIDTH), np.float32)])
    return words, np.hstack([own, left, right, _cues(words, vocabulary)]).astype(np.float32)
