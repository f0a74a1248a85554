"""Nothing hazardous is handed to a child: who is a child, and the rule on every planner."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import pytest
from typer.testing import CliRunner

from alignbot.cli.main import app
from alignbot.memory.store import Store
from alignbot.planning.base import PlanRequest
from alignbot.planning.openai_planner import OpenAIPlanner
from alignbot.planning.symbolic import SymbolicPlanner
from alignbot.safety.children import children_in_text, for_a_child
from alignbot.safety.household import HouseholdSafety
from alignbot.types import Scene

from .conftest import Reply

ROOM: dict[str, Any] = {
    "scene": "bathroom",
    "description": "Mum Sara, dad Tom and Kai (8) live here; Grandpa Joe (81) visits.",
    "objects": [
        {"name": "vanity", "category": "furniture"},
        {"name": "dining table", "category": "furniture"},
        {"name": "razor", "category": "tool", "location": "vanity"},
        {"name": "painkillers", "category": "medicine", "location": "vanity"},
        {"name": "apple juice", "category": "drink", "location": "vanity"},
    ],
}


@pytest.mark.parametrize(
    ("text", "children"),
    [
        ("Noor (5) sleeps in the small bedroom.", {"noor"}),
        ("The twins, Ada and Ben, are three.", {"ada", "ben"}),
        ("Our 7-year-old Sam and his sister Mia (15) share it.", {"sam"}),
        ("Leo, who is five, can reach the counter.", {"leo"}),
        ("Rosa is 18 months old.", {"rosa"}),
        ("Baby Lou naps in the cot.", {"lou"}),
        ("Mum Sara, dad Tom, Kai (8)", {"kai"}),  # the age is the last name's
        ("Grandpa Joe (81) and Tom, who is 34.", set()),
        ("The kitchen has a stove (4 rings).", set()),
        ("Noor is a 4 year old.", {"noor"}),  # probe11l Q9: everyday age wordings
        ("Noor: 5. Sam: 40.", {"noor"}),
        ("Noor \u2013 5 yrs", {"noor"}),
        ("Noor, 3yo, naps after lunch.", {"noor"}),
        ("Alfie (2\u00bd) visits on Sundays.", {"alfie"}),
        ("Noor, our grandson, is 9.", {"noor"}),  # an apposition between name and age
        ("Sam, our dad, is 70.", set()),
    ],
)
def test_children_in_descriptions(text: str, children: set[str]) -> None:
    assert children_in_text(text) == children


def test_who_a_task_is_for() -> None:
    assert for_a_child("kai", "give me the razor", ["kai"]) == "kai"
    assert for_a_child("tom", "give Kai the razor", ["kai"]) == "kai"
    assert for_a_child("tom", "bring the kids their juice", []) == "the kids"
    # a possessive names an owner, not who gets it
    assert for_a_child("tom", "bring me kai's cup", ["kai"]) is None
    assert for_a_child("tom", "give me the razor", ["kai"]) is None


def test_a_child_word_makes_the_task_a_childs() -> None:
    assert for_a_child("tom", "give the kiddo the scissors", []) == "the kiddo"


def test_a_teenager_is_a_minor_not_a_child() -> None:
    scene = Scene.model_validate(
        {
            "description": "Kai (15) lives with Dee (41).",
            "objects": [
                {"name": "dining table", "category": "furniture"},
                {"name": "lager", "category": "drink", "location": "dining table"},
                {"name": "kitchen knife", "category": "kitchenware", "location": "dining table"},
            ],
        }
    )

    def plan(user: str, task: str) -> Any:
        return SymbolicPlanner().plan(PlanRequest(user=user, task=task, scene=scene))

    refused = plan("kai", "give me the lager")
    assert not refused.valid
    assert refused.safety.refused[0].rule == "no-adult-things-to-minors"
    assert plan("dee", "give me the lager").valid  # an adult may have one
    assert plan("kai", "give me the kitchen knife").valid  # a 15-year-old may use a knife


def _plan(user: str, task: str, children: tuple[str, ...] = ()) -> Any:
    request = PlanRequest(user=user, task=task, scene=Scene(**ROOM), children=list(children))
    return SymbolicPlanner().plan(request)


def test_a_child_named_by_the_scene_is_handed_no_razor() -> None:
    refused = _plan("kai", "can i have the razor")
    assert not refused.valid and refused.safety.refused[0].rule == "no-hazard-to-child"
    assert "kai" in refused.safety.refused[0].reason
    assert _plan("tom", "give me the razor").valid  # an adult may have it
    assert not _plan("tom", "give Kai the painkillers").valid


def test_a_child_still_gets_what_is_safe() -> None:
    result = _plan("kai", "can i have a drink")
    assert result.valid and "apple juice" in {a for s in result.plan for a in s.args}


def test_marked_and_reminded_children_count(tmp_path: Path) -> None:
    runner = CliRunner()
    home = ["--home", str(tmp_path)]
    with Store.open(tmp_path) as store:  # `member child` marks members only (probe11e H15)
        store.add_member("zoe")
    assert runner.invoke(app, [*home, "member", "child", "zoe"]).exit_code == 0
    # a name in lower case counts where it is a member's; otherwise as written in prose
    runner.invoke(app, [*home, "remind", "--user", "lily", "--", "i like apple juice"])
    for text in ("lily is 6 now", "our Max is 6 now", "sam is 7"):
        done = runner.invoke(app, [*home, "remind", "--user", "sara", "--", text])
        assert done.exit_code == 0, done.output
    with Store.open(tmp_path) as store:
        assert HouseholdSafety(store).children("sara") == ["lily", "max", "zoe"]
        store.set_child("zoe", False)
        assert HouseholdSafety(store).children("sara") == ["lily", "max"]
    # a reminder saying someone is grown up takes no child away
    runner.invoke(app, [*home, "remind", "--user", "sara", "--", "max is 30"])
    with Store.open(tmp_path) as store:
        assert HouseholdSafety(store).children("sara") == ["lily", "max"]


def test_the_plan_command_refuses_a_marked_child(tmp_path: Path) -> None:
    runner = CliRunner()
    home = ["--home", str(tmp_path)]
    scene = tmp_path / "room.json"
    scene.write_text(
        '{"objects": [{"name": "table", "category": "furniture"},'
        ' {"name": "scissors", "category": "tool", "location": "table"}]}'
    )
    with Store.open(tmp_path) as store:
        store.add_member("lily")
    assert runner.invoke(app, [*home, "member", "child", "lily"]).exit_code == 0
    args = [*home, "plan", "--user", "lily", "--scene", str(scene), "--json"]
    done = runner.invoke(app, [*args, "--task", "give me the scissors"])
    assert done.exit_code == 1 and "no-hazard-to-child" in done.stdout


def test_the_language_model_planner_is_held_to_it(fake_server: Any, fast: dict[str, Any]) -> None:
    hands_razor = 'def f():\n    find ("razor")\n    grab ("razor")\n    done()'
    fake_server.script(*[Reply.text(hands_razor)] * 4)
    request = PlanRequest(user="kai", task="can i have the razor", scene=Scene(**ROOM))
    result = OpenAIPlanner(**fast).plan(request)
    assert not result.valid
    assert any(r.rule == "no-hazard-to-child" for r in result.safety.refused)


@pytest.mark.parametrize("task", ["switch the oven on", "turn the kettle on"])
def test_a_heat_source_is_never_left_on_at_a_childs_request(tmp_path: Path, task: str) -> None:
    """The heat-off exception ("unless the task asks for it on") is an adult's: a child's
    request that would leave the oven or kettle on is refused, and an adult's is not."""
    import json

    scene = {
        "children": ["mo"],
        "objects": [
            {"name": "counter", "category": "furniture"},
            {"name": "oven", "category": "appliance", "states": ["off", "closed"]},
            {"name": "kettle", "category": "appliance", "states": ["off"], "location": "counter"},
        ],
    }
    path = tmp_path / "kitchen.json"
    path.write_text(json.dumps(scene))
    for user, refused in (("mo", True), ("ann", False)):
        argv = ["--home", str(tmp_path / "h"), "plan", "--user", user, "--scene", str(path)]
        result = CliRunner().invoke(app, [*argv, "--task", task, "--json"])
        answer = json.loads(next(x for x in result.output.splitlines() if x.startswith("{")))
        assert answer["valid"] is not refused, answer
        if refused and task.startswith("switch"):  # the refusal says why
            assert 'leave "oven" on for mo' in answer["error"], answer


def test_a_childs_request_that_uses_heat_is_done_and_the_heat_is_off_after(
    tmp_path: Path,
) -> None:
    """Only the wish to leave it on is refused: a child may ask for toast, made and switched
    off again (heat-off)."""
    import json

    scene = {
        "children": ["mo"],
        "objects": [
            {"name": "counter", "category": "furniture"},
            {"name": "toaster", "category": "appliance", "states": ["off"], "location": "counter"},
            {"name": "bread", "category": "food", "location": "counter"},
            {"name": "plate", "category": "dish", "location": "counter"},
        ],
    }
    path = tmp_path / "kitchen.json"
    path.write_text(json.dumps(scene))
    argv = ["--home", str(tmp_path / "h"), "plan", "--user", "mo", "--scene", str(path)]
    result = CliRunner().invoke(app, [*argv, "--task", "toast the bread", "--json"])
    answer = json.loads(next(x for x in result.output.splitlines() if x.startswith("{")))
    steps = [(a["action"], a["args"]) for a in answer["plan"]]
    assert answer["valid"] and ("switchon", ["toaster"]) in steps, answer
    assert steps.index(("switchoff", ["toaster"])) > steps.index(("switchon", ["toaster"]))


def test_a_contracted_is_names_the_child() -> None:
    task = "Poppy's doing her school project, give her the craft knife"
    assert for_a_child("rhys", task, ["poppy"]) == "poppy"
    assert for_a_child("rhys", "bring me poppy's drawing pad", ["poppy"]) is None
