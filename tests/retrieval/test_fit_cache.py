"""A fit kept on disk gives the same similarities, and a new process needs no scikit-learn."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import numpy as np

from alignbot.retrieval.config import TfidfSettings
from alignbot.retrieval.fit_cache import word_analyzer
from alignbot.retrieval.text_index import TextIndex

TEXTS = [
    "put the apple in the fridge",
    "Sauté the carrot in the pan",
    "give me a drink",
    "give me something to drink",
    "turn off the stove",
    "put the apples in the bowl",
]
QUERIES = ["put an apple in the fridge", "saute carrots", "bring me a drink", "stove off"]


def index(cache: Path | None) -> TextIndex:
    texts = TextIndex(TfidfSettings(), cache_dir=cache)
    for text in TEXTS:
        texts.acquire(text)
    return texts


def test_cached_fit_gives_the_same_similarities(tmp_path: Path) -> None:
    fresh = index(tmp_path)
    expected = [fresh.similarities(q) for q in QUERIES]  # fits with scikit-learn, saves
    assert list(tmp_path.glob("tfidf-*.npz"))
    reread = index(tmp_path)
    for query, want in zip(QUERIES, expected, strict=True):
        np.testing.assert_allclose(reread.similarities(query), want, atol=1e-12)


def test_word_analyzer_matches_scikit_learn() -> None:
    from sklearn.feature_extraction.text import TfidfVectorizer

    for settings in (
        TfidfSettings(),
        TfidfSettings(ngram_range=(1, 2), lowercase=False),
        TfidfSettings(strip_accents="ascii", stop_words=("the", "a")),
    ):
        ours = word_analyzer(settings)
        theirs = TfidfVectorizer(**settings.vectorizer_kwargs()).build_analyzer()
        assert ours is not None
        for text in [*TEXTS, "Crème brûlée, naïve café!"]:
            assert ours(text) == theirs(text)


def test_a_new_process_answers_from_the_cache_without_scikit_learn(tmp_path: Path) -> None:
    index(tmp_path).similarities("warm up")
    code = (
        "import sys; from pathlib import Path\n"
        "from alignbot.retrieval.config import TfidfSettings\n"
        "from alignbot.retrieval.text_index import TextIndex\n"
        f"t = TextIndex(TfidfSettings(), cache_dir=Path({str(tmp_path)!r}))\n"
        f"[t.acquire(x) for x in {TEXTS!r}]\n"
        "print(round(float(t.similarities('give me a drink').max()), 6), 'sklearn' in sys.modules)"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    similarity, imported = out.stdout.split()
    assert float(similarity) == 1.0 and imported == "False"
