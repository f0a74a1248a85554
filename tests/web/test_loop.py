"""The whole loop through the API and the forms: plan, feedback, approve, the case, history."""

from __future__ import annotations

import base64
import json

from fastapi.testclient import TestClient

from .helpers import api_login, page_login, png
from .test_browser import KITCHEN

TASK = "give me something to drink"


def drinks(answer: dict) -> list[str]:  # type: ignore[type-arg]
    return [step["args"][0] for step in answer["plan"] if step["action"] == "grab"]


def test_plan_feedback_approve_then_the_case_is_retrieved(client: TestClient) -> None:
    headers = {"X-CSRF-Token": api_login(client, "bob")}
    first = client.post(
        "/api/plan",
        headers=headers,
        json={"task": TASK, "scene": KITCHEN, "image_base64": base64.b64encode(png()).decode()},
    )
    assert first.status_code == 200, first.text
    plan = first.json()
    assert plan["valid"] and plan["program"].startswith("def give_me_something_to_drink():")
    assert drinks(plan) == ["cola"] and plan["cues"] == [] and plan["cases"] == []

    fixed = client.post(
        "/api/feedback",
        headers=headers,
        json={"dialogue": plan["dialogue"], "text": "Bob only drinks sugar-free drinks."},
    ).json()
    assert drinks(fixed) == ["sugar-free cola"] and fixed["valid"]
    assert fixed["reminder"]["kind"] == "preference"
    assert fixed["cues"][0]["kind"] == "preference"

    approved = client.post(
        "/api/approve", headers=headers, json={"dialogue": plan["dialogue"]}
    ).json()
    case = approved["case"]
    assert case["task"] == TASK and ["sugar-free cola"] in [s["args"][:1] for s in case["plan"]]
    view = client.get(f"/api/dialogues/{plan['dialogue']}").json()
    assert view["status"] == "approved" and view["case"]["id"] == case["id"]
    assert [r["feedback"] for r in view["rounds"]] == ["Bob only drinks sugar-free drinks.", None]
    assert view["rounds"][1]["approved"] and view["has_image"]
    history = client.get("/api/history").json()
    assert [c["id"] for c in history["cases"]] == [case["id"]]

    again = client.post("/api/plan", headers=headers, json={"task": TASK, "scene": KITCHEN})
    assert case["id"] in [c["id"] for c in again.json()["cases"]]
    assert drinks(again.json()) == ["sugar-free cola"]
    twice = client.post("/api/approve", headers=headers, json={"dialogue": plan["dialogue"]})
    assert twice.status_code == 200 and twice.json()["case"]["id"] == case["id"]  # idempotent


def test_one_members_feedback_does_not_shape_anothers_plan(client_for) -> None:  # type: ignore[no-untyped-def]
    bob, carol = client_for(), client_for()
    bob_headers = {"X-CSRF-Token": api_login(bob, "bob")}
    carol_headers = {"X-CSRF-Token": api_login(carol, "carol")}
    plan = bob.post("/api/plan", headers=bob_headers, json={"task": TASK, "scene": KITCHEN}).json()
    bob.post(
        "/api/feedback",
        headers=bob_headers,
        json={"dialogue": plan["dialogue"], "text": "Bob only drinks sugar-free drinks."},
    )
    bob.post("/api/approve", headers=bob_headers, json={"dialogue": plan["dialogue"]})
    theirs = carol.post(
        "/api/plan", headers=carol_headers, json={"task": TASK, "scene": KITCHEN}
    ).json()
    assert theirs["cues"] == [] and theirs["cases"] == [] and drinks(theirs) == ["cola"]


def test_forms_drive_the_same_loop(client: TestClient) -> None:
    token = page_login(client, "alice")
    answer = client.post(
        "/plan",
        data={"csrf_token": token, "task": TASK, "description": "the drinks are in the fridge"},
        files={
            "scene_file": ("kitchen.json", json.dumps(KITCHEN).encode(), "application/json"),
            "image": ("photo.jpg", png(fmt="JPEG"), "image/jpeg"),
        },
        follow_redirects=False,
    )
    assert answer.status_code == 303, answer.text
    url = answer.headers["location"]
    page = client.get(url).text
    assert "The validator accepts this plan" in page and "PREFERENCE" not in page
    assert 'src="' + url + '/image"' in page and "the drinks are in the fridge" in page
    assert client.get(url + "/image").headers["content-type"] == "image/jpeg"
    fed = client.post(
        url + "/feedback",
        data={"csrf_token": token, "text": "Alice only drinks sugar-free drinks."},
        follow_redirects=False,
    )
    assert fed.status_code == 303
    page = client.get(url).text
    assert "Plan 2" in page and "sugar-free cola" in page and "kind-preference" in page
    assert (
        client.post(url + "/feedback", data={"csrf_token": token, "text": " "}).status_code == 400
    )
    done = client.post(url + "/approve", data={"csrf_token": token}, follow_redirects=False)
    assert done.status_code == 303
    assert "Saved as case" in client.get(url).text
    assert TASK in client.get("/history").text
