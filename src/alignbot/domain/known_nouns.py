"""The nearest known noun of a fixture name the affordance lists do not have.

``affordances`` reads what a fixture can do from its head noun, by hand lists; a scene from
another household names fixtures those lists lack ("worktop", "fridge-freezer", "airing
cupboard"). The sentence encoder places such a name next to the known noun it means
(worktop -> countertop, freezer -> fridge), whose affordances it then takes.

The known nouns' vectors are a committed table (``data/known_nouns.npz``, rebuilt by
``python -m alignbot.domain.known_nouns``), so only the unknown name itself is encoded, by the
numpy encoder (no torch), once per process. Without the encoder package nothing is inferred.
"""

from __future__ import annotations

import functools
import logging
from collections.abc import Iterable
from importlib import resources
from pathlib import Path

import numpy as np

log = logging.getLogger(__name__)
TABLE_FILE = "known_nouns.npz"
# cosine of all-MiniLM-L6-v2 (name, known noun): worktop/countertop 0.64, freezer/fridge 0.66,
# bunk bed/bed 0.72; wrong pairs stay below it (kitchen island/cooktop 0.53, banana/machine
# 0.45, towel/jar 0.43)
NEAR_ENOUGH = 0.58


def table_path() -> Path:
    return Path(str(resources.files("alignbot.domain").joinpath("data", TABLE_FILE)))


@functools.cache
def _table() -> tuple[tuple[str, ...], np.ndarray] | None:
    path = table_path()
    if not path.exists():
        log.warning("no known-noun table at %s: python -m alignbot.domain.known_nouns", path)
        return None
    with np.load(path, allow_pickle=False) as data:
        return tuple(str(n) for n in data["nouns"]), data["vectors"].astype(np.float32)


def _encoder() -> object | None:
    from alignbot.language.encoder import shared_encoder

    encoder = shared_encoder()
    return encoder if encoder.available else None


@functools.cache
def nearest_known_noun(name: str) -> str | None:
    """The known noun ``name`` means, when the encoder places it close enough to one."""
    table = _table()
    encoder = _encoder()
    if table is None or encoder is None:
        return None
    nouns, vectors = table
    vector = encoder.encode([name.lower()])[0]  # type: ignore[attr-defined]
    scores = vectors @ vector
    best = int(np.argmax(scores))
    log.debug("nearest known noun of %r: %s (%.2f)", name, nouns[best], float(scores[best]))
    return nouns[best] if float(scores[best]) >= NEAR_ENOUGH else None


def build_table(nouns: Iterable[str], out: Path | None = None) -> Path:
    """Encode the known nouns and save them (float16: the table stays small)."""
    from alignbot.language.encoder import shared_encoder

    ordered = sorted(set(nouns))
    vectors = shared_encoder().encode(ordered)
    path = out or table_path()
    path.parent.mkdir(parents=True, exist_ok=True)
    np.savez_compressed(path, nouns=np.array(ordered), vectors=vectors.astype(np.float16))
    return path


if __name__ == "__main__":
    from alignbot.domain.affordances import known_nouns

    print(build_table(known_nouns()))
