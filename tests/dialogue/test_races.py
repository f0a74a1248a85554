"""Approve and feedback racing on one dialogue from two connections (two web workers, two
processes): each action re-checks the dialogue inside its write transaction, so an approved
dialogue takes no feedback, two approvals give the same case, and no raw database error leaks."""

from __future__ import annotations

import threading
from collections.abc import Callable
from pathlib import Path

from alignbot.dialogue.session import Assistant
from alignbot.errors import AlignbotError
from alignbot.memory.store import Store
from alignbot.observation import load_scene
from alignbot.types import TurnRole

SCENE = load_scene(Path(__file__).resolve().parents[2] / "examples" / "kitchen.json")
TASK = "put the red apple in the blue bowl"


def _race(home: Path, *actions: Callable[[Assistant], object]) -> list[object]:
    """Run each action on its own thread with its own store connection, all at once."""
    stores = [Store.open(home, check_same_thread=False) for _ in actions]
    assistants = [Assistant(store) for store in stores]
    for assistant in assistants:  # load the backends before the start line
        assistant.case_index()
    barrier = threading.Barrier(len(actions))
    results: list[object] = [None] * len(actions)

    def go(i: int) -> None:
        barrier.wait()
        try:
            results[i] = actions[i](assistants[i])
        except AlignbotError as error:
            results[i] = error
        except Exception as error:  # a raw error is what the test is hunting
            results[i] = ("RAW", repr(error))

    threads = [threading.Thread(target=go, args=(i,)) for i in range(len(actions))]
    for thread in threads:
        thread.start()
    for thread in threads:
        thread.join()
    for store in stores:
        store.close()
    return results


def _open_dialogue(home: Path) -> str:
    with Store.open(home) as store:
        assistant = Assistant(store)
        first = assistant.plan("alice", TASK, SCENE).dialogue
        assistant.approve(first.id)  # a case, so approval also updates case statistics
        return assistant.plan("alice", TASK, SCENE).dialogue.id


def test_approve_and_feedback_at_once_one_wins_cleanly(tmp_path: Path) -> None:
    home = tmp_path / "home"
    for _ in range(4):
        dialogue_id = _open_dialogue(home)
        approved, corrected = _race(
            home,
            lambda a, d=dialogue_id: a.approve(d),
            lambda a, d=dialogue_id: a.feedback(d, "use the green bowl instead"),
        )
        assert not isinstance(approved, tuple) and not isinstance(corrected, tuple)
        with Store.open(home) as store:
            dialogue = store.dialogue(dialogue_id)
            assert dialogue is not None
            turns = store.turns(dialogue_id)
            if dialogue.status == "approved":  # approval won: feedback was refused
                assert isinstance(corrected, AlignbotError)
                assert "already approved" in str(corrected)
                assert turns[-1].role == TurnRole.USER and turns[-1].approved
            else:  # feedback won: the approval was refused, the dialogue re-planned
                assert isinstance(approved, AlignbotError)
                assert dialogue.status == "open" and turns[-1].role == TurnRole.ROBOT


def test_two_approvals_at_once_give_the_same_case(tmp_path: Path) -> None:
    home = tmp_path / "home"
    for _ in range(3):
        dialogue_id = _open_dialogue(home)
        first, second = _race(
            home, lambda a, d=dialogue_id: a.approve(d), lambda a, d=dialogue_id: a.approve(d)
        )
        assert not isinstance(first, (tuple, AlignbotError)), first
        assert not isinstance(second, (tuple, AlignbotError)), second
        assert first is not None and second is not None
        assert first.id == second.id  # type: ignore[attr-defined]
    with Store.open(home) as store:
        assert store.counts()["cases"] == 6


def test_a_stale_case_index_is_rebuilt_not_patched(tmp_path: Path) -> None:
    """A worker whose index misses a case another worker added must not fail on it."""
    home = tmp_path / "home"
    with Store.open(home) as one, Store.open(home) as two:
        a, b = Assistant(one), Assistant(two)
        a.case_index(), b.case_index()
        d1 = a.plan("alice", TASK, SCENE).dialogue
        a.approve(d1.id)  # b's index does not hold this case
        d2 = a.plan("alice", TASK, SCENE).dialogue
        assert d2.case_ids or one.dialogue(d2.id).case_ids  # type: ignore[union-attr]
        b.feedback(d2.id, "use the green bowl instead")  # updates a case b never indexed
        b.approve(d2.id)
        assert one.counts()["cases"] == 2
