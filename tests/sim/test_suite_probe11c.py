"""Suite files the third black-box probe (probe11c) got through: each is now one clear error."""

from __future__ import annotations

import copy
from pathlib import Path
from typing import Any

import pytest
import yaml

from alignbot.errors import InputError
from alignbot.sim.suite import builtin_suite_path, load_suite, parse_suite


@pytest.fixture(scope="module")
def builtin() -> dict[str, Any]:
    data = yaml.safe_load(builtin_suite_path().read_text())
    assert isinstance(data, dict)
    return data


def _refused(data: dict[str, Any], match: str) -> str:
    with pytest.raises(InputError, match=match) as info:
        parse_suite(data, "s.yaml")
    message = str(info.value)
    assert "\n" not in message and message.startswith("suite file s.yaml: ")
    return message


@pytest.mark.parametrize("weights", [{"fridge": 0}, {"fridge": -1}, {"fridge": float("nan")}])
def test_weights_are_non_negative_with_a_positive_total(
    builtin: dict[str, Any], weights: dict[str, float]
) -> None:
    data = copy.deepcopy(builtin)
    data["tasks"][0]["targets"][0]["at"] = weights
    message = _refused(data, "weight")
    assert "tasks[0]" in message and "targets[0].at" in message


def test_a_zero_weight_beside_a_positive_one_is_fine(builtin: dict[str, Any]) -> None:
    data = copy.deepcopy(builtin)
    group = data["tasks"][0]["targets"][0]
    places = list(group["at"])
    group["at"] = {places[0]: 1, **dict.fromkeys(places[1:], 0)}
    parse_suite(data, "s.yaml")


def test_version_bool_counts_names_and_members(builtin: dict[str, Any]) -> None:
    data = copy.deepcopy(builtin)
    data["version"] = 2
    _refused(data, "version")
    data = copy.deepcopy(builtin)
    data["tasks"][0]["targets"][0]["count"] = [True, True]
    _refused(data, "count")
    data = copy.deepcopy(builtin)
    data["tasks"][0]["targets"][0]["count"] = True
    _refused(data, "count")
    data = copy.deepcopy(builtin)
    data["objects"] = [{"name": "Red Hammer", "category": "household"}]
    _refused(data, "lower case: write 'red hammer'")
    data["objects"] = [{"name": "red hammer", "category": "household"}] * 2
    _refused(data, "duplicate object name")
    data = copy.deepcopy(builtin)
    data["members"].append({**data["members"][0], "name": data["members"][0]["name"].upper()})
    for rule in data["members"][-1].get("rules", []):
        rule["id"] = rule["id"] + "-2"
    _refused(data, "duplicate member name")


@pytest.mark.parametrize(
    ("text", "match"),
    [
        ("name: a\nname: b\ntasks: []\n", "line 2: the key 'name' is given twice"),
        ("tasks:\n  - {id: x, id: y}\n", "the key 'id' is given twice"),
        ("name: !!binary aGVsbG8=\n", "binary values"),
    ],
)
def test_yaml_duplicate_keys_and_binary_refused(tmp_path: Path, text: str, match: str) -> None:
    path = tmp_path / "s.yaml"
    path.write_text(text)
    with pytest.raises(InputError, match=match) as info:
        load_suite(path)
    assert "\n" not in str(info.value)
