"""A reminder said outside any task ("only sugar-free drinks for me") still trains the adapter."""

from __future__ import annotations

import json
from pathlib import Path

from alignbot.dialogue.session import Assistant
from alignbot.memory.store import Store
from alignbot.training.build import BuildConfig, build_datasets
from alignbot.training.dataset_dc import MAX_REQUESTS, requests_for


def test_task_less_reminder_gets_cue_rows_under_related_requests(tmp_path: Path) -> None:
    with Store.open(tmp_path / "home") as store:
        reminder = Assistant(store).remind("bob", "I'm diabetic, only sugar-free drinks for me")
        tasks = requests_for(store, reminder)
        assert 0 < len(tasks) <= MAX_REQUESTS
        assert all(
            "drink" in t or "cup" in t or "give" in t or "bring" in t or "pass" in t or "hand" in t
            for t in tasks
        )
        build_datasets(store, tmp_path / "ds", BuildConfig(render=False))
    rows = [
        json.loads(line) for line in (tmp_path / "ds" / "cues_train.jsonl").read_text().splitlines()
    ]
    assert rows and all("sugar-free" in json.dumps(row) for row in rows)
