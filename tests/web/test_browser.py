"""The web app in real headless Chromium: sign in, plan, correct, approve, see the case.

Chromium is Debian's (``/usr/bin/chromium``), driven by Playwright; the app runs under uvicorn
on an ephemeral port of 127.0.0.1 in a thread. Screenshots go to ``test-artifacts/web/``.
"""

from __future__ import annotations

import json
import socket
import threading
import time
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import pytest

from alignbot.observation import scene_from_data
from alignbot.sim.render import draw_scene
from alignbot.web.app import create_app
from alignbot.web.config import WebConfig

from .helpers import PASSWORDS, stored_dialogue

CHROMIUM = Path("/usr/bin/chromium")
ARTIFACTS = Path(__file__).resolve().parents[2] / "test-artifacts" / "web"
CHROMIUM_ARGS = [
    "--headless",
    "--no-sandbox",
    "--disable-gpu",
    "--disable-quic",
    "--no-first-run",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
]
PHONE = {"width": 390, "height": 844}
KITCHEN = {
    "scene": "kitchen",
    "objects": [
        {"name": "dining table", "category": "furniture"},
        {"name": "counter", "category": "furniture"},
        {"name": "fridge", "category": "appliance", "states": ["closed"]},
        {
            "name": "cola",
            "category": "drinks",
            "attributes": {"color": "red"},
            "location": "fridge",
        },
        {
            "name": "sugar-free cola",
            "category": "drinks",
            "attributes": {"color": "black"},
            "location": "fridge",
        },
        {"name": "red apple", "category": "fruit", "location": "counter"},
    ],
}

pytestmark = [
    pytest.mark.browser,
    pytest.mark.skipif(
        not CHROMIUM.exists(),
        reason="needs Debian's chromium at /usr/bin/chromium (apt-get install chromium)",
    ),
]


class Server:
    """uvicorn serving the app in a thread, on a port the OS picked."""

    def __init__(self, app: Any) -> None:
        import uvicorn

        self.sock = socket.socket(socket.AF_INET, socket.SOCK_STREAM)
        self.sock.bind(("127.0.0.1", 0))
        self.url = f"http://127.0.0.1:{self.sock.getsockname()[1]}"
        config = uvicorn.Config(app, log_level="warning", lifespan="off")
        self.server = uvicorn.Server(config)
        self.thread = threading.Thread(
            target=self.server.run, kwargs={"sockets": [self.sock]}, daemon=True
        )

    def __enter__(self) -> Server:
        self.thread.start()
        deadline = time.monotonic() + 20
        while not self.server.started:
            if time.monotonic() > deadline or not self.thread.is_alive():
                raise RuntimeError("uvicorn did not start")
            time.sleep(0.02)
        return self

    def __exit__(self, *_: object) -> None:
        self.server.should_exit = True
        self.thread.join(timeout=10)
        self.sock.close()


@pytest.fixture
def server(home: Path) -> Iterator[Server]:
    app = create_app(home, WebConfig())
    with Server(app) as running:
        yield running
    app.state.web.services.close()


@pytest.fixture(scope="module")
def browser() -> Iterator[Any]:
    from playwright.sync_api import sync_playwright

    with sync_playwright() as playwright:
        launched = playwright.chromium.launch(
            executable_path=str(CHROMIUM), headless=True, args=CHROMIUM_ARGS
        )
        yield launched
        launched.close()


@pytest.fixture
def phone(browser: Any) -> Iterator[Any]:
    """A fresh phone-sized browser context (its own cookies) and one page in it."""
    context = browser.new_context(viewport=PHONE, device_scale_factor=1)
    context.set_default_timeout(20_000)
    yield context.new_page()
    context.close()


def shot(page: Any, name: str) -> None:
    ARTIFACTS.mkdir(parents=True, exist_ok=True)
    page.screenshot(path=str(ARTIFACTS / f"{name}.png"), full_page=True)


def fits_the_screen(page: Any) -> bool:
    width: int = page.evaluate("document.documentElement.scrollWidth")
    return width <= PHONE["width"]


def sign_in(page: Any, base: str, name: str, start: str = "/plan") -> None:
    page.goto(base + start)
    assert "/login" in page.url
    page.fill("input[name=name]", name)
    page.fill("input[name=password]", PASSWORDS[name])
    page.click("button[type=submit]")
    page.wait_for_url(base + start)


def test_plan_feedback_approve_and_the_case_appears(
    server: Server, phone: Any, tmp_path: Path
) -> None:
    page, base = phone, server.url
    page.goto(base + "/history")
    assert "/login" in page.url
    shot(page, "01-sign-in")
    sign_in(page, base, "bob", "/history")
    page.goto(base + "/plan")
    photo = tmp_path / "kitchen.png"
    picture = draw_scene(scene_from_data(KITCHEN))  # the simulated household's renderer
    picture.save(photo)
    page.fill("input[name=task]", "give me something to drink")
    page.set_input_files("input[name=image]", str(photo))
    page.fill("textarea[name=scene_json]", json.dumps(KITCHEN))
    assert fits_the_screen(page)
    shot(page, "02-new-request")
    page.click("text=Plan it")
    page.wait_for_selector("[data-testid=steps]")
    assert "/dialogues/" in page.url and fits_the_screen(page)
    assert page.locator("[data-testid=verdict]").first.inner_text().startswith("✓")
    # the picture loads after the page does: wait for it (a broken image never completes)
    page.wait_for_function("() => document.querySelector('img.scene')?.naturalWidth > 0")
    assert page.locator("img.scene").evaluate("img => img.naturalWidth") == picture.width
    shot(page, "03-first-plan")

    page.fill("textarea[name=text]", "Bob only drinks sugar-free drinks.")
    page.click("text=Correct and re-plan")
    page.wait_for_selector("#latest h2:has-text('Plan 2')")
    latest = page.locator("#latest")
    assert "sugar-free cola" in latest.locator("[data-testid=steps]").inner_text()
    assert latest.locator("[data-testid=cues] .kind-preference").count() == 1
    assert "Bob only drinks sugar-free drinks." in page.content()
    shot(page, "04-after-feedback")

    page.click("text=Approve this plan")
    page.wait_for_selector("[data-testid=saved-case]")
    assert page.locator("[data-testid=status]").inner_text() == "approved"
    shot(page, "05-approved")
    page.click("nav >> text=History")
    cases = page.locator("[data-testid=case-list]")
    assert "give me something to drink" in cases.inner_text()
    assert fits_the_screen(page)
    shot(page, "06-history-with-case")

    page.click("nav >> text=Reminders")
    page.click("text=review and edit")
    page.select_option("select[name=kind]", "preference")
    page.fill("textarea[name=cue]", "Give Bob only sugar-free drinks.")
    page.click("text=Save")
    page.wait_for_selector("[data-testid=saved]")
    shot(page, "07-reminder-edited")
    page.goto(base + "/reminders")
    assert "Give Bob only sugar-free drinks." in page.content()


def test_refused_without_a_session_and_across_members(
    home: Path, server: Server, browser: Any
) -> None:
    theirs = stored_dialogue(home, "bob", task="bring me a cola")
    anonymous = browser.new_context(viewport=PHONE)
    page = anonymous.new_page()
    response = page.goto(f"{server.url}/dialogues/{theirs.id}")
    assert response is not None and "/login" in page.url
    assert "bring me a cola" not in page.content()
    api = page.goto(f"{server.url}/api/history")
    assert api is not None and api.status == 401
    anonymous.close()

    other = browser.new_context(viewport=PHONE)
    page = other.new_page()
    sign_in(page, server.url, "alice")
    response = page.goto(f"{server.url}/dialogues/{theirs.id}")
    assert response is not None and response.status == 404
    assert "bring me a cola" not in page.content() and "Not found" in page.content()
    shot(page, "08-other-members-dialogue")
    image = page.goto(f"{server.url}/dialogues/{theirs.id}/image")
    assert image is not None and image.status == 404
    other.close()
