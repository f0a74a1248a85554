"""OpenAICueGenerator: the paper's concise prompt, the image or scene, parsing the answer."""

from __future__ import annotations

import base64
import logging
from pathlib import Path
from typing import Any

import pytest

from alignbot.cues.base import CUE_GENERATORS, CueRequest
from alignbot.cues.openai_endpoint import OpenAICueGenerator
from alignbot.llm.prompts import cue_question, task_phrase
from alignbot.types import Cue, Reminder, ReminderKind, Scene

from .fake_server import FakeServer, Reply

PNG = base64.b64decode(
    "iVBORw0KGgoAAAANSUhEUgAAAAEAAAABCAYAAAAfFcSJAAAADUlEQVR42mP8z8BQDwAEhQGAhKmMIQAAAABJRU5ErkJggg=="
)
ANSWER = "Give Bob only sugar-free drinks.\nClose the fridge after taking something out."


@pytest.fixture
def needs_parse_cues() -> None:
    pytest.importorskip("alignbot.cues.format", reason="alignbot.cues.format not written yet")


@pytest.mark.parametrize(
    ("task", "phrase"),
    [
        ("Give me something to drink.", "give me something to drink"),
        ("  put the   apple in the bowl!", "put the apple in the bowl"),
        ("TV off please", "TV off please"),
        ("I want coffee", "I want coffee"),
    ],
)
def test_task_phrase(task: str, phrase: str) -> None:
    assert task_phrase(task) == phrase


def test_prompt_is_the_papers_concise_question(apple_kitchen: Scene, tmp_path: Path) -> None:
    image = tmp_path / "view.png"
    image.write_bytes(PNG)
    generator = OpenAICueGenerator(base_url="http://127.0.0.1:9/v1")
    text = generator.prompt_text(
        CueRequest(user="Bob", task="Give me a drink.", scene=apple_kitchen, image=image)
    )
    assert text == (
        "Bob wants a robot to give me a drink. Can you provide some cues to the "
        "robot?\nLet's think step by step."
    )
    assert cue_question("Bob", "Give me a drink.") == text.splitlines()[0]


def test_without_image_the_scene_is_described(apple_kitchen: Scene) -> None:
    generator = OpenAICueGenerator(base_url="http://127.0.0.1:9/v1", think=False)
    text = generator.prompt_text(CueRequest(user="Bob", task="tidy up", scene=apple_kitchen))
    lines = text.splitlines()
    assert lines[0] == "Bob wants a robot to tidy up. Can you provide some cues to the robot?"
    assert lines[1] == "The robot sees:"
    assert "- fridge (appliance): closed" in lines
    assert "Let's think step by step." not in text


def test_reminders_are_shown_only_when_asked(apple_kitchen: Scene) -> None:
    reminder = Reminder(id="r1", user="Bob", text="no cola for me", cue="Never give Bob the cola.")
    old = Reminder(id="r0", user="Bob", text="cola is fine", superseded_by="r1")
    request = CueRequest(user="Bob", task="give me a drink", reminders=[reminder, old])
    plain = OpenAICueGenerator(base_url="http://127.0.0.1:9/v1").prompt_text(request)
    assert "cola" not in plain
    shown = OpenAICueGenerator(
        base_url="http://127.0.0.1:9/v1", include_reminders=True
    ).prompt_text(request)
    assert '{"author": "Bob", "kind": "unknown", "said": "Never give Bob the cola."}' in shown
    assert "~~~reminders" in shown
    assert "cola is fine" not in shown


@pytest.mark.usefixtures("needs_parse_cues")
def test_request_body_and_parsed_cues(
    fake_server: FakeServer, fast: dict[str, Any], apple_kitchen: Scene, tmp_path: Path
) -> None:
    image = tmp_path / "view.png"
    image.write_bytes(PNG)
    fake_server.script(Reply.text(ANSWER))
    generator = OpenAICueGenerator(model="household", **fast)
    cues = generator.generate(
        CueRequest(user="Bob", task="give me a drink", scene=apple_kitchen, image=image)
    )
    body = fake_server.chat_requests[0]
    assert body["model"] == "household" and body["temperature"] == 0.6
    assert [m["role"] for m in body["messages"]] == ["user"]
    parts = body["messages"][0]["content"]
    assert parts[0]["text"].startswith("Bob wants a robot to give me a drink.")
    assert parts[1]["image_url"]["url"].startswith("data:image/png;base64,")
    texts = [cue.text for cue in cues]
    assert len(cues) == 2
    assert any("sugar-free" in text for text in texts)
    assert any("fridge" in text for text in texts)


@pytest.mark.usefixtures("needs_parse_cues")
def test_text_only_request_has_plain_content(
    fake_server: FakeServer, fast: dict[str, Any], apple_kitchen: Scene
) -> None:
    fake_server.script(Reply.text(ANSWER))
    OpenAICueGenerator(**fast).generate(CueRequest(user="Bob", task="tidy up", scene=apple_kitchen))
    content = fake_server.chat_requests[0]["messages"][0]["content"]
    assert isinstance(content, str) and "The robot sees:" in content


class _Remembered:
    name = "remembered"

    def __init__(self) -> None:
        self.requests: list[CueRequest] = []

    def generate(self, request: CueRequest) -> list[Cue]:
        self.requests.append(request)
        return [Cue(kind=ReminderKind.PREFERENCE, text="Give Bob only sugar-free drinks.")]


@pytest.mark.usefixtures("needs_parse_cues")
def test_unreadable_answer_falls_back_on_memory(
    fake_server: FakeServer, fast: dict[str, Any], caplog: pytest.LogCaptureFixture
) -> None:
    fake_server.script(Reply.text(""))
    memory = _Remembered()
    request = CueRequest(user="Bob", task="give me a drink")
    with caplog.at_level(logging.WARNING, logger="alignbot.cues.openai_endpoint"):
        cues = OpenAICueGenerator(fallback=memory, **fast).generate(request)
    assert [cue.text for cue in cues] == ["Give Bob only sugar-free drinks."]
    assert memory.requests == [request]
    assert "no readable cue" in caplog.text


def test_registered_as_openai(fast: dict[str, Any]) -> None:
    generator = CUE_GENERATORS.create("openai", adapter="unused/by/this/backend", **fast)
    assert isinstance(generator, OpenAICueGenerator)
    assert generator.client.config.model == "llava-1.5-7b"
    assert generator.client.config.temperature == 0.6


def test_cue_server_has_its_own_env_variables(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setenv("ALIGNBOT_OPENAI_BASE_URL", "http://planner:1/v1")
    assert OpenAICueGenerator().client.config.resolved_base_url() == "http://planner:1/v1"
    monkeypatch.setenv("ALIGNBOT_CUES_BASE_URL", "http://localhost:8000/v1")
    assert OpenAICueGenerator().client.config.resolved_base_url() == "http://localhost:8000/v1"
    monkeypatch.setenv("ALIGNBOT_CUES_MODEL", "household")
    assert OpenAICueGenerator().client.config.model == "household"
    assert OpenAICueGenerator(model="other").client.config.model == "other"
