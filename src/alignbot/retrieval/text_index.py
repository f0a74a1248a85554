"""TF-IDF over the distinct task texts of the stored cases, and cosine similarity to a query.

Cases repeat their task texts heavily (the same request approved many times), so the model
works on distinct texts: each text gets a stable id and a count of the cases using it, the
vectorizer is fitted on the live texts (count > 0), and a query yields one similarity per text.
Fitting on distinct texts also means a task approved a hundred times does not make its own
words look common: adding a case whose text is known changes nothing here.

Refit policy (``stale_limit``): a change of the live text set (a new text, a text whose last
case went, one that came back) changes the vocabulary and the IDF of every term, so an exact
answer needs a refit. The refit is lazy, at the next query, and costs one ``fit_transform`` over
the distinct texts (about 0.1 s for 20,000 of them here). With ``stale_limit`` n > 0 up to n
changes are served with the last fit first: new texts are vectorised with the old vocabulary
and IDF (words the fit never saw are ignored), so similarities are approximate until the refit.

The query is vectorised here with the fitted analyzer, vocabulary and IDF instead of
``TfidfVectorizer.transform``, which costs ~0.4 ms of overhead for one short text; the tests
check that both give the same vector.
"""

from __future__ import annotations

import logging
import math
from collections import Counter
from collections.abc import Callable
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from alignbot.retrieval import fit_cache
from alignbot.retrieval.config import TfidfSettings

if TYPE_CHECKING:
    from scipy.sparse import csr_matrix

log = logging.getLogger(__name__)


class _Fit:
    """A fitted vectorizer's pieces that vectorising a text needs."""

    def __init__(
        self,
        analyzer: Callable[[str], list[str]],
        vocabulary: dict[str, int],
        idf: np.ndarray | None,
        settings: TfidfSettings,
    ) -> None:
        self.analyzer = analyzer
        self.vocabulary = vocabulary
        self.idf = idf if settings.use_idf else None
        self.sublinear = settings.sublinear_tf

    @classmethod
    def of(cls, vectorizer: Any, settings: TfidfSettings) -> _Fit:
        vocabulary = {t: int(j) for t, j in vectorizer.vocabulary_.items()}
        idf = vectorizer.idf_ if settings.use_idf else None
        return cls(vectorizer.build_analyzer(), vocabulary, idf, settings)

    def vector(self, text: str) -> dict[int, float]:
        """The l2-normalised TF-IDF vector of ``text`` as {term index: weight}."""
        counts = Counter(self.analyzer(text))
        weights: dict[int, float] = {}
        for term, count in counts.items():
            j = self.vocabulary.get(term)
            if j is None:
                continue
            tf = 1.0 + math.log(count) if self.sublinear else float(count)
            weights[j] = tf * (float(self.idf[j]) if self.idf is not None else 1.0)
        norm = math.sqrt(sum(w * w for w in weights.values()))
        return {j: w / norm for j, w in weights.items()} if norm > 0 else {}


class TextIndex:
    """Distinct texts with case counts; ``similarities(query)`` gives one cosine per text id."""

    def __init__(
        self,
        settings: TfidfSettings | None = None,
        stale_limit: int = 0,
        cache_dir: Path | None = None,
    ) -> None:
        self.settings = settings or TfidfSettings()
        self.stale_limit = stale_limit
        self.cache_dir = cache_dir  # where fits are kept for the next process (fit_cache)
        self._texts: list[str] = []
        self._ids: dict[str, int] = {}
        self._counts: list[int] = []
        self._fit: _Fit | None = None
        self._matrix: csr_matrix | None = None  # rows: text ids [0, fitted)
        self._fitted = 0
        self._extra: csr_matrix | None = None  # rows: text ids [fitted, n), vectorised stale
        self._changes = 0  # live-set changes since the last fit

    def __len__(self) -> int:
        return len(self._texts)

    def text(self, text_id: int) -> str:
        return self._texts[text_id]

    @property
    def live_count(self) -> int:
        return sum(1 for c in self._counts if c > 0)

    def acquire(self, text: str) -> int:
        """Count one more case using ``text``; returns its text id."""
        text_id = self._ids.get(text)
        if text_id is None:
            text_id = len(self._texts)
            self._ids[text] = text_id
            self._texts.append(text)
            self._counts.append(0)
            self._extra = None
        if self._counts[text_id] == 0:
            self._changes += 1
        self._counts[text_id] += 1
        return text_id

    def release(self, text_id: int) -> None:
        """Count one case fewer using the text; a text with no cases leaves the IDF corpus."""
        self._counts[text_id] -= 1
        if self._counts[text_id] == 0:
            self._changes += 1

    def similarities(self, query: str) -> np.ndarray:
        """Cosine similarity of ``query`` to every text id (0 for words the fit never saw)."""
        self._ensure_fresh()
        sims = np.zeros(len(self._texts))
        if self._fit is None or self._matrix is None:
            return sims
        vector = self._fit.vector(query)
        if not vector:
            return sims
        dense = np.zeros(len(self._fit.vocabulary))
        dense[list(vector)] = list(vector.values())
        sims[: self._fitted] = self._matrix @ dense
        if self._fitted < len(self._texts):
            sims[self._fitted :] = self._extra_rows() @ dense
        return np.minimum(sims, 1.0, out=sims)  # rounding can put an identical text at 1 + ulp

    def refit(self) -> None:
        """Fit the vectorizer on the live texts and vectorise every text with it."""
        self._changes = 0
        self._extra = None
        live = [i for i, count in enumerate(self._counts) if count > 0]
        dead = [i for i, count in enumerate(self._counts) if count == 0]
        if self._refit_from_cache(live):
            return
        from scipy.sparse import csr_matrix, vstack
        from sklearn.feature_extraction.text import TfidfVectorizer

        vectorizer = TfidfVectorizer(**self.settings.vectorizer_kwargs())
        try:
            live_rows = vectorizer.fit_transform([self._texts[i] for i in live])
        except ValueError as exc:  # no live texts, or none has a term the analyzer keeps
            log.debug("no TF-IDF vocabulary over %d texts: %s", len(live), exc)
            self._fit, self._matrix, self._fitted = None, None, len(self._texts)
            return
        blocks = [live_rows]
        if dead:
            blocks.append(vectorizer.transform([self._texts[i] for i in dead]))
        stacked = csr_matrix(vstack(blocks, format="csr"))
        order = np.argsort(np.asarray(live + dead))  # back to text-id order
        self._matrix = csr_matrix(stacked[order])
        self._fit = _Fit.of(vectorizer, self.settings)
        self._fitted = len(self._texts)
        log.debug("TF-IDF refit: %d live texts, %d terms", len(live), len(self._fit.vocabulary))
        if self.cache_dir is not None:
            key = fit_cache.fit_key(self.settings, [self._texts[i] for i in live])
            fit_cache.save(self.cache_dir, key, self._fit.vocabulary, self._fit.idf)

    def _refit_from_cache(self, live: list[int]) -> bool:
        """Take a fit of exactly these live texts from the cache, without scikit-learn."""
        analyzer = fit_cache.word_analyzer(self.settings)
        if self.cache_dir is None or analyzer is None or not live:
            return False
        key = fit_cache.fit_key(self.settings, [self._texts[i] for i in live])
        cached = fit_cache.load(self.cache_dir, key)
        if cached is None:
            return False
        self._fit = _Fit(analyzer, cached[0], cached[1], self.settings)
        self._fitted = 0
        self._matrix = self._vectorised(self._texts)
        self._fitted = len(self._texts)
        log.debug("TF-IDF fit of %d live texts read from the cache", len(live))
        return True

    def _vectorised(self, texts: list[str]) -> csr_matrix:
        from scipy.sparse import csr_matrix

        assert self._fit is not None
        rows, cols, vals = [], [], []
        for row, text in enumerate(texts):
            for j, w in self._fit.vector(text).items():
                rows.append(row)
                cols.append(j)
                vals.append(w)
        return csr_matrix((vals, (rows, cols)), shape=(len(texts), len(self._fit.vocabulary)))

    def _ensure_fresh(self) -> None:
        never_fitted = self._fit is None and self._changes > 0
        if never_fitted or self._changes > self.stale_limit:
            self.refit()

    def _extra_rows(self) -> csr_matrix:
        """Rows for texts added since the fit, vectorised with the fit (approximate)."""
        if self._extra is None:
            self._extra = self._vectorised(self._texts[self._fitted :])
        return self._extra
