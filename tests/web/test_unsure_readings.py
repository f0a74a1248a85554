"""An unsure reading is shown with a confirm button; confirming it makes it enforced."""

from __future__ import annotations

from pathlib import Path

from fastapi.testclient import TestClient

from alignbot.memory.store import Store
from alignbot.types import Constraint, Reminder, ReminderKind

from .helpers import page_login


def _unsure(home: Path, user: str) -> Reminder:
    with Store.open(home) as store:
        return store.add_reminder(
            Reminder(
                id="",
                user=user,
                text="no cola pls",
                kind=ReminderKind.PREFERENCE,
                cue="Never give Bob cola.",
                constraint=Constraint(type="avoid", subject="cola"),
                confidence=0.41,
                confirmed=False,
            )
        )


def test_confirm_button_enforces_the_reading(home: Path, client: TestClient) -> None:
    reminder = _unsure(home, "bob")
    token = page_login(client, "bob")
    page = client.get("/reminders").text
    assert "unsure: not enforced" in page and f"/reminders/{reminder.id}/confirm" in page
    answer = client.post(
        f"/reminders/{reminder.id}/confirm",
        data={"csrf_token": token, "next": "/reminders"},
        follow_redirects=False,
    )
    assert answer.status_code == 303 and answer.headers["location"] == "/reminders"
    with Store.open(home) as store:
        assert store.reminder(reminder.id).confirmed  # type: ignore[union-attr]
    assert "unsure: not enforced" not in client.get("/reminders").text


def test_confirm_needs_the_csrf_token_and_the_owner(home: Path, client: TestClient) -> None:
    reminder = _unsure(home, "bob")
    page_login(client, "bob")
    refused = client.post(f"/reminders/{reminder.id}/confirm", data={}, follow_redirects=False)
    assert refused.status_code in (400, 403)
    other = _unsure(home, "carol")
    token = page_login(client, "bob")
    hidden = client.post(
        f"/reminders/{other.id}/confirm", data={"csrf_token": token}, follow_redirects=False
    )
    assert hidden.status_code == 404
    with Store.open(home) as store:
        assert not store.reminder(other.id).confirmed  # type: ignore[union-attr]


def test_an_off_site_next_is_not_followed(home: Path, client: TestClient) -> None:
    reminder = _unsure(home, "bob")
    token = page_login(client, "bob")
    answer = client.post(
        f"/reminders/{reminder.id}/confirm",
        data={"csrf_token": token, "next": "//evil.example/"},
        follow_redirects=False,
    )
    assert answer.headers["location"].startswith(f"/reminders/{reminder.id}")
