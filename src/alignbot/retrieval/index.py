"""A cached, incrementally updatable index of cases for the retriever.

Build it once from the stored cases, then keep it in step with the store: ``add`` a newly
approved case, ``apply_updates`` with the same tuples given to the store's
``update_case_stats`` after an outcome. Neither refits the TF-IDF model unless the set of
distinct task texts changes (see ``text_index`` for the refit trade-off).

Per-case values the query needs (text id, user, shared flag, priority, rank of the id) live in
numpy columns, so a query is a sparse product over the distinct texts plus a few vectorised
passes over the cases, whatever the number of candidates; the Case objects are touched only
for the k cases returned.
"""

from __future__ import annotations

import bisect
from collections.abc import Collection, Iterable, Iterator
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from alignbot.errors import InputError
from alignbot.retrieval.columns import Column
from alignbot.retrieval.config import TfidfSettings
from alignbot.retrieval.text_index import TextIndex
from alignbot.types import Case

StatsUpdate = tuple[str, float, float, int]  # (case id, priority, gradient, use_count)
_BULK = 64  # add_many of more cases re-ranks the ids once instead of case by case


@dataclass(frozen=True)
class Candidates:
    """Cases above the threshold visible to the user: parallel arrays, one entry per case."""

    positions: np.ndarray  # into the index (``CaseIndex.case_at``)
    similarity: np.ndarray
    priority: np.ndarray
    rank: np.ndarray  # order of the case ids (unique), the final tie-break

    def __len__(self) -> int:
        return len(self.positions)


class CaseIndex:
    """Cases by id with their task texts in a ``TextIndex`` and per-case numpy columns."""

    def __init__(
        self,
        cases: Iterable[Case] = (),
        settings: TfidfSettings | None = None,
        stale_limit: int = 0,
        cache_dir: Path | None = None,
    ) -> None:
        self.texts = TextIndex(settings, stale_limit, cache_dir)
        self._cases: list[Case | None] = []  # by position; None once removed
        self._position: dict[str, int] = {}
        self._user_codes: dict[str, int] = {}
        self._text = Column(np.int64)
        self._user = Column(np.int64)
        self._shared = Column(np.bool_)
        self._alive = Column(np.bool_)
        self._priority = Column(np.float64)
        self._rank = Column(np.int64, fill=-1)
        self._sorted_ids: list[str] = []
        self.revision = 0  # bumped on every change, for callers that cache on it
        self.add_many(cases)

    def __len__(self) -> int:
        return len(self._position)

    def __contains__(self, case_id: object) -> bool:
        return case_id in self._position

    def __iter__(self) -> Iterator[Case]:
        return (case for case in self._cases if case is not None)

    def get(self, case_id: str) -> Case | None:
        position = self._position.get(case_id)
        return None if position is None else self._cases[position]

    def case_at(self, position: int) -> Case:
        case = self._cases[position]
        if case is None:
            raise InputError(f"no case at position {position}; it was removed")
        return case

    def add(self, case: Case) -> None:
        """Add a case, or replace the one with the same id (cheaply if only its stats differ)."""
        self._add(case, rank=True)

    def add_many(self, cases: Iterable[Case]) -> None:
        batch = list(cases)
        bulk = len(batch) > _BULK
        moved = [self._add(case, rank=not bulk) for case in batch]
        if bulk and any(moved):
            self._rerank()

    def refresh(self, cases: Iterable[Case]) -> None:
        """Swap in newer copies of indexed cases whose statistics changed (faster than ``add``).

        A case that is new, or whose text, user or shared flag changed, goes through ``add``.
        """
        positions: list[int] = []
        priorities: list[float] = []
        for case in cases:
            position = self._position.get(case.id)
            old = None if position is None else self._cases[position]
            if (
                position is None
                or old is None
                or (old.task, old.user, old.shared)
                != (
                    case.task,
                    case.user,
                    case.shared,
                )
            ):
                self.add(case)
                continue
            self._cases[position] = case
            positions.append(position)
            priorities.append(case.priority)
        self._priority.values[positions] = priorities
        self.revision += 1

    def remove(self, case_id: str) -> None:
        position = self._position.get(case_id)
        if position is None:
            raise InputError(f"case '{case_id}' is not in the index; add it first")
        self.revision += 1
        self._drop(position, rank=True)

    def apply_updates(self, updates: Iterable[StatsUpdate]) -> None:
        """Apply (id, priority, gradient, use_count) tuples, as persisted after an outcome."""
        for case_id, priority, gradient, use_count in updates:
            position = self._position.get(case_id)
            if position is None:
                raise InputError(f"case '{case_id}' is not in the index; add it first")
            stats = {"priority": priority, "gradient": gradient, "use_count": use_count}
            self._cases[position] = self.case_at(position).model_copy(update=stats)
            self._priority[position] = priority
            self.revision += 1

    def candidates(
        self,
        task: str,
        user: str,
        household: bool,
        tau: float,
        members: Collection[str] | None = None,
    ) -> Candidates:
        """Cases visible to ``user`` whose task text has cosine similarity > tau to ``task``.

        Visible: the user's own cases; with ``household`` also the cases that the other
        ``members`` of the user's household marked shared (never another household's; the
        Assistant always names them; ``None``: every shared case of this index).
        """
        sims = self.texts.similarities(task)
        above = sims > tau
        text = self._text.values
        code = self._user_codes.get(user, -1)
        visible = self._user.values == code
        if household:
            shared = self._shared.values
            if members is not None:
                codes = [self._user_codes[m] for m in members if m in self._user_codes]
                shared = shared & np.isin(self._user.values, codes)
            visible |= shared
        positions = np.flatnonzero(above[text] & visible & self._alive.values)
        return Candidates(
            positions=positions,
            similarity=sims[text[positions]],
            priority=self._priority.values[positions],
            rank=self._rank.values[positions],
        )

    def _add(self, case: Case, rank: bool) -> bool:
        """Add or replace; False when only the statistics of a known case changed."""
        self.revision += 1
        position = self._position.get(case.id)
        if position is not None:
            old = self.case_at(position)
            if (old.task, old.user, old.shared) == (case.task, case.user, case.shared):
                self._cases[position] = case
                self._priority[position] = case.priority
                return False
            self._drop(position, rank)
        self._insert(case, rank)
        return True

    def _insert(self, case: Case, rank: bool) -> None:
        self._position[case.id] = len(self._cases)
        self._cases.append(case)
        self._text.append(self.texts.acquire(case.task))
        self._user.append(self._user_codes.setdefault(case.user, len(self._user_codes)))
        self._shared.append(case.shared)
        self._alive.append(True)
        self._priority.append(case.priority)
        self._rank.append(-1)
        if rank:
            at = bisect.bisect_left(self._sorted_ids, case.id)
            self._sorted_ids.insert(at, case.id)
            ranks = self._rank.values
            ranks[ranks >= at] += 1
            ranks[-1] = at

    def _drop(self, position: int, rank: bool) -> None:
        case = self.case_at(position)
        self.texts.release(int(self._text[position]))
        self._alive[position] = False
        self._cases[position] = None
        del self._position[case.id]
        if rank:
            at = int(self._rank[position])
            del self._sorted_ids[at]
            ranks = self._rank.values
            ranks[ranks > at] -= 1
            ranks[position] = -1

    def _rerank(self) -> None:
        self._sorted_ids = sorted(self._position)
        ranks = self._rank.values
        ranks[:] = -1
        for at, case_id in enumerate(self._sorted_ids):
            ranks[self._position[case_id]] = at
