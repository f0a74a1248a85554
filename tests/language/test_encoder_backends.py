"""The numpy MiniLM gives the torch model's vectors; heads train reproducibly and load back."""

from __future__ import annotations

import importlib.util
from pathlib import Path

import numpy as np
import pytest

from alignbot.language.corpus import load_corpus
from alignbot.language.encoder import SentenceEncoder
from alignbot.language.heads import HEAD_NAMES, Heads
from alignbot.language.reader import TRAINED, load_heads
from alignbot.language.training import train_heads

TEXTS = ["never give the toddler the scissors", "ok", "Put the pears in the bowl, then close it."]


@pytest.mark.skipif(importlib.util.find_spec("torch") is None, reason="torch not installed")
def test_numpy_and_torch_backends_agree() -> None:
    fast = SentenceEncoder(backend="numpy").encode(TEXTS)
    slow = SentenceEncoder(backend="torch").encode(TEXTS)
    assert fast.shape == slow.shape == (3, 384)
    assert np.allclose((fast * slow).sum(1), 1.0, atol=1e-5)
    assert np.allclose(np.linalg.norm(fast, axis=1), 1.0, atol=1e-5)


def test_auto_backend_encodes_one_text_without_torch() -> None:
    import sys

    had_torch = "torch" in sys.modules
    SentenceEncoder().encode(["bring me a glass of water"])
    assert had_torch or "torch" not in sys.modules


def test_training_is_reproducible_and_round_trips(tmp_path: Path) -> None:
    examples = load_corpus()[::6]  # a slice keeps the test to seconds
    first = train_heads(examples, seed=3, cross_validate=False)
    second = train_heads(examples, seed=3, cross_validate=False)
    for name in HEAD_NAMES:
        assert np.array_equal(first.heads[name].coef, second.heads[name].coef)
    loaded = Heads.load(first.save(tmp_path))
    x = np.random.default_rng(0).normal(size=(2, first.heads["type"].coef.shape[1]))
    x = x.astype(np.float32)
    for a, b in zip(first.predict(x), loaded.predict(x), strict=True):
        assert {k: v.label for k, v in a.items()} == {k: v.label for k, v in b.items()}


def test_the_committed_heads_load_and_cover_every_decision() -> None:
    heads = load_heads(TRAINED)
    assert set(heads.heads) == set(HEAD_NAMES)
    assert "none" in heads.heads["type"].classes and len(heads.heads["type"].classes) == 9
    assert set(heads.heads["polarity"].classes) == {"do", "dont"}
    assert heads.meta["examples"] == len(load_corpus())  # trained on the corpus as committed
