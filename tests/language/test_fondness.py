"""A fondness ("I like tea") is a soft wish: worded as one, and never a rule that refuses other
drinks; "only" stays a rule (probe 11d G14)."""

from __future__ import annotations

import json
from pathlib import Path

from typer.testing import CliRunner

from alignbot.cli.main import app

SCENE = str(Path(__file__).resolve().parents[2] / "examples" / "kitchen.json")


def _run(home: Path, *args: str):  # type: ignore[no-untyped-def]
    return CliRunner().invoke(app, ["--home", str(home), *args])


def test_a_fondness_is_a_soft_wish_that_refuses_nothing(tmp_path: Path) -> None:
    home = tmp_path / "home"
    said = json.loads(_run(home, "remind", "-u", "bob", "--yes", "--json", "I like cola").output)
    assert said["constraint"]["strength"] == "rather" and "would rather" in said["cue"]
    plan = _run(home, "plan", "-u", "bob", "--scene", SCENE, "--json", "-t", "bring me the water")
    assert json.loads(plan.output)["valid"] is True


def test_only_stays_a_rule(tmp_path: Path) -> None:
    home = tmp_path / "home"
    said = _run(home, "remind", "-u", "bob", "--yes", "--json", "Bob only drinks cola")
    reading = json.loads(said.output)
    assert reading["constraint"]["strength"] != "rather" and "only" in reading["cue"]
