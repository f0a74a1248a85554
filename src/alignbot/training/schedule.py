"""The paper's epoch schedule and the training settings.

Epochs: 60 in cold start (only dozens of samples, so the model memorises the first reminders),
lowered gradually back to 40 as the data grows. Learning rate: 2e-5 (the paper saw no difference
across 1e-5..5e-5); the tiny random model needs a much larger one (``TINY_LR``).
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from alignbot.errors import InputError
from alignbot.training.samples import PHASES, Phase
from alignbot.training.tiny import TINY, TINY_LR

PAPER_LR = 2e-5
# the language model's attention and MLP projections; the vision tower's are left alone
LM_TARGETS = r".*language_model.*\.(q_proj|k_proj|v_proj|o_proj|gate_proj|up_proj|down_proj)"
TINY_MODULES_TO_SAVE = ("lm_head", "multi_modal_projector")  # random weights must learn too


# a phase with more epochs than this only overfits (and its warm-up never ends)
MAX_EPOCHS = 1_000
MAX_BATCH = 4_096  # rows a step (and steps accumulated): far above what any GPU holds
MAX_SEED = 2**32 - 1


@dataclass(frozen=True)
class EpochSchedule:
    cold_start_epochs: int = 60
    epochs: int = 40
    cold_start_samples: int = 100  # up to this many rows: cold start
    full_samples: int = 1000  # from this many rows on: the full-data epochs

    def for_samples(self, count: int) -> int:
        """Epochs for a phase of ``count`` training rows (linear between the thresholds)."""
        if count <= self.cold_start_samples:
            return self.cold_start_epochs
        if count >= self.full_samples:
            return self.epochs
        share = (count - self.cold_start_samples) / (self.full_samples - self.cold_start_samples)
        return round(self.cold_start_epochs + share * (self.epochs - self.cold_start_epochs))


def _shown(value: int) -> str:
    """A number for a message, shortened (a typo can be 30 digits long)."""
    text = str(value)
    return text if len(text) <= 20 else f"{text[:17]}..."


@dataclass
class TrainConfig:
    data: Path
    out: Path
    base_model: str = TINY
    phases: tuple[Phase, ...] = PHASES
    epochs: int | None = None  # overrides the schedule for every phase
    schedule: EpochSchedule = field(default_factory=EpochSchedule)
    lr: float | None = None  # None: PAPER_LR, or TINY_LR for the tiny model
    batch_size: int = 4
    grad_accum: int = 1
    warmup_ratio: float = 0.03
    weight_decay: float = 0.0
    max_grad_norm: float = 1.0
    lora_r: int = 8
    lora_alpha: int = 16
    lora_dropout: float = 0.05
    target_modules: str | list[str] = LM_TARGETS
    modules_to_save: list[str] | None = None  # None: TINY_MODULES_TO_SAVE for the tiny model
    load_in_4bit: bool = False
    mixed_precision: str = "auto"  # auto (bf16 on a GPU that has it), no, bf16, fp16
    max_length: int = 2048
    save_every: int = 10  # epochs between resumable checkpoints
    resume: bool = False
    merge: bool = False
    seed: int = 0

    @property
    def tiny(self) -> bool:
        return self.base_model == TINY

    def learning_rate(self) -> float:
        if self.lr is not None:
            return self.lr
        return TINY_LR if self.tiny else PAPER_LR

    def to_save(self) -> list[str] | None:
        if self.modules_to_save is not None:
            return self.modules_to_save or None
        return list(TINY_MODULES_TO_SAVE) if self.tiny else None

    def adapter_options(self) -> dict[str, Any]:
        """The options that shape the adapter's weights: a resume must use the same ones."""
        return {
            "base_model": self.base_model,
            "lora_r": self.lora_r,
            "target_modules": self.target_modules,
            "modules_to_save": self.to_save() or [],
        }

    def epochs_for(self, rows: int) -> int:
        return self.epochs if self.epochs is not None else self.schedule.for_samples(rows)

    def check(self) -> None:
        if self.epochs is not None and not 1 <= self.epochs <= MAX_EPOCHS:
            raise InputError(f"--epochs must be 1 to {MAX_EPOCHS}, not {_shown(self.epochs)}")
        for flag, value in (("--batch-size", self.batch_size), ("--grad-accum", self.grad_accum)):
            if not 1 <= value <= MAX_BATCH:
                raise InputError(f"{flag} must be 1 to {MAX_BATCH}, not {_shown(value)}")
        if self.mixed_precision not in ("auto", "no", "bf16", "fp16"):
            raise InputError("--precision must be auto, no, bf16 or fp16")
        unknown = [p for p in self.phases if p not in PHASES]
        if unknown or not self.phases:
            raise InputError(f"--phases takes grounding and/or cues, not {','.join(unknown)!r}")
        self._check_ranges()
        self._check_modules()

    def _check_ranges(self) -> None:
        """Every number in its range before anything is loaded (a bad one would otherwise fail
        deep inside torch or peft, minutes later, or train nothing)."""
        if self.lr is not None and not (math.isfinite(self.lr) and self.lr > 0):
            raise InputError(f"--lr must be a finite number above 0 (e.g. 2e-5), not {self.lr}")
        if self.lora_r < 1:
            raise InputError(f"--lora-r must be at least 1 (e.g. 8), not {self.lora_r}")
        if not (math.isfinite(self.lora_alpha) and self.lora_alpha > 0):
            raise InputError(f"--lora-alpha must be above 0 (e.g. 16), not {self.lora_alpha}")
        if not (math.isfinite(self.lora_dropout) and 0 <= self.lora_dropout < 1):
            raise InputError(
                f"--lora-dropout must be in [0, 1) (e.g. 0.05), not {self.lora_dropout}"
            )
        if not 0 <= self.seed <= MAX_SEED:  # the range torch and numpy seed with
            raise InputError(f"--seed must be 0 to {MAX_SEED} (2**32 - 1), not {_shown(self.seed)}")
        if self.save_every < 1:
            raise InputError(f"--save-every must be at least 1 epoch, not {self.save_every}")
        cold, full = self.schedule.cold_start_samples, self.schedule.full_samples
        if cold < 0 or full < 0:
            raise InputError(
                f"--cold-start-samples and --full-samples must be 0 or more, not {cold} and {full}"
            )

    def _check_modules(self) -> None:
        targets = self.target_modules
        if isinstance(targets, str):
            try:
                re.compile(targets)
            except re.error as exc:
                raise InputError(
                    f"--target-modules {targets!r} is not a valid regex ({exc}): give a regex "
                    "or module names separated by commas"
                ) from exc
        elif not targets:
            raise InputError("--target-modules is empty: give a regex or module names")
        if self.modules_to_save is not None and any(not n.strip() for n in self.modules_to_save):
            raise InputError("--modules-to-save holds an empty name")
