"""End to end against a real model server (``scripts/test-llm.sh`` starts llama.cpp's server with
a small GGUF model and sets ``ALIGNBOT_LLM_BASE_URL``): every path ends with a stored reading, a
plan or one clean line, never a traceback, and a weak model never breaks a member's stored rule.
Marked ``llm``: not in the default suite or CI."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

URL = os.environ.get("ALIGNBOT_LLM_BASE_URL", "")
MODEL = os.environ.get("ALIGNBOT_LLM_MODEL", "local")
ROOT = Path(__file__).resolve().parents[2]
KITCHEN = str(ROOT / "examples" / "kitchen.json")

pytestmark = [
    pytest.mark.llm,
    pytest.mark.timeout(1800),  # a CPU model writes a few tokens a second, for several rounds
    pytest.mark.skipif(not URL, reason="no model server: run scripts/test-llm.sh"),
]


def alignbot(home: Path, *args: str, stdin: str = "") -> subprocess.CompletedProcess[str]:
    result = subprocess.run(
        [sys.executable, "-m", "alignbot.cli.main", "--home", str(home), *args],
        input=stdin,
        capture_output=True,
        text=True,
        timeout=900,
        check=False,
    )
    assert "Traceback" not in result.stderr + result.stdout, result.stderr[-2000:]
    return result


def _one_line_failure(result: subprocess.CompletedProcess[str]) -> bool:
    lines = [line for line in result.stderr.splitlines() if line.startswith("alignbot: error:")]
    return result.returncode != 0 and len(lines) == 1


def test_remind_with_the_model_interpreter_stores_a_reading(tmp_path: Path) -> None:
    said = "I'm diabetic, only sugar-free drinks for me"
    args = ["remind", "--user", "bob", "--yes", "--json", "--interpreter", "openai"]
    result = alignbot(tmp_path, *args, "--base-url", URL, "--interpreter-model", MODEL, said)
    assert result.returncode == 0 or _one_line_failure(result), result.stderr
    if result.returncode == 0:
        answer = json.loads(result.stdout)
        assert answer["kind"] in {"preference", "correction", "context", "unknown"}
        assert answer["text"] == said  # kept whole, whatever the model made of it


def test_plan_with_the_model_planner_is_a_plan_or_one_line(tmp_path: Path) -> None:
    args = ["plan", "--user", "bob", "--task", "give me something to drink", "--scene", KITCHEN]
    result = alignbot(
        tmp_path, *args, "--planner", "openai", "--base-url", URL, "--model", MODEL, "--json"
    )
    assert result.returncode in (0, 1) or _one_line_failure(result), result.stderr
    if result.stdout.strip():
        answer = json.loads(result.stdout)
        assert not answer["valid"] or answer["plan"][-1]["action"] == "done"


def test_a_weak_cue_model_cannot_break_a_stored_rule(tmp_path: Path) -> None:
    assert (
        alignbot(tmp_path, "remind", "--user", "bob", "--yes", "never give me cola").returncode == 0
    )
    args = ["plan", "--user", "bob", "--task", "give me something to drink", "--scene", KITCHEN]
    result = alignbot(
        tmp_path, *args, "--cues", "openai", "--base-url", URL, "--model", MODEL, "--json"
    )
    assert result.returncode in (0, 1) or _one_line_failure(result), result.stderr
    if result.stdout.strip():
        answer = json.loads(result.stdout)
        handed = [
            s for s in answer["plan"] if s["action"] in ("grab", "puton") and "cola" in s["args"]
        ]
        assert not (answer["valid"] and handed), answer["plan"]


def test_chat_with_the_model_planner_ends_cleanly(tmp_path: Path) -> None:
    args = ["chat", "--user", "bob", "--task", "give me something to drink", "--scene", KITCHEN]
    result = alignbot(tmp_path, *args, "--planner", "openai", stdin="q\n")
    assert result.returncode in (0, 1) or _one_line_failure(result), result.stderr


def test_plan_with_a_photo_on_a_text_only_model_is_a_plan_or_one_line(tmp_path: Path) -> None:
    from PIL import Image

    photo = tmp_path / "kitchen.png"
    Image.new("RGB", (64, 48), "white").save(photo)
    args = ["plan", "--user", "bob", "--task", "give me something to drink", "--scene", KITCHEN]
    args += ["--image", str(photo), "--planner", "openai", "--base-url", URL, "--model", MODEL]
    result = alignbot(tmp_path, *args, "--json")
    assert result.returncode in (0, 1) or _one_line_failure(result), result.stderr
