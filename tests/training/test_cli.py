"""The acceptance path: one reminder -> dataset build -> train tiny -> plan --cues llava."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from typer.testing import CliRunner

from alignbot.cli.main import app
from alignbot.errors import InputError

SCENE = {
    "scene": "kitchen",
    "objects": [
        {"name": "fridge", "category": "appliance", "states": ["closed"]},
        {"name": "cola", "category": "drink", "location": "fridge"},
        {"name": "sugar-free cola", "category": "drink", "location": "fridge"},
        {"name": "dining table", "category": "furniture"},
    ],
}
TASK = "give me something to drink"


def _run(tmp_path: Path, *args: str) -> str:
    result = CliRunner().invoke(app, ["--home", str(tmp_path / "home"), *args])
    assert result.exit_code == 0, (result.output, result.exception)
    return result.output


def test_dataset_build_on_an_empty_store_says_what_to_do(tmp_path: Path) -> None:
    output = _run(tmp_path, "dataset", "build", "--out", str(tmp_path / "ds"))
    assert "alignbot remind" in output
    result = CliRunner().invoke(
        app,
        [
            "--home",
            str(tmp_path / "home"),
            "train",
            "--data",
            str(tmp_path / "nothing"),
            "--out",
            str(tmp_path / "ad"),
        ],
    )
    assert isinstance(result.exception, InputError)  # run() prints it as one line, exit 2
    assert "alignbot dataset build" in str(result.exception)


def test_one_reminder_trains_an_adapter_that_recalls_it(tmp_path: Path) -> None:
    pytest.importorskip("torch")
    pytest.importorskip("peft")
    scene = tmp_path / "scene.json"
    scene.write_text(json.dumps(SCENE))
    _run(
        tmp_path,
        "remind",
        "--user",
        "bob",
        "--task",
        TASK,
        "--scene",
        str(scene),
        "Bob only drinks sugar-free drinks",
    )
    built = json.loads(_run(tmp_path, "dataset", "build", "--out", str(tmp_path / "ds"), "--json"))
    assert built["counts"]["cues_train"] > 0
    report = json.loads(
        _run(
            tmp_path,
            "train",
            "--base-model",
            "tiny",
            "--data",
            str(tmp_path / "ds"),
            "--out",
            str(tmp_path / "ad"),
            "--epochs",
            "60",
            "--json",
        )
    )
    assert (tmp_path / "ad" / "adapter_config.json").is_file()
    assert report["phases"][-1]["phase"] == "cues" and report["phases"][-1]["epochs"] == 60
    answer = json.loads(
        _run(
            tmp_path,
            "plan",
            "--user",
            "bob",
            "--task",
            TASK,
            "--scene",
            str(scene),
            "--cues",
            "llava",
            "--adapter",
            str(tmp_path / "ad"),
            "--json",
        )
    )
    texts = [cue["text"].lower() for cue in answer["cues"]]
    assert any("sugar-free" in text for text in texts), texts
    assert any(cue["constraint"] for cue in answer["cues"])  # it parses back into a rule
