"""The web app reads through the CLI's input path: the same scene limits, the same text limits
and escape removal for reminder edits, strict types."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from fastapi.testclient import TestClient

from alignbot.inputs import LIMITS

from .helpers import api_login, stored_reminder


def _nested(depth: int) -> object:
    value: object = "x"
    for _ in range(depth):
        value = {"a": value}
    return value


@pytest.mark.parametrize(
    ("scene", "match"),
    [
        ({"objects": [{"name": "cup", "extra": _nested(60)}]}, "nested more than 32"),
        ({"objects": [{"name": "cup", "attributes": {"w": float("nan")}}]}, "not a JSON number"),
        ({"objects": [{"name": "fridge", "states": ["exploded"]}]}, "unknown state"),
        ({"objects": [{"name": "\x1b[31mcola"}]}, "control characters"),
    ],
)
def test_the_scene_limits_of_the_cli(client: TestClient, scene: object, match: str) -> None:
    headers = {"X-CSRF-Token": api_login(client, "bob"), "content-type": "application/json"}
    body = json.dumps({"task": "give me something to drink", "scene": scene}, allow_nan=True)
    answer = client.post("/api/plan", content=body, headers=headers)
    assert answer.status_code == 400, answer.text
    assert match in answer.json()["detail"]


@pytest.mark.parametrize(
    ("edit", "status"),
    [
        ({"text": "x" * (LIMITS.max_reminder_chars + 1)}, 400),
        ({"cue": "c" * (LIMITS.max_reminder_chars + 1)}, 400),
        ({"task": "t" * (LIMITS.max_task_chars + 1)}, 400),
        ({"shared": "yes"}, 422),
    ],
)
def test_reminder_edits_have_the_cli_limits(
    home: Path, client: TestClient, edit: dict[str, object], status: int
) -> None:
    reminder = stored_reminder(home, "bob")
    headers = {"X-CSRF-Token": api_login(client, "bob")}
    answer = client.patch(f"/api/reminders/{reminder.id}", headers=headers, json=edit)
    assert answer.status_code == status, answer.text


def test_reminder_edits_lose_their_escapes(home: Path, client: TestClient) -> None:
    reminder = stored_reminder(home, "bob")
    headers = {"X-CSRF-Token": api_login(client, "bob")}
    answer = client.patch(
        f"/api/reminders/{reminder.id}", headers=headers, json={"text": "\x1b[31mno cola"}
    )
    assert answer.status_code == 200 and answer.json()["text"] == "no cola"
