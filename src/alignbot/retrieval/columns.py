"""A numpy array that grows by doubling, for per-case values appended one at a time."""

from __future__ import annotations

from typing import Any

import numpy as np


class Column:
    """Amortised O(1) ``append``; ``values`` is a view of the filled part (no copy)."""

    def __init__(self, dtype: Any, fill: Any = 0, capacity: int = 64) -> None:
        self._fill = fill
        self._data = np.full(capacity, fill, dtype=dtype)
        self._size = 0

    def __len__(self) -> int:
        return self._size

    @property
    def values(self) -> np.ndarray:
        return self._data[: self._size]

    def append(self, value: Any) -> None:
        if self._size == len(self._data):
            grown = np.full(2 * len(self._data), self._fill, dtype=self._data.dtype)
            grown[: self._size] = self._data
            self._data = grown
        self._data[self._size] = value
        self._size += 1

    def __getitem__(self, position: int) -> Any:
        return self.values[position]

    def __setitem__(self, position: int, value: Any) -> None:
        self.values[position] = value
