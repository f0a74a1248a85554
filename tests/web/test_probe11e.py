"""The web findings of the black-box probe probe11e: H8, H9, H10."""

from __future__ import annotations

import pytest
from fastapi.testclient import TestClient

from .helpers import api_login, page_login

JSON = {"content-type": "application/json"}
SCENE = '{"objects":[{"name":"cola","category":"drinks","attributes":{"size":%s}}]}'


@pytest.mark.parametrize(
    ("body", "match"),
    [
        ('{"task":"drink","scene":' + SCENE % ("1" + "0" * 45) + "}", "a number of 46 characters"),
        ('{"task":"drink","scene":' + SCENE % ("1." + "1" * 60 + "e5") + "}", "characters"),
        ('{"task":"drink","scene":' + SCENE % "NaN" + "}", "NaN"),
        ('{"task":"drink","scene":' + SCENE % "1e999" + "}", "not finite"),
        ('{"task":"drink","x":1}', 'unknown key "x"'),
        ('{"task":"drink","user":"alice"}', 'unknown key "user"'),
    ],
)
def test_h8_api_plan_has_the_cli_number_limits_and_no_unknown_keys(
    client: TestClient, body: str, match: str
) -> None:
    headers = {**JSON, "X-CSRF-Token": api_login(client, "bob")}
    answer = client.post("/api/plan", content=body.encode(), headers=headers)
    assert answer.status_code == 400, answer.text
    assert match in answer.json()["detail"]


def test_h9_the_form_has_the_api_description_limit(client: TestClient) -> None:
    token = page_login(client, "bob")
    data = {"task": "give me a drink", "description": "x" * 6000, "csrf_token": token}
    answer = client.post("/plan", data=data, follow_redirects=False)
    assert answer.status_code == 400 and "keep it under 5,000" in answer.text


def test_h9_scene_file_and_scene_json_together_are_400(client: TestClient) -> None:
    token = page_login(client, "bob")
    scene = '{"objects":[{"name":"cola"}]}'
    data = {"task": "give me a drink", "scene_json": scene, "csrf_token": token}
    files = {"scene_file": ("s.json", scene.encode(), "application/json")}
    answer = client.post("/plan", data=data, files=files, follow_redirects=False)
    assert answer.status_code == 400
    assert "scene_file" in answer.text and "scene_json" in answer.text


def test_h10_a_422_does_not_echo_a_huge_field(client: TestClient) -> None:
    headers = {**JSON, "X-CSRF-Token": api_login(client, "bob")}
    body = '{"task":"drink","description":"' + "d" * 20_000 + '"}'
    answer = client.post("/api/plan", content=body.encode(), headers=headers)
    assert answer.status_code == 422 and len(answer.content) < 2_000, len(answer.content)
    assert answer.json()["detail"][0]["field"] == "description"
