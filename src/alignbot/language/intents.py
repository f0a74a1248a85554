"""Which task shape a request asks for: a trained head on the sentence encoder.

The head is a multinomial logistic regression over all-MiniLM-L6-v2 vectors, trained by
``alignbot language train-requests`` from ``data/requests_train.jsonl`` (written for this
repository) and the built-in suite's task phrasings; its weights are a small ``.npz`` next to
the data, so reading needs numpy and the encoder, not scikit-learn.
Shapes: fetch/give (a drink, a snack, or a named thing), put in/on, put away/tidy, boil, heat,
cook, cut, coffee, toast, open, close, switch on/off, throw away, fill, make safe, and "none"
(not a household task).
"""

from __future__ import annotations

import functools
import json
import logging
from collections.abc import Sequence
from dataclasses import dataclass
from importlib import resources
from pathlib import Path
from typing import Any

import numpy as np

log = logging.getLogger(__name__)

INTENTS = (
    "give",
    "give_drink",
    "give_snack",
    "put",
    "put_away",
    "boil",
    "heat",
    "cook",
    "cut",
    "coffee",
    "toast",
    "open",
    "close",
    "switch_on",
    "switch_off",
    "throw_away",
    "fill",
    "secure",
    "none",
)
SURE = 0.30  # under this the reader is unsure (cross-validated: 92 % of requests above, 91 % right)
HEAD_FILE = "request_head.npz"

# the built-in suite's tasks, by id, as shapes (multi-step phrasings are left out)
SUITE_SHAPES = {
    "appleInFridge": "put",
    "boilWater": "boil",
    "cutCarrot": "cut",
    "heatPot": "heat",
    "heatPotato": "heat",
    "putPearDrawer": "put",
    "makeCoffee": "coffee",
    "toastBread": "toast",
    "Organizeitems": "put_away",
    "givesomethingdrink": "give_drink",
    "putthingsdrawer": "put",
    "putAppleBowl": "put",
    "putFruitsBowl": "put",
    "Organiztable": "put_away",
    "givecup": "give",
    "givesalt": "give",
    "givesnacks": "give_snack",
    "putbox": "put_away",
}


@dataclass(frozen=True)
class IntentGuess:
    intent: str
    probability: float
    runner_up: str

    @property
    def sure(self) -> bool:
        return self.probability >= SURE


class RequestHead:
    """Softmax over encoder vectors with the trained weights."""

    def __init__(self, weights: np.ndarray, bias: np.ndarray, labels: Sequence[str]) -> None:
        self.weights = weights
        self.bias = bias
        self.labels = list(labels)

    def predict(self, vectors: np.ndarray) -> list[IntentGuess]:
        logits = vectors @ self.weights.T + self.bias
        logits -= logits.max(axis=1, keepdims=True)
        probs = np.exp(logits)
        probs /= probs.sum(axis=1, keepdims=True)
        guesses = []
        for row in probs:
            order = np.argsort(-row)
            guesses.append(
                IntentGuess(self.labels[order[0]], float(row[order[0]]), self.labels[order[1]])
            )
        return guesses

    def save(self, path: Path, meta: dict[str, Any]) -> None:
        np.savez_compressed(
            path,
            weights=self.weights.astype(np.float32),
            bias=self.bias.astype(np.float32),
            labels=np.array(self.labels),
            meta=np.array(json.dumps(meta)),
        )

    @classmethod
    def load(cls, path: Path) -> RequestHead:
        with np.load(path, allow_pickle=False) as data:
            return cls(data["weights"], data["bias"], [str(x) for x in data["labels"]])


def head_path() -> Path:
    return Path(str(resources.files("alignbot.language").joinpath("data", HEAD_FILE)))


@functools.cache
def default_head() -> RequestHead | None:
    path = head_path()
    if not path.exists():
        log.warning("no trained request head at %s: run `alignbot language train-requests`", path)
        return None
    return RequestHead.load(path)


def training_examples() -> list[tuple[str, str]]:
    """(text, shape) pairs: the repository's own requests and the suite's phrasings."""
    import yaml

    examples = []
    data = resources.files("alignbot.language").joinpath("data/requests_train.jsonl")
    for line in data.read_text(encoding="utf-8").splitlines():
        if line.strip():
            row = json.loads(line)
            examples.append((row["text"], row["intent"]))
    suite = resources.files("alignbot.sim").joinpath("data/household.yaml").read_text()
    for task in yaml.safe_load(suite)["tasks"]:
        shape = SUITE_SHAPES.get(task["id"])
        if shape is not None:
            examples += [(text, shape) for text in task["texts"]]
    return examples
