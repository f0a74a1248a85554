"""A cue model adds to a member's stored rules, never replaces them (issue 13, item 4)."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

from alignbot.dialogue.session import Assistant, AssistantConfig
from alignbot.memory.store import Store
from alignbot.types import Scene

from .fake_server import FakeServer, Reply

KITCHEN = Scene(**json.loads((Path(__file__).parents[2] / "examples" / "kitchen.json").read_text()))


def _drink(tmp_path: Path, cues: str, options: dict[str, Any]) -> tuple[set[str], list[str]]:
    with Store.open(tmp_path) as store:
        assistant = Assistant(store, AssistantConfig(cues=cues, backend_options=options))
        readings = assistant.remind_readings(
            "bob", "Bob never drinks cola, give him the clear bottle"
        )
        assistant.confirm(readings)
        result = assistant.plan("bob", "give me a drink", KITCHEN).result
    grabbed = {s.args[0] for s in result.plan if s.action == "grab"}
    return grabbed, [c.text.lower() for c in result.cues]


def test_a_forgetful_cue_model_cannot_drop_bobs_rule(
    tmp_path: Path, fake_server: FakeServer, fast: dict[str, Any]
) -> None:
    # the model's only cue is beside the point: it forgets that Bob gets the clear bottle
    fake_server.script(*[Reply.text("Cues:\n1. Use the blue bowl for fruit.")] * 4)
    grabbed, cues = _drink(tmp_path / "openai", "openai", {"cues": {**fast, "model": "m"}})
    assert fake_server.chat_requests, "the cue model was asked"
    assert any("blue bowl" in c for c in cues)  # the model's cue is kept, Bob's rule added
    assert any("clear bottle" in c for c in cues)
    assert grabbed == {"clear bottle"}
    # the no-cue ablation stays without cues (the benchmark's vanilla method)
    assert _drink(tmp_path / "none", "none", {})[1] == []
