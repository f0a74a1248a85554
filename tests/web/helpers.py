"""Helpers for the web tests: members, signing in, small images, a stored dialogue."""

from __future__ import annotations

import functools
import io
import re
from pathlib import Path

from fastapi.testclient import TestClient

from alignbot.memory.store import Store
from alignbot.types import Action, Cue, Dialogue, Reminder, ReminderKind, TurnRole
from alignbot.web.passwords import hash_password
from alignbot.web.roles import Roles

PASSWORDS = {
    "alice": "alice-password",
    "bob": "bob-password",
    "carol": "carol-password",
    "dave": "dave-password",
}
# alice and carol share a household; bob and dave live elsewhere; alice and dave annotate
HOUSEHOLDS = {"alice": "default", "carol": "default", "bob": "smith", "dave": "smith"}
ANNOTATORS = ("alice", "dave")


@functools.cache
def _hash(name: str) -> str:  # scrypt is slow on purpose: hash each password once per run
    return hash_password(PASSWORDS[name])


def add_members(home: Path) -> None:
    with Store.open(home) as store:
        for name in PASSWORDS:
            store.add_member(name, _hash(name), HOUSEHOLDS[name])
    for name in ANNOTATORS:
        Roles(home).set_annotator(name, True)


def png(size: tuple[int, int] = (8, 6), color: str = "red", fmt: str = "PNG") -> bytes:
    from PIL import Image

    buffer = io.BytesIO()
    Image.new("RGB", size, color).save(buffer, format=fmt)
    return buffer.getvalue()


def api_login(client: TestClient, name: str) -> str:
    """Sign in through the API; the CSRF token."""
    answer = client.post("/api/login", json={"name": name, "password": PASSWORDS[name]})
    assert answer.status_code == 200, answer.text
    token: str = answer.json()["csrf_token"]
    return token


def page_token(html: str) -> str:
    found = re.search(r'name="csrf_token" value="([^"]+)"', html)
    assert found, "no CSRF field on the page"
    return found.group(1)


def page_login(client: TestClient, name: str) -> str:
    """Sign in through the form; the CSRF token of the signed-in session."""
    token = page_token(client.get("/login").text)
    answer = client.post(
        "/login",
        data={"name": name, "password": PASSWORDS[name], "csrf_token": token, "next": "/plan"},
        follow_redirects=False,
    )
    assert answer.status_code == 303, answer.text
    return page_token(client.get("/plan").text)


def stored_dialogue(
    home: Path, user: str, task: str = "bring me a cola", image: bytes | None = None
) -> Dialogue:
    """A dialogue with one robot plan, written straight to the store (no planner needed)."""
    with Store.open(home) as store:
        dialogue = store.start_dialogue(user, task, None, image)
        store.add_turn(
            dialogue.id,
            TurnRole.ROBOT,
            plan=[Action(action="find", args=("cola",)), Action(action="grab", args=("cola",))],
            cues=[Cue(kind=ReminderKind.PREFERENCE, text=f"Give {user} only cola.")],
        )
        return dialogue


def stored_reminder(
    home: Path, user: str, text: str = "I only drink cola", shared: bool = False
) -> Reminder:
    with Store.open(home) as store:
        return store.add_reminder(
            Reminder(
                id="",
                user=user,
                text=text,
                kind=ReminderKind.PREFERENCE,
                cue=f"Give {user} only cola.",
                shared=shared,
            )
        )
