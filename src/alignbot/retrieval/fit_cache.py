"""A TF-IDF fit kept on disk, so that a new process answers queries without scikit-learn.

Importing scikit-learn costs over a second, more than the whole ``alignbot plan`` start-up
budget. A fit is only its vocabulary and IDF; they are saved under the data home, keyed by the
settings and the exact set of texts fitted, and read back by the next process that has the same
texts. Vectorising then needs only the analyzer, which for the word analyzer is rebuilt here
exactly as scikit-learn defines it (lower-casing, accent stripping, the token pattern, n-grams).
Any other analyzer, and any cache miss, goes back to scikit-learn.
"""

from __future__ import annotations

import errno
import hashlib
import json
import logging
import os
import re
import tempfile
import unicodedata
from collections.abc import Callable, Sequence
from pathlib import Path

import numpy as np

from alignbot.retrieval.config import TfidfSettings

log = logging.getLogger(__name__)


def fit_key(settings: TfidfSettings, texts: Sequence[str]) -> str:
    digest = hashlib.sha256(settings.model_dump_json().encode())
    for text in sorted(texts):
        digest.update(b"\0" + text.encode())
    return digest.hexdigest()[:32]


def _strip_accents(text: str) -> str:
    # scikit-learn's strip_accents_unicode: decompose, drop combining marks
    normalized = unicodedata.normalize("NFKD", text)
    if normalized == text:
        return text
    return "".join(c for c in normalized if not unicodedata.combining(c))


def _strip_accents_ascii(text: str) -> str:
    return unicodedata.normalize("NFKD", text).encode("ASCII", "ignore").decode("ASCII")


def word_analyzer(settings: TfidfSettings) -> Callable[[str], list[str]] | None:
    """scikit-learn's word analyzer for these settings, or None when only it can say."""
    if settings.analyzer != "word" or settings.stop_words == "english":
        return None
    pattern = re.compile(settings.token_pattern)
    stop = set(settings.stop_words or ())
    low, high = settings.ngram_range
    accents = {"unicode": _strip_accents, "ascii": _strip_accents_ascii}.get(
        settings.strip_accents or ""
    )

    def analyze(text: str) -> list[str]:
        if settings.lowercase:
            text = text.lower()
        if accents is not None:
            text = accents(text)
        found = pattern.findall(text)
        words = [w for w in found if w not in stop]
        grams = list(words) if low == 1 else []
        for n in range(max(low, 2), high + 1):
            grams += [" ".join(words[i : i + n]) for i in range(len(words) - n + 1)]
        return grams

    return analyze


def load(folder: Path, key: str) -> tuple[dict[str, int], np.ndarray | None] | None:
    path = folder / f"tfidf-{key}.npz"
    if not path.is_file():
        return None
    try:
        with np.load(path, allow_pickle=False) as data:
            terms = json.loads(str(data["terms"]))
            idf = data["idf"] if data["idf"].size else None
    except (OSError, ValueError, KeyError) as exc:
        log.warning("ignoring unreadable TF-IDF cache %s: %s", path, exc)
        return None
    return {term: index for index, term in enumerate(terms)}, idf


def save(folder: Path, key: str, vocabulary: dict[str, int], idf: np.ndarray | None) -> None:
    """Write atomically; a failure only costs the next process a refit."""
    terms = [""] * len(vocabulary)
    for term, index in vocabulary.items():
        terms[index] = term
    try:
        folder.parent.mkdir(mode=0o700, parents=True, exist_ok=True)  # the home's private cache
        folder.mkdir(mode=0o700, exist_ok=True)
        for old in folder.glob("tfidf-*.npz"):
            old.unlink(missing_ok=True)
        handle, temp = tempfile.mkstemp(dir=folder, suffix=".npz")
        with os.fdopen(handle, "wb") as out:
            np.savez(
                out, terms=np.array(json.dumps(terms)), idf=idf if idf is not None else np.array([])
            )
        os.replace(temp, folder / f"tfidf-{key}.npz")
    except OSError as exc:
        # a read-only home refuses the write the caller makes next, in one line of its own
        quiet = exc.errno in (errno.EROFS, errno.EACCES, errno.EPERM)
        (log.debug if quiet else log.warning)(
            "could not keep the TF-IDF fit in %s: %s", folder, exc
        )
