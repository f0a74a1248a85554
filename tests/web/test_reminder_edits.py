"""The annotator's edits: kind, cue sentence and constraint fields, checked; export."""

from __future__ import annotations

import json
from pathlib import Path

from fastapi.testclient import TestClient

from .helpers import api_login, page_login, stored_reminder


def test_patch_changes_only_the_given_fields(home: Path, client: TestClient) -> None:
    reminder = stored_reminder(home, "bob", "I only drink sugar-free drinks")
    token = api_login(client, "bob")
    headers = {"X-CSRF-Token": token}
    constraint = {"type": "prefer", "subject": "sugar-free", "obj": "drink"}
    answer = client.patch(
        f"/api/reminders/{reminder.id}",
        headers=headers,
        json={"cue": "Give Bob only sugar-free drinks.", "constraint": constraint},
    )
    assert answer.status_code == 200, answer.text
    body = answer.json()
    assert body["cue"] == "Give Bob only sugar-free drinks."
    assert body["constraint"]["type"] == "prefer" and body["constraint"]["obj"] == "drink"
    assert body["text"] == "I only drink sugar-free drinks" and body["kind"] == "preference"
    cleared = client.patch(
        f"/api/reminders/{reminder.id}", headers=headers, json={"constraint": None}
    )
    assert cleared.json()["constraint"] is None
    assert cleared.json()["cue"] == "Give Bob only sugar-free drinks."


def test_patch_refuses_what_cannot_be_enforced(home: Path, client: TestClient) -> None:
    reminder = stored_reminder(home, "bob")
    headers = {"X-CSRF-Token": api_login(client, "bob")}
    url = f"/api/reminders/{reminder.id}"
    assert client.patch(url, headers=headers, json={"kind": "whim"}).status_code == 422
    assert client.patch(url, headers=headers, json={"owner": "alice"}).status_code == 422
    bad_type = {"constraint": {"type": "teleport", "subject": "cola"}}
    assert client.patch(url, headers=headers, json=bad_type).status_code == 422
    missing = client.patch(
        url, headers=headers, json={"constraint": {"type": "place", "subject": "apple"}}
    )
    assert missing.status_code == 400 and "needs its obj" in missing.json()["detail"]
    action = client.patch(
        url,
        headers=headers,
        json={
            "constraint": {
                "type": "require_after",
                "subject": "stove",
                "action": "turnoff",
                "trigger": "cook",
            }
        },
    )
    assert action.status_code == 400 and "is not an action" in action.json()["detail"]
    empty = client.patch(url, headers=headers, json={"cue": "  "})
    assert empty.status_code == 400


def test_edit_form_round_trip(home: Path, client: TestClient) -> None:
    reminder = stored_reminder(home, "carol", "switch the stove off after cooking")
    token = page_login(client, "carol")
    page = client.get(f"/reminders/{reminder.id}").text
    assert 'name="c_type"' in page and 'name="shared"' in page
    form = {
        "csrf_token": token,
        "text": reminder.text,
        "kind": "correction",
        "cue": "Switch the stove off after cooking.",
        "task": "cook soup",
        "c_type": "require_after",
        "c_subject": "stove",
        "c_action": "switchoff",
        "c_trigger": "switchon",
        "c_trigger_subject": "stove",
        "shared": "on",
    }
    answer = client.post(f"/reminders/{reminder.id}", data=form, follow_redirects=False)
    assert answer.status_code == 303
    saved = client.get(answer.headers["location"])
    assert "Saved." in saved.text
    stored = client.get(f"/api/reminders/{reminder.id}").json()
    assert stored["kind"] == "correction" and stored["shared"] is True
    assert stored["task"] == "cook soup"
    assert stored["constraint"]["trigger"] == "switchon"
    bad = client.post(
        f"/reminders/{reminder.id}",
        data={**form, "c_type": "place", "c_action": "", "c_trigger": ""},
    )
    assert bad.status_code == 400 and "needs its obj" in bad.text
    listed = client.get("/reminders").text
    assert "Switch the stove off after cooking." in listed and "shared" in listed


def test_export_jsonl_has_the_distilled_fields(home: Path, client: TestClient) -> None:
    stored_reminder(home, "dave", "keep the bleach away from food")
    page_login(client, "dave")
    answer = client.get("/export/reminders.jsonl")
    assert answer.headers["content-type"].startswith("application/x-ndjson")
    assert "attachment" in answer.headers["content-disposition"]
    rows = [json.loads(line) for line in answer.text.splitlines()]
    assert rows[0]["text"] == "keep the bleach away from food"
    assert {"kind", "cue", "constraint", "user", "task", "created_at"} <= set(rows[0])
    assert "reminders.jsonl" in client.get("/export").text


def test_training_export_holds_only_the_members_data(home: Path, client: TestClient) -> None:
    import io
    import zipfile

    from alignbot.memory.store import Store
    from alignbot.types import TurnRole

    from .helpers import stored_dialogue

    mine = stored_dialogue(home, "bob", task="bring me a drink")
    stored_dialogue(home, "alice", task="feed the cat secretly")
    with Store.open(home) as store:
        turn = store.add_turn(mine.id, TurnRole.USER, text="only sugar-free", approved=False)
        store.add_reminder(
            store.reminder(stored_reminder(home, "bob", "only sugar-free").id).model_copy(
                update={"id": "r-linked", "turn_id": turn.id}
            )
        )
        store.add_reminder(
            store.reminder(stored_reminder(home, "alice", "cat secret").id).model_copy(
                update={"id": "r-alice"}
            )
        )
    page_login(client, "bob")
    assert "alignbot-training.zip" in client.get("/export").text
    answer = client.get("/export/training.zip")
    assert answer.status_code == 200, answer.text
    assert answer.headers["content-type"] == "application/zip"
    with zipfile.ZipFile(io.BytesIO(answer.content)) as archive:
        names = archive.namelist()
        assert "alignbot-training/manifest.json" in names
        text = "".join(
            archive.read(n).decode("utf-8", "replace")
            for n in names
            if n.endswith((".json", ".jsonl"))
        )
    assert "Give bob only cola." in text  # bob's cue reached D_c
    assert "cat" not in text and "alice" not in text


def test_patch_cleans_and_limits_the_constraint_text(home: Path, client: TestClient) -> None:
    """probe11c F4/F17: the constraint's text fields follow the rules of the other fields."""
    reminder = stored_reminder(home, "bob")
    headers = {"X-CSRF-Token": api_login(client, "bob")}
    url = f"/api/reminders/{reminder.id}"
    dirty = {"type": "avoid", "subject": "cola\x1b]0;PWNED\x07\x1b[2J", "obj": "\u202egnirts"}
    answer = client.patch(url, headers=headers, json={"constraint": dirty})
    assert answer.status_code == 200, answer.text
    stored = answer.json()["constraint"]
    assert stored["subject"] == "cola" and stored["obj"] == "gnirts"
    for subject in ("", "  ", "\u202e", "\x1b[2J"):
        empty = client.patch(
            url, headers=headers, json={"constraint": {"type": "avoid", "subject": subject}}
        )
        assert empty.status_code == 400 and "subject is empty" in empty.json()["detail"]
    long = client.patch(
        url, headers=headers, json={"constraint": {"type": "avoid", "subject": "x" * 5000}}
    )
    assert long.status_code == 400 and "the limit is 200" in long.json()["detail"]
    two_lines = {"type": "prefer", "subject": "cola", "obj": "diet\ncola"}
    assert client.patch(url, headers=headers, json={"constraint": two_lines}).status_code == 400
    nul = client.patch(
        url, headers=headers, json={"constraint": {"type": "avoid", "subject": "co\x00la"}}
    )
    assert nul.status_code == 200 and "\x00" not in nul.json()["constraint"]["subject"]
    page = client.get("/reminders")
    assert "\x1b" not in page.text and "\u202e" not in page.text
