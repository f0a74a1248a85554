"""probe11k P8: the web API's 422 answers say what is wrong in the API's own words."""

from __future__ import annotations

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
