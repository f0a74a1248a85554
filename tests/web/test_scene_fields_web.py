"""The web app's JSON bodies and scene fields: the same checks as scene files; the warm-up."""

from __future__ import annotations

from pathlib import Path

import pytest
from fastapi.testclient import TestClient

from alignbot.web.app import create_app
from alignbot.web.config import WebConfig
from alignbot.web.uploads import build_scene

from .helpers import api_login

TASK = "give me something to drink"


@pytest.mark.parametrize(
    ("body", "match"),
    [
        (
            '{"task": "x", "task": "give me something to drink", "scene": {"objects": []}}',
            'the request body: the key "task" appears twice',
        ),
        (
            '{"task": "t", "scene": {"objects": [{"name": "a", "name": "b"}]}}',
            'the key "name" appears twice',
        ),
        (
            '{"task": "t", "scene": {"objects": [{"name": "a", "location": "a"}]}}',
            "located in itself",
        ),
        (
            '{"task": "t", "scene": {"objects": [{"name": "a", "relation": "under"}]}}',
            'write "in" or "on"',
        ),
        (
            '{"task": "t", "scene": {"objects": [{"name": "a", "hazardous": "yes"}]}}',
            "write true or false",
        ),
    ],
)
def test_plan_bodies_are_checked_like_scene_files(
    client: TestClient, body: str, match: str
) -> None:
    headers = {"X-CSRF-Token": api_login(client, "bob"), "content-type": "application/json"}
    answer = client.post("/api/plan", content=body, headers=headers)
    assert answer.status_code == 400, answer.text
    assert match in answer.json()["detail"]


def test_bad_json_bodies_are_still_answered_422(client: TestClient) -> None:
    headers = {"X-CSRF-Token": api_login(client, "bob"), "content-type": "application/json"}
    answer = client.post("/api/plan", content=b'{"task": ', headers=headers)
    assert answer.status_code == 422


def test_a_description_loses_its_escapes() -> None:
    scene = build_scene(None, "\x1b]0;owned\x07a kitchen\x1b[2J")
    assert scene is not None and scene.description == "a kitchen"
    assert build_scene(None, "\x1b[2J\x07") is None


def test_serve_warms_up_before_the_first_request(
    home: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    from alignbot.web.services import Services

    calls: list[int] = []
    monkeypatch.setattr(Services, "warm_up", lambda self: calls.append(1) or 0.0)
    app = create_app(home, WebConfig(warm_up=True))
    with TestClient(app) as client:
        assert calls == [1]  # during start-up, before any request
        assert client.get("/login").status_code == 200
    cold = create_app(home, WebConfig())
    with TestClient(cold):
        assert calls == [1]


def test_a_failed_warm_up_is_logged_not_raised(caplog: pytest.LogCaptureFixture) -> None:
    from alignbot.web.warmup import warm_up

    class Broken:
        @property
        def assistant(self) -> object:
            raise RuntimeError("no model")

    assert warm_up(Broken()) >= 0.0  # type: ignore[arg-type]
    assert "warm-up failed" in caplog.text


def test_the_serve_command_asks_for_the_warm_up(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    import uvicorn
    from typer.testing import CliRunner

    from alignbot.cli.main import app as cli

    seen: list[bool] = []
    monkeypatch.setattr(uvicorn, "run", lambda app, **_: seen.append(app.state.web.config.warm_up))
    result = CliRunner().invoke(cli, ["--home", str(tmp_path / "home"), "serve"])
    assert result.exit_code == 0, result.output
    assert seen == [True]
