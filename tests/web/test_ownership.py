"""A member sees and changes only their own data, unless their household shares it."""

from __future__ import annotations

from pathlib import Path

from fastapi.testclient import TestClient

from .helpers import api_login, page_login, png, stored_dialogue, stored_reminder


def test_another_members_dialogue_is_not_found(home: Path, client: TestClient) -> None:
    dialogue = stored_dialogue(home, "alice", image=png())
    token = api_login(client, "carol")  # same household: dialogues are still private
    headers = {"X-CSRF-Token": token}
    assert client.get(f"/api/dialogues/{dialogue.id}").status_code == 404
    assert client.get(f"/api/dialogues/{dialogue.id}/image").status_code == 404
    for path, body in (
        ("/api/feedback", {"dialogue": dialogue.id, "text": "use the pepsi"}),
        ("/api/approve", {"dialogue": dialogue.id}),
        ("/api/abandon", {"dialogue": dialogue.id}),
    ):
        assert client.post(path, json=body, headers=headers).status_code == 404, path
    assert dialogue.id not in client.get("/api/history").text
    owner = TestClient(client.app)
    api_login(owner, "alice")
    assert owner.get(f"/api/dialogues/{dialogue.id}").json()["status"] == "open"
    assert owner.get(f"/api/dialogues/{dialogue.id}/image").content == png()


def test_another_members_dialogue_pages_are_not_found(home: Path, client: TestClient) -> None:
    dialogue = stored_dialogue(home, "bob")
    token = page_login(client, "alice")
    assert client.get(f"/dialogues/{dialogue.id}").status_code == 404
    for action in ("feedback", "approve", "abandon"):
        answer = client.post(
            f"/dialogues/{dialogue.id}/{action}", data={"csrf_token": token, "text": "no"}
        )
        assert answer.status_code == 404, action
    assert "Not found" in client.get(f"/dialogues/{dialogue.id}").text


def test_own_dialogue_shows_its_plan(home: Path, client: TestClient) -> None:
    dialogue = stored_dialogue(home, "bob", task="bring me a cola")
    page_login(client, "bob")
    page = client.get(f"/dialogues/{dialogue.id}").text
    assert "bring me a cola" in page and "Give bob only cola." in page
    assert "find (&#34;cola&#34;)" in page or 'find ("cola")' in page
    assert "The validator accepts this plan" in page
    api = client.get(f"/api/dialogues/{dialogue.id}").json()
    assert api["rounds"][0]["plan"][1] == {"action": "grab", "args": ["cola"]}
    assert api["rounds"][0]["program"].startswith("def bring_me_a_cola():")


def test_abandon_own_dialogue(home: Path, client: TestClient) -> None:
    dialogue = stored_dialogue(home, "dave")
    token = page_login(client, "dave")
    answer = client.post(
        f"/dialogues/{dialogue.id}/abandon", data={"csrf_token": token}, follow_redirects=False
    )
    assert answer.status_code == 303
    assert client.get(f"/api/dialogues/{dialogue.id}").json()["status"] == "abandoned"
    again = client.post(f"/dialogues/{dialogue.id}/abandon", data={"csrf_token": token})
    assert again.status_code == 400 and "already abandoned" in again.text


def test_reminders_private_shared_and_annotated(home: Path, client: TestClient) -> None:
    private = stored_reminder(home, "carol", "I hate apples")
    shared = stored_reminder(home, "carol", "the blue cup is mine", shared=True)
    elsewhere = stored_reminder(home, "bob", "no sugar for me", shared=True)
    token = api_login(client, "alice")  # annotator of carol's household, not of bob's
    seen = {r["id"]: r for r in client.get("/api/reminders").json()}
    assert {private.id, shared.id} <= set(seen) and elsewhere.id not in seen
    assert seen[private.id]["editable"]
    assert client.get(f"/api/reminders/{elsewhere.id}").status_code == 404
    patch = client.patch(
        f"/api/reminders/{elsewhere.id}", json={"cue": "x"}, headers={"X-CSRF-Token": token}
    )
    assert patch.status_code == 404
    edited = client.patch(
        f"/api/reminders/{private.id}", json={"kind": "context"}, headers={"X-CSRF-Token": token}
    )
    assert edited.status_code == 200 and edited.json()["kind"] == "context"
    share = client.patch(
        f"/api/reminders/{private.id}", json={"shared": True}, headers={"X-CSRF-Token": token}
    )
    assert share.status_code == 403  # only carol decides what carol shares


def test_plain_member_sees_shared_but_cannot_edit(home: Path, client: TestClient) -> None:
    private = stored_reminder(home, "dave", "my pills are in the drawer")
    shared = stored_reminder(home, "dave", "the dog eats at six", shared=True)
    token = api_login(client, "bob")  # dave's household, not an annotator
    ids = {r["id"]: r["editable"] for r in client.get("/api/reminders").json()}
    assert ids == {shared.id: False}
    assert client.get(f"/api/reminders/{private.id}").status_code == 404
    patch = client.patch(
        f"/api/reminders/{shared.id}",
        json={"cue": "Feed the dog."},
        headers={"X-CSRF-Token": token},
    )
    assert patch.status_code == 403
    page_login(client, "bob")
    assert "review and edit" not in client.get("/reminders").text
    assert 'name="cue"' not in client.get(f"/reminders/{shared.id}").text


def test_history_and_export_are_scoped(home: Path, client: TestClient) -> None:
    mine = stored_dialogue(home, "carol", task="water the plants")
    theirs = stored_dialogue(home, "alice", task="feed the cat")
    stored_reminder(home, "alice", "the cat food is in the cupboard")
    api_login(client, "carol")
    history = client.get("/api/history").json()
    assert [d["id"] for d in history["dialogues"]] == [mine.id]
    dialogues = client.get("/api/export/dialogues").text
    assert mine.id in dialogues and theirs.id not in dialogues
    assert client.get("/api/export/reminders").text == ""
    annotator = TestClient(client.app)
    api_login(annotator, "alice")
    both = annotator.get("/api/export/dialogues").text.splitlines()
    assert len(both) == 2
    assert annotator.get("/api/export/secrets").status_code == 404
