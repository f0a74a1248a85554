"""Property tests: every parser of user material answers with a result or an AlignbotError."""

from __future__ import annotations

import contextlib
import json
from pathlib import Path

from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from alignbot.domain.program import actions_from_json, parse_program
from alignbot.errors import AlignbotError
from alignbot.memory.records import import_records
from alignbot.memory.store import Store
from alignbot.sim.suite import parse_suite

PROGRAM_WORDS = st.sampled_from(
    ["def", "find", "grab", "putin", "(", ")", '"', "'", ",", "cup", "bowl", ":", "\n", " ", "#"]
)
json_values = st.recursive(
    st.none() | st.booleans() | st.integers() | st.floats(allow_nan=False) | st.text(max_size=12),
    lambda inner: (
        st.lists(inner, max_size=4)
        | st.dictionaries(
            st.sampled_from(["action", "args", "user", "task", "tasks", "members", "name", "text"]),
            inner,
            max_size=4,
        )
    ),
    max_leaves=25,
)
QUICK = settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.too_slow])


@QUICK
@given(st.lists(PROGRAM_WORDS, max_size=60).map("".join) | st.text(max_size=200))
def test_program_text_always_parses_into_steps_and_problems(text: str) -> None:
    parsed = parse_program(text)
    assert all(step.action for step in parsed.actions)


@QUICK
@given(st.lists(json_values, max_size=5))
def test_plan_json_steps_parse_or_fail_cleanly(items: list[object]) -> None:
    try:
        actions = actions_from_json(items)  # type: ignore[arg-type]
    except ValueError:  # the record importer turns it into a reported problem
        return
    assert len(actions) == len(items)


@QUICK
@given(json_values)
def test_suite_data_parses_or_fails_cleanly(data: object) -> None:
    with contextlib.suppress(AlignbotError):
        parse_suite(data, "suite.yaml")


@settings(
    max_examples=40,
    deadline=None,
    suppress_health_check=[HealthCheck.too_slow, HealthCheck.function_scoped_fixture],
)
@given(json_values)
def test_record_files_import_or_report_problems(tmp_path: Path, data: object) -> None:
    record = tmp_path / "record.json"
    record.write_text(json.dumps(data), encoding="utf-8")
    with Store.open(tmp_path / "home") as store:
        try:
            report = import_records(store, record, None)
        except AlignbotError:
            return
    assert report is not None
