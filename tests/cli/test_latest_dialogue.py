"""`approve` and `feedback` without --dialogue act on the member's latest dialogue, never on an
older open one behind a request that was refused or given up."""

from __future__ import annotations

import json
from pathlib import Path

from typer.testing import CliRunner

from alignbot.cli.main import app
from alignbot.memory.store import Store

SCENE = str(Path(__file__).resolve().parents[2] / "examples" / "kitchen.json")


def run(home: Path, *args: str):  # type: ignore[no-untyped-def]
    return CliRunner().invoke(app, ["--home", str(home), *args])


def test_approve_after_a_refused_request_does_not_accept_the_earlier_plan(tmp_path: Path) -> None:
    home = tmp_path / "home"
    first = run(
        home, "plan", "--user", "ann", "--scene", SCENE, "--json", "--task", "bring me the cola"
    )
    assert first.exit_code == 0, first.output
    earlier = json.loads(first.output)["dialogue"]
    refused = run(
        home, "plan", "--user", "ann", "--scene", SCENE, "--json", "--task", "iron my shirt"
    )
    assert refused.exit_code != 0

    approved = run(home, "approve", "--user", "ann")
    assert approved.exit_code != 0
    assert "latest request" in str(approved.exception) and "iron my shirt" in str(
        approved.exception
    )
    feedback = run(home, "feedback", "--user", "ann", "no, the sugar-free one")
    assert feedback.exit_code != 0 and "--dialogue" in str(feedback.exception)
    with Store.open(home) as store:
        dialogue = store.dialogue(earlier)
        assert dialogue is not None and dialogue.status == "open"
        assert store.cases("ann") == []

    # naming the earlier dialogue still works, and approving twice answers the same case
    named = run(home, "approve", "--user", "ann", "--dialogue", earlier, "--json")
    assert named.exit_code == 0, named.output
    again = run(home, "approve", "--user", "ann", "--dialogue", earlier, "--json")
    assert json.loads(again.output)["case"] == json.loads(named.output)["case"]


def test_approving_the_latest_twice_answers_the_same_case(tmp_path: Path) -> None:
    home = tmp_path / "home"
    older = run(
        home, "plan", "--user", "ann", "--scene", SCENE, "--json", "--task", "bring me the cola"
    )
    newer = run(
        home, "plan", "--user", "ann", "--scene", SCENE, "--json", "--task", "boil some water"
    )
    assert older.exit_code == 0 and newer.exit_code == 0, newer.output
    once = run(home, "approve", "--user", "ann", "--json")
    twice = run(home, "approve", "--user", "ann", "--json")
    assert once.exit_code == 0 and twice.exit_code == 0, twice.output
    assert json.loads(once.output)["case"] == json.loads(twice.output)["case"]
    assert json.loads(twice.output)["dialogue"] == json.loads(newer.output)["dialogue"]
    with Store.open(home) as store:
        assert len(store.cases("ann")) == 1


def test_a_case_approved_shared_is_retrieved_for_the_household(tmp_path: Path) -> None:
    def cases_for_alice(home: Path) -> list[object]:
        answer = run(
            home, "plan", "--user", "alice", "--scene", SCENE, "--json",
            "--task", "bring me the cola", "--scope", "household",
        )  # fmt: skip
        return list(json.loads(answer.output)["cases"])

    for shared, expected in ((False, 0), (True, 1)):
        home = tmp_path / f"home-{shared}"
        run(home, "plan", "--user", "bob", "--scene", SCENE, "--task", "bring me the cola")
        flags = ["--shared"] if shared else []
        assert run(home, "approve", "--user", "bob", *flags).exit_code == 0
        assert len(cases_for_alice(home)) == expected


def test_every_batch_answer_names_its_line_past_a_blank_one(tmp_path: Path) -> None:
    request = json.dumps({"user": "ann", "task": "bring me the cola", "scene": SCENE})
    path = tmp_path / "requests.jsonl"
    path.write_text(f"{request}\n\n{request}\n")
    done = run(tmp_path / "home", "plan", "--requests", str(path))
    assert done.exit_code == 0, done.output
    assert [json.loads(line)["line"] for line in done.output.splitlines()] == [1, 3]


def test_a_requests_line_with_a_bare_no_to_remember_fails_and_stores_nothing(
    tmp_path: Path,
) -> None:
    line = {"user": "ann", "task": "bring me the cola", "scene": SCENE, "remind": ["no"]}
    path = tmp_path / "requests.jsonl"
    path.write_text(json.dumps(line) + "\n")
    done = run(tmp_path / "home", "plan", "--requests", str(path))
    assert done.exit_code != 0
    assert "too short" in json.loads(done.output.splitlines()[0])["error"]
    with Store.open(tmp_path / "home") as store:
        assert store.reminders("ann") == []
