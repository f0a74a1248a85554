"""What hazard class a person's word for what something *is* names ("weedkiller", "my meds").

The rule book's word lists come first (exact, cheap). A word they do not list is compared on
the shared sentence encoder with every listed hazard kind and with harmless anchors (the rule
book's exceptions, such as "butter knife", and its food and drink words): it takes the class
of its nearest entry when that entry is a hazard kind at cosine ``SIMILAR`` or more. The
anchors keep near misses harmless ("orange juice" is nearest "juice", not "cough syrup").
docs/safety.md has the words this was measured on.

The entries' vectors are saved with the package (``data/hazard_kinds.npz``, written by
``alignbot language train-safety``), so a plan does not encode the whole list; a rule book
whose entries differ from the saved ones is encoded when first needed.
"""

from __future__ import annotations

import hashlib
import json
import logging
from collections.abc import Iterable
from functools import lru_cache
from pathlib import Path

import numpy as np

from alignbot.domain.matching import tokens
from alignbot.safety.rules import RuleBook, rulebook

log = logging.getLogger(__name__)
SIMILAR = 0.7
VECTORS = Path(__file__).parent / "data" / "hazard_kinds.npz"
_LOADED: dict[str, tuple[list[str], np.ndarray]] = {}  # by digest of the entries


def kind_entries(book: RuleBook) -> list[tuple[str, str]]:
    """(word, hazard class or "" for a harmless anchor) for every entry, in a fixed order."""
    entries: list[tuple[str, str]] = []
    for cls, spec in book.hazard_classes.items():
        entries += [(w, cls) for w in spec.words] + [(w, "") for w in spec.except_words]
    return entries + [(w, "") for w in book.food_request_words]


def _digest(entries: list[tuple[str, str]]) -> str:
    return hashlib.sha256(json.dumps(entries).encode()).hexdigest()[:16]


def write_kind_vectors(book: RuleBook | None = None, path: Path = VECTORS) -> Path:
    from alignbot.language.encoder import shared_encoder

    entries = kind_entries(book or rulebook())
    vectors = shared_encoder().encode([w for w, _ in entries]).astype(np.float16)
    np.savez_compressed(path, vectors=vectors, digest=np.array(_digest(entries)))
    return path


def _vectors(book: RuleBook) -> tuple[list[str], np.ndarray]:
    entries = kind_entries(book)
    digest = _digest(entries)
    if digest not in _LOADED:
        saved = np.load(VECTORS) if VECTORS.exists() else None
        if saved is not None and str(saved["digest"]) == digest:
            vectors = saved["vectors"].astype(np.float32)
        else:
            from alignbot.language.encoder import shared_encoder

            log.info("hazard kinds: the saved vectors are not of this rule book; encoding")
            vectors = shared_encoder().encode([w for w, _ in entries])
        _LOADED[digest] = ([c for _, c in entries], vectors)
    return _LOADED[digest]


def _mended(words: list[str], book: RuleBook) -> list[str]:
    """Each word that is no real word but one slip from a listed hazard word ("bleech",
    "poisen", "scisors", "kn1fe"; five letters or more) read as that word: a label with a typo
    still names its hazard."""
    return mended(words, hazard_words(book))


def hazard_words(book: RuleBook) -> frozenset[str]:
    """Every single word of the hazard classes' entries."""
    return frozenset(
        w for spec in book.hazard_classes.values() for e in spec.words for w in tokens(e)
    )


def mended(words: Iterable[str], listed: frozenset[str]) -> list[str]:
    """``words``, each no real word but one slip from a word of ``listed`` (two for eight
    letters or more; same first letter; five letters or more) read as that word."""
    return [_mended_word(word, listed) for word in words]


@lru_cache(maxsize=8192)
def _mended_word(word: str, listed: frozenset[str]) -> str:
    from rapidfuzz import process
    from rapidfuzz.distance import DamerauLevenshtein

    from alignbot.language.grounding import real_words

    if len(word) < 5 or word in listed or word in real_words():
        return word
    most = 1 if len(word) < 8 else 2
    found = process.extractOne(
        word, sorted(listed), scorer=DamerauLevenshtein.distance, score_cutoff=most
    )
    return found[0] if found and found[0][:1] == word[:1] else word


def named_hazard(phrase: str | None, book: RuleBook | None = None) -> str | None:
    """The hazard class ``phrase`` names, or None (see the module docstring)."""
    book = book or rulebook()
    words = tokens(phrase or "")
    if not words:
        return None
    listed = book.hazard_class(words) or book.hazard_class(_mended(words, book))
    if listed is not None:
        return listed
    from alignbot.language.encoder import shared_encoder

    encoder = shared_encoder()
    if not encoder.available:
        return None
    classes, vectors = _vectors(book)
    similarity = vectors @ encoder.encode([str(phrase).strip().lower()])[0]
    best = int(similarity.argmax())
    if similarity[best] < SIMILAR:
        return None
    return classes[best] or None  # "" is a harmless anchor
