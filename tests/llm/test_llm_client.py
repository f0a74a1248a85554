"""ChatClient: configuration from the environment, retries with backoff, error mapping."""

from __future__ import annotations

import logging
import socket
import subprocess
import sys
import time
from pathlib import Path
from typing import Any

import pytest

from alignbot.errors import BackendError, InputError
from alignbot.llm.client import (
    LOCAL_API_KEY,
    ChatClient,
    ChatError,
    ClientConfig,
    client_config,
    image_data_url,
    redact,
    retry_after,
    user_message,
)

from .fake_server import FakeServer, Reply

HELLO = [{"role": "user", "content": "hello"}]


def _client(options: dict[str, Any], **extra: Any) -> tuple[ChatClient, list[float]]:
    waits: list[float] = []
    settings = {**options, **extra}
    return ChatClient(client_config(model="fake-model", **settings), sleep=waits.append), waits


# --- configuration -----------------------------------------------------------------------
def test_base_url_from_env_in_order(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setenv("OPENAI_BASE_URL", "http://b:1/v1")
    assert ClientConfig(model="m").resolved_base_url() == "http://b:1/v1"
    monkeypatch.setenv("ALIGNBOT_OPENAI_BASE_URL", "http://a:2/v1/")
    assert ClientConfig(model="m").resolved_base_url() == "http://a:2/v1"
    assert ClientConfig(model="m", base_url="http://c:3/v1").resolved_base_url() == "http://c:3/v1"


def test_default_is_openai_and_needs_a_key(monkeypatch: pytest.MonkeyPatch) -> None:
    config = ClientConfig(model="gpt-4o")
    assert config.resolved_base_url() is None and config.where() == "api.openai.com"
    with pytest.raises(BackendError, match="set OPENAI_API_KEY, or point --base-url"):
        config.resolved_api_key()
    monkeypatch.setenv("OPENAI_API_KEY", "sk-from-env-123")
    assert config.resolved_api_key() == "sk-from-env-123"


def test_local_server_needs_no_key() -> None:
    config = ClientConfig(model="m", base_url="http://localhost:8000/v1")
    assert config.resolved_api_key() == LOCAL_API_KEY


def test_key_is_not_in_repr_or_where() -> None:
    config = ClientConfig(
        model="m", api_key="sk-secret-value-42", base_url="http://user:pw@host:8000/v1"
    )
    assert "sk-secret-value-42" not in repr(config)
    assert config.where() == "host:8000/v1"


def test_bad_option_is_one_line_input_error() -> None:
    with pytest.raises(InputError, match="invalid model-server option max_tokens"):
        client_config(model="m", max_tokens=0)


def test_redact_masks_keys() -> None:
    text = "Incorrect API key provided: sk-abc123XYZ. Header Bearer sk-zzz\nsecond line"
    masked = redact(text, "sk-abc123XYZ")
    assert "sk-abc" not in masked and "sk-zzz" not in masked and "\n" not in masked


@pytest.mark.parametrize(
    ("headers", "expected"),
    [
        ({"Retry-After": "2"}, 2.0),
        ({"retry-after": "0.25"}, 0.25),
        ({"retry-after-ms": "150"}, 0.15),
        ({"Retry-After": "soon"}, None),
        ({}, None),
    ],
)
def test_retry_after(headers: dict[str, str], expected: float | None) -> None:
    assert retry_after(headers) == expected


def test_retry_after_http_date() -> None:
    when = time.strftime("%a, %d %b %Y %H:%M:%S GMT", time.gmtime(time.time() + 30))
    wait = retry_after({"Retry-After": when})
    assert wait is not None and 25 <= wait <= 31


# --- images --------------------------------------------------------------------------------
def test_image_data_url_and_message(tmp_path: Path) -> None:
    jpeg = tmp_path / "a.jpg"
    jpeg.write_bytes(b"\xff\xd8\xff\xe0rest")
    assert image_data_url(jpeg) == "data:image/jpeg;base64,/9j/4HJlc3Q="
    message = user_message("look", jpeg)
    assert message["content"][0] == {"type": "text", "text": "look"}
    assert message["content"][1]["image_url"]["url"].startswith("data:image/jpeg;base64,")
    assert user_message("plain") == {"role": "user", "content": "plain"}


def test_bad_images_are_input_errors(tmp_path: Path) -> None:
    with pytest.raises(InputError, match="image file not found"):
        image_data_url(tmp_path / "missing.png")
    text = tmp_path / "notes.png"
    text.write_text("not an image")
    with pytest.raises(InputError, match="is not a PNG, JPEG"):
        image_data_url(text)


# --- retries -------------------------------------------------------------------------------
def test_success_sends_key_and_returns_text(fake_server: FakeServer, fast: dict[str, Any]) -> None:
    fake_server.script(Reply.text("hi there"))
    client, waits = _client(fast, api_key="sk-test-key-1")
    assert client.complete(HELLO, temperature=0.1, max_tokens=7) == "hi there"
    received = fake_server.received[0]
    assert received.headers.get("authorization") == "Bearer sk-test-key-1"
    assert received.body["temperature"] == 0.1 and received.body["max_tokens"] == 7
    assert waits == []


def test_an_answer_that_takes_too_long_is_not_asked_for_again(
    fake_server: FakeServer, fast: dict[str, Any]
) -> None:
    # the server took the request and is still writing: sent again, its work would start over
    fake_server.script(Reply.text("late", delay_s=0.8), Reply.text("on time"))
    client, waits = _client(fast, timeout_s=0.3)
    with pytest.raises(ChatError, match=r"no answer from 127\.0\.0\.1:\d+/v1 within 0.3s after 1"):
        client.complete(HELLO)
    assert len(fake_server.chat_requests) == 1 and waits == []


def test_a_local_server_gets_a_longer_wait_than_a_remote_one(
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    from alignbot.llm.client import ClientConfig

    monkeypatch.delenv("ALIGNBOT_LLM_TIMEOUT_S", raising=False)
    assert ClientConfig(model="m", base_url="http://127.0.0.1:8080/v1").resolved_timeout_s() == 600
    assert ClientConfig(model="m", base_url="https://api.example.com/v1").resolved_timeout_s() == 60
    monkeypatch.setenv("ALIGNBOT_LLM_TIMEOUT_S", "1200")
    assert ClientConfig(model="m", base_url="http://localhost:8080/v1").resolved_timeout_s() == 1200
    assert ClientConfig(model="m", timeout_s=5).resolved_timeout_s() == 5


def test_rate_limit_honours_retry_after(fake_server: FakeServer, fast: dict[str, Any]) -> None:
    fake_server.script(
        Reply.error(429, "slow down", headers={"Retry-After": "0.2"}), Reply.text("ok")
    )
    client, waits = _client(fast)
    assert client.complete(HELLO) == "ok"
    assert waits == [0.2]
    assert len(fake_server.chat_requests) == 2


def test_retry_after_is_capped(fake_server: FakeServer, fast: dict[str, Any]) -> None:
    fake_server.script(
        Reply.error(429, "slow down", headers={"Retry-After": "3600"}), Reply.text("ok")
    )
    client, waits = _client(fast, max_backoff_s=0.5)
    assert client.complete(HELLO) == "ok"
    assert waits == [0.5]


def test_rate_limit_really_waits(fake_server: FakeServer, fast: dict[str, Any]) -> None:
    fake_server.script(
        Reply.error(429, "slow down", headers={"Retry-After": "0.3"}), Reply.text("ok")
    )
    client = ChatClient(client_config(model="fake-model", **fast))  # the real time.sleep
    start = time.monotonic()
    assert client.complete(HELLO) == "ok"
    assert time.monotonic() - start >= 0.3


def test_quota_exhausted_is_not_retried(fake_server: FakeServer, fast: dict[str, Any]) -> None:
    fake_server.script(Reply.error(429, "You exceeded your quota", code="insufficient_quota"))
    client, waits = _client(fast)
    with pytest.raises(ChatError, match="quota exhausted"):
        client.complete(HELLO)
    assert waits == [] and len(fake_server.chat_requests) == 1


def test_server_errors_back_off_exponentially_then_fail(
    fake_server: FakeServer, fast: dict[str, Any]
) -> None:
    fake_server.script(*[Reply.error(500, "internal")] * 4)
    client, waits = _client(fast, backoff_s=0.01, max_retries=3)
    with pytest.raises(ChatError, match=r"kept failing \(500\) after 4 tries") as info:
        client.complete(HELLO)
    assert info.value.status == 500
    assert waits == [0.01, 0.02, 0.04]
    assert len(fake_server.chat_requests) == 4


def test_503_then_success(fake_server: FakeServer, fast: dict[str, Any]) -> None:
    fake_server.script(Reply.error(503, "loading model"), Reply.text("ready"))
    client, waits = _client(fast)
    assert client.complete(HELLO) == "ready" and waits == [0.01]


def test_backoff_is_bounded(fake_server: FakeServer, fast: dict[str, Any]) -> None:
    fake_server.script(*[Reply.error(502, "bad gateway")] * 6)
    client, waits = _client(fast, backoff_s=1.0, max_backoff_s=3.0, max_retries=5)
    with pytest.raises(ChatError):
        client.complete(HELLO)
    assert waits == [1.0, 2.0, 3.0, 3.0, 3.0]


def test_auth_error_is_hard_and_hides_the_key(
    fake_server: FakeServer, fast: dict[str, Any], caplog: pytest.LogCaptureFixture
) -> None:
    key = "sk-very-secret-key-987"
    fake_server.script(Reply.error(401, f"Incorrect API key provided: {key}"))
    client, waits = _client(fast, api_key=key)
    with caplog.at_level(logging.DEBUG), pytest.raises(BackendError) as info:
        client.complete(HELLO)
    message = str(info.value)
    assert "rejected the API key (401): check OPENAI_API_KEY" in message
    assert key not in message and key not in caplog.text
    assert "\n" not in message and waits == []


def test_bad_request_is_hard_with_server_reason(
    fake_server: FakeServer, fast: dict[str, Any]
) -> None:
    fake_server.script(Reply.error(400, "max_tokens is too large"))
    client, waits = _client(fast)
    with pytest.raises(ChatError, match=r"refused the request \(400\): max_tokens is too large"):
        client.complete(HELLO)
    assert waits == [] and len(fake_server.chat_requests) == 1


def test_unknown_model_lists_what_the_server_offers(
    fake_server: FakeServer, fast: dict[str, Any]
) -> None:
    fake_server.script(Reply.error(404, "The model does not exist"))
    client, _ = _client(fast)
    with pytest.raises(ChatError, match="--model one of fake-model, household"):
        client.complete(HELLO)
    assert client.models() == ["fake-model", "household"]


def test_unreachable_server_fails_fast() -> None:
    with socket.socket() as probe:  # a port nobody listens on
        probe.bind(("127.0.0.1", 0))
        port = probe.getsockname()[1]
    waits: list[float] = []
    client = ChatClient(
        client_config(model="m", base_url=f"http://127.0.0.1:{port}/v1", backoff_s=0.01),
        sleep=waits.append,
    )
    with pytest.raises(BackendError, match=r"cannot reach the model server at 127\.0\.0\.1"):
        client.complete(HELLO)
    assert waits == []


def test_empty_choices_give_empty_text(fake_server: FakeServer, fast: dict[str, Any]) -> None:
    fake_server.script(
        Reply(
            body={"id": "x", "object": "chat.completion", "created": 0, "model": "m", "choices": []}
        )
    )
    client, _ = _client(fast)
    assert client.complete(HELLO) == ""


def test_openai_is_imported_lazily() -> None:
    code = (
        "import sys, alignbot.planning.openai_planner, alignbot.cues.openai_endpoint, "
        "alignbot.reminders.openai_interpreter; print('openai' in sys.modules)"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "False"


def test_missing_openai_package_is_a_backend_error(
    monkeypatch: pytest.MonkeyPatch, fast: dict[str, Any]
) -> None:
    monkeypatch.setitem(sys.modules, "openai", None)  # makes `import openai` fail
    client, _ = _client(fast)
    with pytest.raises(BackendError, match="pip install openai"):
        client.complete(HELLO)


def test_a_text_only_model_is_asked_again_without_the_image(
    fake_server: FakeServer, fast: dict[str, Any], tmp_path: Path
) -> None:
    from PIL import Image

    photo = tmp_path / "kitchen.png"
    Image.new("RGB", (4, 4), "red").save(photo)
    fake_server.script(
        Reply.error(500, "this chat template cannot take image parts (no mmproj loaded)"),
        Reply.text("plan one"),
        Reply.text("plan two"),
    )
    client, waits = _client(fast)
    message = user_message("plan this; the scene in words: a cup on the table", photo)
    assert client.complete([message]) == "plan one"
    assert client.complete([message]) == "plan two"
    sent = [b["messages"][0]["content"] for b in fake_server.chat_requests]
    assert isinstance(sent[0], list)  # first with the picture
    assert sent[1] == sent[2] == "plan this; the scene in words: a cup on the table"
    assert waits == []  # the deterministic 500 was not retried
