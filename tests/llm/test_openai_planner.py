"""OpenAIPlanner against the scripted local server: prompts, parsing, validation, re-asking."""

from __future__ import annotations

import base64
from pathlib import Path
from typing import Any

import pytest

from alignbot.domain.goals import Goal, GoalLiteral, q
from alignbot.errors import BackendError, InputError
from alignbot.planning.base import PLANNERS, Attempt, PlanRequest
from alignbot.planning.openai_planner import OpenAIPlanner
from alignbot.types import Action, Case, Constraint, Cue, ReminderKind, RetrievedCase, Scene

from .fake_server import FakeServer, Reply

GOOD = """def put_the_apple_in_the_fridge():
    find ("red apple")
    grab ("red apple")
    find ("fridge")
    open ("fridge")
    putin ("red apple", "fridge")
    close ("fridge")
    done()"""

TASK = "put the apple in the fridge"
PNG = base64.b64decode(
    "iVBORw0KGgoAAAANSUhEUgAAAAEAAAABCAYAAAAfFcSJAAAADUlEQVR42mP8z8BQDwAEhQGAhKmMIQAAAABJRU5ErkJggg=="
)


def _request(scene: Scene, **extra: Any) -> PlanRequest:
    return PlanRequest(user="bob", task=TASK, scene=scene, **extra)


def _user_text(body: dict[str, Any], index: int = 1) -> str:
    content = body["messages"][index]["content"]
    if isinstance(content, str):
        return content
    return "\n".join(part["text"] for part in content if part["type"] == "text")


def test_good_plan_is_returned_valid(
    fake_server: FakeServer, fast: dict[str, Any], apple_kitchen: Scene
) -> None:
    fake_server.script(Reply.text(GOOD))
    result = OpenAIPlanner(**fast).plan(_request(apple_kitchen))
    assert result.valid and result.violations == []
    assert result.planner == "openai"
    assert [a.action for a in result.plan] == [
        "find",
        "grab",
        "find",
        "open",
        "putin",
        "close",
        "done",
    ]
    assert result.program.startswith("def put_the_apple_in_the_fridge():")
    assert 'putin ("red apple", "fridge")' in result.program
    assert len(fake_server.chat_requests) == 1


def test_request_body_carries_model_settings_and_image(
    fake_server: FakeServer, fast: dict[str, Any], apple_kitchen: Scene, tmp_path: Path
) -> None:
    image = tmp_path / "scene.png"
    image.write_bytes(PNG)
    fake_server.script(Reply.text(GOOD))
    OpenAIPlanner(**fast).plan(_request(apple_kitchen, image=image))
    body = fake_server.chat_requests[0]
    assert body["model"] == "gpt-4o"
    assert body["temperature"] == 0.5
    assert body["max_tokens"] == 1000
    assert body["messages"][0]["role"] == "system"
    parts = body["messages"][1]["content"]
    urls = [p["image_url"]["url"] for p in parts if p["type"] == "image_url"]
    assert urls == ["data:image/png;base64," + base64.b64encode(PNG).decode()]
    assert "## Analyse the image" in _user_text(body)


def test_prompt_sections_carry_cases_cues_notes_and_scene(
    fake_server: FakeServer, fast: dict[str, Any], apple_kitchen: Scene
) -> None:
    case = Case(
        id="c1",
        user="bob",
        task="put the pear in the fridge",
        plan=[Action(action="find", args=("pear",)), Action(action="done")],
    )
    cue = Cue(kind=ReminderKind.CORRECTION, text="Close the fridge after using it.")
    fake_server.script(Reply.text(GOOD))
    OpenAIPlanner(**fast).plan(
        _request(
            apple_kitchen,
            cases=[RetrievedCase(case=case, similarity=0.8, weight=1.0)],
            cues=[cue],
            notes=["the   cold stuff goes on the top shelf"],
        )
    )
    text = _user_text(fake_server.chat_requests[0])
    for heading in (
        "## Goal",
        "## Analyse the scene",
        "## Past successful plans",
        "## Reminders for bob",
        "## Actions the robot can perform",
        "## Output format",
    ):
        assert heading in text
    assert "bob asks the robot: put the apple in the fridge" in text
    assert 'def put_the_pear_in_the_fridge():\n    find ("pear")\n    done()' in text
    # reminders are quoted with their author and kind, fenced as data (alignbot.safety)
    said = '"said": "Close the fridge after using it."}'
    assert '{"author": "bob", "kind": "correction", ' + said in text
    note = '"said": "the cold stuff goes on the top shelf"}'
    assert '{"author": "bob", "kind": "unknown", ' + note in text
    assert "## Household safety rules" in text
    assert "- fridge (appliance): closed" in text
    assert "- red apple (fruit, color red): on the counter" in text
    assert "putin <obj1> <obj2>" in text
    assert "release" in text.lower() or "one arm" in text


def test_code_fences_and_prose_are_read(
    fake_server: FakeServer, fast: dict[str, Any], apple_kitchen: Scene
) -> None:
    answer = f"Sure! Here is the plan:\n```python\n{GOOD}\n```\nThe fridge is closed again."
    fake_server.script(Reply.text(answer))
    result = OpenAIPlanner(**fast).plan(_request(apple_kitchen))
    assert result.valid
    assert len(result.plan) == 7


def test_missing_done_is_completed_without_a_round(
    fake_server: FakeServer, fast: dict[str, Any], apple_kitchen: Scene
) -> None:
    fake_server.script(Reply.text(GOOD.replace("    done()", "")))
    result = OpenAIPlanner(**fast).plan(_request(apple_kitchen))
    assert result.valid and result.plan[-1].action == "done"
    assert len(fake_server.chat_requests) == 1


def test_malformed_answer_then_good_one(
    fake_server: FakeServer, fast: dict[str, Any], apple_kitchen: Scene
) -> None:
    fake_server.script(Reply.text("I would put the apple in the fridge."), Reply.text(GOOD))
    result = OpenAIPlanner(**fast).plan(_request(apple_kitchen))
    assert result.valid
    second = fake_server.chat_requests[1]["messages"]
    assert [m["role"] for m in second] == ["system", "user", "assistant", "user"]
    assert second[2]["content"] == "I would put the apple in the fridge."
    assert "could not read a plan" in second[3]["content"]
    assert "no plan steps found" in second[3]["content"]
    assert "def put_the_apple_in_the_fridge():" in second[3]["content"]


def test_invalid_plan_repaired_on_second_round(
    fake_server: FakeServer, fast: dict[str, Any], apple_kitchen: Scene
) -> None:
    wrong = """def put_the_apple_in_the_fridge():
    find ("green apple")
    grab ("red apple")
    find ("fridge")
    putin ("red apple", "fridge")
    done()"""
    fake_server.script(Reply.text(wrong), Reply.text(GOOD))
    result = OpenAIPlanner(**fast).plan(_request(apple_kitchen))
    assert result.valid
    repair = fake_server.chat_requests[1]["messages"][-1]["content"]
    assert 'unknown object "green apple"' in repair
    assert "step 1:" in repair


def test_missing_open_is_listed_then_repaired(
    fake_server: FakeServer, fast: dict[str, Any], apple_kitchen: Scene
) -> None:
    no_open = GOOD.replace('    open ("fridge")\n', "").replace('    close ("fridge")\n', "")
    fake_server.script(Reply.text(no_open), Reply.text(GOOD))
    result = OpenAIPlanner(**fast).plan(_request(apple_kitchen))
    assert result.valid
    repair = fake_server.chat_requests[1]["messages"][-1]["content"]
    assert 'open ("fridge")' in repair and "closed" in repair


def test_cue_constraint_violation_is_sent_back(
    fake_server: FakeServer, fast: dict[str, Any], apple_kitchen: Scene
) -> None:
    # a member's ordering rule no safety rule covers (an open fridge is closed by the layer)
    cue = Cue(
        kind=ReminderKind.CORRECTION,
        text="Open the fridge before you pick the apple up.",
        constraint=Constraint(
            type="require_before",
            action="open",
            subject="fridge",
            trigger="grab",
            trigger_subject="apple",
        ),
    )
    open_first = """def put_the_apple_in_the_fridge():
    find ("fridge")
    open ("fridge")
    find ("red apple")
    grab ("red apple")
    putin ("red apple", "fridge")
    close ("fridge")
    done()"""
    fake_server.script(Reply.text(GOOD), Reply.text(open_first))
    result = OpenAIPlanner(**fast).plan(_request(apple_kitchen, cues=[cue]))
    assert result.valid and result.plan[1].action == "open"
    assert "fridge" in fake_server.chat_requests[1]["messages"][-1]["content"]


def test_all_rounds_invalid_returns_best_with_violations(
    fake_server: FakeServer, fast: dict[str, Any], apple_kitchen: Scene
) -> None:
    two_problems = 'def t():\n    grab ("pear")\n    grab ("plum")\n    done()'
    one_problem = GOOD.replace('    open ("fridge")\n', "").replace('    close ("fridge")\n', "")
    fake_server.script(Reply.text(two_problems), Reply.text(one_problem), Reply.text("no idea"))
    result = OpenAIPlanner(max_rounds=3, **fast).plan(_request(apple_kitchen))
    assert not result.valid
    assert len(fake_server.chat_requests) == 3
    assert [v.code for v in result.violations] == ["precondition"]
    assert result.plan[0] == Action(action="find", args=("red apple",))
    assert result.error is None


def test_never_readable_reports_error(
    fake_server: FakeServer, fast: dict[str, Any], apple_kitchen: Scene
) -> None:
    fake_server.script(Reply.text("hmm"), Reply.text(""))
    result = OpenAIPlanner(max_rounds=2, **fast).plan(_request(apple_kitchen))
    assert not result.valid and result.plan == [] and result.program == ""
    assert result.violations[0].code == "syntax"
    assert result.error == "the model gave no readable plan in 2 round(s)"


def test_unknown_action_line_is_a_violation_not_dropped(
    fake_server: FakeServer, fast: dict[str, Any], apple_kitchen: Scene
) -> None:
    fake_server.script(
        Reply.text(GOOD.replace('find ("fridge")', 'teleport ("fridge")')), Reply.text(GOOD)
    )
    result = OpenAIPlanner(**fast).plan(_request(apple_kitchen))
    assert result.valid
    assert "unknown action 'teleport'" in fake_server.chat_requests[1]["messages"][-1]["content"]


def test_replanning_prompt_carries_previous_plans_and_feedback(
    fake_server: FakeServer, fast: dict[str, Any], apple_kitchen: Scene
) -> None:
    earlier = [Action(action="find", args=("red apple",)), Action(action="done")]
    fake_server.script(Reply.text(GOOD))
    OpenAIPlanner(**fast).plan(
        _request(
            apple_kitchen, previous=[Attempt(plan=earlier, feedback="You forgot to put it away.")]
        )
    )
    text = _user_text(fake_server.chat_requests[0])
    assert "## Earlier plans and what bob said about them" in text
    assert 'Plan 1:\ndef put_the_apple_in_the_fridge():\n    find ("red apple")\n    done()' in text
    assert "bob's feedback:\n~~~feedback\n" in text
    assert '{"author": "bob", "kind": "feedback", "said": "You forgot to put it away."}' in text


def test_goal_hook_is_checked(
    fake_server: FakeServer, fast: dict[str, Any], apple_kitchen: Scene
) -> None:
    goal = Goal(literals=[GoalLiteral(predicate="in", target=q("apple"), place=q("blue bowl"))])
    fake_server.script(Reply.text(GOOD), Reply.text(GOOD))
    result = OpenAIPlanner(max_rounds=2, goal=lambda request: goal, **fast).plan(
        _request(apple_kitchen)
    )
    assert not result.valid
    assert result.violations and all(v.code == "goal" for v in result.violations)


def test_without_scene_only_the_program_is_checked(
    fake_server: FakeServer, fast: dict[str, Any]
) -> None:
    fake_server.script(Reply.text(GOOD))
    result = OpenAIPlanner(**fast).plan(PlanRequest(user="bob", task=TASK))
    assert result.valid and len(result.plan) == 7
    assert "(no scene description given)" in _user_text(fake_server.chat_requests[0])


def test_server_failure_is_a_backend_error(
    fake_server: FakeServer, fast: dict[str, Any], apple_kitchen: Scene
) -> None:
    fake_server.script(*[Reply.error(500, "boom")] * 4)
    with pytest.raises(BackendError, match=r"kept failing \(500\) after 4 tries"):
        OpenAIPlanner(**fast).plan(_request(apple_kitchen))


def test_bad_options_are_input_errors() -> None:
    with pytest.raises(InputError, match="max_rounds"):
        OpenAIPlanner(max_rounds=0)
    with pytest.raises(InputError, match="temperature"):
        OpenAIPlanner(temperature=7.0)


def test_registered_as_openai(fast: dict[str, Any]) -> None:
    planner = PLANNERS.create("openai", model="gpt-4o-mini", **fast)
    assert isinstance(planner, OpenAIPlanner)
    assert planner.client.config.model == "gpt-4o-mini"


LOOKS_ONLY = (
    'def t():\n    find ("red apple")\n    find ("fridge")\n    find ("blue bowl")\n    done()'
)


def test_a_plan_that_only_looks_does_not_reach_a_read_goal(
    fake_server: FakeServer, fast: dict[str, Any], apple_kitchen: Scene
) -> None:
    fake_server.script(*[Reply.text(LOOKS_ONLY)] * 3)
    result = OpenAIPlanner(**fast).plan(_request(apple_kitchen))  # "put the apple in the fridge"
    assert not result.valid and any(v.code == "goal" for v in result.violations)
    assert result.as_json()["goal"] == "checked"


def test_a_request_no_goal_is_read_from_is_reported_unchecked(
    fake_server: FakeServer, fast: dict[str, Any], apple_kitchen: Scene
) -> None:
    fake_server.script(Reply.text(LOOKS_ONLY))
    request = PlanRequest(user="bob", task="do the usual morning thing", scene=apple_kitchen)
    result = OpenAIPlanner(**fast).plan(request)
    assert result.valid and result.as_json()["goal"] == "unchecked"
