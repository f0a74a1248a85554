"""The web findings of the black-box probe probe11g: K6 (a multipart text field that is not
UTF-8, or a field given twice, is refused, not decoded as Latin-1 or picked silently) and K10
(/api/login refuses unknown keys; an unreadable JSON body says what is wrong with it)."""

from __future__ import annotations

from pathlib import Path

import pytest
from fastapi.testclient import TestClient

from .helpers import PASSWORDS, api_login, page_login

BOUNDARY = "probe11gboundary"


def _multipart(fields: list[tuple[str, bytes]]) -> bytes:
    parts = [
        f'--{BOUNDARY}\r\nContent-Disposition: form-data; name="{name}"\r\n\r\n'.encode()
        + value
        + b"\r\n"
        for name, value in fields
    ]
    return b"".join(parts) + f"--{BOUNDARY}--\r\n".encode()


def _post_plan(client: TestClient, fields: list[tuple[str, bytes]]) -> tuple[int, str]:
    headers = {"content-type": f"multipart/form-data; boundary={BOUNDARY}"}
    answer = client.post("/plan", content=_multipart(fields), headers=headers)
    return answer.status_code, answer.text


def _history(client: TestClient) -> list[object]:
    token = api_login(client, "bob")
    tasks: list[object] = client.get("/api/history", headers={"X-CSRF-Token": token}).json()[
        "dialogues"
    ]
    return tasks


def test_k6_a_latin1_multipart_task_is_refused_not_stored(client: TestClient, home: Path) -> None:
    token = page_login(client, "bob").encode()
    status, text = _post_plan(client, [("csrf_token", token), ("task", b"give me caf\xe9")])
    assert status == 400 and "not UTF-8" in text
    assert _history(client) == []


def test_k6_a_task_given_twice_is_refused(client: TestClient, home: Path) -> None:
    token = page_login(client, "bob").encode()
    fields = [("csrf_token", token), ("task", b"give me a drink"), ("task", b"give me the bleach")]
    status, text = _post_plan(client, fields)
    assert status == 400 and "more than once" in text
    assert _history(client) == []


def test_k6_a_utf8_multipart_task_still_plans(client: TestClient, home: Path) -> None:
    token = page_login(client, "bob").encode()
    fields = [("csrf_token", token), ("task", "put the café cup away".encode())]
    status, text = _post_plan(client, fields)
    assert status in (303, 400), text  # planned, or a planning answer: the text was taken
    assert "not UTF-8" not in text and "more than once" not in text


def test_k10_login_refuses_an_unknown_key(client: TestClient) -> None:
    body = {"name": "bob", "password": PASSWORDS["bob"], "x": 1}
    assert client.post("/api/login", json=body).status_code == 422


def test_k10_an_unreadable_json_body_says_why(client: TestClient) -> None:
    headers = {"content-type": "application/json", "X-CSRF-Token": api_login(client, "bob")}
    answer = client.post("/api/feedback", content=b'{"text": "caf\xe9"}', headers=headers)
    assert answer.status_code in (400, 422), answer.text
    assert "UTF-8" in answer.text or "utf-8" in answer.text
    deep = b"[" * 5000 + b"]" * 5000
    answer = client.post("/api/feedback", content=deep, headers=headers)
    assert answer.status_code in (400, 422), answer.text
    assert "There was an error parsing the body" not in answer.text


def test_l9_a_utf16_json_body_is_refused(client: TestClient) -> None:
    headers = {"content-type": "application/json", "X-CSRF-Token": api_login(client, "bob")}
    body = '{"task": "give me a drink", "scene": {"objects": [{"name": "cola"}]}}'
    answer = client.post("/api/plan", content=body.encode("utf-16"), headers=headers)
    assert answer.status_code == 400 and "UTF-8" in answer.text
    assert _history(client) == []


def test_l8_a_request_that_cannot_be_done_leaves_no_open_dialogue(
    client: TestClient, home: Path
) -> None:
    headers = {"content-type": "application/json", "X-CSRF-Token": api_login(client, "bob")}
    body = {"task": "give me a drink", "scene": {"objects": [{"name": "wooden chair"}]}}
    answer = client.post("/api/plan", json=body, headers=headers)
    assert answer.status_code == 200, answer.text
    assert answer.json()["plan"] == [] and answer.json()["error"]
    dialogues = _history(client)
    assert dialogues and all(d["status"] == "abandoned" for d in dialogues)  # type: ignore[index]


def test_m10_a_form_field_no_form_sends_is_refused(client: TestClient, home: Path) -> None:
    token = page_login(client, "bob").encode()
    fields = [("csrf_token", token), ("task", b"give me a drink"), ("zzz", b"1")]
    status, text = _post_plan(client, fields)
    assert status == 400 and "zzz" in text
    assert _history(client) == []


def test_m11_a_read_only_home_is_said_in_a_members_words(
    client: TestClient, monkeypatch: pytest.MonkeyPatch
) -> None:
    from alignbot.errors import ReadOnlyHome
    from alignbot.memory.store import Store

    def read_only(*args: object, **kwargs: object) -> None:
        raise ReadOnlyHome("the data home /x is read-only (make it writable, or pass --home DIR)")

    headers = {"content-type": "application/json", "X-CSRF-Token": api_login(client, "bob")}
    monkeypatch.setattr(Store, "start_dialogue", read_only)
    body = {"task": "give me a drink", "scene": {"objects": [{"name": "cola"}]}}
    answer = client.post("/api/plan", json=body, headers=headers)
    assert answer.status_code == 503 and "read-only" in answer.text
    assert "--home" not in answer.text
