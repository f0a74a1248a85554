"""The request reader through the CLI: an answer that says what it understood, and the
training command reproducing the committed head."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from typer.testing import CliRunner

from alignbot.cli.main import app
from alignbot.language.encoder import shared_encoder
from alignbot.language.intents import RequestHead, head_path, training_examples

pytestmark = pytest.mark.skipif(not shared_encoder().available, reason="no sentence encoder")
KITCHEN = Path(__file__).resolve().parents[2] / "examples" / "kitchen.json"


def test_plan_answer_says_what_was_understood(tmp_path: Path) -> None:
    result = CliRunner().invoke(
        app,
        [
            "--home",
            str(tmp_path),
            "plan",
            "--user",
            "sam",
            "--task",
            "bring me a beer",
            "--scene",
            str(KITCHEN),
            "--json",
        ],
    )
    answer = json.loads(result.stdout.strip().splitlines()[-1])
    assert not answer["plan"]
    assert "I understood: bring you" in answer["error"]
    assert "cola" in answer["error"]  # what it can bring instead


def test_train_requests_reproduces_the_committed_head(tmp_path: Path) -> None:
    out = tmp_path / "head.npz"
    result = CliRunner().invoke(app, ["language", "train-requests", "--out", str(out), "--json"])
    assert result.exit_code == 0, result.output
    report = json.loads(result.stdout)
    assert report["cv_accuracy"] > 0.75
    fresh, committed = RequestHead.load(out), RequestHead.load(head_path())
    assert fresh.labels == committed.labels
    # the encoder's numpy and torch backends differ in rounding (cosine >= 0.99999), so the
    # refit is the committed head up to that: it reads the requests the same way
    vectors = shared_encoder().encode([text.lower() for text, _ in training_examples()])
    same = [
        a.intent == b.intent
        for a, b in zip(fresh.predict(vectors), committed.predict(vectors), strict=True)
    ]
    assert sum(same) / len(same) > 0.98
