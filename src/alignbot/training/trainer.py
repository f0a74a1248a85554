"""Phased LoRA training: semantic grounding first, then cue generation, each its own phase.

One ``accelerate.Accelerator`` drives the loop, so the same code runs on a CPU, on one GPU in
bf16, and on several GPUs under ``accelerate launch``. Each phase writes its adapter to
``OUT/phases/<phase>`` and resumable checkpoints to ``OUT/checkpoints/<phase>``; the final adapter
(PEFT files, processor, ``alignbot_adapter.json``) goes to ``OUT`` with ``loss.jsonl`` and
``loss.png``.
"""

from __future__ import annotations

import logging
import math
import time
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any, Protocol

from alignbot.errors import InputError
from alignbot.training import checkpoint as ckpt
from alignbot.training.collate import Encoded, collate, encode
from alignbot.training.conversation import cue_prompt
from alignbot.training.curves import LOSS_LOG, LOSS_PLOT, LossLog, plot_losses
from alignbot.training.modeling import (
    MANIFEST,
    add_lora,
    base_for_training,
    merge_adapter,
    write_manifest,
)
from alignbot.training.samples import Phase, Sample, load_phase
from alignbot.training.schedule import TrainConfig
from alignbot.training.tiny import TINY

log = logging.getLogger(__name__)


class Progress(Protocol):
    """What the trainer reports as it goes (the CLI draws a rich progress bar)."""

    def start(self, phase: str, total: int, completed: int) -> None: ...

    def advance(self, loss: float) -> None: ...

    def finish(self) -> None: ...


@dataclass
class PhaseResult:
    phase: str
    rows: int
    validation_rows: int = 0
    epochs: int = 0
    steps: int = 0
    loss: float | None = None
    val_loss: float | None = None
    seconds: float = 0.0
    status: str = "trained"  # trained, resumed (done before), skipped (no rows)


@dataclass
class TrainReport:
    adapter: Path
    base_model: str
    lr: float
    phases: list[PhaseResult] = field(default_factory=list)
    loss_plot: Path | None = None
    merged: Path | None = None

    def as_json(self) -> dict[str, Any]:
        data = asdict(self)
        return {
            key: str(value) if isinstance(value, Path) else value for key, value in data.items()
        }


class EncodedRows:
    """Rows encoded on first use and kept (the same rows come back every epoch)."""

    def __init__(self, processor: Any, rows: list[Sample], root: Path, max_length: int) -> None:
        self.processor, self.rows, self.root, self.max_length = processor, rows, root, max_length
        self._cache: dict[int, Encoded] = {}

    def __len__(self) -> int:
        return len(self.rows)

    def __getitem__(self, index: int) -> Encoded:
        if index not in self._cache:
            self._cache[index] = encode(
                self.processor, self.rows[index], self.root, self.max_length
            )
        return self._cache[index]


@dataclass
class _Run:
    config: TrainConfig
    accelerator: Any
    model: Any
    processor: Any
    losses: LossLog
    progress: Progress | None


def _accelerator(config: TrainConfig) -> Any:
    import torch
    from accelerate import Accelerator
    from accelerate.utils import DataLoaderConfiguration

    precision = config.mixed_precision
    if precision == "auto":
        cuda = torch.cuda.is_available()
        precision = "bf16" if cuda and torch.cuda.is_bf16_supported() else "no"
    return Accelerator(
        mixed_precision=precision,
        gradient_accumulation_steps=config.grad_accum,
        dataloader_config=DataLoaderConfiguration(use_seedable_sampler=True),
    )


def _vocabulary_texts(rows: list[Sample]) -> list[str]:
    """What the tiny tokenizer learns from: the rows and the fixed parts of the prompts."""
    texts = ["USER: ASSISTANT:", cue_prompt("someone", "do something", think=True)]
    return texts + [text for row in rows for text in (row.prompt, row.answer)]


def _load_base(config: TrainConfig, rows: list[Sample], accelerator: Any) -> tuple[Any, Any, Path]:
    import torch

    dtype = torch.bfloat16 if accelerator.mixed_precision == "bf16" and not config.tiny else None
    device_map = {"": accelerator.local_process_index} if config.load_in_4bit else None
    if config.tiny and not accelerator.is_main_process:
        accelerator.wait_for_everyone()  # the main process builds and saves the tiny base first
        return base_for_training(_resuming(config), [], dtype, device_map)
    loaded = base_for_training(config, _vocabulary_texts(rows), dtype, device_map)
    if config.tiny:
        accelerator.wait_for_everyone()
    return loaded


def _resuming(config: TrainConfig) -> TrainConfig:
    from dataclasses import replace

    return replace(config, resume=True)


def train(config: TrainConfig, progress: Progress | None = None) -> TrainReport:
    """Run every phase of ``config`` and write the adapter; see the module docstring."""
    from accelerate.utils import set_seed

    config.check()
    rows = {phase: load_phase(config.data, phase, "train") for phase in config.phases}
    held = {phase: load_phase(config.data, phase, "validation") for phase in config.phases}
    if not any(rows.values()):
        raise InputError(
            f"{config.data} has no training rows for {', '.join(config.phases)}: "
            "run `alignbot dataset build --out DIR` after storing some reminders"
        )
    config.out.mkdir(parents=True, exist_ok=True)
    ckpt.check_options(config.out, config.adapter_options(), config.resume)  # before loading
    accelerator = _accelerator(config)
    set_seed(config.seed)
    all_rows = [row for part in rows.values() for row in part]
    model, processor, base = _load_base(config, all_rows, accelerator)
    model = accelerator.prepare(add_lora(model, config))
    ckpt.record_options(config.out, config.adapter_options())  # everything checked by now
    run = _Run(
        config,
        accelerator,
        model,
        processor,
        LossLog(config.out / LOSS_LOG, enabled=accelerator.is_main_process),
        progress,
    )
    results = [_phase(run, phase, rows[phase], held[phase]) for phase in config.phases]
    return _finish(run, base, results)


def _phase(run: _Run, phase: Phase, rows: list[Sample], held: list[Sample]) -> PhaseResult:
    config = run.config
    done = ckpt.done_summary(ckpt.phase_dir(config.out, phase)) if config.resume else None
    if done is not None:
        folder = ckpt.phase_dir(config.out, phase)
        ckpt.load_weights(run.accelerator.unwrap_model(run.model), folder)
        return PhaseResult(**{**done, "status": "resumed"})
    if not rows:
        log.info("no %s rows in %s: phase skipped", phase, config.data)
        return PhaseResult(phase=phase, rows=0, status="skipped")
    started = time.perf_counter()
    result = _train_phase(run, phase, rows, held)
    result.seconds = round(time.perf_counter() - started, 3)
    if run.accelerator.is_main_process:
        folder = ckpt.phase_dir(config.out, phase)
        run.accelerator.unwrap_model(run.model).save_pretrained(folder)
        ckpt.mark_done(folder, asdict(result))
    run.accelerator.wait_for_everyone()
    return result


def _loader(run: _Run, rows: list[Sample], shuffle: bool) -> Any:
    from functools import partial

    from torch.utils.data import DataLoader

    data = EncodedRows(run.processor, rows, run.config.data, run.config.max_length)
    pad = run.processor.tokenizer.pad_token_id or 0
    loader: Any = DataLoader(
        data,  # type: ignore[arg-type]  # any object with __len__ and __getitem__ will do
        batch_size=run.config.batch_size,
        shuffle=shuffle,
        collate_fn=partial(collate, pad_id=pad),
    )
    return run.accelerator.prepare(loader)


def _optimiser(run: _Run, steps: int) -> tuple[Any, Any]:
    import torch
    from transformers import get_cosine_schedule_with_warmup

    params = [p for p in run.model.parameters() if p.requires_grad]
    optimizer = torch.optim.AdamW(
        params, lr=run.config.learning_rate(), weight_decay=run.config.weight_decay
    )
    warmup = math.ceil(run.config.warmup_ratio * steps)
    scheduler = get_cosine_schedule_with_warmup(optimizer, warmup, steps)
    prepared = run.accelerator.prepare(optimizer, scheduler)
    return prepared[0], prepared[1]


def _train_phase(run: _Run, phase: Phase, rows: list[Sample], held: list[Sample]) -> PhaseResult:
    config, accelerator = run.config, run.accelerator
    epochs = config.epochs_for(len(rows))
    loader = _loader(run, rows, shuffle=True)
    val_loader = _loader(run, held, shuffle=False) if held else None
    per_epoch = math.ceil(len(loader) / config.grad_accum)
    optimizer, scheduler = _optimiser(run, per_epoch * epochs)
    result = PhaseResult(phase=phase, rows=len(rows), validation_rows=len(held), epochs=epochs)
    start = _resume(run, phase, optimizer, scheduler, result)
    log.info(
        "phase %s: %d rows, %d epochs, lr %g", phase, len(rows), epochs, config.learning_rate()
    )
    if run.progress:
        run.progress.start(phase, per_epoch * epochs, result.steps)
    for epoch in range(start, epochs):
        loader.set_epoch(epoch)
        _epoch(run, phase, loader, optimizer, scheduler, epoch, result)
        last = epoch + 1 == epochs
        if (epoch + 1) % config.save_every == 0 or last:
            if val_loader is not None:
                result.val_loss = _validate(run, val_loader)
                run.losses.write(
                    phase=phase, epoch=epoch + 1, step=result.steps, val_loss=result.val_loss
                )
            if accelerator.is_main_process and not last:
                ckpt.save_state(
                    ckpt.checkpoint_dir(config.out, phase),
                    accelerator.unwrap_model(run.model),
                    optimizer,
                    scheduler,
                    epoch=epoch + 1,
                    step=result.steps,
                )
    if run.progress:
        run.progress.finish()
    return result


def _resume(run: _Run, phase: str, optimizer: Any, scheduler: Any, result: PhaseResult) -> int:
    """The epoch to start from (0, or the one after the last checkpoint)."""
    folder = ckpt.checkpoint_dir(run.config.out, phase)
    state = ckpt.load_state(folder) if run.config.resume else None
    if state is None:
        return 0
    ckpt.load_weights(run.accelerator.unwrap_model(run.model), folder)
    optimizer.load_state_dict(state["optimizer"])
    scheduler.load_state_dict(state["scheduler"])
    result.steps = int(state["step"])
    log.info("phase %s: resumed after epoch %d", phase, state["epoch"])
    return int(state["epoch"])


def _epoch(
    run: _Run,
    phase: str,
    loader: Any,
    optimizer: Any,
    scheduler: Any,
    epoch: int,
    result: PhaseResult,
) -> None:
    accelerator, model = run.accelerator, run.model
    model.train()
    for batch in loader:
        with accelerator.accumulate(model):
            loss = model(**batch).loss
            accelerator.backward(loss)
            if accelerator.sync_gradients:
                accelerator.clip_grad_norm_(model.parameters(), run.config.max_grad_norm)
            optimizer.step()
            scheduler.step()
            optimizer.zero_grad()
        if accelerator.sync_gradients:
            result.steps += 1
            result.loss = float(accelerator.gather(loss.detach()).mean().item())
            run.losses.write(
                phase=phase,
                epoch=epoch + 1,
                step=result.steps,
                loss=result.loss,
                lr=scheduler.get_last_lr()[0],
            )
            if run.progress:
                run.progress.advance(result.loss)


def _validate(run: _Run, loader: Any) -> float:
    import torch

    model = run.model
    model.eval()
    total, count = 0.0, 0
    with torch.no_grad():
        for batch in loader:
            losses = run.accelerator.gather(model(**batch).loss.detach().reshape(1))
            total += float(losses.sum().item())
            count += int(losses.numel())
    model.train()
    return total / max(count, 1)


def _finish(run: _Run, base: Path, results: list[PhaseResult]) -> TrainReport:
    config = run.config
    report = TrainReport(
        adapter=config.out,
        lr=config.learning_rate(),
        phases=results,
        base_model=TINY if config.tiny else str(base.resolve()),
    )
    if run.accelerator.is_main_process:
        run.accelerator.unwrap_model(run.model).save_pretrained(config.out)
        run.processor.save_pretrained(config.out)
        write_manifest(
            config.out,
            {
                "base_model": TINY if config.tiny else str(base.resolve()),
                "phases": [asdict(r) for r in results],
                "lr": config.learning_rate(),
                "lora": {
                    "r": config.lora_r,
                    "alpha": config.lora_alpha,
                    "dropout": config.lora_dropout,
                    "targets": config.target_modules,
                    "modules_to_save": config.to_save(),
                },
                "data": str(config.data.resolve()),
                "think_trained": _think_trained(config.data),
            },
        )
        report.loss_plot = plot_losses(config.out / LOSS_LOG, config.out / LOSS_PLOT)
        if config.merge:
            report.merged = merge_adapter(config.out, config.out / "merged")
    run.accelerator.wait_for_everyone()
    log.info("adapter written to %s (%s)", config.out, MANIFEST)
    return report


def _think_trained(data: Path) -> bool:
    """Whether the cue rows were also asked with the "think step by step" line."""
    import json

    manifest = data / "manifest.json"
    if not manifest.exists():
        return False
    return bool(json.loads(manifest.read_text("utf-8")).get("config", {}).get("think_variants"))
