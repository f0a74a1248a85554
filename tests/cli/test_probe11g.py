"""Findings of the black-box probe probe11g: typed ids and filters that are not UTF-8 are one
line (K1); approving a dialogue approved without a case says so (K5)."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from typer.testing import CliRunner

from alignbot.cli.main import app
from alignbot.errors import InputError

SCENE = str(Path(__file__).resolve().parents[2] / "examples" / "kitchen.json")


def run(home: Path, *args: str):  # type: ignore[no-untyped-def]
    return CliRunner().invoke(app, ["--home", str(home), *args])


@pytest.mark.parametrize(
    "args",
    [
        ("confirm", "r-\udcff"),
        ("approve", "--user", "bob", "--dialogue", "d-\udcff"),
        ("feedback", "--user", "bob", "--dialogue", "d-\udcff", "close the fridge please"),
        ("member", "list", "--household", "\udcff"),
    ],
)
def test_k1_an_id_or_filter_that_is_not_utf8_is_one_line(tmp_path: Path, args: tuple[str]) -> None:
    done = run(tmp_path / "home", *args)
    assert done.exit_code != 0
    assert isinstance(done.exception, InputError), done.exception
    assert "not UTF-8" in str(done.exception)


def test_k5_approving_a_dialogue_approved_anyway_says_it_is_done(tmp_path: Path) -> None:
    home = tmp_path / "home"
    run(home, "remind", "--user", "bob", "--yes", "never give me cola")
    run(home, "plan", "--user", "bob", "--scene", SCENE, "--task", "bring me the cola")
    assert run(home, "approve", "--user", "bob", "--anyway").exit_code == 0
    again = run(home, "approve", "--user", "bob")
    assert again.exit_code != 0 and "already approved" in str(again.exception)


@pytest.mark.parametrize("said", [5, "ok"])
def test_k3_an_imported_instruction_that_is_no_wish_is_refused(
    tmp_path: Path, said: object
) -> None:
    record = {"user": "bob", "goal": "bring me a drink", "user instructions": said}
    path = tmp_path / "records.json"
    path.write_text(json.dumps(record))
    done = run(tmp_path / "home", "import", str(path))
    assert done.exit_code != 0
    assert run(tmp_path / "home", "reminders", "--user", "bob", "--json").output.count('"id"') == 0


@pytest.mark.parametrize(
    ("states", "match"), [(["melted"], "unknown state"), (["open", "closed"], "contradict")]
)
def test_k4_a_suite_object_with_unknown_or_contradictory_states_is_refused(
    states: list[str], match: str
) -> None:
    from alignbot.sim.suite import load_suite, parse_suite

    data = load_suite().spec.model_dump(mode="json")
    data["objects"] = [{"name": "odd jar", "category": "household", "states": states}]
    with pytest.raises(InputError, match=match):
        parse_suite(data, "suite.yaml")
