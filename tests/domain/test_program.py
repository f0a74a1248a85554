from __future__ import annotations

import pytest

from alignbot.domain.program import (
    actions_from_json,
    actions_to_json,
    format_program,
    parse_program,
    task_function_name,
)
from alignbot.types import Action

PLAN = [
    Action(action="find", args=("red apple",)),
    Action(action="grab", args=("red apple",)),
    Action(action="putin", args=("red apple", "blue bowl")),
    Action(action="wait", args=("5",)),
    Action(action="done"),
]


def test_round_trip_program_text() -> None:
    text = format_program("Put the red apple in the blue bowl!", PLAN)
    assert text.splitlines()[0] == "def put_the_red_apple_in_the_blue_bowl():"
    parsed = parse_program(text)
    assert parsed.ok, parsed.problems
    assert parsed.actions == PLAN
    assert parsed.name == "put_the_red_apple_in_the_blue_bowl"


def test_round_trip_json() -> None:
    assert actions_from_json(actions_to_json(PLAN)) == PLAN


@pytest.mark.parametrize(
    "text",
    [
        # code fence and prose around it
        'Sure! Here is the plan:\n```python\ndef t():\n    find("red apple")\n'
        '    grab("red apple")\n    putin("red apple", "blue bowl")\n    wait(5)\n'
        "    done()\n```\nLet me know.",
        # numbered lines, single quotes, capitalised actions
        "1. Find('red apple')\n2. GRAB('red apple')\n3. PutIn('red apple', 'blue bowl')\n"
        "4. wait('5 minutes')\n5. done()",
        # bullets, no quotes, several calls on one line
        "- find (red apple); grab (red apple)\n- putin (red apple, blue bowl)\n"
        "- wait (5)\n- done()",
        # bare words
        "find red apple\ngrab red apple\nputin red apple into blue bowl\nwait 5\ndone",
        # curly quotes and a trailing comment
        "find (\u201cred apple\u201d)  # look for it\ngrab (\u201cred apple\u201d)\n"
        "putin (\u201cred apple\u201d, \u201cblue bowl\u201d)\nwait (5)\ndone()",
    ],
)
def test_tolerant_parsing(text: str) -> None:
    parsed = parse_program(text)
    assert parsed.actions == PLAN, parsed.problems
    assert parsed.ok


def test_reports_what_it_cannot_read() -> None:
    parsed = parse_program('find("cup")\nwash("cup")\ngrab("cup", "plate")\ngrab("cup")')
    assert [a.action for a in parsed.actions] == ["find", "grab"]
    problems = " | ".join(parsed.problems)
    assert "unknown action 'wash'" in problems
    assert "grab takes 1 argument(s), got 2" in problems
    assert "does not end with done()" in problems


def test_steps_after_done_are_reported() -> None:
    parsed = parse_program('find("cup")\ndone()\ngrab("cup")')
    assert [a.action for a in parsed.actions] == ["find", "done"]
    assert any("after done()" in p for p in parsed.problems)


def test_empty_text() -> None:
    assert parse_program("no code here").problems == ["no plan steps found"]


def test_function_name_of_odd_tasks() -> None:
    assert task_function_name("3 apples, please") == "task_3_apples_please"
    assert task_function_name("!!!") == "task"
