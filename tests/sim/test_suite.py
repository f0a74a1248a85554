"""Suite files: the built-in one, round trips, custom suites, and clear errors for bad files."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import pytest
import yaml

from alignbot.errors import InputError
from alignbot.sim.suite import builtin_suite_path, load_suite, parse_suite, save_suite

from .handplans import plan_for


def _builtin() -> dict[str, Any]:
    data = yaml.safe_load(builtin_suite_path().read_text())
    assert isinstance(data, dict)
    return data


@pytest.mark.parametrize("suffix", [".yaml", ".json"])
def test_round_trip_keeps_members_tasks_and_scenarios(tmp_path: Path, suffix: str) -> None:
    original = load_suite()
    copy = load_suite(save_suite(original, tmp_path / f"suite{suffix}"))
    assert copy.dump() == original.dump()
    for task_id in ("givesalt", "sauteeCarrot"):
        assert [s.model_dump() for s in copy.scenarios("eval", task_id)] == [
            s.model_dump() for s in original.scenarios("eval", task_id)
        ]
    assert [r.id for r in copy.member("carol").profile.rules] == [
        r.id for r in original.member("carol").profile.rules
    ]


def test_a_custom_suite_with_its_own_object_room_and_member(tmp_path: Path) -> None:
    text = """
name: garage
generation: {seed: 3, eval_per_task: 2, train_per_task: 4}
objects:
  - {name: red hammer, category: household, attributes: {color: red, shape: long, kind: tool}}
scenes:
  - name: garage
    fixtures:
      - {name: workbench, style: table, box: [40, 300, 360, 14], area: [50, 250, 340, 50]}
      - {name: tool drawer, style: drawer, box: [60, 330, 100, 30], states: [closed]}
tasks:
  - id: storeTools
    scene: garage
    family: tidying up
    texts: [put the tools away]
    goal:
      - {predicate: at, target: {text: tool, quantifier: all, movable: true}, place: tool drawer}
    uses: [workbench]
    targets:
      - {pick: [red hammer], at: [workbench]}
    distractors:
      - {pick: [tv remote, red book], count: [1, 2], at: [workbench]}
    fixtures:
      tool drawer: {closed: 1, open: 1}
members:
  - name: dan
    rules:
      - id: dan-close
        kind: correction
        constraint: {type: require_at_end, action: close, subject: drawer}
        phrasings: ["Close the drawer, please."]
"""
    path = tmp_path / "garage.yaml"
    path.write_text(text)
    suite = load_suite(path)
    scenarios = suite.scenarios("eval")
    assert len(scenarios) == 2 and len(suite.scenarios("train")) == 4
    scenario = scenarios[0]
    assert scenario.scene.object("red hammer") is not None
    plan = [
        {"action": "find", "args": ["red hammer"]},
        {"action": "grab", "args": ["red hammer"]},
        {"action": "find", "args": ["tool drawer"]},
    ]
    from alignbot.domain.program import actions_from_json

    steps = actions_from_json(plan)  # type: ignore[arg-type]
    if "closed" in scenario.scene.object("tool drawer").states:  # type: ignore[union-attr]
        steps += actions_from_json([{"action": "open", "args": ["tool drawer"]}])
    steps += actions_from_json(
        [
            {"action": "putin", "args": ["red hammer", "tool drawer"]},
            {"action": "close", "args": ["tool drawer"]},
            {"action": "done", "args": []},
        ]
    )
    assert suite.member("dan").review(scenario, steps).accepted
    suite.render(scenario, tmp_path / "garage.png")
    assert (tmp_path / "garage.png").stat().st_size > 1000


def _broken(change: Any) -> dict[str, Any]:
    data = _builtin()
    change(data)
    return data


@pytest.mark.parametrize(
    "change,message",
    [
        (lambda d: d["tasks"][2].pop("goal"), "tasks[2] (cutCarrot): missing key 'goal'"),
        (lambda d: d.pop("members"), "missing key 'members'"),
        (
            lambda d: d["members"][0]["rules"][3].update(scope=["cookDinner"]),
            "unknown task 'cookDinner' in scope",
        ),
        (
            lambda d: d["members"][1]["rules"][0]["constraint"].update(type="prefers"),
            "members[1] (bob).rules[0] (bob-appliances-off).constraint.type",
        ),
        (
            lambda d: d["members"][1]["rules"][0]["constraint"].update(action="unplug"),
            "'unplug' is not an action",
        ),
        (lambda d: d["tasks"][0].update(scene="garden"), "unknown scene 'garden'"),
        (
            lambda d: d["tasks"][0]["targets"][0].update(pick=["blue apple"]),
            "unknown catalogue object 'blue apple'",
        ),
        (lambda d: d["tasks"][0]["targets"][0].update(at={"attic": 1}), "unknown place(s)"),
        (lambda d: d["tasks"][0]["fixtures"].update(oven={"on": 1}), "'oven' is not a fixture"),
        (lambda d: d["tasks"].append(dict(d["tasks"][0])), "duplicate task id 'appleInFridge'"),
        (
            lambda d: d["members"][0]["rules"].append(dict(d["members"][0]["rules"][0])),
            "duplicate rule id",
        ),
        (
            lambda d: d["tasks"][0]["goal"][0].update(predicate="inside"),
            "tasks[0] (appleInFridge).goal[0].predicate",
        ),
        (lambda d: d["tasks"][0]["targets"][0].update(count=[3, 1]), "count must be"),
        (lambda d: d.update(colour="blue"), "colour"),
    ],
)
def test_bad_suite_files_say_what_to_fix(change: Any, message: str) -> None:
    with pytest.raises(InputError) as caught:
        parse_suite(_broken(change), "bad.yaml")
    text = str(caught.value)
    assert message in text and text.startswith("suite file bad.yaml")
    assert "\n" not in text


def test_unreadable_or_malformed_files(tmp_path: Path) -> None:
    with pytest.raises(InputError, match=r"suite file .* does not exist"):
        load_suite(tmp_path / "missing.yaml")
    bad = tmp_path / "bad.yaml"
    bad.write_text("tasks: [unclosed\n")
    with pytest.raises(InputError, match="not valid YAML"):
        load_suite(bad)
    listed = tmp_path / "list.yaml"
    listed.write_text("- just a list\n")
    with pytest.raises(InputError, match="expected a mapping"):
        load_suite(listed)


def test_unknown_task_and_member_names(tmp_path: Path) -> None:
    suite = load_suite()
    with pytest.raises(InputError, match="unknown task 'flyKite'"):
        suite.scenarios("eval", "flyKite")
    with pytest.raises(InputError, match="unknown member 'dave'; choose one of: alice, bob, carol"):
        suite.member("dave")
    scenario = suite.scenario("heatPot", "eval", 1)
    assert suite.member("carol").review(scenario, plan_for(scenario)).accepted


@pytest.mark.parametrize(
    ("change", "match"),
    [
        ({"generation": {"eval_per_task": 1_000_000_000}}, "allowed range is 1 to 1000"),
        ({"generation": {"train_per_task": 200_000}}, "allowed range is 0 to 10000"),
        ({"generation": {"train_per_task": -1}}, "allowed range is 0 to 10000"),
        ({"generation": {"seed": 10**40}}, "out of range"),
    ],
)
def test_generation_counts_are_bounded(change: dict[str, Any], match: str) -> None:
    data = {**_builtin(), **change}
    with pytest.raises(InputError, match=match) as error:
        parse_suite(data, "s.yaml")
    assert "\n" not in str(error.value) and "generation." in str(error.value)


@pytest.mark.parametrize(
    ("count", "match"),
    [
        ([100_000, 200_000], "<= 100, got \\[100000, 200000\\]"),
        ([-5, -1], "<= 100"),
        ([3, 2], "<= 100"),
    ],
)
def test_group_counts_are_bounded(count: list[int], match: str) -> None:
    data = _builtin()
    data["tasks"][0]["targets"][0]["count"] = count
    with pytest.raises(InputError, match=match) as error:
        parse_suite(data, "s.yaml")
    assert "Value error" not in str(error.value)


def test_a_task_whose_scenes_could_overflow_the_scene_limit_is_refused() -> None:
    data = _builtin()
    data["tasks"][0]["distractors"] = [
        {"pick": ["red mug"], "count": 100, "at": ["counter"]} for _ in range(6)
    ]
    with pytest.raises(InputError, match="at most 500: lower the counts"):
        parse_suite(data, "s.yaml")


def test_the_built_in_and_dev_suites_are_within_the_bounds() -> None:
    load_suite()
    dev3 = Path(__file__).parents[2] / "benchmarks" / "dev3" / "household3.yaml"
    if dev3.exists():
        load_suite(dev3)
