"""CLI processes and web workers writing to one data home at once lose nothing."""

from __future__ import annotations

import subprocess
import sys
import threading
from pathlib import Path

from fastapi.testclient import TestClient

from alignbot.memory.store import Store
from alignbot.web.app import create_app
from alignbot.web.config import WebConfig

from .helpers import add_members, api_login

SCENE = {
    "objects": [
        {"name": "counter"},
        {"name": "red apple", "location": "counter"},
        {"name": "blue bowl", "location": "counter"},
    ]
}
CLI_REMINDERS = 4
WEB_PLANS = 6


def _cli_remind(home: Path, index: int) -> subprocess.CompletedProcess[str]:
    command = [
        sys.executable,
        "-m",
        "alignbot.cli.main",
        "--home",
        str(home),
        "remind",
        "--yes",
        "--user",
        "bob",
        f"no cola for me, note {index}",
    ]
    return subprocess.run(command, capture_output=True, text=True, timeout=120, check=False)


def test_cli_and_web_writers_on_one_home(tmp_path: Path) -> None:
    home = tmp_path / "home"
    home.mkdir()
    add_members(home)
    app = create_app(home, WebConfig(workers=3))
    results: list[subprocess.CompletedProcess[str]] = []
    with TestClient(app) as client:
        headers = {"X-CSRF-Token": api_login(client, "alice")}
        writers = [
            threading.Thread(target=lambda i=i: results.append(_cli_remind(home, i)))
            for i in range(CLI_REMINDERS)
        ]
        for writer in writers:
            writer.start()
        answers = [
            client.post(
                "/api/plan",
                headers=headers,
                json={"task": "put the red apple in the blue bowl", "scene": SCENE},
            )
            for _ in range(WEB_PLANS)
        ]
        for writer in writers:
            writer.join(180)
    assert [a.status_code for a in answers] == [200] * WEB_PLANS
    assert all(r.returncode == 0 for r in results), [r.stderr for r in results]
    with Store.open(home) as store:
        assert store.integrity_check() == "ok"
        assert len(store.reminders("bob", include_shared=False, active_only=False)) >= CLI_REMINDERS
        assert len(store.dialogues("alice")) == WEB_PLANS
