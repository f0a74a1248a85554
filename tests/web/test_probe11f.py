"""The web findings of the black-box probe probe11f: J12 (unknown keys and loose booleans are
refused in every body, not only in /api/plan)."""

from __future__ import annotations

from pathlib import Path

import pytest
from fastapi.testclient import TestClient

from .helpers import api_login, stored_dialogue, stored_reminder

JSON = {"content-type": "application/json"}


@pytest.mark.parametrize("extra", [{"bogus": 1}, {"anyway": "yes"}])
def test_j12_approve_refuses_unknown_keys_and_loose_booleans(
    client: TestClient, home: Path, extra: dict[str, object]
) -> None:
    dialogue = stored_dialogue(home, "bob")
    headers = {**JSON, "X-CSRF-Token": api_login(client, "bob")}
    answer = client.post("/api/approve", json={"dialogue": dialogue.id, **extra}, headers=headers)
    assert answer.status_code == 422, answer.text
    assert client.get("/api/history", headers=headers).json()["cases"] == []


def test_j12_an_edited_constraint_refuses_an_unknown_field(client: TestClient, home: Path) -> None:
    reminder = stored_reminder(home, "bob")
    headers = {**JSON, "X-CSRF-Token": api_login(client, "bob")}
    body = {"constraint": {"type": "avoid", "subject": "cola", "bogus": 1}}
    answer = client.patch(f"/api/reminders/{reminder.id}", json=body, headers=headers)
    assert answer.status_code == 422, answer.text
    good = {"constraint": {"type": "avoid", "subject": "cola"}}
    assert client.patch(f"/api/reminders/{reminder.id}", json=good, headers=headers).is_success
