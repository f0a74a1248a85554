"""The benchmark end to end at a small size: outputs, their schema, and honest baselines."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from alignbot.bench.protocol import BenchConfig, run_benchmark
from alignbot.bench.report import write
from alignbot.errors import InputError


@pytest.fixture(scope="module")
def results(tmp_path_factory: pytest.TempPathFactory) -> tuple[dict, Path]:  # type: ignore[type-arg]
    out = tmp_path_factory.mktemp("bench")
    config = BenchConfig(
        out=out,
        methods=["vanilla", "alignbot"],
        train_per_task=1,
        repetitions=1,
        curve_points=2,
        curve_sample=20,
        rated_per_task=1,
    )
    data = run_benchmark(config)
    write(data, out)
    return data, out


def test_outputs_and_schema(results: tuple[dict, Path]) -> None:  # type: ignore[type-arg]
    data, out = results
    on_disk = json.loads((out / "results.json").read_text())
    assert set(on_disk["methods"]) == {"vanilla", "alignbot"}
    for summary in on_disk["methods"].values():
        assert summary["n"] == 20 * 5 * 3
        assert 0.0 <= summary["success_rate"] <= 1.0
    assert on_disk["methods"]["alignbot"]["cue_rating"] is not None
    assert on_disk["methods"]["vanilla"]["cue_rating"] is None
    assert "| vanilla" in (out / "results.md").read_text()
    for png in ("success_by_method.png", "learning_curve.png"):
        assert (out / png).read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert data["training"]["dialogues"] == 20 * 3
    assert data["training"]["store"]["reminders"] > 0


def test_reminders_help_even_after_one_dialogue_per_task(results: tuple[dict, Path]) -> None:  # type: ignore[type-arg]
    methods = results[0]["methods"]
    assert methods["alignbot"]["success_rate"] > methods["vanilla"]["success_rate"]
    curve = results[0]["training"]["learning_curve"]
    assert curve[0]["reminders"] == 0 and curve[-1]["reminders"] > 0


def test_unknown_method_is_refused(tmp_path: Path) -> None:
    with pytest.raises(InputError, match="unknown method"):
        run_benchmark(BenchConfig(out=tmp_path, methods=["magic"]))
