"""Resumable state: the adapter weights plus optimiser, scheduler and position in the phase.

``OUT/checkpoints/<phase>/`` holds the latest mid-phase state (overwritten each time);
``OUT/phases/<phase>/`` the adapter at the end of that phase, with ``phase.json``.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

STATE = "trainer_state.pt"
PHASE_DONE = "phase.json"
WEIGHTS = "adapter_model.safetensors"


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


def load_weights(model: Any, folder: Path) -> None:
    """Put the adapter weights saved in ``folder`` into the (peft) model."""
    from peft import set_peft_model_state_dict
    from safetensors.torch import load_file

    set_peft_model_state_dict(model, load_file(str(folder / WEIGHTS)))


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
