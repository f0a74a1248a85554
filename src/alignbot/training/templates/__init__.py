"""Conversation templates and question phrasings of the training data (data files)."""

from __future__ import annotations

from functools import lru_cache
from importlib import resources
from typing import Any

import yaml


@lru_cache(maxsize=8)
def text(name: str) -> str:
    return resources.files(__name__).joinpath(name).read_text(encoding="utf-8")


@lru_cache(maxsize=8)
def data(name: str) -> dict[str, Any]:
    loaded = yaml.safe_load(text(name))
    if not isinstance(loaded, dict):
        raise ValueError(f"template file {name} is not a mapping")
    return loaded
