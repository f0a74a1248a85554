from __future__ import annotations

from pathlib import Path

from rich.console import Console

from alignbot.dialogue.demo import run_demo


def test_demo_learns(tmp_path: Path) -> None:
    console = Console(record=True, width=120)
    tallies = run_demo(str(tmp_path), seed=0, tasks_per_member=2, console=console)
    text = console.export_text()
    assert "what the robot learned" in text
    assert {t.name for t in tallies} == {"alice", "bob", "carol"}
    assert sum(t.after for t in tallies) >= sum(t.before for t in tallies)
    assert (tmp_path / "demo" / "alignbot.db").exists()
