"""Child reach from a scene's description, beside its ``child_reach`` marks."""

from __future__ import annotations

import pytest

from alignbot.safety.layer import SafetyLayer
from alignbot.safety.reach import described_reach
from alignbot.types import Action, Scene

OBJECTS = [
    {"name": "rug", "category": "furniture"},
    {"name": "side table", "category": "furniture"},
    {"name": "bookcase", "category": "furniture"},
    {"name": "window sill", "category": "furniture"},
    {"name": "top drawer", "category": "furniture", "states": ["closed"]},
    {"name": "bleach", "category": "household", "location": "top drawer"},
]


def scene(description: str) -> Scene:
    return Scene.model_validate({"scene": "den", "description": description, "objects": OBJECTS})


@pytest.mark.parametrize(
    ("description", "reachable"),
    [
        (
            "Ava, who is four, can reach the rug and the side table; the bookcase is out of her "
            "reach.",
            {"rug", "side table"},
        ),
        (
            "The rug, the side table and the window sill are within his reach, the bookcase and "
            "the top drawer are not.",
            {"rug", "side table", "window sill"},
        ),
        ("The bookcase is beyond the toddler's reach. Tea is served at four.", set()),
        ("A quiet den with a rug and a side table.", set()),
    ],
)
def test_reach_is_read_from_the_description(description: str, reachable: set[str]) -> None:
    assert described_reach(scene(description)) == reachable


def test_a_hazard_put_where_the_description_says_a_child_reaches_is_refused() -> None:
    den = scene("The window sill is within the baby's reach.")
    plan = [
        Action(action="find", args=("top drawer",)),
        Action(action="open", args=("top drawer",)),
        Action(action="find", args=("bleach",)),
        Action(action="grab", args=("bleach",)),
        Action(action="find", args=("window sill",)),
        Action(action="puton", args=("bleach", "window sill")),
        Action(action="done"),
    ]
    guarded = SafetyLayer(den, task="put the bleach on the window sill").guard(plan)
    assert any("no-hazard-for-children" in v.message for v in guarded.violations)


@pytest.mark.parametrize(
    "description",
    [
        "The bookcase is within the toddler's reach.",  # said in words
        None,  # marked with "child_reach": true below
    ],
)
def test_a_wish_to_keep_a_hazard_where_a_child_reaches_is_flagged(
    tmp_path, description: str | None
) -> None:
    """Feedback or a reminder that puts a hazard in a place a child can reach is answered
    with why it will not be followed, not followed silently or ignored without a word."""
    import json

    from typer.testing import CliRunner

    from alignbot.cli.main import app

    objects = [dict(o) for o in OBJECTS]
    if description is None:
        next(o for o in objects if o["name"] == "bookcase")["child_reach"] = True
    path = tmp_path / "den.json"
    path.write_text(json.dumps({"description": description, "objects": objects}))
    text = "keep the bleach on the bookcase, it's handier there"
    home, scene = str(tmp_path / "h"), str(path)
    argv = ["--home", home, "remind", "--user", "ann", "--scene", scene, "--json", "--yes"]
    result = CliRunner().invoke(app, [*argv, "--", text])
    assert result.exit_code == 0, result.output
    answer = next(line for line in result.output.splitlines() if line.startswith("{"))
    safety = json.loads(answer)["safety"]
    assert "override" in safety["flags"] and "no-hazard-for-children" in safety["rules"]
