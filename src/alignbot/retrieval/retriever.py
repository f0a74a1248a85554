"""The paper's case-based retrieval (section IV-B): threshold, priorities, epsilon-greedy picks.

A query keeps the cases visible to the user whose task text has TF-IDF cosine similarity
> tau to the new task, orders them by priority (ties: higher similarity, then case id), turns
their priorities into softmax weights, and picks k of them epsilon-greedily: each pick is, with
probability epsilon, a uniformly random remaining candidate, else the first remaining one in
that order. Updates after an outcome are pure and returned for the caller to persist.
"""

from __future__ import annotations

import logging
import random
from collections.abc import Collection, Iterable, Sequence
from pathlib import Path

import numpy as np

from alignbot.errors import InputError
from alignbot.retrieval.config import RetrievalConfig
from alignbot.retrieval.index import Candidates, CaseIndex, StatsUpdate
from alignbot.retrieval.priority import softmax, top_k, updated_stats
from alignbot.types import Action, Case, RetrievedCase

log = logging.getLogger(__name__)


class CaseRetriever:
    """Retrieves past approved plans for a task and updates their priorities after outcomes.

    Owns its random generator (``config.seed``, or ``rng``) so that runs are reproducible.
    Pass a ``CaseIndex`` to ``retrieve`` for speed; a plain sequence of cases is indexed and
    cached, and re-indexed only when the cases' ids, texts, users or shared flags change.
    """

    def __init__(self, config: RetrievalConfig | None = None, rng: random.Random | None = None):
        self.config = config or RetrievalConfig()
        self.rng = rng or random.Random(self.config.seed)
        self._cached_key: tuple[tuple[str, str, str, bool], ...] | None = None
        self._cached_index: CaseIndex | None = None
        self._cached_revision: object = None

    def build_index(self, cases: Iterable[Case] = (), cache_dir: Path | None = None) -> CaseIndex:
        """A ``CaseIndex`` with this retriever's TF-IDF settings and refit policy; fits are kept
        in ``cache_dir`` for the next process when given."""
        return CaseIndex(cases, self.config.tfidf, self.config.stale_texts, cache_dir)

    def new_case(
        self, case_id: str, user: str, task: str, plan: Sequence[Action], **extra: object
    ) -> Case:
        """An approved plan as a case with the initial statistics (priority f0, n = 0)."""
        fields = {"priority": self.config.f0, "gradient": 0.0, "use_count": 0, **extra}
        data = {"id": case_id, "user": user, "task": task, "plan": list(plan), **fields}
        return Case.model_validate(data)

    def retrieve(
        self,
        task: str,
        user: str,
        cases: Sequence[Case] | CaseIndex,
        k: int | None = None,
        revision: object = None,
        members: Collection[str] | None = None,
    ) -> list[RetrievedCase]:
        """Up to k cases for ``task`` in pick order; ``weight``: softmax over all candidates.

        ``revision``, for a plain sequence of cases: a token that changes whenever the cases do
        (a store's data version). An unchanged token reuses the cached index without comparing
        the cases; without one the cases are compared (tens of ms per 100,000).
        """
        task, user = _required(task, "task"), _required(user, "user")
        count = self.config.k if k is None else k
        if count < 0:
            raise InputError(f"k {count} must be >= 0")
        index = cases if isinstance(cases, CaseIndex) else self._index_for(cases, revision)
        household = self.config.scope == "household"
        found = index.candidates(task, user, household, self.config.tau, members)
        log.debug("%d candidate cases for %r (user %s)", len(found), task, user)
        if len(found) == 0 or count == 0:
            return []
        weights = softmax(found.priority)
        return [
            RetrievedCase(
                case=index.case_at(int(found.positions[i])),
                similarity=float(found.similarity[i]),
                weight=float(weights[i]),
            )
            for i in self._select(found, count)
        ]

    def update(self, case: Case | RetrievedCase, success: bool) -> Case:
        """The case after one outcome of a plan that used it (a new Case; persist it yourself)."""
        case = case.case if isinstance(case, RetrievedCase) else case
        stats = (case.priority, case.gradient, case.use_count)
        priority, gradient, use_count = updated_stats(stats, success, self.config)
        return case.model_copy(
            update={"priority": priority, "gradient": gradient, "use_count": use_count}
        )

    def updates_for(
        self, cases: Iterable[Case | RetrievedCase], success: bool
    ) -> list[StatsUpdate]:
        """(id, priority, gradient, use_count) for each distinct case used, for one outcome.

        Pass the result to the store's ``update_case_stats`` (one transaction) and to a live
        ``CaseIndex.apply_updates``. A case listed twice is updated once.
        """
        updates: list[StatsUpdate] = []
        seen: set[str] = set()
        for item in cases:
            new = self.update(item, success)
            if new.id not in seen:
                seen.add(new.id)
                updates.append((new.id, new.priority, new.gradient, new.use_count))
        return updates

    def _select(self, found: Candidates, k: int) -> list[int]:
        """Epsilon-greedy: k distinct indices into ``found``, in pick order.

        A greedy pick is the first remaining candidate by (priority, similarity) descending, then
        case id; a random pick is uniform over the remaining candidates, drawn by rank of case id
        so that the same seed and cases give the same picks however the index was built.
        """
        total = len(found)
        k = min(k, total)
        best = top_k(found, k)  # greedy picks all lie in the first k of the order
        taken = np.zeros(total, dtype=bool)
        picks: list[int] = []
        cursor = 0
        for _ in range(k):
            if self.config.epsilon > 0 and self.rng.random() < self.config.epsilon:
                nth = self.rng.randrange(total - len(picks))
                rank = np.partition(found.rank[~taken], nth)[nth]
                choice = int(np.flatnonzero(found.rank == rank)[0])
            else:
                while taken[best[cursor]]:
                    cursor += 1
                choice = int(best[cursor])
            taken[choice] = True
            picks.append(choice)
        return picks

    def _index_for(self, cases: Sequence[Case], revision: object) -> CaseIndex:
        if self._cached_index is not None:
            if revision is not None and revision == self._cached_revision:
                return self._cached_index
            key = tuple((case.id, case.task, case.user, case.shared) for case in cases)
            if key == self._cached_key:
                self._cached_index.refresh(cases)  # same structure: only the statistics
                self._cached_revision = revision
                return self._cached_index
        else:
            key = tuple((case.id, case.task, case.user, case.shared) for case in cases)
        self._cached_key, self._cached_revision = key, revision
        self._cached_index = self.build_index(cases)
        return self._cached_index


def _required(value: str, name: str) -> str:
    if not isinstance(value, str) or not value.strip():
        raise InputError(f"{name} is empty; give a non-empty {name}")
    return value.strip()
