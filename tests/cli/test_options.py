from __future__ import annotations

from alignbot.cli.common import backend_options


def test_cue_server_can_differ_from_the_planner_server() -> None:
    options = backend_options(
        "https://api.example/v1",
        "gpt-4o",
        None,
        "openai",
        "openai",
        cues_base_url="http://localhost:8000/v1",
        cues_model="household",
    )
    assert options["planner"] == {"base_url": "https://api.example/v1", "model": "gpt-4o"}
    assert options["cues"] == {"base_url": "http://localhost:8000/v1", "model": "household"}


def test_one_server_for_everything_by_default() -> None:
    options = backend_options("http://localhost:8000/v1", None, "adapter-dir", "llava", "symbolic")
    assert all(part["base_url"] == "http://localhost:8000/v1" for part in options.values())
    assert options["cues"]["adapter"] == "adapter-dir"
