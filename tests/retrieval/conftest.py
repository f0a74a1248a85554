"""Helpers shared by the retrieval tests: compact case construction."""

from __future__ import annotations

from collections.abc import Callable

import pytest

from alignbot.types import Action, Case

PLAN = [Action(action="find", args=("cup",)), Action(action="done")]


def make_case(case_id: str, task: str, user: str = "bob", **fields: object) -> Case:
    return Case.model_validate({"id": case_id, "user": user, "task": task, "plan": PLAN, **fields})


@pytest.fixture
def case() -> Callable[..., Case]:
    return make_case
