"""probe11e H6: a generation count given as true (or "5", 5.0) is refused, not run as 1."""

from __future__ import annotations

import copy
from pathlib import Path
from typing import Any

import pytest
import yaml

from alignbot.errors import InputError
from alignbot.sim.suite import builtin_suite_path, parse_suite


@pytest.mark.parametrize("field", ["eval_per_task", "train_per_task", "seed"])
@pytest.mark.parametrize("value", [True, False, "5", 5.0])
def test_h6_booleans_and_text_are_not_counts(field: str, value: Any) -> None:
    data = yaml.safe_load(Path(builtin_suite_path()).read_text())
    suite = copy.deepcopy(data)
    suite["generation"] = {field: value}
    with pytest.raises(InputError, match=f"generation.{field}") as info:
        parse_suite(suite, "s.yaml")
    assert "\n" not in str(info.value)
