"""Cues from a LLaVA-architecture model with a LoRA adapter, in this process (transformers).

The adapter trained by ``alignbot train`` (or a merged model) is asked the paper's concise
question, "<user> wants a robot to <task>. Can you provide some cues to the robot?", with the
zero-shot "Let's think step by step." line, about the observation's picture (the stored image,
else the scene drawn by the sim renderer, else a blank canvas: the same pictures it was trained
on). Its answer is read by ``alignbot.cues.format.parse_cues``. When nothing can be read from it,
the memory adapter's cues are returned instead, with a logged warning, never an empty answer.
torch and transformers are imported only when the model is first needed.
"""

from __future__ import annotations

import logging
import tempfile
from pathlib import Path
from typing import Any, ClassVar

from alignbot.cues.base import CueGenerator, CueRequest
from alignbot.errors import InputError
from alignbot.reminders.base import ReminderInterpreter
from alignbot.types import Cue

log = logging.getLogger(__name__)


def _folder(path: str | None, what: str, flag: str) -> Path | None:
    if path is None:
        return None
    folder = Path(path).expanduser()
    if not folder.is_dir():
        raise InputError(f"{what} {folder} does not exist: check {flag}")
    return folder


class LlavaCueGenerator:
    """The fine-tuned adapter of the paper, run locally; see the module docstring."""

    name: ClassVar[str] = "llava"

    def __init__(
        self,
        adapter: str | None = None,
        base_model: str | None = None,
        *,
        think: bool | None = None,
        max_new_tokens: int = 256,
        temperature: float = 0.0,
        device: str | None = None,
        fallback: CueGenerator | None = None,
        interpreter: ReminderInterpreter | None = None,
        **_: object,
    ) -> None:
        self.adapter = _folder(adapter, "adapter folder", "--adapter")
        self.base_model = base_model
        if self.adapter is None and base_model is None:
            raise InputError("--cues llava needs --adapter ADAPTER (from `alignbot train`)")
        if self.adapter is None:
            _folder(base_model, "model folder", "the base_model option")
        self.think = think  # None: as the adapter was trained (manifest), else the paper's CoT
        self.max_new_tokens = max_new_tokens
        self.temperature = temperature
        self.device = device
        self.fallback = fallback
        self.interpreter = interpreter
        self._loaded: tuple[Any, Any] | None = None

    # -- model -------------------------------------------------------------------------------

    def _load(self) -> tuple[Any, Any]:
        if self._loaded is None:
            self._loaded = self._load_model()
        return self._loaded

    def _load_model(self) -> tuple[Any, Any]:
        import torch
        from transformers.utils import logging as hf_logging

        from alignbot.training.modeling import load_adapter, load_model, load_processor

        device = self.device or ("cuda" if torch.cuda.is_available() else "cpu")
        dtype = torch.bfloat16 if device.startswith("cuda") else None
        bars = hf_logging.is_progress_bar_enabled()
        hf_logging.disable_progress_bar()  # a loading bar would land in the middle of a plan
        try:
            if self.adapter is not None:
                model, processor = load_adapter(self.adapter, self.base_model, dtype=dtype)
            else:
                folder = Path(str(self.base_model)).expanduser()
                model, processor = load_model(folder, dtype=dtype), load_processor(folder)
        finally:
            if bars:
                hf_logging.enable_progress_bar()
        model.to(device)
        model.eval()
        return model, processor

    def uses_think_line(self) -> bool:
        if self.think is not None:
            return self.think
        from alignbot.training.modeling import read_manifest

        folder = self.adapter or Path(str(self.base_model)).expanduser()
        return bool(read_manifest(folder).get("think_trained", True))

    # -- cues --------------------------------------------------------------------------------

    def answer_text(self, request: CueRequest) -> str:
        """The model's raw answer for the request (what ``generate`` parses)."""
        from alignbot.training.conversation import cue_prompt
        from alignbot.training.generate import answer
        from alignbot.training.images import observation_image

        model, processor = self._load()
        prompt = cue_prompt(request.user, request.task, think=self.uses_think_line())
        with tempfile.TemporaryDirectory() as scratch:
            image = observation_image(request.image, request.scene, Path(scratch))
        return answer(
            model,
            processor,
            prompt,
            image,
            max_new_tokens=self.max_new_tokens,
            temperature=self.temperature,
        )

    def generate(self, request: CueRequest) -> list[Cue]:
        from alignbot.cues.format import parse_cues

        text = self.answer_text(request)
        cues = parse_cues(text, user=request.user, interpreter=self.interpreter)
        if cues:
            return cues
        log.warning(
            "the llava adapter wrote no readable cue (%.120r): using the memory "
            "adapter's cues instead",
            text,
        )
        return self._fallback().generate(request)

    def _fallback(self) -> CueGenerator:
        if self.fallback is None:
            from alignbot.cues.memory import MemoryCueGenerator

            self.fallback = MemoryCueGenerator()
        return self.fallback
