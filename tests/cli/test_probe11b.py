"""One test per class of finding of the second black-box probe (probe11b): tracebacks turned
into one-line errors before any work, escapes never echoed, garbage refused, exit statuses."""

from __future__ import annotations

import io
import json
import sqlite3
import sys
from pathlib import Path
from types import SimpleNamespace

import pytest
from typer.testing import CliRunner

from alignbot.cli.common import safe_console
from alignbot.cli.main import app
from alignbot.errors import AlignbotError, InputError
from alignbot.inputs import terminal_safe
from alignbot.memory.store import Store

EXAMPLES = Path(__file__).resolve().parents[2] / "examples"
SCENE = str(EXAMPLES / "kitchen.json")
CSI, OSC = "\x1b[2J\x1b[31m", "\x1b]0;pwned\x07"


@pytest.fixture
def home(tmp_path: Path) -> Path:
    return tmp_path / "home"


def run(home: Path, *args: str, stdin: str | None = None):  # type: ignore[no-untyped-def]
    return CliRunner().invoke(app, ["--home", str(home), *args], input=stdin)


def refused(result, match: str) -> None:  # type: ignore[no-untyped-def]
    """Exit non-zero with a one-line reason (an alignbot error or a usage error), no crash."""
    assert result.exit_code != 0, result.output
    if not isinstance(result.exception, AlignbotError):  # typer's usage error: a range
        assert result.exit_code == 2 and match in result.output, result.output
        return
    error = result.exception
    assert isinstance(error, AlignbotError), repr(error)
    assert match in str(error) and "\n" not in str(error), str(error)


# -- T: tracebacks -------------------------------------------------------------------------


def test_undecodable_password_is_one_line(monkeypatch: pytest.MonkeyPatch) -> None:
    from alignbot.cli.web_cmds import _read_password

    raw = io.BytesIO(b"\xff\xfe\xfdpassword\n")
    monkeypatch.setattr(sys, "stdin", io.TextIOWrapper(raw, errors="surrogateescape"))
    with pytest.raises(InputError, match="not UTF-8"):
        _read_password(True)


@pytest.fixture
def dataset(tmp_path: Path) -> Path:
    folder = tmp_path / "ds"
    folder.mkdir()
    (folder / "dataset_info.json").write_text("{}", encoding="utf-8")
    return folder


@pytest.mark.parametrize("where", ["file", "under-a-file"])
def test_out_is_checked_before_any_work(
    home: Path, tmp_path: Path, dataset: Path, where: str
) -> None:
    file = tmp_path / "plain.json"
    file.write_text("{}", encoding="utf-8")
    out = str(file if where == "file" else file / "x")
    match = "is a file" if where == "file" else "cannot be written"
    refused(run(home, "dataset", "build", "--out", out), match)
    refused(run(home, "train", "--data", str(dataset), "--out", out), match)
    refused(run(home, "language", "train-safety", "--out", out), match)
    refused(run(home, "language", "train", "--out", out), match)
    refused(run(home, "bench", "--out", out), match)


def test_language_request_head_out_is_a_file(home: Path, tmp_path: Path) -> None:
    refused(run(home, "language", "train-requests", "--out", str(tmp_path)), "is a folder")
    refused(
        run(home, "language", "train-requests", "--out", str(tmp_path / "no" / "h.npz")),
        "cannot be written",
    )


@pytest.mark.parametrize(
    ("flag", "value", "match"),
    [
        ("--lr", "nan", "--lr"),
        ("--lr", "inf", "--lr"),
        ("--lr", "-1", "--lr"),
        ("--lora-r", "0", "--lora-r"),
        ("--lora-dropout", "2", "--lora-dropout"),
        ("--lora-dropout", "nan", "--lora-dropout"),
        ("--lora-alpha", "-16", "--lora-alpha"),
        ("--save-every", "0", "--save-every"),
        ("--cold-start-samples", "-5", "--cold-start-samples"),
        ("--target-modules", "([", "not a valid regex"),
        ("--target-modules", ",", "--target-modules is empty"),
    ],
)
def test_train_numbers_are_ranged_before_loading(
    home: Path, tmp_path: Path, dataset: Path, flag: str, value: str, match: str
) -> None:
    out = tmp_path / "adapter"
    refused(run(home, "train", "--data", str(dataset), "--out", str(out), flag, value), match)
    assert not out.exists()  # refused before anything was written


def test_module_names_must_exist() -> None:
    from alignbot.training.modeling import check_module_names
    from alignbot.training.schedule import TrainConfig

    modules = [("", None), ("model.language_model.layers.0.q_proj", None), ("lm_head", None)]
    model = SimpleNamespace(named_modules=lambda: iter(modules))
    config = TrainConfig(data=Path("d"), out=Path("o"), modules_to_save=["lm_head"])
    check_module_names(model, config)
    for change, match in (
        ({"modules_to_save": ["nope_module"]}, "no module named nope_module"),
        ({"target_modules": r".*vision.*"}, "matches no module"),
        ({"target_modules": ["k_proj"]}, "no module named k_proj"),
    ):
        bad = TrainConfig(data=Path("d"), out=Path("o"), **change)  # type: ignore[arg-type]
        with pytest.raises(InputError, match=match):
            check_module_names(model, bad)


def test_home_name_too_long_is_one_line(tmp_path: Path) -> None:
    refused(
        run(tmp_path / ("x" * 300), "reminders", "--user", "bob"), "cannot create the data home"
    )


def test_import_time_out_of_range_is_a_warning(home: Path, tmp_path: Path) -> None:
    record = {"user": "bob", "goal": "drink", "instructions": ["no cola"], "time": 10**30}
    path = tmp_path / "records.json"
    path.write_text(json.dumps([record]), encoding="utf-8")
    result = run(home, "import", str(path))
    assert result.exit_code == 0, result.output
    assert "out of range" in result.output


def test_database_missing_a_table_is_not_usable(home: Path) -> None:
    with Store.open(home) as store:
        store.connection.execute("DROP TABLE reminders")
    refused(run(home, "reminders", "--user", "bob"), "not a usable alignbot database")
    refused(run(home, "remind", "--user", "bob", "--yes", "no cola"), "missing table reminders")


def test_another_sqlite_database_is_refused(home: Path) -> None:
    home.mkdir()
    with sqlite3.connect(home / "alignbot.db") as conn:
        conn.execute("CREATE TABLE x (y)")
    refused(run(home, "reminders", "--user", "bob"), "another SQLite database")
    with sqlite3.connect(home / "alignbot.db") as conn:  # left as it was
        tables = {r[0] for r in conn.execute("SELECT name FROM sqlite_master")}
    assert tables == {"x"}


def test_existing_alignbot_home_still_opens(home: Path) -> None:
    with Store.open(home) as store:
        store.add_member("bob")
    with Store.open(home) as store:
        assert [m.name for m in store.members()] == ["bob"]


# -- R: raw escapes ------------------------------------------------------------------------


def test_terminal_safe_keeps_layout() -> None:
    assert terminal_safe(f"a{CSI}b{OSC}c\n  d\x9b31m\t") == "abc\n  d\t"


def test_console_output_has_no_user_escapes() -> None:
    from rich.table import Table

    console = safe_console()
    console.file = io.StringIO()
    table = Table(title=f"reminders of x{CSI}y")
    table.add_column("cue")
    table.add_row(f"no {OSC}cola")
    console.print(table)
    text = console.file.getvalue()
    assert "\x1b" not in text and "\x07" not in text and "of xy" in text and "no cola" in text


def test_headings_and_error_lines_are_cleaned(
    home: Path, monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]
) -> None:
    # since probe11c (F8) a name with an escape is refused, in one clean line, not cleaned
    result = run(home, "reminders", "--user", f"x{CSI}y")
    assert result.exit_code != 0 and "\x1b" not in result.output
    assert "\x1b" not in str(result.exception)
    from alignbot.cli.main import run as entry

    monkeypatch.setattr(
        sys, "argv", ["alignbot", "--home", str(home), "confirm", "--user", f"x{CSI}y", "r-x"]
    )
    with pytest.raises(SystemExit) as info:
        entry()
    assert info.value.code == 2
    err = capsys.readouterr().err
    assert "\x1b" not in err and err.count("\n") == 1 and "control or format character" in err


# -- S: silent garbage ---------------------------------------------------------------------


def test_language_read_has_the_reminder_limits(home: Path) -> None:
    refused(run(home, "language", "read", "x " * 50_000), "the limit is 2000")
    refused(run(home, "language", "read", f"{CSI} "), "is empty")


@pytest.mark.parametrize(("household", "match"), [("", "empty"), ("h" * 5000, "limit is 200")])
def test_household_is_a_name(home: Path, household: str, match: str) -> None:
    args = ("member", "add", "hh", "--household", household, "--password-stdin")
    refused(run(home, *args, stdin="a long enough password\n"), match)


@pytest.mark.parametrize(
    "args",
    [
        ("dataset", "build", "--out", "OUT", "--views", "-1"),
        ("dataset", "build", "--out", "OUT", "--views", "100000000"),
        ("demo", "--tasks", "-1"),
        ("demo", "--tasks", "99999999999"),
        ("chat", "--user", "bob", "--task", "drink", "--max-rounds", "0"),
    ],
)
def test_counts_are_ranged(home: Path, tmp_path: Path, args: tuple[str, ...]) -> None:
    args = tuple(str(tmp_path / "out") if a == "OUT" else a for a in args)
    result = run(home, *args)
    assert result.exit_code == 2 and "Invalid value" in result.output, result.output


def test_bench_empty_methods_refused(home: Path, tmp_path: Path) -> None:
    refused(run(home, "bench", "--out", str(tmp_path / "b"), "--methods", ""), "--methods is empty")


@pytest.mark.parametrize("location", [f"co{CSI}unter", "c" * 5000])
def test_scene_locations_follow_the_name_rules(home: Path, tmp_path: Path, location: str) -> None:
    scene = tmp_path / "scene.json"
    scene.write_text(json.dumps({"objects": [{"name": "cola", "location": location}]}))
    refused(
        run(home, "plan", "--user", "bob", "--task", "drink", "--scene", str(scene)), "location"
    )


def test_import_of_a_folder_is_refused(home: Path, tmp_path: Path) -> None:
    (tmp_path / "r.json").write_text("[]", encoding="utf-8")
    refused(run(home, "import", str(tmp_path)), "is a folder")


# -- E: exit statuses ----------------------------------------------------------------------


@pytest.mark.parametrize("user", ["", "  "])
def test_history_of_an_empty_user(home: Path, user: str) -> None:
    refused(run(home, "history", "--user", user), "the user name is empty")


def test_plan_that_cannot_be_done_exits_1(home: Path, tmp_path: Path) -> None:
    scene = tmp_path / "scene.json"
    scene.write_text(json.dumps({"objects": [{"name": "red apple"}, {"name": "table"}]}))
    args = ("plan", "--user", "sam", "--task", "give me something to drink", "--scene", str(scene))
    result = run(home, *args, "--json")
    assert result.exit_code == 1
    answer = json.loads(result.output)
    assert answer["error"] and answer["plan"] == []
    with Store.open(home) as store:
        assert store.latest_open_dialogue("sam") is None  # nothing left to approve


def test_requests_of_blank_lines_hold_no_requests(home: Path, tmp_path: Path) -> None:
    path = tmp_path / "blank.jsonl"
    path.write_text("\n   \n\n", encoding="utf-8")
    result = run(home, "plan", "--requests", str(path))
    assert result.exit_code == 1 and "holds no requests" in result.output
