"""The loss log (JSON Lines, one record per optimiser step or evaluation) and its plot."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

LOSS_LOG = "loss.jsonl"
LOSS_PLOT = "loss.png"


class LossLog:
    """Appends records; a resumed run keeps adding to the same file."""

    def __init__(self, path: Path, *, enabled: bool = True) -> None:
        self.path = path
        self.enabled = enabled

    def write(self, **record: Any) -> None:
        if not self.enabled:
            return
        with self.path.open("a", encoding="utf-8") as handle:
            handle.write(json.dumps(record) + "\n")


def read_log(path: Path) -> list[dict[str, Any]]:
    if not path.exists():
        return []
    return [json.loads(line) for line in path.read_text("utf-8").splitlines() if line.strip()]


def plot_losses(log_path: Path, png: Path) -> Path | None:
    """Training loss per step and validation loss per evaluation, one colour per phase."""
    records = read_log(log_path)
    if not records:
        return None
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    figure, axes = plt.subplots(figsize=(8, 4.5))
    offset = 0
    for phase in dict.fromkeys(r["phase"] for r in records):
        steps = [r for r in records if r["phase"] == phase and "loss" in r]
        evals = [r for r in records if r["phase"] == phase and "val_loss" in r]
        if steps:
            axes.plot(
                [offset + r["step"] for r in steps],
                [r["loss"] for r in steps],
                label=f"{phase} train",
                linewidth=1,
            )
        if evals:
            axes.plot(
                [offset + r["step"] for r in evals],
                [r["val_loss"] for r in evals],
                "o--",
                label=f"{phase} validation",
            )
        offset += max((r["step"] for r in steps), default=0)
    axes.set_xlabel("optimiser step (phases in order)")
    axes.set_ylabel("cross-entropy on answer tokens")
    axes.set_yscale("log")
    axes.legend()
    axes.grid(alpha=0.3)
    figure.tight_layout()
    figure.savefig(png, dpi=120)
    plt.close(figure)
    return png
