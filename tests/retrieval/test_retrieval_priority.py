"""The update formulas of section IV-B (and the code release's variant), the softmax, top-k."""

from __future__ import annotations

import math
from collections.abc import Callable

import numpy as np
import pytest

from alignbot.retrieval import CaseRetriever, RetrievalConfig
from alignbot.retrieval.index import Candidates
from alignbot.retrieval.priority import softmax, step, top_k, updated_stats
from alignbot.types import Case

PAPER = RetrievalConfig()
RELEASE = RetrievalConfig(variant="release")


@pytest.mark.parametrize("n", [0, 1, 3, 10, 40])
def test_paper_steps_decay_with_use_count(n: int) -> None:
    assert step(n, True, PAPER) == pytest.approx(0.05 * math.exp(-0.1 * n))
    assert step(n, False, PAPER) == pytest.approx(-0.05 * math.exp(-0.1 * n))
    priority, gradient, count = updated_stats((0.5, 0.0, n), True, PAPER)
    assert priority == pytest.approx(0.5 + 0.05 * math.exp(-0.1 * n))
    assert gradient == pytest.approx(0.05 * math.exp(-0.1 * n)) and count == n + 1
    priority, gradient, count = updated_stats((0.5, 0.0, n), False, PAPER)
    assert priority == pytest.approx(0.5 - 0.05 * math.exp(-0.1 * n))
    assert gradient == pytest.approx(-0.05 * math.exp(-0.1 * n)) and count == n + 1


def test_alpha_and_beta_decay_separately() -> None:
    config = RetrievalConfig(alpha=0.1, beta=0.5, df0=0.2)
    assert step(3, True, config) == pytest.approx(0.2 * math.exp(-0.3))
    assert step(3, False, config) == pytest.approx(-0.2 * math.exp(-1.5))
    separate = RetrievalConfig(df0=0.2, df0_negative=0.08)
    assert step(2, True, separate) == pytest.approx(0.2 * math.exp(-0.2))
    assert step(2, False, separate) == pytest.approx(-0.08 * math.exp(-0.2))


@pytest.mark.parametrize(
    ("priority", "success", "expected"),
    [
        (0.98, True, 1.0),
        (1.0, True, 1.0),
        (0.12, False, 0.1),
        (0.1, False, 0.1),
        (0.99, False, 0.94),
    ],
)
def test_priority_clamps_to_its_range(priority: float, success: bool, expected: float) -> None:
    assert updated_stats((priority, 0.0, 0), success, PAPER)[0] == pytest.approx(expected)


def test_paper_gradient_is_the_latest_step_not_a_sum() -> None:
    assert updated_stats((0.5, 0.7, 2), True, PAPER)[1] == pytest.approx(0.05 * math.exp(-0.2))


def test_release_accumulates_the_step_into_the_gradient() -> None:
    delta = 0.05 * math.exp(-0.1 * 2)
    priority, gradient, count = updated_stats((0.3, 0.2, 2), True, RELEASE)
    assert gradient == pytest.approx(0.2 + delta)
    assert priority == pytest.approx(0.3 + 0.2 + delta) and count == 3
    priority, gradient, _ = updated_stats((0.6, 0.2, 2), False, RELEASE)
    assert gradient == pytest.approx(0.2 - delta)
    assert priority == pytest.approx(0.6 + 0.2 - delta)  # a positive gradient still lifts f


@pytest.mark.parametrize(
    ("gradient", "success", "expected_gradient", "expected_priority"),
    [(0.99, True, 1.0, 1.0), (-0.99, False, -1.0, 0.1), (1.0, True, 1.0, 1.0)],
)
def test_release_gradient_clamps_at_one(
    gradient: float, success: bool, expected_gradient: float, expected_priority: float
) -> None:
    priority, new_gradient, _ = updated_stats((0.5, gradient, 0), success, RELEASE)
    assert new_gradient == pytest.approx(expected_gradient)
    assert priority == pytest.approx(expected_priority)


def test_release_sequence_of_outcomes() -> None:
    stats = (0.5, 0.0, 0)
    expected_f, expected_g = 0.5, 0.0
    for n, success in enumerate([True, True, False, True]):
        stats = updated_stats(stats, success, RELEASE)
        expected_g += (1 if success else -1) * 0.05 * math.exp(-0.1 * n)
        expected_f = min(max(expected_f + expected_g, 0.1), 1.0)
        assert stats == pytest.approx((expected_f, expected_g, n + 1))


def test_update_is_pure_and_updates_for_deduplicates(case: Callable[..., Case]) -> None:
    retriever = CaseRetriever()
    original = case("c1", "boil water", priority=0.5, use_count=2)
    updated = retriever.update(original, True)
    assert original.priority == 0.5 and original.use_count == 2
    assert updated.priority == pytest.approx(0.5 + 0.05 * math.exp(-0.2))
    assert (updated.id, updated.task, updated.plan) == (original.id, original.task, original.plan)
    other = case("c2", "boil water", priority=0.1)
    updates = retriever.updates_for([original, other, original], False)
    assert [u[0] for u in updates] == ["c1", "c2"]
    assert updates[0] == pytest.approx(
        ("c1", 0.5 - 0.05 * math.exp(-0.2), -0.05 * math.exp(-0.2), 3)
    )
    assert updates[1] == pytest.approx(("c2", 0.1, -0.05, 1))


def test_softmax_against_hand_values() -> None:
    priorities = [0.9, 0.5, 0.2]
    exps = [math.exp(p) for p in priorities]
    np.testing.assert_allclose(softmax(priorities), [e / sum(exps) for e in exps], rtol=1e-12)
    assert softmax([]).size == 0


def candidates(priority: list[float], similarity: list[float], rank: list[int]) -> Candidates:
    return Candidates(
        positions=np.arange(len(priority)),
        similarity=np.array(similarity, dtype=float),
        priority=np.array(priority, dtype=float),
        rank=np.array(rank),
    )


def test_top_k_orders_by_priority_then_similarity_then_id_rank() -> None:
    found = candidates([0.5, 0.9, 0.5, 0.5, 0.9], [0.6, 0.7, 0.8, 0.6, 0.7], [4, 3, 2, 1, 0])
    assert top_k(found, 5).tolist() == [4, 1, 2, 3, 0]
    assert top_k(found, 2).tolist() == [4, 1]


@pytest.mark.parametrize("seed", range(12))
def test_top_k_equals_a_full_sort_with_many_ties(seed: int) -> None:
    rng = np.random.default_rng(seed)
    size = int(rng.integers(1, 400))
    priority = rng.choice([0.1, 0.5, 0.55, 1.0], size).tolist()
    similarity = rng.choice([0.6, 0.75, 1.0], size).tolist()
    rank = rng.permutation(size).tolist()
    found = candidates(priority, similarity, rank)
    full = sorted(range(size), key=lambda i: (-priority[i], -similarity[i], rank[i]))
    for k in (1, 3, 5, 17):
        assert top_k(found, k).tolist() == full[:k]
