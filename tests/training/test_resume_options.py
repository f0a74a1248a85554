"""G6 (probe11d): --resume with other adapter options is one line, before any model loads."""

from __future__ import annotations

from pathlib import Path

import pytest

from alignbot.errors import InputError
from alignbot.training.checkpoint import OPTIONS, check_options, record_options
from alignbot.training.schedule import TrainConfig


def options(**changes: object) -> dict[str, object]:
    return TrainConfig(data=Path("d"), out=Path("o"), **changes).adapter_options()  # type: ignore[arg-type]


def test_resume_after_other_modules_to_save_is_refused(tmp_path: Path) -> None:
    check_options(tmp_path, options(modules_to_save=[]), resume=False)
    assert not (tmp_path / OPTIONS).exists()  # checking writes nothing (H5)
    record_options(tmp_path, options(modules_to_save=[]))
    with pytest.raises(InputError, match="trained with --modules-to-save '', not lm_head,multi"):
        check_options(tmp_path, options(), resume=True)
    with pytest.raises(InputError, match="--lora-r 8, not 4"):
        check_options(tmp_path, options(modules_to_save=[], lora_r=4), resume=True)


def test_the_same_options_resume_and_a_fresh_run_may_change_them(tmp_path: Path) -> None:
    record_options(tmp_path, options())
    check_options(tmp_path, options(), resume=True)
    check_options(tmp_path, options(lora_r=4), resume=False)  # no --resume: starts over
    record_options(tmp_path, options(lora_r=4))
    check_options(tmp_path, options(lora_r=4), resume=True)
