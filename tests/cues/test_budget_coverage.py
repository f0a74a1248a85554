"""The cue budget never drops a placement or identity grounded in the scene (issue 9, item 7)."""

from __future__ import annotations

from alignbot.types import Scene, SceneObject


def test_cue_budget_keeps_placements_for_scene_objects() -> None:
    from alignbot.cues.base import CueRequest
    from alignbot.cues.memory import MemoryCueGenerator
    from alignbot.types import Constraint, Reminder

    scene = Scene(
        objects=[
            SceneObject(name="drawer", category="furniture", states=["closed"]),
            *[SceneObject(name=f"toy {i}", category="toys", location="floor") for i in range(6)],
        ]
    )
    avoid = [
        Reminder(
            id=f"a{i}",
            user="u",
            text=f"never use toy {i}",
            kind="preference",
            constraint=Constraint(type="avoid", subject=f"toy {i}"),
        )
        for i in range(6)
    ]
    place = [
        Reminder(
            id=f"p{i}",
            user="u",
            text=f"toy {i} goes in the drawer",
            kind="preference",
            constraint=Constraint(type="place", subject=f"toy {i}", obj="drawer"),
        )
        for i in range(6)
    ]
    generator = MemoryCueGenerator(max_cues=4, semantic=False)
    cues = generator.generate(
        CueRequest(user="u", task="tidy up the toys", scene=scene, reminders=avoid + place)
    )
    placed = {c.constraint.subject for c in cues if c.constraint and c.constraint.type == "place"}
    assert placed == {f"toy {i}" for i in range(6)}  # none dropped by the budget of 4
    assert all(c.constraint and c.constraint.type == "place" for c in cues)
