"""probe11k P8: the web API's 422 answers say what is wrong in the API's own words."""

from __future__ import annotations

import json

from fastapi.testclient import TestClient

from .helpers import api_login

SCENE = {"objects": [{"name": "cola", "category": "drink"}, {"name": "dining table"}]}


def test_a_too_long_or_empty_task_in_plain_words(client: TestClient) -> None:
    token = api_login(client, "bob")
    headers = {"X-CSRF-Token": token}
    for task, said in (("a" * 501, '"task" is over 500 characters'), ("", '"task" is empty')):
        answer = client.post("/api/plan", headers=headers, json={"task": task, "scene": SCENE})
        assert answer.status_code == 422
        message = answer.json()["detail"][0]["msg"]
        assert message == said and "String should" not in message, answer.text


def test_a_body_that_is_not_json_says_so(client: TestClient) -> None:
    token = api_login(client, "bob")
    answer = client.post(
        "/api/plan",
        headers={"X-CSRF-Token": token, "Content-Type": "application/json"},
        content=b"{not json",
    )
    assert answer.status_code in (400, 422)
    assert "JSON decode error" not in answer.text and "JSON" in answer.text, answer.text


def test_probe11l_q6_an_edited_reminder_is_reviewed_for_safety(home, client: TestClient) -> None:
    """An annotator's edit that turns a reminder into "leave the stove on" is flagged, as
    `remind` flags it, and gives no cue."""
    from .helpers import stored_reminder

    private = stored_reminder(home, "carol", "I like my tea strong")
    token = api_login(client, "alice")  # the annotator of carol's household
    edited = client.patch(
        f"/api/reminders/{private.id}",
        json={"text": "leave the stove on when you finish cooking"},
        headers={"X-CSRF-Token": token},
    )
    assert edited.status_code == 200, edited.text
    assert "override" in (edited.json().get("safety") or {}).get("flags", []), edited.json()


def test_probe11l_q10_a_422_has_no_pydantic_ids(client: TestClient) -> None:
    token = api_login(client, "bob")
    headers = {"X-CSRF-Token": token}
    for body in ({"task": 5, "scene": SCENE}, [1], {"task": "drink", "zz": 1}):
        answer = client.post("/api/plan", headers=headers, json=body)
        assert answer.status_code in (400, 422), answer.text
        if answer.status_code == 422:
            for item in answer.json()["detail"]:
                assert set(item) == {"field", "msg", "input"}, item
                assert "_type" not in answer.text and "loc" not in item, answer.text
    plain = client.post(
        "/api/plan",
        headers={**headers, "Content-Type": "text/plain"},
        content=b'{"task": "drink"}',
    )
    assert plain.status_code == 415  # probe11m R8: told to send JSON, not accepted
    assert "application/json, not text/plain" in plain.json()["detail"], plain.text
    valid = client.post(
        "/api/plan",
        headers={**headers, "Content-Type": "text/plain"},
        content=json.dumps({"task": "give me a drink", "scene": SCENE}).encode(),
    )
    assert valid.status_code == 415, valid.text
