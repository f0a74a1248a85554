"""The web app and the household safety rules: plain words on the page, approval means safe."""

from __future__ import annotations

from pathlib import Path

from fastapi.testclient import TestClient

from alignbot.memory.store import Store
from alignbot.types import Action, Scene, TurnRole

from .helpers import api_login

KITCHEN = {
    "scene": "kitchen",
    "objects": [
        {"name": "counter"},
        {"name": "dining table"},
        {"name": "stove", "states": ["off"]},
        {"name": "pot", "location": "counter"},
        {"name": "sink"},
        {"name": "faucet", "location": "sink", "states": ["off"]},
        {"name": "cola", "category": "drink", "location": "counter"},
    ],
}


def _dialogue_with(home: Path, user: str, task: str, plan: list[Action]) -> str:
    with Store.open(home) as store:
        dialogue = store.start_dialogue(user, task, Scene.model_validate(KITCHEN))
        store.add_turn(dialogue.id, TurnRole.ROBOT, plan=plan)
        return dialogue.id


def test_plan_shows_the_safety_rules_in_words(client: TestClient) -> None:
    headers = {"X-CSRF-Token": api_login(client, "bob")}
    answer = client.post(
        "/api/plan", headers=headers, json={"task": "boil water", "scene": KITCHEN}
    )
    plan = answer.json()
    assert plan["valid"] and plan["safety"]["steps_added"][0]["rule"] == "heat-off"
    view = client.get(f"/api/dialogues/{plan['dialogue']}").json()
    words = view["rounds"][0]["safety"]
    assert any(line.startswith("Kept: heat sources") for line in words)
    page = client.get(f"/dialogues/{plan['dialogue']}").text
    assert "Household safety" in page and "heat sources the robot switched on" in page


def test_unsafe_plan_is_refused_and_a_member_rule_needs_anyway(
    client: TestClient, home: Path
) -> None:
    headers = {"X-CSRF-Token": api_login(client, "bob")}
    stove_on = [
        Action(action="find", args=("stove",)),
        Action(action="switchon", args=("stove",)),
        Action(action="done"),
    ]
    unsafe = _dialogue_with(home, "bob", "warm the kitchen", stove_on)
    refused = client.post(
        "/api/approve", headers=headers, json={"dialogue": unsafe, "anyway": True}
    )
    assert refused.status_code == 400 and "heat-off" in refused.json()["detail"]

    reminded = client.post(
        "/api/plan",
        headers=headers,
        json={"task": "bring me the cola", "scene": KITCHEN},
    ).json()
    client.post(
        "/api/feedback",
        headers=headers,
        json={"dialogue": reminded["dialogue"], "text": "never give me cola"},
    )
    cola = [
        Action(action="find", args=("cola",)),
        Action(action="grab", args=("cola",)),
        Action(action="find", args=("dining table",)),
        Action(action="puton", args=("cola", "dining table")),
        Action(action="done"),
    ]
    breaks_rule = _dialogue_with(home, "bob", "bring me a drink", cola)
    asked = client.post("/api/approve", headers=headers, json={"dialogue": breaks_rule})
    assert asked.status_code == 400 and '"anyway": true' in asked.json()["detail"]
    anyway = client.post(
        "/api/approve", headers=headers, json={"dialogue": breaks_rule, "anyway": True}
    )
    assert anyway.status_code == 200 and anyway.json()["case"] is None
