"""Household scope: shared cases of one's own household only, never another household's."""

from __future__ import annotations

from pathlib import Path

from alignbot.dialogue.session import Assistant, AssistantConfig
from alignbot.memory.store import Store
from alignbot.retrieval.config import RetrievalConfig
from alignbot.types import Action, Case

PLAN = [Action(action="find", args=("cup",)), Action(action="done")]


def test_household_scope_stays_inside_the_household(tmp_path: Path) -> None:
    with Store.open(tmp_path / "home") as store:
        store.add_member("alice", None, "default")
        store.add_member("carol", None, "default")
        store.add_member("zed", None, "next door")
        for user in ("carol", "zed"):
            store.add_case(
                Case(id=f"c-{user}", user=user, task="bring me a cup", plan=PLAN, shared=True)
            )
        config = AssistantConfig(retrieval=RetrievalConfig(scope="household", epsilon=0.0))
        found = {c.case.user for c in Assistant(store, config).retrieve("alice", "bring me a cup")}
        assert found == {"carol"}
