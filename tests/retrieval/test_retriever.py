"""CaseRetriever: threshold, scoping, softmax weights, epsilon-greedy statistics, seeding."""

from __future__ import annotations

import math
import random
from collections import Counter
from collections.abc import Callable

import pytest

from alignbot.errors import InputError
from alignbot.retrieval import CaseIndex, CaseRetriever, RetrievalConfig
from alignbot.types import Case

Make = Callable[..., Case]


def greedy(**fields: object) -> CaseRetriever:
    return CaseRetriever(RetrievalConfig(epsilon=0.0, **fields))


def test_threshold_is_strict(case: Make) -> None:
    cases = [case("fridge", "put apple fridge"), case("bowl", "put apple bowl")]
    query = "put the apple in the fridge"
    sims = {r.case.id: r.similarity for r in greedy(tau=0.0).retrieve(query, "bob", cases)}
    # two texts: idf("put") = idf("apple") = 1, idf("fridge") = idf("bowl") = ln(3/2) + 1
    rare = math.log(3 / 2) + 1
    assert sims["bowl"] == pytest.approx(2 / (2 + rare**2), rel=1e-12)  # 0.503
    at_threshold = greedy(tau=sims["bowl"]).retrieve(query, "bob", cases)
    assert [r.case.id for r in at_threshold] == ["fridge"]
    below = greedy(tau=math.nextafter(sims["bowl"], 0.0)).retrieve(query, "bob", cases)
    assert {r.case.id for r in below} == {"fridge", "bowl"}
    assert greedy().retrieve("boil water", "bob", cases) == []


def household_cases(case: Make) -> list[Case]:
    return [
        case("bob-own", "give me something to drink", user="bob"),
        case("bob-shared", "give me a drink", user="bob", shared=True),
        case("ann-private", "give me a drink", user="ann"),
        case("ann-shared", "give me a drink please", user="ann", shared=True),
        case("cat-shared", "put the apple in the fridge", user="cat", shared=True),
    ]


def test_user_scope_returns_only_the_users_own_cases(case: Make) -> None:
    cases = household_cases(case)
    found = greedy().retrieve("give me a drink", "bob", cases)
    assert {r.case.id for r in found} == {"bob-own", "bob-shared"}
    assert {r.case.id for r in greedy().retrieve("give me a drink", "ann", cases)} == {
        "ann-private",
        "ann-shared",
    }
    assert greedy().retrieve("give me a drink", "nobody", cases) == []


def test_household_scope_adds_only_cases_others_shared(case: Make) -> None:
    found = greedy(scope="household").retrieve("give me a drink", "bob", household_cases(case))
    assert {r.case.id for r in found} == {"bob-own", "bob-shared", "ann-shared"}
    assert all(r.case.id != "ann-private" for r in found)


def test_greedy_order_and_softmax_weights(case: Make) -> None:
    cases = [
        case("low", "boil water", priority=0.2),
        case("high", "boil water", priority=0.9),
        case("mid-b", "boil water", priority=0.5),
        case("mid-a", "boil water", priority=0.5),
        case("mid-less-similar", "boil the water now", priority=0.5),
    ]
    found = greedy().retrieve("boil water", "bob", cases, k=10)
    assert [r.case.id for r in found] == ["high", "mid-a", "mid-b", "mid-less-similar", "low"]
    exps = {c.id: math.exp(c.priority) for c in cases}
    total = sum(exps.values())
    for r in found:
        assert r.weight == pytest.approx(exps[r.case.id] / total, rel=1e-12)
    assert sum(r.weight for r in found) == pytest.approx(1.0)
    top2 = greedy().retrieve("boil water", "bob", cases, k=2)
    assert [r.weight for r in top2] == pytest.approx([found[0].weight, found[1].weight])


def test_k_larger_than_candidates_and_empty_store(case: Make) -> None:
    cases = [case(f"c{i}", "boil water") for i in range(3)]
    retriever = CaseRetriever(RetrievalConfig(seed=1, epsilon=0.5, k=10))
    found = retriever.retrieve("boil water", "bob", cases)
    assert sorted(r.case.id for r in found) == ["c0", "c1", "c2"]
    assert retriever.retrieve("boil water", "bob", []) == []
    assert retriever.retrieve("boil water", "bob", cases, k=0) == []


def test_epsilon_zero_is_deterministic_without_a_seed(case: Make) -> None:
    cases = [case(f"c{i}", "boil water", priority=0.1 + 0.1 * i) for i in range(8)]
    first = [
        r.case.id
        for r in CaseRetriever(RetrievalConfig(epsilon=0.0)).retrieve("boil water", "bob", cases)
    ]
    for _ in range(20):
        again = CaseRetriever(RetrievalConfig(epsilon=0.0)).retrieve("boil water", "bob", cases)
        assert [r.case.id for r in again] == first == ["c7", "c6", "c5", "c4", "c3"]


def draws(
    retriever: CaseRetriever, cases: list[Case], times: int, k: int = 1
) -> list[tuple[str, ...]]:
    return [
        tuple(r.case.id for r in retriever.retrieve("boil water", "bob", cases, k=k))
        for _ in range(times)
    ]


def test_same_seed_same_picks_and_different_seed_different_picks(case: Make) -> None:
    cases = [case(f"c{i}", "boil water", priority=0.1 * (i + 1)) for i in range(9)]
    config = RetrievalConfig(seed=7, epsilon=0.5)
    assert draws(CaseRetriever(config), cases, 200, k=3) == draws(
        CaseRetriever(config), cases, 200, k=3
    )
    other = CaseRetriever(RetrievalConfig(seed=8, epsilon=0.5))
    assert draws(other, cases, 200, k=3) != draws(CaseRetriever(config), cases, 200, k=3)


def test_epsilon_greedy_frequencies_within_binomial_tolerance(case: Make) -> None:
    m, epsilon, n = 4, 0.2, 10_000
    cases = [case(f"c{i}", "boil water", priority=0.2 * (i + 1)) for i in range(m)]  # c3 is top
    counts = Counter(d[0] for d in draws(CaseRetriever(RetrievalConfig(seed=11)), cases, n))
    expected_top = 1 - epsilon + epsilon / m
    tolerance = 4 * math.sqrt(expected_top * (1 - expected_top) / n)
    assert abs(counts["c3"] / n - expected_top) < tolerance
    other = epsilon / m
    for i in range(m - 1):
        assert abs(counts[f"c{i}"] / n - other) < 4 * math.sqrt(other * (1 - other) / n)


def test_epsilon_one_picks_uniformly_without_repetition(case: Make) -> None:
    cases = [case(f"c{i}", "boil water", priority=0.2 * (i + 1)) for i in range(5)]
    results = draws(CaseRetriever(RetrievalConfig(seed=3, epsilon=1.0)), cases, 5_000, k=2)
    assert all(len(set(pair)) == 2 for pair in results)
    firsts = Counter(pair[0] for pair in results)
    for i in range(5):
        assert abs(firsts[f"c{i}"] / 5_000 - 0.2) < 4 * math.sqrt(0.2 * 0.8 / 5_000)


class ScriptedRandom(random.Random):
    """Plays back fixed draws: random() decides explore/exploit, randrange() the random pick."""

    def __init__(self, coins: list[float], indices: list[int]) -> None:
        super().__init__(0)
        self.coins, self.indices = coins, indices

    def random(self) -> float:
        return self.coins.pop(0)

    def randrange(self, stop: int) -> int:  # type: ignore[override]
        value = self.indices.pop(0)
        assert 0 <= value < stop
        return value


@pytest.mark.parametrize(
    ("coins", "indices", "expected"),
    [
        ([0.9, 0.9, 0.9], [], ["c4", "c3", "c2"]),  # all greedy
        ([0.1, 0.9, 0.9], [0], ["c0", "c4", "c3"]),  # random: the remaining case of lowest id
        ([0.1, 0.9, 0.9], [4], ["c4", "c3", "c2"]),  # random hit the top: greedy goes on below
        ([0.9, 0.1, 0.1], [0, 1], ["c4", "c0", "c2"]),  # 2nd remaining of c1, c2, c3 is c2
        ([0.1, 0.1, 0.9], [2, 2], ["c2", "c3", "c4"]),
    ],
)
def test_epsilon_greedy_picks_follow_the_draws(
    case: Make, coins: list[float], indices: list[int], expected: list[str]
) -> None:
    # ids c0..c4 sort in the same order; priorities make c4 the best, c0 the worst
    cases = [case(f"c{i}", "boil water", priority=0.2 * (i + 1)) for i in (3, 0, 4, 2, 1)]
    retriever = CaseRetriever(RetrievalConfig(epsilon=0.2), rng=ScriptedRandom(coins, indices))
    assert [r.case.id for r in retriever.retrieve("boil water", "bob", cases, k=3)] == expected


def test_priority_updates_change_the_ranking(case: Make) -> None:
    retriever = greedy()
    index = retriever.build_index(
        [case("a", "boil water", priority=0.5), case("b", "boil water", priority=0.5)]
    )
    assert [r.case.id for r in retriever.retrieve("boil water", "bob", index, k=1)] == ["a"]
    used = retriever.retrieve("boil water", "bob", index, k=1)
    index.apply_updates(retriever.updates_for(used, success=False))
    assert index.get("a").priority == pytest.approx(0.45)  # type: ignore[union-attr]
    assert index.get("a").use_count == 1  # type: ignore[union-attr]
    assert [r.case.id for r in retriever.retrieve("boil water", "bob", index, k=1)] == ["b"]


def test_a_plain_list_is_indexed_once_and_sees_new_statistics(case: Make) -> None:
    retriever = greedy()
    cases = [case("a", "boil water", priority=0.5), case("b", "boil water", priority=0.6)]
    assert retriever.retrieve("boil water", "bob", cases)[0].case.id == "b"
    cached = retriever._cached_index
    cases = [cases[0].model_copy(update={"priority": 0.9}), cases[1]]
    found = retriever.retrieve("boil water", "bob", cases)
    assert retriever._cached_index is cached
    assert found[0].case.id == "a" and found[0].case.priority == 0.9
    retriever.retrieve("boil water", "bob", [*cases, case("c", "boil water")])
    assert retriever._cached_index is not cached


def test_new_case_starts_at_f0() -> None:
    retriever = CaseRetriever(RetrievalConfig(f0=0.7))
    made = retriever.new_case("x", "bob", "boil water", [], shared=True)
    assert (made.priority, made.gradient, made.use_count, made.shared) == (0.7, 0.0, 0, True)


@pytest.mark.parametrize(
    ("task", "user", "k"), [("  ", "bob", None), ("boil", "", None), ("boil", "bob", -1)]
)
def test_bad_requests_raise_input_error(task: str, user: str, k: int | None) -> None:
    with pytest.raises(InputError):
        CaseRetriever().retrieve(task, user, [], k=k)


def test_a_revision_token_skips_comparing_the_cases(case: Make) -> None:
    retriever = greedy()
    cases = [case("a", "boil water", priority=0.5), case("b", "boil water", priority=0.6)]
    assert retriever.retrieve("boil water", "bob", cases, revision=1)[0].case.id == "b"
    changed = [cases[0].model_copy(update={"priority": 0.9}), cases[1]]
    # same token: the caller vouches nothing changed, so the cached statistics are used
    assert retriever.retrieve("boil water", "bob", changed, revision=1)[0].case.id == "b"
    assert retriever.retrieve("boil water", "bob", changed, revision=2)[0].case.id == "a"


def test_refresh_swaps_statistics_and_adds_what_changed(case: Make) -> None:
    index = CaseIndex(
        [case("a", "boil water", priority=0.5), case("b", "boil water", priority=0.6)]
    )
    index.refresh(
        [
            case("a", "boil water", priority=0.95),
            case("b", "give me a drink", priority=0.6),
            case("c", "boil water", priority=0.2),
        ]
    )
    found = greedy().retrieve("boil water", "bob", index, k=10)
    assert [(r.case.id, r.case.priority) for r in found] == [("a", 0.95), ("c", 0.2)]
    assert [r.case.id for r in greedy().retrieve("give me a drink", "bob", index)] == ["b"]
