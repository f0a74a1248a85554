"""The in-process ``llava`` cue backend over a tiny adapter trained here."""

from __future__ import annotations

import logging
from pathlib import Path

import pytest

pytest.importorskip("torch")
pytest.importorskip("transformers")
pytest.importorskip("peft")

from alignbot.cues.base import CUE_GENERATORS, CueRequest
from alignbot.errors import InputError
from alignbot.memory.store import Store
from alignbot.types import (
    Constraint,
    Reminder,
    ReminderKind,
    Scene,
    SceneObject,
)

TASK = "give me something to drink"
CUE = "Give Bob only sugar-free drinks."


def _reminder() -> Reminder:
    return Reminder(
        id="r-1",
        user="bob",
        text="Bob only drinks sugar-free drinks",
        cue=CUE,
        kind=ReminderKind.PREFERENCE,
        task=TASK,
        constraint=Constraint(type="prefer", subject="sugar-free", obj="drink"),
    )


def _scene() -> Scene:
    return Scene(
        scene="kitchen",
        objects=[
            SceneObject(name="fridge", category="appliance", states=["closed"]),
            SceneObject(name="cola", category="drink", location="fridge"),
            SceneObject(name="sugar-free cola", category="drink", location="fridge"),
        ],
    )


@pytest.fixture(scope="module")
def adapter(tmp_path_factory: pytest.TempPathFactory) -> Path:
    from alignbot.training.build import build_datasets
    from alignbot.training.schedule import TrainConfig
    from alignbot.training.trainer import train

    folder = tmp_path_factory.mktemp("llava")
    with Store.open(folder / "home") as store:
        store.add_reminder(_reminder())
        build_datasets(store, folder / "data")
    train(TrainConfig(data=folder / "data", out=folder / "adapter", epochs=60))
    return folder / "adapter"


def _request(scene: Scene | None = None) -> CueRequest:
    return CueRequest(user="bob", task=TASK, scene=scene, reminders=[_reminder()])


def test_adapter_recalls_the_reminder_with_and_without_a_scene(adapter: Path) -> None:
    generator = CUE_GENERATORS.create("llava", adapter=str(adapter))
    assert generator.name == "llava"
    for scene in (None, _scene()):
        cues = generator.generate(_request(scene))
        assert [cue.text for cue in cues] == [CUE]
        assert cues[0].kind == ReminderKind.PREFERENCE


def test_the_prompt_is_the_papers_with_the_think_line(
    adapter: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    from alignbot.cues.llava import LlavaCueGenerator
    from alignbot.training import generate

    asked: list[str] = []

    def spy(model: object, processor: object, prompt: str, image: object, **_: object) -> str:
        asked.append(prompt)
        return "- nothing"

    monkeypatch.setattr(generate, "answer", spy)
    LlavaCueGenerator(adapter=str(adapter)).answer_text(_request())
    LlavaCueGenerator(adapter=str(adapter), think=False).answer_text(_request())
    assert asked == [
        f"bob wants a robot to {TASK}. Can you provide some cues to the robot?\n"
        "Let's think step by step.",
        f"bob wants a robot to {TASK}. Can you provide some cues to the robot?",
    ]


def test_malformed_generation_falls_back_to_memory(
    adapter: Path, monkeypatch: pytest.MonkeyPatch, caplog: pytest.LogCaptureFixture
) -> None:
    from alignbot.cues.llava import LlavaCueGenerator

    generator = LlavaCueGenerator(adapter=str(adapter))
    monkeypatch.setattr(generator, "answer_text", lambda request: "")
    with caplog.at_level(logging.WARNING, logger="alignbot.cues.llava"):
        cues = generator.generate(_request(_scene()))
    assert cues and cues[0].reminder_id == "r-1"  # the memory adapter's cue
    assert "memory adapter" in caplog.text


def test_missing_adapter_is_an_input_error(tmp_path: Path) -> None:
    from alignbot.cues.llava import LlavaCueGenerator

    with pytest.raises(InputError, match="--adapter"):
        LlavaCueGenerator()
    with pytest.raises(InputError, match="does not exist"):
        LlavaCueGenerator(adapter=str(tmp_path / "nowhere"))
    generator = LlavaCueGenerator(adapter=str(tmp_path))
    with pytest.raises(InputError, match=r"adapter_config\.json"):
        generator.generate(_request())


def test_merged_model_serves_the_same_cues(adapter: Path, tmp_path: Path) -> None:
    from alignbot.cues.llava import LlavaCueGenerator
    from alignbot.training.modeling import merge_adapter

    merged = merge_adapter(adapter, tmp_path / "merged")
    cues = LlavaCueGenerator(base_model=str(merged)).generate(_request(_scene()))
    assert [cue.text for cue in cues] == [CUE]
