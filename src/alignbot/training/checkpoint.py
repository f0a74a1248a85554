"""Resumable state: the adapter weights plus optimiser, scheduler and position in the phase.

``OUT/checkpoints/<phase>/`` holds the latest mid-phase state (overwritten each time);
``OUT/phases/<phase>/`` the adapter at the end of that phase, with ``phase.json``.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

from alignbot.errors import InputError

STATE = "trainer_state.pt"
PHASE_DONE = "phase.json"
WEIGHTS = "adapter_model.safetensors"
OPTIONS = "adapter_options.json"  # the options that shape the weights (check_options)


def checkpoint_dir(out: Path, phase: str) -> Path:
    return out / "checkpoints" / phase


def phase_dir(out: Path, phase: str) -> Path:
    return out / "phases" / phase


def save_state(
    folder: Path, model: Any, optimizer: Any, scheduler: Any, *, epoch: int, step: int
) -> None:
    """Write the adapter and the trainer state (call on the main process only)."""
    import torch

    folder.mkdir(parents=True, exist_ok=True)
    model.save_pretrained(folder)
    state = {
        "epoch": epoch,
        "step": step,
        "optimizer": optimizer.state_dict(),
        "scheduler": scheduler.state_dict(),
        "rng": torch.get_rng_state(),
    }
    torch.save(state, folder / f"{STATE}.tmp")
    (folder / f"{STATE}.tmp").replace(folder / STATE)  # never a half-written state file


def check_options(out: Path, options: dict[str, Any], resume: bool) -> None:
    """With ``resume``, refuse options that differ from the ones recorded in ``out`` (the saved
    weights would not fit the new adapter). Writes nothing: see ``record_options``."""
    path = out / OPTIONS
    if resume and path.is_file():
        before = json.loads(path.read_text(encoding="utf-8"))
        changed = [key for key in options if key in before and before[key] != options[key]]
        if changed:
            key = changed[0]
            raise InputError(
                f"--resume: the checkpoint in {out} was trained with --{key.replace('_', '-')} "
                f"{_option_text(before[key])}, not {_option_text(options[key])}: give the same "
                "options, or train into a new --out"
            )


def record_options(out: Path, options: dict[str, Any]) -> None:
    """Record the adapter's options in ``out``, only once the base model and LoRA loaded: a
    run refused before (a missing --base-model) leaves an existing adapter folder as it was."""
    path = out / OPTIONS
    path.with_suffix(".tmp").write_text(json.dumps(options, indent=2), encoding="utf-8")
    path.with_suffix(".tmp").replace(path)


def _option_text(value: Any) -> str:
    if isinstance(value, list):
        return ",".join(str(item) for item in value) or "''"
    return str(value)


def load_weights(model: Any, folder: Path) -> None:
    """Put the adapter weights saved in ``folder`` into the (peft) model; weights saved by an
    adapter of other options (a folder from before ``check_options``) are one line."""
    from peft import get_peft_model_state_dict, set_peft_model_state_dict
    from safetensors.torch import load_file

    saved = load_file(str(folder / WEIGHTS))
    if set(saved) != set(get_peft_model_state_dict(model)):
        raise InputError(
            f"--resume: the checkpoint in {folder} was trained with other adapter options "
            "(--modules-to-save, --target-modules, --lora-r or --base-model): give the same "
            "options, or train into a new --out"
        )
    set_peft_model_state_dict(model, saved)


def load_state(folder: Path) -> dict[str, Any] | None:
    import torch

    path = folder / STATE
    if not path.exists() or not (folder / WEIGHTS).exists():
        return None
    return dict(torch.load(path, map_location="cpu", weights_only=False))


def mark_done(folder: Path, summary: dict[str, Any]) -> None:
    (folder / PHASE_DONE).write_text(json.dumps(summary, indent=2), encoding="utf-8")


def done_summary(folder: Path) -> dict[str, Any] | None:
    path = folder / PHASE_DONE
    if not path.exists() or not (folder / WEIGHTS).exists():
        return None
    return dict(json.loads(path.read_text(encoding="utf-8")))
