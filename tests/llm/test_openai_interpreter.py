"""OpenAIInterpreter: strict JSON schema, one re-ask, the unknown fallback that keeps the text."""

from __future__ import annotations

import json
import logging
from typing import Any

import pytest

from alignbot.errors import BackendError, InputError
from alignbot.reminders.base import INTERPRETERS
from alignbot.reminders.openai_interpreter import (
    OpenAIInterpreter,
    constraint_schema,
    read_answer,
    response_format,
)
from alignbot.types import Constraint, ReminderKind, Scene

from .fake_server import FakeServer, Reply

SAID = "I'm diabetic, only sugar-free drinks for me"
GOOD = {
    "kind": "preference",
    "cue": "Give Bob only sugar-free drinks.",
    "constraint": {
        "type": "prefer",
        "subject": "sugar-free drink",
        "obj": "drink",
        "action": None,
        "trigger": None,
        "trigger_subject": None,
        "instead_of": None,
        "scope": None,
    },
}


def _interpreter(fast: dict[str, Any], **extra: Any) -> OpenAIInterpreter:
    return OpenAIInterpreter(**{**fast, **extra})


def test_schema_follows_the_constraint_model() -> None:
    schema = constraint_schema()
    assert set(schema["properties"]) == set(Constraint.model_fields)
    assert schema["required"] == list(Constraint.model_fields)
    assert schema["properties"]["subject"] == {"type": "string"}
    assert schema["properties"]["scope"] == {"type": ["string", "null"]}
    assert "keep_apart" in schema["properties"]["type"]["enum"]
    outer = response_format()
    assert outer["type"] == "json_schema" and outer["json_schema"]["strict"] is True
    kinds = outer["json_schema"]["schema"]["properties"]["kind"]["enum"]
    assert kinds == ["preference", "correction", "context", "unknown"]


def test_happy_path(fake_server: FakeServer, fast: dict[str, Any], apple_kitchen: Scene) -> None:
    fake_server.script(Reply.text(json.dumps(GOOD)))
    found = _interpreter(fast).interpret(
        SAID, user="Bob", task="give me a drink", scene=apple_kitchen
    )
    assert found.kind is ReminderKind.PREFERENCE
    assert found.cue == "Give Bob only sugar-free drinks."
    assert found.constraint == Constraint(type="prefer", subject="sugar-free drink", obj="drink")
    body = fake_server.chat_requests[0]
    assert body["model"] == "gpt-4o-mini"
    assert body["response_format"] == response_format()
    question = body["messages"][1]["content"]
    assert SAID in question and "red apple, fridge, blue bowl" in question
    assert "Member: Bob" in question and "give me a drink" in question
    assert "switchoff" in body["messages"][0]["content"]


def test_null_constraint_is_fine(fake_server: FakeServer, fast: dict[str, Any]) -> None:
    answer = {"kind": "context", "cue": "The kettle is new.", "constraint": None}
    fake_server.script(Reply.text(json.dumps(answer)))
    found = _interpreter(fast).interpret("the kettle is new", user="Bob")
    assert found.kind is ReminderKind.CONTEXT and found.constraint is None


def test_invalid_json_is_reasked_once(fake_server: FakeServer, fast: dict[str, Any]) -> None:
    fake_server.script(
        Reply.text('{"kind": "preference", "cue": '),
        Reply.text("```json\n" + json.dumps(GOOD) + "\n```"),
    )
    found = _interpreter(fast).interpret(SAID, user="Bob")
    assert found.kind is ReminderKind.PREFERENCE
    retry = fake_server.chat_requests[1]["messages"]
    assert [m["role"] for m in retry] == ["system", "user", "assistant", "user"]
    assert "no JSON object" in retry[3]["content"] or "invalid JSON" in retry[3]["content"]


def test_schema_mismatch_then_fallback_keeps_the_reminder(
    fake_server: FakeServer, fast: dict[str, Any], caplog: pytest.LogCaptureFixture
) -> None:
    bad_type = {**GOOD, "constraint": {**GOOD["constraint"], "type": "likes"}}
    fake_server.script(Reply.text(json.dumps(bad_type)), Reply.text("sorry, I can't"))
    with caplog.at_level(logging.WARNING, logger="alignbot.reminders.openai_interpreter"):
        found = _interpreter(fast).interpret(f"  {SAID}  ", user="Bob")
    assert found.kind is ReminderKind.UNKNOWN
    assert found.cue == SAID and found.constraint is None
    assert len(fake_server.chat_requests) == 2
    assert "constraint.type" in fake_server.chat_requests[1]["messages"][3]["content"]
    assert "kept as unknown" in caplog.text


def test_action_outside_vocabulary_is_a_mismatch(
    fake_server: FakeServer, fast: dict[str, Any]
) -> None:
    wrong = {
        "kind": "correction",
        "cue": "Turn the stove off after cooking.",
        "constraint": {"type": "require_at_end", "subject": "stove", "action": "turnoff"},
    }
    right = {
        **wrong,
        "constraint": {**wrong["constraint"], "action": "switchoff", "scope": "cooking"},
    }
    fake_server.script(Reply.text(json.dumps(wrong)), Reply.text(json.dumps(right)))
    found = _interpreter(fast).interpret("you left the stove on", user="Bob")
    assert found.constraint is not None and found.constraint.action == "switchoff"
    assert (
        "'turnoff' is not a robot action" in fake_server.chat_requests[1]["messages"][3]["content"]
    )


def test_a_server_refusing_json_schema_is_asked_for_a_json_object_then_plainly(
    fake_server: FakeServer, fast: dict[str, Any]
) -> None:
    fake_server.script(
        Reply.error(400, "response_format json_schema is not supported"),
        Reply.error(400, "response_format json_object is not supported"),
        Reply.text(json.dumps(GOOD)),
        Reply.text(json.dumps(GOOD)),
    )
    interpreter = _interpreter(fast)
    assert interpreter.interpret(SAID, user="Bob").kind is ReminderKind.PREFERENCE
    assert interpreter.interpret(SAID, user="Bob").kind is ReminderKind.PREFERENCE
    formats = [b.get("response_format", {}).get("type") for b in fake_server.chat_requests]
    assert formats == ["json_schema", "json_object", None, None]  # remembered: plain at once


def test_a_llama_cpp_500_for_json_schema_is_not_retried_and_json_object_is_kept(
    fake_server: FakeServer, fast: dict[str, Any]
) -> None:
    # llama.cpp answers a json_schema response_format with a 500 naming it, every time
    fake_server.script(
        Reply.error(500, "Unsupported response_format type: json_schema"),
        Reply.text(json.dumps(GOOD)),
        Reply.text(json.dumps(GOOD)),
    )
    interpreter = _interpreter(fast)
    assert interpreter.interpret(SAID, user="Bob").kind is ReminderKind.PREFERENCE
    assert interpreter.interpret(SAID, user="Bob").kind is ReminderKind.PREFERENCE
    bodies = fake_server.chat_requests
    assert len(bodies) == 3  # no retry of the deterministic 500
    assert [b["response_format"]["type"] for b in bodies] == [
        "json_schema",
        "json_object",
        "json_object",
    ]
    assert bodies[1]["response_format"]["schema"]["required"] == ["kind", "cue", "constraint"]


def test_a_500_that_names_no_format_is_still_retried(
    fake_server: FakeServer, fast: dict[str, Any]
) -> None:
    fake_server.script(Reply.error(500, "CUDA out of memory"), Reply.text(json.dumps(GOOD)))
    assert _interpreter(fast).interpret(SAID, user="Bob").kind is ReminderKind.PREFERENCE
    assert [b["response_format"]["type"] for b in fake_server.chat_requests] == [
        "json_schema",
        "json_schema",
    ]


def test_empty_cue_takes_the_raw_text(fake_server: FakeServer, fast: dict[str, Any]) -> None:
    fake_server.script(Reply.text(json.dumps({**GOOD, "cue": " "})))
    assert _interpreter(fast).interpret(SAID, user="Bob").cue == SAID


def test_empty_reminder_is_an_input_error(fast: dict[str, Any]) -> None:
    with pytest.raises(InputError, match="the reminder is empty"):
        _interpreter(fast).interpret("   ", user="Bob")


def test_server_down_is_a_backend_error(fake_server: FakeServer, fast: dict[str, Any]) -> None:
    fake_server.script(Reply.error(401, "bad key"))
    with pytest.raises(BackendError, match="401"):
        _interpreter(fast).interpret(SAID, user="Bob")


def test_read_answer_reasons() -> None:
    assert read_answer("nothing here") == (None, "no JSON object in the answer")
    found, problem = read_answer('{"kind": "preference"}')
    assert found is None and problem.startswith("cue:")


def test_registered_as_openai(fast: dict[str, Any]) -> None:
    assert isinstance(INTERPRETERS.create("openai", **fast), OpenAIInterpreter)


def test_remind_takes_the_interpreter_server_and_model_from_flags(
    fake_server: FakeServer, tmp_path: Any
) -> None:
    from typer.testing import CliRunner

    from alignbot.cli.main import app

    fake_server.script(
        Reply.error(500, "Unsupported response_format type: json_schema"),
        Reply.text(json.dumps(GOOD)),
    )
    args = ["--home", str(tmp_path), "remind", "--user", "bob", "--yes", "--json"]
    args += ["--interpreter", "openai", "--base-url", fake_server.base_url]
    result = CliRunner().invoke(app, [*args, "--interpreter-model", "household", SAID])
    assert result.exit_code == 0, result.output
    assert json.loads(result.output)["constraint"]["subject"] == "sugar-free drink"
    assert {b["model"] for b in fake_server.chat_requests} == {"household"}


def test_the_interpreter_model_can_come_from_the_environment(
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    monkeypatch.setenv("ALIGNBOT_INTERPRETER_MODEL", "qwen2.5-7b-instruct")
    interpreter = OpenAIInterpreter(base_url="http://127.0.0.1:9/v1")
    assert interpreter.client.config.model == "qwen2.5-7b-instruct"
