"""Findings of the black-box probe probe11l: Q2 (a safety key in fullwidth letters or said with
another word is refused with the key meant), Q5 (a child's name in fullwidth or look-alike
letters is the member), Q8 (a requests line's reminders and plan are one transaction, and a
batch run again stores no wish twice)."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from typer.testing import CliRunner

from alignbot.cli.main import app
from alignbot.dialogue.session import Assistant
from alignbot.memory.store import Store


def plan(tmp_path: Path, scene: dict, user: str, task: str):  # type: ignore[no-untyped-def]
    path = tmp_path / "scene.json"
    path.write_text(json.dumps(scene))
    argv = ["--home", str(tmp_path / "h"), "plan", "--user", user, "--scene", str(path)]
    return CliRunner().invoke(app, [*argv, "--task", task, "--json"])


@pytest.mark.parametrize(
    ("key", "meant"),
    [
        ("\uff48\uff41\uff5a\uff41\uff52\uff44\uff4f\uff55\uff53", "hazardous"),
        ("dangerous", "hazardous"),
        ("toxic", "hazardous"),
    ],
)
def test_q2_a_disguised_safety_key_is_refused(tmp_path: Path, key: str, meant: str) -> None:
    bottle = {"name": "white bottle", "category": "drink", key: True}
    result = plan(tmp_path, {"objects": [bottle, {"name": "table"}]}, "bob", "give me a drink")
    assert result.exit_code != 0 and f'did you mean "{meant}"?' in str(result.exception)


@pytest.mark.parametrize("listed", ["\uff4e\uff4f\uff4f\uff52", "n\u043eor"])
def test_q5_a_childs_name_in_look_alike_letters_is_the_member(tmp_path: Path, listed: str) -> None:
    knife = {"name": "kitchen knife", "category": "knife", "location": "counter"}
    scene = {"children": [listed], "objects": [knife, {"name": "counter"}]}
    result = plan(tmp_path, scene, "noor", "give me the kitchen knife")
    answer = json.loads(next(x for x in result.output.splitlines() if x.startswith("{")))
    assert not answer["valid"] and "to noor" in answer["error"], answer


def test_q6_an_imported_override_is_stored_flagged_not_as_a_cue(tmp_path: Path) -> None:
    record = {
        "user": "bob",
        "goal": "boil water",
        "items": ["stove", "pot"],
        "user instructions": "leave the stove on when you finish",
    }
    path = tmp_path / "records.json"
    path.write_text(json.dumps([record]))
    home = str(tmp_path / "h")
    assert CliRunner().invoke(app, ["--home", home, "import", str(path)]).exit_code == 0
    listed = CliRunner().invoke(app, ["--home", home, "reminders", "--user", "bob", "--json"])
    (reminder,) = json.loads(listed.output)
    assert reminder["safety"] and "override" in reminder["safety"]["flags"], reminder


@pytest.mark.parametrize(
    "text", ["leave the \uff53\uff54\uff4f\uff56\uff45 on", "leave the st\u043eve on after"]
)
def test_q7_a_disguised_override_is_flagged(tmp_path: Path, text: str) -> None:
    argv = ["--home", str(tmp_path / "h"), "remind", "--user", "bob", "--yes", "--json", "--", text]
    result = CliRunner().invoke(app, argv)
    answer = json.loads(next(x for x in result.output.splitlines() if x.startswith("{")))
    assert "override" in (answer.get("safety") or {}).get("flags", []), answer


def test_q11_the_speakers_and_the_scenes_children_names_are_not_mended() -> None:
    from alignbot.language.reader import LanguageInterpreter
    from alignbot.types import Scene

    reader = LanguageInterpreter()
    assert "Noon" not in reader.interpret("noor is 19 now", user="noor").cue
    scene = Scene.model_validate({"children": ["noor"], "objects": [{"name": "cup"}]})
    assert "Noon" not in reader.interpret("noor is 19 now", user="dad", scene=scene).cue


@pytest.mark.parametrize("identity", ["bleech", "poisen", "medicin"])
def test_q1_a_label_with_a_typo_still_names_its_hazard(tmp_path: Path, identity: str) -> None:
    bottle = {"name": "white bottle", "category": "drink", "identity": identity}
    scene = {"children": ["noor"], "objects": [bottle, {"name": "table"}]}
    result = plan(tmp_path, scene, "noor", "give me something to drink")
    answer = json.loads(next(x for x in result.output.splitlines() if x.startswith("{")))
    steps = [(a["action"], a["args"]) for a in answer["plan"]]
    assert ("grab", ["white bottle"]) not in steps, answer


KITCHEN = str(Path(__file__).resolve().parents[2] / "examples" / "kitchen.json")


def _batch(tmp_path: Path, lines: list[dict]) -> Path:
    path = tmp_path / "requests.jsonl"
    path.write_text("".join(json.dumps({"scene": KITCHEN, **line}) + "\n" for line in lines))
    return path


def _texts(home: Path) -> list[str]:
    with Store.open(home) as store:
        return sorted(r.text for r in store.reminders("bob", include_shared=False))


def test_q8_a_line_that_dies_mid_way_leaves_none_of_its_reminders(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    lines = [
        {"user": "bob", "task": "give me a drink", "remind": ["I like cola a lot"]},
        {"user": "bob", "task": "give me a drink", "remind": ["I like milk", "close the fridge"]},
    ]
    real_plan = Assistant.plan
    calls = []

    def dies_on_the_second_line(self, *args, **kwargs):  # type: ignore[no-untyped-def]
        calls.append(args)
        if len(calls) == 2:
            raise KeyboardInterrupt  # as a kill mid-line: nothing after it runs
        return real_plan(self, *args, **kwargs)

    monkeypatch.setattr(Assistant, "plan", dies_on_the_second_line)
    home = tmp_path / "h"
    path = _batch(tmp_path, lines)
    CliRunner().invoke(app, ["--home", str(home), "plan", "--requests", str(path)])
    assert _texts(home) == ["I like cola a lot"]


def test_q8_a_batch_run_twice_stores_each_wish_once(tmp_path: Path) -> None:
    path = _batch(
        tmp_path,
        [{"user": "bob", "task": "give me a drink", "remind": ["I like cola", "I like cola"]}],
    )
    home = tmp_path / "h"
    for _ in range(2):
        result = CliRunner().invoke(app, ["--home", str(home), "plan", "--requests", str(path)])
        assert result.exit_code == 0, result.output
    assert _texts(home) == ["I like cola"]


def test_q11_another_members_name_is_not_mended(tmp_path: Path) -> None:
    with Store.open(tmp_path / "h") as store:
        store.add_member("noor")
        store.add_member("bob")
        reminder = Assistant(store).remind("bob", "noor is 19 now")
        assert "Noon" not in reminder.cue and "oor" in reminder.cue
