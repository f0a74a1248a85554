"""The paper's priority bookkeeping: decayed gradient steps, clamps, softmax normalisation.

Pure functions of a case's statistics (priority f, gradient, use count n) and the config; the
caller persists what they return.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import TYPE_CHECKING

import numpy as np

from alignbot.retrieval.config import RetrievalConfig

if TYPE_CHECKING:
    from alignbot.retrieval.index import Candidates

Stats = tuple[float, float, int]  # (priority, gradient, use_count)


def step(use_count: int, success: bool, config: RetrievalConfig) -> float:
    """dF = dF0 * exp(-alpha * n) after a success, -dF0 * exp(-beta * n) after a failure."""
    if success:
        return config.df0 * math.exp(-config.alpha * use_count)
    amplitude = config.df0 if config.df0_negative is None else config.df0_negative
    return -amplitude * math.exp(-config.beta * use_count)


def clamp(value: float, low: float, high: float) -> float:
    return min(max(value, low), high)


def updated_stats(stats: Stats, success: bool, config: RetrievalConfig) -> Stats:
    """One outcome of a plan that used the case: new (priority, gradient, use_count).

    paper: the step is the gradient; f = min(max(f + dF, f_min), f_max).
    release: the step accumulates into the gradient, clamped to [-limit, limit], and the
    gradient is added to f (then f clamped as in the paper).
    """
    priority, gradient, use_count = stats
    delta = step(use_count, success, config)
    if config.variant == "paper":
        gradient = delta
    else:
        limit = config.gradient_limit
        gradient = clamp(gradient + delta, -limit, limit)
    priority = clamp(priority + gradient, config.f_min, config.f_max)
    return priority, gradient, use_count + 1


def softmax(priorities: Sequence[float] | np.ndarray) -> np.ndarray:
    """exp(f_j) / sum_k exp(f_k) over the candidates (shifted by the max for stability)."""
    values = np.asarray(priorities, dtype=np.float64)
    if values.size == 0:
        return values
    exps = np.exp(values - values.max())
    return exps / exps.sum()


def top_k(found: Candidates, k: int) -> np.ndarray:
    """Indices of the k best candidates, best first: priority desc, similarity desc, id rank asc.

    A selection in O(candidates) rather than a full sort: thousands of cases can pass the
    threshold when a task is common.
    """
    keys = (-found.priority, -found.similarity, found.rank)  # smaller is better
    return _smallest(keys, np.arange(len(found)), k)


def _smallest(keys: tuple[np.ndarray, ...], idx: np.ndarray, j: int) -> np.ndarray:
    if j <= 0 or idx.size == 0:
        return idx[:0]
    if len(keys) == 1 and idx.size > j:  # the last key (id rank) has no ties
        idx = idx[np.argpartition(keys[0][idx], j - 1)[:j]]
    if idx.size <= 4 * j or len(keys) == 1:
        order = np.lexsort(tuple(key[idx] for key in reversed(keys)))
        return idx[order[:j]]
    first = keys[0][idx]
    cut = np.partition(first, j - 1)[j - 1]
    better = idx[first < cut]  # fewer than j: sort them fully
    head = better[np.lexsort(tuple(key[better] for key in reversed(keys)))]
    tail = _smallest(keys[1:], idx[first == cut], j - head.size)
    return np.concatenate([head, tail])
