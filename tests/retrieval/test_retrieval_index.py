"""CaseIndex: incremental add/replace/remove/updates give the same results as a rebuild."""

from __future__ import annotations

import random
from collections.abc import Callable

import numpy as np
import pytest

from alignbot.errors import InputError
from alignbot.retrieval import CaseIndex, CaseRetriever, RetrievalConfig
from alignbot.types import Case

Make = Callable[..., Case]
TASKS = [
    "put the apple in the fridge",
    "put an apple into the fridge please",
    "put the pear in the bowl",
    "give me something to drink",
    "give me a drink",
    "bring me a cold drink",
    "turn off the stove",
    "switch off the stove",
    "boil water",
    "boil some water for tea",
]
USERS = ["ann", "bob", "cat"]
QUERIES = ["put the apple in the fridge", "give me a drink", "turn the stove off", "boil water"]


def random_cases(case: Make, count: int, seed: int, prefix: str = "c") -> list[Case]:
    rng = random.Random(seed)
    return [
        case(
            f"{prefix}{rng.getrandbits(32):08x}",
            rng.choice(TASKS),
            user=rng.choice(USERS),
            priority=rng.choice([0.1, 0.5, 0.5, 0.7, 1.0]),
            shared=rng.random() < 0.4,
        )
        for _ in range(count)
    ]


def picks(index: CaseIndex | list[Case], scope: str = "household") -> list[list[tuple[str, float]]]:
    """The picks of a seeded retriever for every (query, user), with similarities."""
    retriever = CaseRetriever(RetrievalConfig(seed=42, epsilon=0.3, k=4, scope=scope))
    return [
        [(r.case.id, round(r.similarity, 12)) for r in retriever.retrieve(q, u, index)]
        for _ in range(5)
        for q in QUERIES
        for u in USERS
    ]


def test_adding_one_by_one_equals_building_at_once(case: Make) -> None:
    cases = random_cases(case, 300, seed=1)
    grown = CaseIndex(cases[:100])
    grown.texts.similarities("boil water")  # fitted before the rest arrives
    for item in cases[100:]:
        grown.add(item)
    assert picks(grown) == picks(CaseIndex(cases))
    assert picks(grown, "user") == picks(CaseIndex(cases), "user")


def test_new_texts_refit_to_the_rebuilt_model(case: Make) -> None:
    cases = random_cases(case, 80, seed=2)
    index = CaseIndex(cases)
    picks(index)
    extra = [
        case("n1", "heat the potato in the oven", user="bob"),
        case("n2", "heat the soup", user="bob"),
    ]
    for item in extra:
        index.add(item)
    rebuilt = CaseIndex([*cases, *extra])
    assert picks(index) == picks(rebuilt)
    query = "heat the potato"
    np.testing.assert_allclose(
        np.sort(index.texts.similarities(query)), np.sort(rebuilt.texts.similarities(query))
    )


def test_insertion_order_does_not_change_the_picks(case: Make) -> None:
    cases = random_cases(case, 200, seed=3)
    shuffled = cases[:]
    random.Random(0).shuffle(shuffled)
    assert picks(CaseIndex(cases)) == picks(CaseIndex(shuffled))
    assert picks(CaseIndex(cases)) == picks(_one_by_one(shuffled))


def _one_by_one(cases: list[Case]) -> CaseIndex:
    index = CaseIndex()
    for item in cases:
        index.add(item)
    return index


def test_remove_and_structural_replace_equal_a_rebuild(case: Make) -> None:
    cases = random_cases(case, 150, seed=4)
    index = CaseIndex(cases)
    picks(index)
    for item in cases[:30]:
        index.remove(item.id)
    moved = [
        item.model_copy(update={"task": "boil water", "shared": not item.shared})
        for item in cases[30:50]
    ]
    for item in moved:
        index.add(item)
    rebuilt = CaseIndex([*moved, *cases[50:]])
    assert len(index) == len(rebuilt) == 120
    assert picks(index) == picks(rebuilt)
    with pytest.raises(InputError, match="not in the index"):
        index.remove(cases[0].id)


def test_removing_every_case_of_a_text_drops_it_from_the_idf(case: Make) -> None:
    cases = [case("a", "put apple fridge"), case("b", "put apple bowl"), case("c", "boil water")]
    index = CaseIndex(cases)
    index.remove("c")
    rebuilt = CaseIndex(cases[:2])
    got = {r.case.id: r.similarity for r in CaseRetriever().retrieve("apple fridge", "bob", index)}
    want = {
        r.case.id: r.similarity for r in CaseRetriever().retrieve("apple fridge", "bob", rebuilt)
    }
    assert got == pytest.approx(want)


def test_stats_replacements_and_updates_need_no_refit(case: Make) -> None:
    cases = random_cases(case, 120, seed=5)
    index = CaseIndex(cases)
    picks(index)
    fit = index.texts._fit
    retriever = CaseRetriever(RetrievalConfig(epsilon=0.0))
    used = retriever.retrieve("boil water", "bob", index)
    updates = retriever.updates_for(used, success=True)
    index.apply_updates(updates)
    index.add(cases[0].model_copy(update={"priority": 0.9}))
    index.add(case("known-text", TASKS[0], user="bob"))
    picks(index)
    assert index.texts._fit is fit
    expected = {c.id: c for c in cases}
    expected[cases[0].id] = cases[0].model_copy(update={"priority": 0.9})
    for case_id, priority, gradient, use_count in updates:
        expected[case_id] = expected[case_id].model_copy(
            update={"priority": priority, "gradient": gradient, "use_count": use_count}
        )
    expected["known-text"] = index.get("known-text")  # type: ignore[assignment]
    assert picks(index) == picks(CaseIndex(expected.values()))
    with pytest.raises(InputError, match="not in the index"):
        index.apply_updates([("missing", 0.5, 0.0, 1)])


def test_stale_texts_serve_new_texts_with_the_old_fit(case: Make) -> None:
    retriever = CaseRetriever(RetrievalConfig(stale_texts=3, epsilon=0.0))
    index = retriever.build_index(random_cases(case, 50, seed=6))
    retriever.retrieve("boil water", "bob", index)
    fit = index.texts._fit
    index.add(case("new", "boil water in the kettle", user="bob"))
    found = {r.case.id for r in retriever.retrieve("boil water", "bob", index, k=100)}
    assert "new" in found and index.texts._fit is fit
    for i in range(3):
        index.add(case(f"more{i}", f"wash the {['cup', 'plate', 'pan'][i]}", user="bob"))
    retriever.retrieve("boil water", "bob", index)
    assert index.texts._fit is not fit  # four changes > 3: refitted


def test_bulk_and_incremental_ranks_agree(case: Make) -> None:
    cases = random_cases(case, 200, seed=7)
    bulk, single = CaseIndex(cases), _one_by_one(cases)
    ranks = {c.id: r for c, r in zip(cases, bulk._rank.values, strict=True)}
    assert ranks == {c.id: r for c, r in zip(cases, single._rank.values, strict=True)}
    assert [cid for cid, _ in sorted(ranks.items(), key=lambda kv: kv[1])] == sorted(ranks)


def test_container_protocol(case: Make) -> None:
    cases = [case("a", "boil water"), case("b", "boil water")]
    index = CaseIndex(cases)
    assert len(index) == 2 and "a" in index and "z" not in index
    assert [c.id for c in index] == ["a", "b"]
    assert index.get("z") is None
    revision = index.revision
    index.remove("a")
    assert index.revision > revision and [c.id for c in index] == ["b"]
