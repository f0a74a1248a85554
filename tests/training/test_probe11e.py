"""probe11e H5 and H7 (train): a refused run writes nothing; a repeated phase is refused."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from typer.testing import CliRunner

from alignbot.cli.main import app
from alignbot.errors import InputError

SCENE = {"objects": [{"name": "fridge", "states": ["closed"]}, {"name": "cola"}]}


def _invoke(tmp_path: Path, *args: str):  # type: ignore[no-untyped-def]
    return CliRunner().invoke(app, ["--home", str(tmp_path / "home"), *args])


def test_h5_a_refused_train_leaves_the_adapter_folder_as_it_was(tmp_path: Path) -> None:
    pytest.importorskip("torch")
    pytest.importorskip("peft")
    scene = tmp_path / "scene.json"
    scene.write_text(json.dumps(SCENE))
    _invoke(tmp_path, "remind", "--user", "bob", "--scene", str(scene), "no cola for me")
    assert _invoke(tmp_path, "dataset", "build", "--out", str(tmp_path / "ds")).exit_code == 0
    out = tmp_path / "ad"
    out.mkdir()
    recorded = '{"base_model": "tiny"}'
    (out / "adapter_options.json").write_text(recorded)
    args = ("train", "--data", str(tmp_path / "ds"), "--out", str(out))
    result = _invoke(tmp_path, *args, "--base-model", str(tmp_path / "nonexistent"))
    assert isinstance(result.exception, InputError), result.output
    assert (out / "adapter_options.json").read_text() == recorded
    assert sorted(p.name for p in out.iterdir()) == ["adapter_options.json"]


def test_h7_a_phase_named_twice_is_refused(tmp_path: Path) -> None:
    result = _invoke(
        tmp_path,
        "train",
        "--data",
        str(tmp_path),
        "--out",
        str(tmp_path / "a"),
        "--phases",
        "cues,cues",
    )
    assert isinstance(result.exception, InputError)
    assert str(result.exception) == "--phases names cues twice: give each phase once"
