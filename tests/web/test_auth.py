"""Signing in and out, sessions and cookies, refused access without a session."""

from __future__ import annotations

import logging
from collections.abc import Callable
from pathlib import Path

import pytest
from fastapi.testclient import TestClient

from alignbot.memory.store import Store
from alignbot.web.passwords import hash_password
from alignbot.web.sessions import COOKIE_NAME

from .helpers import PASSWORDS, api_login, page_login, page_token

API_READS = [
    "/api/me",
    "/api/history",
    "/api/reminders",
    "/api/reminders/r-x",
    "/api/dialogues/d-x",
    "/api/dialogues/d-x/image",
    "/api/export/reminders",
    "/api/openapi.json",
]
API_WRITES = [
    ("post", "/api/plan"),
    ("post", "/api/feedback"),
    ("post", "/api/approve"),
    ("post", "/api/abandon"),
    ("post", "/api/logout"),
    ("patch", "/api/reminders/r-x"),
]
PAGES = [
    "/",
    "/plan",
    "/history",
    "/reminders",
    "/reminders/r-x",
    "/export",
    "/export/reminders.jsonl",
    "/dialogues/d-x",
    "/dialogues/d-x/image",
]


@pytest.mark.parametrize("path", API_READS)
def test_api_without_a_session_is_401(client: TestClient, path: str) -> None:
    answer = client.get(path)
    assert answer.status_code == 401
    assert "sign in" in answer.json()["detail"]


@pytest.mark.parametrize(("method", "path"), API_WRITES)
def test_api_writes_without_a_session_are_401(client: TestClient, method: str, path: str) -> None:
    assert client.request(method, path, json={}).status_code in (401, 422)
    answer = client.request(method, path, json={"dialogue": "d-x", "text": "t", "task": "t"})
    assert answer.status_code == 401


@pytest.mark.parametrize("path", PAGES)
def test_pages_without_a_session_redirect_to_sign_in(client: TestClient, path: str) -> None:
    answer = client.get(path, follow_redirects=False)
    assert answer.status_code == 303
    assert answer.headers["location"].startswith("/login?next=")


def test_schema_is_openapi_for_members(client: TestClient) -> None:
    api_login(client, "alice")
    schema = client.get("/api/openapi.json").json()
    assert schema["openapi"].startswith("3.")
    for path in (
        "/api/plan",
        "/api/feedback",
        "/api/approve",
        "/api/history",
        "/api/reminders",
        "/api/reminders/{reminder_id}",
    ):
        assert path in schema["paths"]
    assert "patch" in schema["paths"]["/api/reminders/{reminder_id}"]
    assert not any(p.startswith("/login") for p in schema["paths"])  # pages stay out


def test_page_sign_in_sets_a_hardened_cookie_and_returns_to_next(client: TestClient) -> None:
    first = client.get("/login?next=/history")
    cookie = first.headers["set-cookie"].lower()
    assert "httponly" in cookie and "samesite=lax" in cookie and "secure" not in cookie
    answer = client.post(
        "/login",
        data={
            "name": "alice",
            "password": PASSWORDS["alice"],
            "csrf_token": page_token(first.text),
            "next": "/history",
        },
        follow_redirects=False,
    )
    assert answer.status_code == 303 and answer.headers["location"] == "/history"
    assert "alice" in client.get("/history").text


def test_cookie_is_secure_over_https(client_for: Callable[..., TestClient]) -> None:
    client = client_for(base_url="https://testserver")
    assert "secure" in client.get("/login").headers["set-cookie"].lower()


@pytest.mark.parametrize("target", ["https://evil.example/", "//evil.example", "/\\evil"])
def test_next_never_leaves_the_site(client: TestClient, target: str) -> None:
    token = page_token(client.get("/login").text)
    answer = client.post(
        "/login",
        data={"name": "bob", "password": PASSWORDS["bob"], "csrf_token": token, "next": target},
        follow_redirects=False,
    )
    assert answer.headers["location"] == "/plan"


def test_wrong_password_and_unknown_member_look_the_same(client: TestClient) -> None:
    token = page_token(client.get("/login").text)
    wrong = client.post(
        "/login", data={"name": "alice", "password": "nope-nope", "csrf_token": token}
    )
    unknown = client.post(
        "/login", data={"name": "zed", "password": "nope-nope", "csrf_token": token}
    )
    assert wrong.status_code == unknown.status_code == 401
    assert "Wrong name or password" in wrong.text and "Wrong name or password" in unknown.text
    assert client.get("/api/me").status_code == 401
    api = client.post("/api/login", json={"name": "alice", "password": "nope-nope"})
    assert api.status_code == 401


def test_repeated_failures_are_throttled_per_address(client: TestClient) -> None:
    names = ["carol", "dave", "erin", "frank", "gina"]  # spraying names from one address
    for name in names:
        client.post("/api/login", json={"name": name, "password": "guess-guess"})
    answer = client.post("/api/login", json={"name": "bob", "password": PASSWORDS["bob"]})
    assert answer.status_code == 429  # this address is paused, whatever the name
    elsewhere = TestClient(client.app, client=("203.0.113.7", 5000))
    assert api_login(elsewhere, "carol")  # the owner elsewhere is never locked out


def test_a_name_attacked_from_many_places_is_slowed_not_refused() -> None:
    from alignbot.web.auth import LoginThrottle

    throttle = LoginThrottle(attempts=3, window_s=60, max_delay_s=2)
    for i in range(6):
        throttle.failed(f"198.51.100.{i}", "Carol")
    assert throttle.delay("carol") == pytest.approx(2, abs=0.05) and throttle.delay("bob") == 0
    assert not throttle.blocked("192.0.2.1")  # a fresh address may still try (slowly)
    throttle.succeeded("192.0.2.1", "carol")
    assert throttle.delay("carol") == 0


def test_guesses_sent_at_once_are_checked_one_delay_apart() -> None:
    """probe11j N5: the waits of one name queue up, so parallel guesses from many addresses
    get no more checks a second than guesses sent one after another."""
    from alignbot.web.auth import LoginThrottle

    throttle = LoginThrottle(attempts=3, window_s=60, max_delay_s=2)
    for i in range(6):
        throttle.failed(f"198.51.100.{i}", "carol")
    waits = [throttle.delay("carol") for _ in range(4)]  # four guesses arriving together
    assert waits == pytest.approx([2, 4, 6, 8], abs=0.05)


def test_a_paused_address_is_told_when_to_try_again(client: TestClient) -> None:
    for name in ["carol", "dave", "erin", "frank", "gina"]:
        client.post("/api/login", json={"name": name, "password": "guess-guess"})
    answer = client.post("/api/login", json={"name": "bob", "password": PASSWORDS["bob"]})
    assert answer.status_code == 429 and int(answer.headers["Retry-After"]) >= 1


def test_member_without_password_cannot_sign_in(home: Path, client: TestClient) -> None:
    with Store.open(home) as store:
        store.start_dialogue("eve", "made implicitly")  # creates eve with no password
    answer = client.post("/api/login", json={"name": "eve", "password": ""})
    assert answer.status_code == 401


def test_forged_or_foreign_cookie_is_no_session(client: TestClient, tmp_path: Path) -> None:
    from alignbot.web.secret import load_or_create_secret
    from alignbot.web.sessions import Session, SessionCodec

    other_key = load_or_create_secret(tmp_path / "elsewhere")
    forged = SessionCodec(other_key, 3600).dumps(Session.anonymous().signed_in("alice", "x"))
    client.cookies.set(COOKIE_NAME, forged)
    assert client.get("/api/me").status_code == 401


def test_new_password_ends_old_sessions(home: Path, client: TestClient) -> None:
    api_login(client, "bob")
    assert client.get("/api/me").json()["member"] == "bob"
    with Store.open(home) as store:
        store.set_password("bob", hash_password("a brand new password"))
    assert client.get("/api/me").status_code == 401


def test_sign_out_ends_the_session(client: TestClient) -> None:
    token = page_login(client, "carol")
    answer = client.post("/logout", data={"csrf_token": token}, follow_redirects=False)
    assert answer.status_code == 303 and answer.headers["location"] == "/login"
    assert client.get("/plan", follow_redirects=False).status_code == 303
    api_token = api_login(client, "carol")
    assert client.post("/api/logout", headers={"X-CSRF-Token": api_token}).status_code == 200
    assert client.get("/api/me").status_code == 401


def test_no_secret_reaches_a_page_or_the_log(
    home: Path, client: TestClient, caplog: pytest.LogCaptureFixture
) -> None:
    caplog.set_level(logging.DEBUG)
    secret = (home / "web" / "secret").read_text().strip()
    with Store.open(home) as store:
        stored_hash = store.member("alice").password_hash  # type: ignore[union-attr]
    token = api_login(client, "alice")
    bodies = [
        client.get(p).text
        for p in (
            "/plan",
            "/history",
            "/reminders",
            "/export",
            "/api/me",
            "/api/history",
            "/api/openapi.json",
        )
    ]
    bodies.append(client.get("/export/reminders.jsonl").text)
    assert token in bodies[0]  # the CSRF token is meant to be on the page
    logged = "\n".join(r.getMessage() for r in caplog.records)
    for text in [*bodies, logged]:
        assert secret not in text
        assert PASSWORDS["alice"] not in text
        assert stored_hash not in text and "scrypt$" not in text


def test_security_headers_on_pages(client: TestClient) -> None:
    answer = client.get("/login")
    assert "default-src 'none'" in answer.headers["content-security-policy"]
    assert answer.headers["x-frame-options"] == "DENY"
    assert answer.headers["x-content-type-options"] == "nosniff"
    assert answer.headers["cache-control"] == "no-store"
    assert client.get("/static/style.css").status_code == 200


def test_sign_in_page_after_a_session_ended_does_not_loop(home: Path, client: TestClient) -> None:
    page_login(client, "dave")
    with Store.open(home) as store:
        store.set_password("dave", hash_password("another password"))
    answer = client.get("/login", follow_redirects=False)
    assert answer.status_code == 200 and 'name="password"' in answer.text
    assert client.get("/login?next=/history", follow_redirects=False).status_code == 200


def test_the_pause_comes_after_exactly_the_documented_count(client: TestClient) -> None:
    codes = [
        client.post("/api/login", json={"name": "carol", "password": "guess-guess"}).status_code
        for _ in range(6)
    ]
    assert codes == [401] * 5 + [429]  # five failures answered, then the address waits


def test_a_forwarded_address_is_not_believed_by_default(client: TestClient) -> None:
    for i in range(5):
        headers = {"X-Forwarded-For": f"10.9.0.{i}"}
        client.post("/api/login", json={"name": "x", "password": "guess"}, headers=headers)
    answer = client.post(
        "/api/login",
        json={"name": "bob", "password": PASSWORDS["bob"]},
        headers={"X-Forwarded-For": "10.9.9.9"},
    )
    assert answer.status_code == 429  # rotating the header does not escape the pause


def test_serve_trusts_forwarded_headers_only_when_told(monkeypatch: pytest.MonkeyPatch) -> None:
    import uvicorn
    from typer.testing import CliRunner

    from alignbot.cli.main import app

    seen: list[dict[str, object]] = []
    monkeypatch.setattr(uvicorn, "run", lambda *_, **kw: seen.append(kw))
    runner, home = CliRunner(), "--home"
    import tempfile

    with tempfile.TemporaryDirectory() as folder:
        assert runner.invoke(app, [home, folder, "serve"]).exit_code == 0
        assert (
            runner.invoke(app, [home, folder, "serve", "--trust-proxy", "127.0.0.1"]).exit_code == 0
        )
    assert seen[0]["proxy_headers"] is False
    assert seen[1]["proxy_headers"] is True and seen[1]["forwarded_allow_ips"] == ["127.0.0.1"]


def test_a_name_with_a_hidden_character_is_named_not_counted(client: TestClient) -> None:
    """probe11j N13: "bob<ZWSP>" is refused with its code point; it is no failed password."""
    answer = client.post("/api/login", json={"name": "bob\u200b", "password": PASSWORDS["bob"]})
    assert answer.status_code == 400 and "U+200B" in answer.text
    assert api_login(client, "bob")


def test_a_burst_of_guesses_sent_at_once_is_no_free_pass() -> None:
    """probe11k P16: checks under way count as failures to come, so a burst of parallel
    guesses for a fresh name is slowed once it is past the allowed count."""
    from alignbot.web.auth import LoginThrottle

    throttle = LoginThrottle(attempts=3, window_s=60, max_delay_s=2)
    waits = [throttle.delay("dora") for _ in range(6)]  # six guesses arriving together
    assert waits[:3] == [0, 0, 0] and all(w > 0 for w in waits[3:]), waits
    for _ in range(6):
        throttle.checked("dora")
    assert throttle.delay("dora") == 0  # nothing failed: the burst is over and forgotten
