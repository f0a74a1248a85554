"""Approval is one transaction and idempotent: a crash midway leaves nothing half-written, and
approving the same dialogue twice answers with the one case it made."""

from __future__ import annotations

from pathlib import Path

import pytest

from alignbot.dialogue.session import Assistant
from alignbot.memory.store import Store
from alignbot.observation import load_scene

SCENE = load_scene(Path(__file__).resolve().parents[2] / "examples" / "kitchen.json")
TASK = "put the red apple in the blue bowl"


def test_approving_twice_gives_the_same_single_case(tmp_path: Path) -> None:
    with Store.open(tmp_path / "home") as store:
        assistant = Assistant(store)
        dialogue = assistant.plan("alice", TASK, SCENE).dialogue
        first = assistant.approve(dialogue.id)
        again = assistant.approve(dialogue.id)
        assert first is not None and again is not None and again.id == first.id
        assert store.counts()["cases"] == 1


def test_a_failure_inside_approval_leaves_the_dialogue_open_and_no_case(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    with Store.open(tmp_path / "home") as store:
        assistant = Assistant(store)
        dialogue = assistant.plan("alice", TASK, SCENE).dialogue
        before = store.counts()

        def crash(*_: object, **__: object) -> None:
            raise RuntimeError("killed between add_case and close_dialogue")

        monkeypatch.setattr(store, "close_dialogue", crash)
        with pytest.raises(RuntimeError):
            assistant.approve(dialogue.id)
        monkeypatch.undo()
        assert store.counts() == before  # no case, no approving turn
        reopened = store.dialogue(dialogue.id)
        assert reopened is not None and reopened.status == "open"
        case = assistant.approve(dialogue.id)  # the member can simply approve again
        assert case is not None and store.counts()["cases"] == 1


def test_a_failed_plan_leaves_no_half_started_dialogue(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    with Store.open(tmp_path / "home") as store:
        assistant = Assistant(store)

        def crash(*_: object, **__: object) -> None:
            raise RuntimeError("killed while recording the first plan")

        monkeypatch.setattr(assistant, "_record_plan", crash)
        with pytest.raises(RuntimeError):
            assistant.plan("alice", TASK, SCENE)
        assert store.counts()["dialogues"] == 0 and store.latest_open_dialogue("alice") is None


def test_overlong_or_escaped_text_is_cleaned_or_refused(tmp_path: Path) -> None:
    from alignbot.errors import InputError

    with Store.open(tmp_path / "home") as store:
        assistant = Assistant(store)
        stored = assistant.remind("bob", "no cola \x1b[0mfor me")
        assert stored.user == "bob" and "\x1b" not in stored.text
        with pytest.raises(InputError, match="control or format character U\\+001B"):
            assistant.remind("bob\x1b[31m", "no cola for me")  # a name is refused, not cleaned
        with pytest.raises(InputError, match="limit is 2000"):
            assistant.remind("bob", "x" * 5000)
