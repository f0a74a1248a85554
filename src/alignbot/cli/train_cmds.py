"""``dataset build`` and ``train``: the adapter's training data and its phased LoRA training."""

from __future__ import annotations

import sys
from pathlib import Path
from typing import TYPE_CHECKING, Annotated, Any

import typer

from alignbot.cli.common import echo, open_store, output_folder, print_json, safe_console
from alignbot.errors import InputError

if TYPE_CHECKING:
    from alignbot.training.schedule import TrainConfig

JsonOpt = Annotated[bool, typer.Option("--json", help="Machine output.")]

dataset_app = typer.Typer(
    help="Training data (D_s, D_c) built from the store.", no_args_is_help=True
)


@dataset_app.command("build")
def build(
    ctx: typer.Context,
    out: Annotated[Path, typer.Option("--out", help="Folder to write the dataset to.")],
    validation: Annotated[
        float, typer.Option("--validation", help="Share of observations held out for validation.")
    ] = 0.2,
    seed: Annotated[int, typer.Option("--seed", help="Seed of the split and augmentation.")] = 0,
    views: Annotated[
        int,
        typer.Option("--views", min=0, max=100, help="Crops/occlusions per drawn observation."),
    ] = 2,
    think: Annotated[
        bool,
        typer.Option(
            "--think/--no-think", help="Also ask cues with the 'think step by step' line."
        ),
    ] = True,
    render: Annotated[
        bool, typer.Option("--render/--no-render", help="Draw scenes stored without an image.")
    ] = True,
    as_json: JsonOpt = False,
) -> None:
    """Build D_s and D_c from the store: JSONL rows, LLaVA and ShareGPT (LLaMA-Factory) files."""
    from alignbot.training.build import BuildConfig, build_datasets

    if not 0.0 <= validation < 1.0:
        raise InputError(f"--validation must be in [0, 1), not {validation}")
    output_folder(out)
    config = BuildConfig(
        validation_fraction=validation,
        seed=seed,
        views_per_image=views,
        think_variants=think,
        render=render,
    )
    with open_store(ctx.obj.home) as store:
        report = build_datasets(store, out, config)
    if as_json:
        print_json(report.as_json())
        return
    counts = ", ".join(f"{name} {count}" for name, count in report.counts.items())
    echo(f"dataset written to {out}: {counts}")
    echo(
        f"  {report.scenarios} observations, {len(report.validation_scenarios)} held out; "
        f"{report.groups} cue groups; {report.rendered} scenes drawn"
    )
    if not any(report.counts.values()):
        echo("  (empty: store reminders or dialogues first, e.g. `alignbot remind`)")


class RichProgress:
    """A rich progress bar per phase, on stderr (stdout stays clean for --json)."""

    def __init__(self) -> None:

        self.console = safe_console(stderr=True)
        self._bar: Any = None
        self._task: Any = None

    def start(self, phase: str, total: int, completed: int) -> None:
        from rich.progress import (
            BarColumn,
            MofNCompleteColumn,
            Progress,
            TextColumn,
            TimeElapsedColumn,
            TimeRemainingColumn,
        )

        self._bar = Progress(
            TextColumn("{task.description}"),
            BarColumn(),
            MofNCompleteColumn(),
            TextColumn("loss {task.fields[loss]}"),
            TimeElapsedColumn(),
            TimeRemainingColumn(),
            console=self.console,
            transient=False,
        )
        self._bar.start()
        self._task = self._bar.add_task(phase, total=total, completed=completed, loss="-")

    def advance(self, loss: float) -> None:
        if self._bar is not None:
            self._bar.update(self._task, advance=1, loss=f"{loss:.4f}")

    def finish(self) -> None:
        if self._bar is not None:
            self._bar.stop()
            self._bar = None


def _list(value: str | None) -> list[str] | None:
    if value is None:
        return None
    return [part.strip() for part in value.split(",") if part.strip()]


def _targets(value: str | None) -> str | list[str] | None:
    """A regex (the default form) or a comma-separated list of module names."""
    if value is None:
        return None
    return value if any(ch in value for ch in "*.|()[]\\") else _list(value)


def _config(
    data: Path,
    out: Path,
    base_model: str,
    phases: str,
    values: dict[str, Any],
    schedule: tuple[int, int],
) -> TrainConfig:
    from alignbot.training.samples import PHASES
    from alignbot.training.schedule import EpochSchedule, TrainConfig

    chosen = tuple(_list(phases) or [])
    unknown = [p for p in chosen if p not in PHASES]
    if unknown or not chosen:
        raise InputError(f"--phases takes grounding and/or cues (comma-separated), not {phases!r}")
    repeated = [p for i, p in enumerate(chosen) if p in chosen[:i]]
    if repeated:
        raise InputError(f"--phases names {repeated[0]} twice: give each phase once")
    if not (data / "dataset_info.json").exists():
        raise InputError(f"{data} is not a dataset folder: run `alignbot dataset build --out DIR`")
    options = {key: value for key, value in values.items() if value is not None}
    cold, full = schedule
    config = TrainConfig(
        data=data,
        out=out,
        base_model=base_model,
        phases=chosen,  # type: ignore[arg-type]
        schedule=EpochSchedule(cold_start_samples=cold, full_samples=full),
        **options,
    )
    config.check()  # every range before torch is imported or a model loaded
    output_folder(out)
    return config


def train(
    data: Annotated[Path, typer.Option("--data", help="Dataset folder (alignbot dataset build).")],
    out: Annotated[Path, typer.Option("--out", help="Adapter folder to write.")],
    base_model: Annotated[
        str,
        typer.Option(
            "--base-model", help="Base model folder (llava-1.5-7b-hf), or 'tiny' (built here)."
        ),
    ] = "tiny",
    epochs: Annotated[
        int | None,
        typer.Option(
            "--epochs", help="Epochs of every phase (default: 60 in cold start, 40 with more data)."
        ),
    ] = None,
    lr: Annotated[
        float | None,
        typer.Option(
            "--lr",
            help="Learning rate (default 2e-5; 2e-3 for --base-model tiny, whose random "
            "weights learn nothing at 2e-5).",
        ),
    ] = None,
    batch_size: Annotated[int | None, typer.Option("--batch-size")] = None,
    grad_accum: Annotated[
        int | None, typer.Option("--grad-accum", help="Gradient accumulation.")
    ] = None,
    lora_r: Annotated[int | None, typer.Option("--lora-r", help="LoRA rank (8).")] = None,
    lora_alpha: Annotated[int | None, typer.Option("--lora-alpha", help="LoRA alpha (16).")] = None,
    lora_dropout: Annotated[float | None, typer.Option("--lora-dropout")] = None,
    target_modules: Annotated[
        str | None,
        typer.Option(
            "--target-modules",
            help="Regex or comma list (default: the language model's projections).",
        ),
    ] = None,
    modules_to_save: Annotated[
        str | None,
        typer.Option(
            "--modules-to-save",
            help="Comma list trained in full (tiny: lm_head, multi_modal_projector).",
        ),
    ] = None,
    phases: Annotated[str, typer.Option("--phases", help="Phases in order.")] = "grounding,cues",
    cold_start_samples: Annotated[
        int,
        typer.Option(
            "--cold-start-samples", help="Rows up to which a phase gets the cold-start epochs."
        ),
    ] = 100,
    full_samples: Annotated[
        int,
        typer.Option("--full-samples", help="Rows from which a phase gets the full-data epochs."),
    ] = 1000,
    load_in_4bit: Annotated[
        bool, typer.Option("--load-in-4bit", help="QLoRA (CUDA and bitsandbytes only).")
    ] = False,
    precision: Annotated[
        str | None, typer.Option("--precision", help="auto (bf16 on GPUs), no, bf16, fp16.")
    ] = None,
    save_every: Annotated[
        int | None, typer.Option("--save-every", help="Epochs between checkpoints.")
    ] = None,
    resume: Annotated[
        bool, typer.Option("--resume", help="Go on from the last checkpoint.")
    ] = False,
    merge: Annotated[bool, typer.Option("--merge", help="Also write OUT/merged.")] = False,
    seed: Annotated[int | None, typer.Option("--seed")] = None,
    as_json: JsonOpt = False,
) -> None:
    """Phased LoRA training (grounding, then cues) of a LLaVA-architecture adapter."""
    from alignbot.training.trainer import train as run_training

    values = {
        "epochs": epochs,
        "lr": lr,
        "batch_size": batch_size,
        "grad_accum": grad_accum,
        "lora_r": lora_r,
        "lora_alpha": lora_alpha,
        "lora_dropout": lora_dropout,
        "target_modules": _targets(target_modules),
        "modules_to_save": _list(modules_to_save),
        "load_in_4bit": load_in_4bit,
        "mixed_precision": precision,
        "save_every": save_every,
        "resume": resume,
        "merge": merge,
        "seed": seed,
    }
    config = _config(data, out, base_model, phases, values, (cold_start_samples, full_samples))
    _quiet_libraries()
    report = run_training(config, None if as_json or not sys.stderr.isatty() else RichProgress())
    if as_json:
        print_json(report.as_json())
        return
    for phase in report.phases:
        loss = f"{phase.loss:.4f}" if phase.loss is not None else "-"
        echo(
            f"{phase.phase}: {phase.status}, {phase.rows} rows, {phase.epochs} epochs, "
            f"{phase.steps} steps, loss {loss}, {phase.seconds:.1f} s"
        )
    echo(
        f"adapter written to {report.adapter} (lr {report.lr:g}); "
        f"use it with `alignbot plan ... --cues llava --adapter {report.adapter}`"
    )


def _quiet_libraries() -> None:
    """transformers' own progress bars and notices would interleave with ours."""
    from transformers.utils import logging as hf_logging

    hf_logging.disable_progress_bar()
    hf_logging.set_verbosity_error()


def register(app: typer.Typer) -> None:
    app.add_typer(dataset_app, name="dataset")
    app.command()(train)
