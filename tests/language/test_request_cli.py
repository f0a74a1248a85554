"""The request reader through the CLI: an answer that says what it understood, and the
training command reproducing the committed head."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest
from typer.testing import CliRunner

from alignbot.cli.main import app
from alignbot.language.encoder import shared_encoder
from alignbot.language.intents import head_path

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
    with np.load(out) as fresh, np.load(head_path()) as committed:
        assert list(fresh["labels"]) == list(committed["labels"])
        # the encoder's numpy and torch backends differ in rounding (cosine >= 0.99999), so
        # the refit matches up to that, not bit for bit
        assert np.allclose(fresh["weights"], committed["weights"], atol=0.05)
