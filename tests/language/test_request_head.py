"""The trained request head: shapes of requests it was not trained on, and its file."""

from __future__ import annotations

import numpy as np
import pytest

from alignbot.language.encoder import shared_encoder
from alignbot.language.intents import INTENTS, RequestHead, default_head, training_examples


def test_training_data_covers_every_shape() -> None:
    shapes = {shape for _, shape in training_examples()}
    assert shapes == set(INTENTS)


def test_head_round_trips(tmp_path) -> None:
    head = RequestHead(np.eye(3, 4, dtype=np.float32), np.zeros(3, np.float32), ["a", "b", "c"])
    head.save(tmp_path / "h.npz", {"seed": 0})
    loaded = RequestHead.load(tmp_path / "h.npz")
    [guess] = loaded.predict(np.array([[0.0, 5.0, 0.0, 0.0]], dtype=np.float32))
    assert guess.intent == "b" and guess.sure


@pytest.mark.skipif(not shared_encoder().available, reason="no sentence encoder")
@pytest.mark.parametrize(
    ("text", "shape"),
    [
        ("I'm absolutely gasping for a drink", "give_drink"),
        ("shove the butter back in the fridge", "put"),
        ("could you switch the radio off", "switch_off"),
        ("whip me up an espresso", "coffee"),
        ("what's the capital of france", "none"),
    ],
)
def test_head_reads_unseen_requests(text: str, shape: str) -> None:
    head = default_head()
    assert head is not None
    [guess] = head.predict(shared_encoder().encode([text]))
    assert guess.intent == shape
