"""The web findings of the black-box probe probe11d: G7 (lone surrogates), G15 (non-UTF-8 forms)."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from fastapi.testclient import TestClient

from alignbot.memory.store import Store

from .helpers import api_login, page_login

JSON = {"content-type": "application/json"}
SCENE = '{"objects":[{"name":"cola","category":"drinks"}]}'


def test_g7_login_with_a_lone_surrogate_is_400_without_a_session(client: TestClient) -> None:
    answer = client.post("/api/login", content=rb'{"name":"\ud800","password":"x"}', headers=JSON)
    assert answer.status_code == 400, answer.text
    assert "the text at name holds a lone surrogate" in answer.json()["detail"]
    # no content type: FastAPI reads the body as JSON all the same
    bare = client.post("/api/login", content=rb'{"name":"bob","password":"\udfff"}')
    assert bare.status_code == 400 and "password" in bare.json()["detail"]


@pytest.mark.parametrize(
    ("body", "where"),
    [
        (r'{"task":"\ud800give me a drink","scene":' + SCENE + "}", "the text at task"),
        (r'{"task":"x","description":"\ud800","scene":' + SCENE + "}", "the text at description"),
        (r'{"task":"x","scene":{"scene":"\ud800","objects":[]}}', "the text at scene.scene"),
        (r'{"task":"x","scene":{"objects":[{"name":"c","category":"d\ud800"}]}}', "category"),
        (r'{"task":"x","scene":{"objects":[{"name":"c","attributes":{"\ud800":1}}]}}', "a key"),
    ],
)
def test_g7_plan_fields_with_a_lone_surrogate_are_400(
    client: TestClient, body: str, where: str
) -> None:
    headers = {**JSON, "X-CSRF-Token": api_login(client, "bob")}
    answer = client.post("/api/plan", content=body.encode(), headers=headers)
    assert answer.status_code == 400, answer.text
    assert where in answer.json()["detail"] and "lone surrogate" in answer.json()["detail"]


def test_g7_feedback_with_a_lone_surrogate_is_400(client: TestClient) -> None:
    headers = {**JSON, "X-CSRF-Token": api_login(client, "bob")}
    plan = client.post("/api/plan", content=f'{{"task":"x","scene":{SCENE}}}', headers=headers)
    dialogue = plan.json()["dialogue"]
    body = '{"dialogue":"' + dialogue + '","text":"no \\ud800 cola"}'
    answer = client.post("/api/feedback", content=body.encode(), headers=headers)
    assert answer.status_code == 400 and "the text at text" in answer.json()["detail"]


def test_g7_the_plan_form_refuses_a_surrogate_in_scene_json(client: TestClient) -> None:
    token = page_login(client, "bob")
    scene = r'{"objects":[{"name":"cola","attributes":{"k":"\udfff"}}]}'
    answer = client.post(
        "/plan", data={"task": "give me a drink", "scene_json": scene, "csrf_token": token}
    )
    assert answer.status_code == 400 and "lone surrogate" in answer.text


def test_g15_a_form_field_that_is_not_utf8_is_refused(client: TestClient, home: Path) -> None:
    token = page_login(client, "bob")
    body = f"task=give+me+%ED%A0%80drink&scene_json=&csrf_token={token}".encode()
    headers = {"content-type": "application/x-www-form-urlencoded"}
    answer = client.post("/plan", content=body, headers=headers, follow_redirects=False)
    assert answer.status_code == 400, answer.text
    assert "is not UTF-8 text" in answer.text and "task" in answer.text
    with Store.open(home) as store:
        tasks = [row[0] for row in store.connection.execute("SELECT task FROM dialogues")]
    assert not any("\ufffd" in task for task in tasks)
    good = {"task": "give me a drink", "scene_json": SCENE, "csrf_token": token}
    assert client.post("/plan", data=good, follow_redirects=False).status_code == 303
    assert json.loads(SCENE)  # the same scene was fine all along
