"""CSRF: a per-session token on every form post and API write; cross-site writes refused."""

from __future__ import annotations

from pathlib import Path

from fastapi.testclient import TestClient

from .helpers import PASSWORDS, api_login, page_login, stored_dialogue, stored_reminder


def test_sign_in_form_needs_its_token(client: TestClient) -> None:
    client.get("/login")
    answer = client.post("/login", data={"name": "alice", "password": PASSWORDS["alice"]})
    assert answer.status_code == 403
    assert client.get("/api/me").status_code == 401


def test_sign_in_form_without_a_cookie_is_refused(client: TestClient) -> None:
    answer = client.post(
        "/login", data={"name": "alice", "password": PASSWORDS["alice"], "csrf_token": "made-up"}
    )
    assert answer.status_code == 403


def test_page_posts_without_or_with_a_wrong_token_are_refused(
    home: Path, client: TestClient
) -> None:
    dialogue = stored_dialogue(home, "alice")
    reminder = stored_reminder(home, "alice")
    token = page_login(client, "alice")
    posts = [
        ("/plan", {"task": "bring a cola"}),
        (f"/dialogues/{dialogue.id}/feedback", {"text": "no"}),
        (f"/dialogues/{dialogue.id}/approve", {}),
        (f"/dialogues/{dialogue.id}/abandon", {}),
        (f"/reminders/{reminder.id}", {"text": "x", "cue": "y"}),
        ("/logout", {}),
    ]
    for path, data in posts:
        assert client.post(path, data=data).status_code == 403, path
        wrong = client.post(path, data={**data, "csrf_token": token[:-1] + "x"})
        assert wrong.status_code == 403, path
    assert client.get(f"/api/dialogues/{dialogue.id}").json()["status"] == "open"
    assert client.get("/api/me").json()["member"] == "alice"  # logout was refused too


def test_api_writes_need_the_header(home: Path, client: TestClient) -> None:
    dialogue = stored_dialogue(home, "bob")
    token = api_login(client, "bob")
    body = {"dialogue": dialogue.id}
    assert client.post("/api/abandon", json=body).status_code == 403
    assert (
        client.post("/api/abandon", json=body, headers={"X-CSRF-Token": "wrong"}).status_code == 403
    )
    assert client.get(f"/api/dialogues/{dialogue.id}").json()["status"] == "open"
    # the token of another session does not work either
    other = TestClient(client.app)
    other_token = api_login(other, "bob")
    assert other_token != token
    assert (
        client.post("/api/abandon", json=body, headers={"X-CSRF-Token": other_token}).status_code
        == 403
    )


def test_cross_site_writes_are_refused_before_anything_runs(client: TestClient) -> None:
    token = api_login(client, "alice")
    headers = {"X-CSRF-Token": token}
    evil = client.post("/api/logout", headers={**headers, "Origin": "https://evil.example"})
    assert evil.status_code == 403
    fetch = client.post("/api/logout", headers={**headers, "Sec-Fetch-Site": "cross-site"})
    assert fetch.status_code == 403
    login = client.post(
        "/api/login", json={"name": "bob", "password": PASSWORDS["bob"]}, headers={"Origin": "null"}
    )
    assert login.status_code == 403
    assert client.get("/api/me").json()["member"] == "alice"
    same = client.post(
        "/api/logout",
        headers={**headers, "Origin": "http://testserver", "Sec-Fetch-Site": "same-origin"},
    )
    assert same.status_code == 200


def test_api_login_wants_json(client: TestClient) -> None:
    answer = client.post(
        "/api/login",
        content='{"name": "bob", "password": "bob-password"}',
        headers={"content-type": "text/plain"},
    )
    assert answer.status_code in (415, 422)
    assert client.get("/api/me").status_code == 401
