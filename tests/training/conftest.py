"""A small household store: two members, photographed and described scenes, reminders."""

from __future__ import annotations

from collections.abc import Iterator
from datetime import UTC, datetime, timedelta
from pathlib import Path

import pytest
from PIL import Image, ImageDraw

from alignbot.memory.store import Store
from alignbot.types import Constraint, Reminder, ReminderKind, Scene, SceneObject, TurnRole

T0 = datetime(2026, 1, 5, 9, 0, tzinfo=UTC)


def photo(path: Path, color: tuple[int, int, int]) -> Path:
    image = Image.new("RGB", (96, 96), (230, 225, 210))
    ImageDraw.Draw(image).rectangle((20, 30, 70, 80), fill=color)
    image.save(path)
    return path


def kitchen_scene(drink: str, fridge_state: str) -> Scene:
    return Scene(
        scene="kitchen",
        objects=[
            SceneObject(name="fridge", category="appliance", states=[fridge_state]),
            SceneObject(
                name=drink, category="drink", attributes={"color": "black"}, location="fridge"
            ),
            SceneObject(
                name="red cup",
                category="kitchenware",
                attributes={"color": "red"},
                location="counter",
            ),
        ],
    )


def _dialogue_with_reminder(
    store: Store,
    user: str,
    task: str,
    scene: Scene,
    image: Path | None,
    cue: str,
    constraint: Constraint | None,
    when: datetime,
) -> None:
    dialogue = store.start_dialogue(user, task, scene, image, created_at=when)
    store.add_turn(dialogue.id, TurnRole.ROBOT, text="", created_at=when)
    turn = store.add_turn(dialogue.id, TurnRole.USER, text=cue, approved=False, created_at=when)
    store.add_reminder(
        Reminder(
            id="",
            user=user,
            text=cue,
            cue=cue,
            kind=ReminderKind.PREFERENCE,
            constraint=constraint,
            task=task,
            turn_id=turn.id,
            created_at=when,
        )
    )


def fill_household(store: Store, folder: Path) -> Store:
    """Six dialogues (four photographed, two described only) with reminders, plus two
    reminders given outside any dialogue."""
    sugar = Constraint(type="prefer", subject="sugar-free", obj="drink")
    fridge = Constraint(
        type="require_after",
        subject="fridge",
        action="close",
        trigger="grab",
        trigger_subject="drink",
    )
    for index, (user, color) in enumerate(
        [
            ("bob", (20, 20, 20)),
            ("bob", (200, 20, 20)),
            ("alice", (20, 160, 20)),
            ("alice", (20, 20, 200)),
        ]
    ):
        when = T0 + timedelta(hours=index)
        scene = kitchen_scene(
            ["sugar-free cola", "cola", "water", "juice"][index], ["closed", "open"][index % 2]
        )
        image = photo(folder / f"photo{index}.png", color)
        cue = (
            "Give Bob only sugar-free drinks."
            if user == "bob"
            else "Close the fridge after taking a drink out."
        )
        _dialogue_with_reminder(
            store,
            user,
            "give me something to drink",
            scene,
            image,
            cue,
            sugar if user == "bob" else fridge,
            when,
        )
    for index, user in enumerate(["bob", "alice"]):
        when = T0 + timedelta(days=1, hours=index)
        scene = kitchen_scene("lemonade", "closed")
        scene.objects.append(SceneObject(name="drawer", category="furniture", states=["closed"]))
        _dialogue_with_reminder(
            store,
            user,
            "put the cup in the drawer",
            scene,
            None,
            "Open the drawer before putting things in.",
            None,
            when,
        )
    store.add_reminder(
        Reminder(
            id="",
            user="bob",
            text="Use the red cup for Bob.",
            cue="Use the red cup for Bob.",
            kind=ReminderKind.PREFERENCE,
            task="give me something to drink",
            created_at=T0 + timedelta(days=2),
        )
    )
    store.add_reminder(
        Reminder(
            id="",
            user="alice",
            text="Water the plants on Sunday.",
            cue="Water the plants on Sunday.",
            kind=ReminderKind.CONTEXT,
            task="water the plants",
            created_at=T0 + timedelta(days=2),
        )
    )
    return store


@pytest.fixture
def household(tmp_path: Path) -> Iterator[Store]:
    with Store.open(tmp_path / "home") as store:
        yield fill_household(store, tmp_path)


@pytest.fixture(scope="session")
def household_dataset(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """The household store's dataset, built once (scenes drawn when the renderer exists)."""
    from alignbot.training.build import build_datasets

    folder = tmp_path_factory.mktemp("household")
    with Store.open(folder / "home") as store:
        build_datasets(fill_household(store, folder), folder / "dataset")
    return folder / "dataset"
