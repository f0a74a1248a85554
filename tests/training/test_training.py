"""A tiny LLaVA trained here for real: phases, labels, LoRA targets, exact recall, save/merge."""

from __future__ import annotations

import json
import shutil
from pathlib import Path

import pytest

pytest.importorskip("torch")
pytest.importorskip("transformers")
pytest.importorskip("peft")

from alignbot.errors import InputError
from alignbot.training.samples import load_phase
from alignbot.training.schedule import TrainConfig
from alignbot.training.trainer import TrainReport, train

# the module's one training run takes about a minute on 2 quiet cores; a machine shared with
# other runs can take several times that, which is no failure of the trainer
pytestmark = pytest.mark.timeout(900)


@pytest.fixture(scope="module")
def trained(household_dataset: Path, tmp_path_factory: pytest.TempPathFactory) -> TrainReport:
    out = tmp_path_factory.mktemp("adapter")
    return train(TrainConfig(data=household_dataset, out=out, epochs=60, batch_size=8))


def test_phases_run_in_order_with_their_checkpoints(trained: TrainReport) -> None:
    assert [p.phase for p in trained.phases] == ["grounding", "cues"]
    assert all(p.status == "trained" and p.epochs == 60 for p in trained.phases)
    out = trained.adapter
    for phase in ("grounding", "cues"):
        assert (out / "phases" / phase / "adapter_model.safetensors").is_file()
        assert json.loads((out / "phases" / phase / "phase.json").read_text())["phase"] == phase
    assert (out / "adapter_config.json").is_file() and (out / "base" / "config.json").is_file()
    assert trained.lr == pytest.approx(2e-3)  # the tiny model's default, not the paper's 2e-5


def test_loss_falls_and_is_logged_and_plotted(trained: TrainReport) -> None:
    records = [
        json.loads(line) for line in (trained.adapter / "loss.jsonl").read_text().splitlines()
    ]
    for phase in ("grounding", "cues"):
        losses = [r["loss"] for r in records if r["phase"] == phase and "loss" in r]
        assert losses[-1] < 0.2 * losses[0]
    assert any("val_loss" in r for r in records)
    assert (trained.adapter / "loss.png").read_bytes()[:4] == b"\x89PNG"


def test_reproduces_its_training_cues_exactly(
    trained: TrainReport, household_dataset: Path
) -> None:
    from alignbot.cues.format import parse_cues
    from alignbot.training.generate import answer_rows
    from alignbot.training.modeling import load_adapter

    model, processor = load_adapter(trained.adapter)
    rows = load_phase(household_dataset, "cues", "train")
    answers = answer_rows(model, processor, rows, household_dataset)
    assert answers == [row.answer for row in rows]
    for row, text in zip(rows, answers, strict=True):
        assert parse_cues(text, user=row.user or "") == parse_cues(row.answer, user=row.user or "")


def test_lora_wraps_the_language_model_only(trained: TrainReport) -> None:
    config = json.loads((trained.adapter / "adapter_config.json").read_text())
    assert "language_model" in str(config["target_modules"])
    from safetensors.torch import load_file

    names = list(load_file(str(trained.adapter / "adapter_model.safetensors")))
    lora = [n for n in names if "lora_" in n]
    assert lora and not any("vision_tower" in n for n in lora)
    assert any("lm_head" in n for n in names)  # random weights: trained in full


def test_labels_cover_the_answer_only(household_dataset: Path, trained: TrainReport) -> None:
    from alignbot.training.collate import IGNORE, encode
    from alignbot.training.modeling import load_processor

    processor = load_processor(trained.adapter)
    row = load_phase(household_dataset, "cues", "train")[0]
    encoded = encode(processor, row, household_dataset)
    answer_ids = encoded.input_ids[encoded.labels != IGNORE]
    assert processor.tokenizer.decode(answer_ids, skip_special_tokens=True).strip() == row.answer
    image_id = processor.tokenizer.convert_tokens_to_ids("<image>")
    assert int((encoded.input_ids == image_id).sum()) == 16
    assert bool((encoded.labels[encoded.input_ids == image_id] == IGNORE).all())


def test_reload_and_merge_give_identical_generations(
    trained: TrainReport, household_dataset: Path, tmp_path: Path
) -> None:
    from alignbot.training.generate import answer_rows
    from alignbot.training.modeling import load_model, load_processor, merge_adapter

    rows = load_phase(household_dataset, "cues", "validation")
    rows += load_phase(household_dataset, "grounding", "validation")[:3]
    copy = tmp_path / "moved"
    shutil.copytree(trained.adapter, copy)  # the adapter folder is self-contained
    from alignbot.training.modeling import load_adapter

    first = answer_rows(*load_adapter(trained.adapter), rows, household_dataset)
    again = answer_rows(*load_adapter(copy), rows, household_dataset)
    merged = merge_adapter(copy, tmp_path / "merged")
    folded = answer_rows(load_model(merged), load_processor(merged), rows, household_dataset)
    assert first == again == folded


def test_resume_continues_from_the_last_checkpoint(household_dataset: Path, tmp_path: Path) -> None:
    config = TrainConfig(
        data=household_dataset,
        out=tmp_path / "run",
        phases=("cues",),
        epochs=4,
        save_every=2,
        batch_size=8,
    )
    full = train(config)
    steps = full.phases[0].steps
    assert (tmp_path / "run" / "checkpoints" / "cues" / "trainer_state.pt").is_file()
    shutil.rmtree(tmp_path / "run" / "phases")  # as if it stopped after epoch 2
    config.resume = True
    resumed = train(config)
    assert resumed.phases[0].steps == steps and resumed.phases[0].status == "trained"
    logged = [
        json.loads(line)
        for line in (tmp_path / "run" / "loss.jsonl").read_text().splitlines()
        if '"loss"' in line
    ]
    second_run = logged[steps:]
    assert second_run and min(r["epoch"] for r in second_run) == 3
    config.resume, config.out = True, tmp_path / "run"
    assert train(config).phases[0].status == "resumed"  # both phases done: nothing to train


def test_bad_requests_are_input_errors(household_dataset: Path, tmp_path: Path) -> None:
    import torch

    with pytest.raises(InputError):
        train(TrainConfig(data=household_dataset, out=tmp_path, epochs=0))
    with pytest.raises(InputError, match=r"config\.json"):
        train(TrainConfig(data=household_dataset, out=tmp_path, base_model=str(tmp_path)))
    if not torch.cuda.is_available():
        with pytest.raises(InputError, match="CUDA"):
            train(
                TrainConfig(
                    data=household_dataset, out=tmp_path, base_model="tiny", load_in_4bit=True
                )
            )
