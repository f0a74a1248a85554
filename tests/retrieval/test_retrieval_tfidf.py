"""TF-IDF cosine similarities against values computed by hand and by an independent numpy model."""

from __future__ import annotations

import math
import random
import re
import unicodedata
from collections import Counter

import numpy as np
import pytest

from alignbot.retrieval import TfidfSettings
from alignbot.retrieval.text_index import TextIndex


def index_of(texts: list[str], settings: TfidfSettings | None = None, stale: int = 0) -> TextIndex:
    index = TextIndex(settings, stale)
    for text in texts:
        index.acquire(text)
    return index


def test_similarities_match_a_hand_computation() -> None:
    # Corpus of 3 texts: smooth idf = ln((1 + 3) / (1 + df)) + 1.
    index = index_of(["put apple fridge", "put apple bowl", "boil water"])
    common = math.log(4 / 3) + 1  # "put", "apple": df 2
    rare = math.log(4 / 2) + 1  # "fridge", "bowl", "boil", "water": df 1
    # "the" and "in" are not in the vocabulary, so the query's vector is that of text 0.
    sims = index.similarities("Put the apple in the FRIDGE")
    expected_bowl = 2 * common**2 / (2 * common**2 + rare**2)  # 0.5363...
    assert sims[0] == pytest.approx(1.0, abs=1e-12)
    assert sims[1] == pytest.approx(expected_bowl, rel=1e-12)
    assert sims[2] == 0.0
    assert 0.536 < expected_bowl < 0.537


def test_sublinear_tf_of_a_repeated_word() -> None:
    index = index_of(["wash cup", "wash plate"])
    wash, rare = math.log(3 / 3) + 1, math.log(3 / 2) + 1
    tf = 1 + math.log(2)  # "cup" twice
    query = np.array([wash, tf * rare])
    doc = np.array([wash, rare])
    expected = query @ doc / (np.linalg.norm(query) * np.linalg.norm(doc))
    assert index.similarities("wash cup cup")[0] == pytest.approx(expected, rel=1e-12)


def reference_similarities(texts: list[str], query: str) -> np.ndarray:
    """Independent TF-IDF: default settings (lowercase, accents stripped, unigrams, sublinear)."""

    def tokens(text: str) -> list[str]:
        text = unicodedata.normalize("NFKD", text.lower())
        text = "".join(ch for ch in text if not unicodedata.combining(ch))
        return re.findall(r"\b\w\w+\b", text)

    docs = [Counter(tokens(text)) for text in texts]
    vocab = sorted({term for doc in docs for term in doc})
    df = np.array([sum(term in doc for doc in docs) for term in vocab])
    idf = np.log((1 + len(docs)) / (1 + df)) + 1

    def vector(counts: Counter[str]) -> np.ndarray:
        tf = np.array([1 + math.log(counts[t]) if counts[t] else 0.0 for t in vocab])
        weights = tf * idf
        norm = np.linalg.norm(weights)
        return weights / norm if norm else weights

    matrix = np.array([vector(doc) for doc in docs])
    return matrix @ vector(Counter(tokens(query)))


WORDS = [
    "put",
    "place",
    "the",
    "apple",
    "pear",
    "bowl",
    "fridge",
    "drawer",
    "cup",
    "café",
    "sauté",
    "boil",
    "water",
    "turn",
    "on",
    "off",
    "stove",
]


def random_text(rng: random.Random) -> str:
    return " ".join(rng.choice(WORDS) for _ in range(rng.randint(1, 7)))


def test_similarities_match_an_independent_model_on_a_random_corpus() -> None:
    rng = random.Random(3)
    texts = list(dict.fromkeys(random_text(rng) for _ in range(60)))
    index = index_of(texts)
    for _ in range(30):
        query = random_text(rng).upper()
        np.testing.assert_allclose(
            index.similarities(query), reference_similarities(texts, query), atol=1e-12
        )


SETTINGS = [
    TfidfSettings(),
    TfidfSettings(ngram_range=(1, 2), sublinear_tf=False),
    TfidfSettings(stop_words="english", strip_accents=None),
    TfidfSettings(stop_words=("the", "on"), use_idf=False),
    TfidfSettings(analyzer="char_wb", ngram_range=(2, 4)),
    TfidfSettings(min_df=2, smooth_idf=False, lowercase=False),
]


@pytest.mark.parametrize("settings", SETTINGS)
def test_query_vectors_equal_sklearn_transform(settings: TfidfSettings) -> None:
    from sklearn.feature_extraction.text import TfidfVectorizer

    rng = random.Random(5)
    texts = list(dict.fromkeys(random_text(rng) for _ in range(40)))
    vectorizer = TfidfVectorizer(**settings.vectorizer_kwargs())
    matrix = vectorizer.fit_transform(texts)
    index = index_of(texts, settings)
    for _ in range(20):
        query = random_text(rng) + " Apple CUP unseenword"
        expected = (matrix @ vectorizer.transform([query]).T).toarray().ravel()
        np.testing.assert_allclose(index.similarities(query), expected, atol=1e-12)


def test_distinct_texts_define_the_idf_so_repeats_change_nothing() -> None:
    once = index_of(["put apple fridge", "put apple bowl"])
    many = index_of(["put apple fridge"] * 50 + ["put apple bowl"])
    np.testing.assert_array_equal(once.similarities("apple bowl"), many.similarities("apple bowl"))


def test_texts_without_cases_leave_the_idf_corpus() -> None:
    index = index_of(["put apple fridge", "put apple bowl", "boil water"])
    index.release(2)
    fresh = index_of(["put apple fridge", "put apple bowl"])
    np.testing.assert_allclose(
        index.similarities("apple fridge")[:2], fresh.similarities("apple fridge")
    )


def test_empty_and_vocabulary_free_corpora_give_zero_similarity() -> None:
    assert index_of([]).similarities("anything").shape == (0,)
    index = index_of(["a b", "c"])  # the token pattern keeps no single letters
    np.testing.assert_array_equal(index.similarities("a b"), [0.0, 0.0])
    index.acquire("boil water")
    assert index.similarities("boil water")[2] == pytest.approx(1.0)


def test_stale_limit_defers_the_refit_then_catches_up() -> None:
    base = ["put apple fridge", "put apple bowl", "boil water"]
    stale = index_of(base, stale=2)
    stale.similarities("warm up")  # first fit
    stale.acquire("warm up milk")  # one change: served with the old fit
    # The old fit has no "warm", "up" or "milk": the new text matches nothing yet.
    assert stale.similarities("warm up milk")[3] == 0.0
    assert stale.similarities("boil water")[2] == pytest.approx(1.0)
    stale.acquire("warm up water")
    stale.acquire("heat milk")  # three changes > 2: refit at the next query
    exact = index_of([*base, "warm up milk", "warm up water", "heat milk"])
    np.testing.assert_allclose(stale.similarities("warm milk"), exact.similarities("warm milk"))


def test_stale_rows_use_the_old_vocabulary_and_idf() -> None:
    stale = index_of(["put apple fridge", "put apple bowl", "boil water"], stale=5)
    stale.similarities("x")
    stale.acquire("put pear fridge")  # "pear" unknown to the old fit: vector of "put fridge"
    old = index_of(["put apple fridge", "put apple bowl", "boil water"])
    sims = stale.similarities("put fridge")
    assert sims[3] == pytest.approx(1.0)  # its stale vector is exactly that of "put fridge"
    np.testing.assert_allclose(sims[:3], old.similarities("put fridge"))
